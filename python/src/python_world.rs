//! What every world stepped from Python is built with (the plugins, the robots in id
//! order) and reads of its robots in that order.

use bevy_ecs::prelude::{Entity, Has, World};
use swarmsim_api::{DVec2, DriveState, Kinematics, Plugin, Removed, Robot, WheelCommand};
use swarmsim_core::goals::goal_of;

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

/// The robot entities of `world`, indexed by robot id, removed robots included (they
/// keep their ids and report their state at arrival).
pub fn robots_by_id(world: &mut World) -> Vec<Entity> {
    let mut rows: Vec<(u32, Entity)> = world
        .query::<(Entity, &Robot, Has<Removed>)>()
        .iter(world)
        .map(|(e, r, _)| (r.id, e))
        .collect();
    rows.sort_unstable_by_key(|&(id, _)| id);
    rows.into_iter().map(|(_, e)| e).collect()
}

/// Each robot's (position, velocity), in the order of `entities`.
pub fn kinematics_of(world: &World, entities: &[Entity]) -> Vec<Kinematics> {
    entities
        .iter()
        .map(|&e| *world.get::<Kinematics>(e).expect("robots have Kinematics"))
        .collect()
}

/// Each robot's goal, in the order of `entities`.
pub fn goals_of(world: &World, entities: &[Entity]) -> Vec<Option<DVec2>> {
    entities.iter().map(|&e| goal_of(world, e)).collect()
}

/// Each differential-drive robot's heading (rad), in the order of `entities`; `None` for
/// holonomic robots.
pub fn headings_of(world: &World, entities: &[Entity]) -> Vec<Option<f64>> {
    entities
        .iter()
        .map(|&e| world.get::<DriveState>(e).map(|d| d.heading))
        .collect()
}

/// Holds `speeds` (left, right; one pair per robot, in the order of `entities`) as the
/// wheel command of each robot from the next step on.
pub fn hold_wheel_speeds(world: &mut World, entities: &[Entity], speeds: Vec<DVec2>) {
    for (&entity, c) in entities.iter().zip(speeds) {
        world.entity_mut(entity).insert(WheelCommand {
            left: c.x,
            right: c.y,
        });
    }
}
