//! The only module that uses rapier: bodies, colliders, the step, and contact events.

mod collider_owner;
mod collision_detector;
mod contact_events;
mod engine_alone;
mod engine_membership;
mod engine_pipeline;
mod engine_scale;
mod engine_settings;
mod obstacle_colliders;
mod payload_bodies;
mod physics_plugin;
mod physics_snapshot;
mod physics_systems;
mod physics_world;
mod robot_bodies;

pub use collider_owner::ColliderOwner;
pub use collision_detector::CollisionDetector;
pub use contact_events::ContactSample;
pub use engine_alone::EngineAlone;
pub use engine_membership::{BodyParams, EngineMembership, ProximityCoverage, RobotState};
pub use engine_scale::{
    CLOSING_MARGIN, STANDARD_ROBOT_RADIUS, contact_prediction, engine_length_unit,
    scenario_length_unit,
};
pub use physics_plugin::{PhysicsPlugin, physics_params};
pub use physics_systems::{
    StepEvents, apply_forces, apply_payload_forces, detect_collisions, refresh_final_contacts,
    step_physics, write_back, write_back_payloads,
};
pub use physics_world::{PhysicsParams, PhysicsWorld, RobotBody};
