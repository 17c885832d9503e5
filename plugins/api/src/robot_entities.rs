//! Giving every robot entity components while a plugin builds.

use bevy_ecs::prelude::{Entity, EntityWorldMut, World};

use crate::Robot;

/// Calls `give` on every robot entity with its id, in query order. The entities are
/// collected first: components cannot be inserted while the world is being queried.
pub fn for_every_robot_entity(world: &mut World, mut give: impl FnMut(u32, EntityWorldMut<'_>)) {
    let robots: Vec<(Entity, u32)> = world
        .query::<(Entity, &Robot)>()
        .iter(world)
        .map(|(e, r)| (e, r.id))
        .collect();
    for (entity, id) in robots {
        give(id, world.entity_mut(entity));
    }
}
