//! What every world stepped from Python is built with: the plugins and the robots in id
//! order.

use bevy_ecs::prelude::{Entity, World};
use swarmsim_api::{Plugin, Robot};

use crate::external_control::ExternalControlPlugin;
use crate::python_planner::PythonPlannerPlugin;

/// The plugins of a world stepped from Python: the shipped ones, external forces
/// (`[plugins.external]`) and desired velocities from Python.
pub fn python_plugins() -> Vec<Box<dyn Plugin>> {
    let mut plugins = swarmsim_core::default_plugins();
    plugins.push(Box::new(ExternalControlPlugin));
    plugins.push(Box::new(PythonPlannerPlugin));
    plugins
}

/// The robot entities of `world`, indexed by robot id.
pub fn robots_by_id(world: &mut World) -> Vec<Entity> {
    let mut rows: Vec<(u32, Entity)> = world
        .query::<(Entity, &Robot)>()
        .iter(world)
        .map(|(e, r)| (r.id, e))
        .collect();
    rows.sort_unstable_by_key(|&(id, _)| id);
    rows.into_iter().map(|(_, e)| e).collect()
}
