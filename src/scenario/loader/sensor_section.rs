//! `[robot] sensor`, `rays` and `ray_phase`.

use crate::model::SensorModel;
use crate::scenario::numeric_limits::MAX_RAYS;
use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::{RayPhase, RobotDefaults, SensorKind};

use super::checker::Checker;

impl Checker<'_> {
    /// `[robot] sensor`, `rays` and `ray_phase`: the beam keys belong to the ray sensor
    /// only, and it needs a beam count.
    pub(super) fn sensor_model(&self, robot: &RobotDefaults) -> Result<SensorModel, ScenarioError> {
        match robot.sensor {
            SensorKind::Exact => {
                for (key, given) in [
                    ("robot.rays", robot.rays.is_some()),
                    ("robot.ray_phase", robot.ray_phase.is_some()),
                ] {
                    if given {
                        return Err(self.error(
                            key,
                            "…",
                            "applies only to the ray sensor: set `robot.sensor = \"rays\"` or remove this key",
                        ));
                    }
                }
                Ok(SensorModel::Exact)
            }
            SensorKind::Rays => {
                let Some(beams) = robot.rays else {
                    return Err(self.error(
                        "robot.sensor",
                        "\"rays\"",
                        "needs `robot.rays`, the number of beams (for example `rays = 32`)",
                    ));
                };
                if !(1..=i64::from(MAX_RAYS)).contains(&beams) {
                    return Err(self.error(
                        "robot.rays",
                        beams,
                        &format!("must be a number of beams from 1 to {MAX_RAYS}"),
                    ));
                }
                Ok(SensorModel::Rays {
                    beams: beams as u32,
                    random_phase: robot.ray_phase == Some(RayPhase::Random),
                })
            }
        }
    }
}
