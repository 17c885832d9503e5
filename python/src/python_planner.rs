//! Desired velocities set from Python (`Simulation.set_desired_velocities`): a planner
//! in the `Plan` stage, so that the paper's law regulates to them.

use bevy_ecs::prelude::{IntoScheduleConfigs, Query, Res, Resource};
use swarmsim_api::config_checks::{check_keys, table};
use swarmsim_api::{
    DVec2, DesiredVelocity, Plugin, PluginContext, PluginError, Robot, StepSystems,
};

/// Each robot's desired velocity (m/s) by robot id while set; `None` leaves them to the
/// scenario (its goals or `v_des`).
#[derive(Resource, Clone, Debug, Default, PartialEq)]
pub struct PlannedVelocities(pub Option<Vec<DVec2>>);

/// Always built by the bindings; writes [`PlannedVelocities`] after the goal stage.
pub struct PythonPlannerPlugin;

impl Plugin for PythonPlannerPlugin {
    fn name(&self) -> &'static str {
        "python_planner"
    }

    fn summary(&self) -> &'static str {
        "desired velocities set from Python (swarmsim.Simulation.set_desired_velocities)"
    }

    fn example_config(&self) -> &'static str {
        ""
    }

    fn always_built(&self) -> bool {
        true
    }

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        check_keys("", table("", &config)?, &[])?;
        ctx.world.init_resource::<PlannedVelocities>();
        ctx.step.add_systems(
            apply_planned_velocities
                .in_set(StepSystems::Plan)
                .after(swarmsim_core::goals::seek_goals),
        );
        Ok(())
    }
}

/// Overwrites each robot's desired velocity with the planned one, when set.
fn apply_planned_velocities(
    planned: Res<PlannedVelocities>,
    mut robots: Query<(&Robot, &mut DesiredVelocity)>,
) {
    if let Some(planned) = &planned.0 {
        for (robot, mut v_des) in &mut robots {
            v_des.0 = planned[robot.id as usize];
        }
    }
}
