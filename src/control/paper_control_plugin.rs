//! The paper's controller's set-up: its law in Control, the actuator limits in Actuate.

use bevy_ecs::prelude::IntoScheduleConfigs;
use swarmsim_api::{ActuateSystems, Plugin, PluginContext, PluginError, StepSystems};

use super::actuator_limits::ActuatorLimits;
use super::control_systems::{PaperControl, accumulate_paper_control, saturate_forces};
use super::paper_controller::PaperController;
use crate::model::{core_stage_identity, refuse_stage_keys};
use crate::scenario::Scenario;

/// The paper's law `u = -k (v - v_des) - k_R phi'(delta*) e_d*` from each robot's
/// percept, and the `[controller]` force and speed limits.
///
/// Installs [`PaperControl`]; runs [`accumulate_paper_control`] in
/// [`StepSystems::Control`] and [`saturate_forces`] in [`ActuateSystems::Limit`].
#[derive(Debug, Default, Clone, Copy)]
pub struct PaperControlPlugin;

impl Plugin for PaperControlPlugin {
    core_stage_identity!(
        "paper_controller",
        "the paper's velocity regulation and obstacle term, actuator limits (core stage, always built)",
    );

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        refuse_stage_keys(&config)?;
        let scenario = ctx.world.resource::<Scenario>();
        let c = scenario.controller;
        let control = PaperControl {
            controller: PaperController {
                k: c.k,
                k_r: c.k_r,
                field: scenario.potential_field(),
            },
            limits: ActuatorLimits {
                max_force: c.max_force,
                max_speed: c.max_speed,
            },
        };
        ctx.world.insert_resource(control);
        ctx.step
            .add_systems(accumulate_paper_control.in_set(StepSystems::Control));
        ctx.step
            .add_systems(saturate_forces.in_set(ActuateSystems::Limit));
        Ok(())
    }
}
