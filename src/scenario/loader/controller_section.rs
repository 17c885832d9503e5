//! `[controller]`: the paper's gains, the desired velocity and the actuator limits.

use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::ControllerSection;
use crate::scenario::validated_scenario::ControllerParams;

use super::checker::Checker;

impl Checker<'_> {
    /// Checks every `[controller]` key.
    pub(super) fn controller(
        &self,
        c: &ControllerSection,
    ) -> Result<ControllerParams, ScenarioError> {
        Ok(ControllerParams {
            k: self.positive("controller.k", c.k)?,
            k_r: self.positive("controller.k_r", c.k_r)?,
            p: self.positive("controller.p", c.p)?,
            v_des: self.velocity("controller.v_des", c.v_des)?,
            force_law: c.force_law,
            avoid_robots: c.avoid_robots,
            max_force: c
                .max_force
                .map(|f| self.positive("controller.max_force", f))
                .transpose()?,
            max_speed: c
                .max_speed
                .map(|s| {
                    self.positive("controller.max_speed", s)
                        .and_then(|s| self.speed("controller.max_speed", s))
                })
                .transpose()?,
        })
    }
}
