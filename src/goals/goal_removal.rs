//! `[goals] on_arrival = "remove"`: robots that reached their last goal leave the world.

use bevy_ecs::prelude::{Entity, World};
use swarmsim_api::{Removed, Robot, SimClock};

use super::goal_progress::GoalProgress;
use crate::physics::PhysicsWorld;

/// `Sense`, before the neighbour grid is built: every robot that has arrived and is still
/// in the world leaves it. Arrivals are found in `Record` from the state after a step, so
/// a robot that arrived during step `n` is removed at the start of step `n + 1`: its last
/// trajectory row is the last record step before its arrival time (none at or after it;
/// the arrival point itself is in the goals table), and a robot that starts on its goal
/// writes no row.
///
/// The entity keeps its id and its state at arrival and gains [`Removed`], which hides it
/// from every query that does not name it; its engine body is disabled for good. Robots
/// are removed in id order, so the ECS tables, and every query's order after them, are the
/// same in a resumed run, which removes the saved robots in (step, id) order.
pub fn remove_arrived(world: &mut World) {
    let step = world.resource::<SimClock>().step;
    let mut arrived: Vec<(u32, Entity)> = world
        .query::<(Entity, &Robot, &GoalProgress)>()
        .iter(world)
        .filter(|(_, _, p)| p.arrived_at.is_some())
        .map(|(e, r, _)| (r.id, e))
        .collect();
    if arrived.is_empty() {
        return;
    }
    arrived.sort_unstable_by_key(|&(id, _)| id);
    for (id, entity) in arrived {
        remove_robot(world, entity, id, Removed { step });
    }
}

/// Takes robot `id` (entity `entity`) out of the world, marked `removed`.
pub fn remove_robot(world: &mut World, entity: Entity, id: u32, removed: Removed) {
    world.entity_mut(entity).insert(removed);
    world.resource_mut::<PhysicsWorld>().remove_robot(id);
}

/// The removed robots of `world` as a checkpoint keeps them: (step, id), in removal order.
pub fn removed_robots(world: &mut World) -> Vec<(u64, u32)> {
    let mut removed: Vec<(u64, u32)> = world
        .query::<(&Robot, &Removed)>()
        .iter(world)
        .map(|(r, m)| (m.step, r.id))
        .collect();
    removed.sort_unstable();
    removed
}

/// Removes again, in the saved (step, id) order, the robots [`removed_robots`] listed.
pub fn restore_removed(world: &mut World, saved: &[(u64, u32)]) -> Result<(), String> {
    let entities: std::collections::BTreeMap<u32, Entity> = world
        .query::<(Entity, &Robot)>()
        .iter(world)
        .map(|(e, r)| (r.id, e))
        .collect();
    for &(step, id) in saved {
        let entity = *entities
            .get(&id)
            .ok_or_else(|| format!("the checkpoint removes robot {id}, which this run lacks"))?;
        remove_robot(world, entity, id, Removed { step });
    }
    Ok(())
}
