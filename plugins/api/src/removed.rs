//! Robots that have left the world.

use bevy_ecs::prelude::Component;

/// Marks a robot that has left the world (`[goals] on_arrival = "remove"`: it reached its
/// last goal). The entity, its [`Robot`](crate::Robot) id and its last state stay, so ids
/// stay dense and stable in every per-id table (the neighbour grid, the engine's robot
/// list, noise streams, output files); nothing is renumbered.
///
/// It is a disabling component: the simulation registers it with
/// `World::register_disabling_component`, so every query that does not name it, the core
/// stages' and every plugin's, skips removed robots without a filter of its own. A query
/// that must still see them (the summary, a checkpoint) names it with
/// `bevy_ecs::query::Allow<Removed>` or `Has<Removed>`. The neighbour grid leaves them out
/// ([`NeighborGrid::is_present`](crate::NeighborGrid::is_present)), and the physics stage
/// disables their engine bodies for good.
#[derive(Component, Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Removed {
    /// The step whose `Sense` stage removed it (the first step it took no part in).
    pub step: u64,
}
