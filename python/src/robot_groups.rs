//! Each robot's group and radius, by id: what `Simulation`, `BatchedEnv` and the
//! learning wrappers report as ``groups``, ``group_ids`` and ``radii``.

use bevy_ecs::prelude::{Entity, World};
use swarmsim_api::RobotDisk;
use swarmsim_core::scenario::Scenario;

/// The robot groups of a built world.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotGroupTable {
    /// The scenario's group names, by group index (`[robot]`'s first).
    pub names: Vec<String>,
    /// Each robot's group index, by id; -1 for a robot a plugin added.
    pub group_of: Vec<i64>,
    /// Each robot's radius (m), by id: its body's (`[robot]`'s for a robot without one).
    pub radii: Vec<f64>,
}

impl RobotGroupTable {
    /// The groups of `world`'s robots, `entities` by robot id.
    pub fn of(world: &World, entities: &[Entity]) -> Self {
        let scenario = world.resource::<Scenario>();
        Self {
            names: scenario.groups.iter().map(|g| g.name.clone()).collect(),
            group_of: (0..entities.len())
                .map(|id| scenario.robots.get(id).map_or(-1, |r| i64::from(r.group)))
                .collect(),
            radii: entities
                .iter()
                .map(|&e| {
                    world
                        .get::<RobotDisk>(e)
                        .map_or(scenario.robot_radius, |d| d.radius)
                })
                .collect(),
        }
    }
}
