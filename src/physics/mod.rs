//! The only module that uses rapier: bodies, colliders, the step, and contact events.

mod collision_detector;
mod engine_membership;
mod physics_plugin;
mod physics_snapshot;
mod physics_systems;
mod physics_world;

pub use collision_detector::CollisionDetector;
pub use engine_membership::{EngineMembership, ProximityCoverage, RobotState};
pub use physics_plugin::PhysicsPlugin;
pub use physics_systems::{
    StepEvents, apply_forces, apply_payload_forces, detect_collisions, refresh_final_contacts,
    step_physics, write_back, write_back_payloads,
};
pub use physics_world::{ColliderOwner, ContactSample, PhysicsParams, PhysicsWorld, RobotBody};
