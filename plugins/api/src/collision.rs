//! Collision messages: ground truth from the contact engine.

use bevy_ecs::prelude::Message;
use glam::DVec2;

/// When two bodies count as touching, and when a touch is over.
///
/// The engine's speculative contacts stop an impacting body exactly at distance zero:
/// after an impact at 0.3 m/s the manifold distance settles near 1e-16 m, rounding noise
/// on either side of zero. A touch is therefore a distance of at most
/// [`ContactThresholds::TOUCH`] (1 nm: ten million times the rounding noise, twenty
/// million times below the engine's 2 cm prediction distance, where near-misses live).
/// A collision ends only when the bodies separate by more than `release`, so a robot
/// sliding along a contact polygon, whose edges touch the true curve at their tangent
/// points, is one collision, not one per edge.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactThresholds {
    /// Separation (m) beyond which a collision is over.
    pub release: f64,
}

impl ContactThresholds {
    /// Distance (m) at or below which two bodies touch.
    pub const TOUCH: f64 = 1e-9;

    /// Thresholds releasing at `release` (never below [`Self::TOUCH`]).
    pub fn new(release: f64) -> Self {
        Self {
            release: release.max(Self::TOUCH),
        }
    }
}

/// What collided with what.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum CollisionKind {
    /// A robot touched an obstacle; `other` is the obstacle index.
    RobotObstacle,
    /// Two robots touched; `other` is the second robot's id.
    RobotRobot,
    /// A payload touched an obstacle; `robot` is the payload id, `other` the obstacle.
    PayloadObstacle,
    /// A robot touched a payload it is not jointed to; `other` is the payload id.
    RobotPayload,
}

impl CollisionKind {
    /// The name written in `events.csv`.
    pub fn name(self) -> &'static str {
        match self {
            CollisionKind::RobotObstacle => "robot_obstacle",
            CollisionKind::RobotRobot => "robot_robot",
            CollisionKind::PayloadObstacle => "payload_obstacle",
            CollisionKind::RobotPayload => "robot_payload",
        }
    }
}

/// A collision that started this step: the contact manifold reached distance <= 0
/// (within [`ContactThresholds::TOUCH`]).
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
