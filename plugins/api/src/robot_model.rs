//! The robot every robot of a run is: one disk radius, mass and sensing range.

use bevy_ecs::prelude::Resource;

/// The scenario's `[robot]` values, shared by every robot.
///
/// Swarms are homogeneous: the physics engine, the sensors and the controllers all use
/// these values, so no component carries a per-robot radius, mass or range.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct RobotModel {
    /// Disk radius `r` (m).
    pub radius: f64,
    /// Mass `m` (kg).
    pub mass: f64,
    /// Sensing range `delta_c` (m): obstacles whose gap is at most this are sensed.
    pub sensing_range: f64,
}
