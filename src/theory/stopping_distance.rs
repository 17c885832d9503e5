//! Whether the sensing range covers the robot's stopping distance, and whether force
//! saturation leaves the repulsion the head-on clearance needs.

use swarmsim_api::PotentialField;

use super::headon_clearance::HeadOnClearance;
use crate::model::{CheckWarning, WarningKind};

/// Warnings for a robot of mass `mass` entering the range `dc` as in `headon`, with the
/// repulsive acceleration `max_repulsion` of Eq. (39) at the clearance and the
/// scenario's optional force limit `max_force` (N).
///
/// The stopping distance under Eq. (26) is `dc - headon_min_gap`; the range covers it
/// when the head-on robot turns back before reaching the obstacle. With saturation, no
/// robot can stop in less than `m v0^2 / (2 F_max)`, which must fit in `dc` too.
pub fn stopping_warnings(
    headon: &HeadOnClearance,
    dc: f64,
    mass: f64,
    max_repulsion: Option<f64>,
    max_force: Option<f64>,
) -> Vec<CheckWarning> {
    let mut warnings = Vec::new();
    if headon.collides {
        warnings.push(CheckWarning::new(
            WarningKind::StoppingDistance,
            format!(
                "the sensing range dc = {dc} m does not cover the stopping distance at v0 = {} m/s: on the head-on line (Eq. 26) the robot reaches the obstacle after {:.3} s at {:.4} m/s (the repulsion is capped at its value at the gap floor {:.1e} m)",
                headon.v0,
                headon.time,
                headon.impact_speed.unwrap_or(0.0),
                PotentialField::GAP_FLOOR_FRACTION * dc
            ),
        ));
    }
    if let Some(f_max) = max_force {
        let braking = mass * headon.v0 * headon.v0 / (2.0 * f_max);
        if braking >= dc {
            warnings.push(CheckWarning::new(
                WarningKind::StoppingDistance,
                format!(
                    "with max_force = {f_max} N a robot of {mass} kg at v0 = {} m/s needs at least {braking:.4} m to stop, more than the sensing range dc = {dc} m",
                    headon.v0
                ),
            ));
        }
        if let Some(a) = max_repulsion
            && mass * a > f_max
        {
            warnings.push(CheckWarning::new(
                WarningKind::ForceSaturation,
                format!(
                    "the head-on clearance needs a repulsive force of {:.4} N (Eq. 39), above max_force = {f_max} N: saturation clips it and the clearance is not guaranteed",
                    mass * a
                ),
            ));
        }
    }
    warnings
}
