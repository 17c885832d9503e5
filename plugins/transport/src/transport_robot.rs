//! Components the plugin puts on its robots: what each robot knows, its integral state, its force.

use bevy_ecs::prelude::Component;
use glam::DVec2;

use crate::assembly_sensor::AssemblyContact;
use crate::rim_search::RimBlocks;

/// A robot holding the payload, and the geometry of its own part of the assembly: the
/// only payload facts it knows (not the mass, inertia or drag).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct TransportRobot {
    /// Its attachment point in the payload frame (m).
    pub anchor: DVec2,
    /// Its share of the payload rim, in the payload frame (m).
    pub rim_share: RimBlocks,
}

/// The robot's own integral of its velocity error (m), clamped at `integral_limit`.
#[derive(
    Component, Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize,
)]
pub struct PiIntegral(pub DVec2);

/// What the robot applied this step, by term (N).
#[derive(
    Component, Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize,
)]
pub struct TransportForce {
    /// The P or PI velocity term.
    pub regulation: DVec2,
    /// The obstacle term `-m k_R phi'(delta*) e_d*`.
    pub repulsion: DVec2,
    /// The sum after `max_force` saturation: what the robot hands to its actuators.
    pub applied: DVec2,
    /// `true` when `max_force` cut the sum this step.
    pub saturated: bool,
    /// The closest sensed obstacle, if any.
    pub contact: Option<AssemblyContact>,
}
