//! Collision messages: ground truth from the contact engine.

use bevy_ecs::prelude::Message;
use glam::DVec2;

/// What collided with what.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum CollisionKind {
    /// A robot touched an obstacle; `other` is the obstacle index.
    RobotObstacle,
    /// Two robots touched; `other` is the second robot's id.
    RobotRobot,
}

impl CollisionKind {
    /// The name written in `events.csv`.
    pub fn name(self) -> &'static str {
        match self {
            CollisionKind::RobotObstacle => "robot_obstacle",
            CollisionKind::RobotRobot => "robot_robot",
        }
    }
}

/// A collision that started this step: the contact manifold reached distance <= 0.
///
/// A pair that stays in contact produces one message, when it starts. Near-misses inside
/// the engine's prediction distance are not collisions.
#[derive(Message, Clone, Copy, Debug, PartialEq)]
pub struct CollisionStarted {
    /// Simulation time at the end of the step that made contact (s).
    pub time: f64,
    /// The kind of pair.
    pub kind: CollisionKind,
    /// The robot's id (the lower id for robot-robot).
    pub robot: u32,
    /// Obstacle index or second robot id, depending on `kind`.
    pub other: u32,
    /// World contact point (m).
    pub point: DVec2,
    /// Penetration depth (m), `>= 0`.
    pub depth: f64,
}
