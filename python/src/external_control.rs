//! `[plugins.external]`: forces set from Python replace the paper's law.

use bevy_ecs::prelude::{Entity, IntoScheduleConfigs, Query, Res, Resource, With};
use swarmsim_api::config_checks::{check_keys, table};
use swarmsim_api::{
    DVec2, ForceAccumulator, PaperTerms, Plugin, PluginContext, PluginError, Robot, StepSystems,
};

/// The plugin's name, as `[plugins.external]` writes it.
pub const EXTERNAL: &str = "external";

/// The force each robot applies (N), indexed by robot id; held until set again.
#[derive(Resource, Clone, Debug, Default, PartialEq)]
pub struct ExternalForces(pub Vec<DVec2>);

/// Turns off both of the paper's terms for every robot and applies [`ExternalForces`]
/// in the `Control` set instead. Actuator limits, physics and collision counting run
/// as for any controller.
pub struct ExternalControlPlugin;

impl Plugin for ExternalControlPlugin {
    fn name(&self) -> &'static str {
        EXTERNAL
    }

    fn summary(&self) -> &'static str {
        "forces set from Python (swarmsim.Simulation.set_forces) replace the paper's law"
    }

    fn example_config(&self) -> &'static str {
        "[plugins.external]\n"
    }

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        check_keys("", table("", &config)?, &[])?;
        let robots: Vec<Entity> = ctx
            .world
            .query_filtered::<Entity, With<Robot>>()
            .iter(ctx.world)
            .collect();
        for entity in &robots {
            ctx.world.entity_mut(*entity).insert(PaperTerms {
                regulation: false,
                repulsion: false,
            });
        }
        // Indexed by robot id: `ctx.robots` lists every robot of the run in id order.
        ctx.world
            .insert_resource(ExternalForces(vec![DVec2::ZERO; ctx.robots.len()]));
        ctx.step
            .add_systems(apply_external_forces.in_set(StepSystems::Control));
        Ok(())
    }
}

/// Adds each robot's external force to its accumulator.
fn apply_external_forces(
    forces: Res<ExternalForces>,
    mut robots: Query<(&Robot, &mut ForceAccumulator)>,
) {
    for (robot, mut accumulator) in &mut robots {
        accumulator.add_force(forces.0[robot.id as usize]);
    }
}
