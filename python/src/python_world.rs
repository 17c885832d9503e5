//! What every world stepped from Python is built with: the plugins, the robots in id
//! order, and a schedule that senses the current state between steps.

use bevy_ecs::prelude::{Entity, IntoScheduleConfigs, Schedule, World};
use bevy_ecs::schedule::{ScheduleLabel, SingleThreadedExecutor};
use swarmsim_api::{Plugin, Robot};
use swarmsim_core::sensing::{rebuild_neighbor_grid, sense};

use crate::external_control::ExternalControlPlugin;
use crate::python_planner::PythonPlannerPlugin;

/// Senses the current state without stepping: percepts and observations between steps.
#[derive(ScheduleLabel, Debug, Clone, PartialEq, Eq, Hash)]
struct SenseNow;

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

/// A schedule that rebuilds the neighbour grid and senses, the step's Sense stage alone.
pub fn sense_now_schedule() -> Schedule {
    let mut schedule = Schedule::new(SenseNow);
    schedule.set_executor(SingleThreadedExecutor::new());
    schedule.add_systems((rebuild_neighbor_grid, sense).chain());
    schedule
}
