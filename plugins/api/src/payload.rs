//! Rigid payloads that plugins add to the world, and the joints that hold robots to them.

use bevy_ecs::prelude::Component;
use glam::DVec2;

/// The shape of a payload, centred on its local origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PayloadShape {
    /// A disk.
    Disk {
        /// Radius (m).
        radius: f64,
    },
    /// A rectangle.
    Rectangle {
        /// Half width and half height (m).
        half_extents: DVec2,
    },
    /// An ellipse; the contact engine uses a polygon that contains it.
    Ellipse {
        /// Semi-axes (m).
        semi_axes: DVec2,
    },
}

/// How a robot is held to a payload.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// The robot is welded to the payload (it turns with it).
    Fixed,
    /// The robot's centre is pinned to the attachment point; it turns freely.
    Revolute,
}

/// A joint between a robot's centre and a point of a payload.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PayloadJoint {
    /// The robot's id.
    pub robot: u32,
    /// Where the robot's centre attaches, in the payload's local frame (m).
    pub anchor: DVec2,
    /// Fixed or revolute.
    pub kind: JointKind,
}

/// A rigid payload. Spawn an entity with this and a [`PayloadState`] during
/// `Plugin::build`; the core turns it into an engine body after every plugin is built.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct Payload {
    /// Index used in `events.csv` (`other` of payload collisions), from 0.
    pub id: u32,
    /// Shape.
    pub shape: PayloadShape,
    /// Mass (kg); the moment of inertia follows from a uniform density over the shape.
    pub mass: f64,
    /// Robots held to it.
    pub joints: Vec<PayloadJoint>,
}

/// Pose and velocity of a payload, written back from the engine after every step.
#[derive(
    Component, Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize,
)]
pub struct PayloadState {
    /// World position of the centre (m).
    pub position: DVec2,
    /// Rotation (rad, counter-clockwise).
    pub angle: f64,
    /// Velocity of the centre (m/s).
    pub velocity: DVec2,
    /// Angular velocity (rad/s).
    pub angular_velocity: f64,
}

/// External force and torque on a payload for the current step, such as drag. Set it in
/// `Control`; the core hands it to the engine in `Actuate`.
#[derive(
    Component, Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize,
)]
pub struct PayloadForce {
    /// Force through the centre of mass (N).
    pub force: DVec2,
    /// Torque (N m).
    pub torque: f64,
}
