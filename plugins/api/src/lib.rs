//! The plugin API of swarmsim: what the core stages and every plugin share.
//!
//! A plugin sees robots through components ([`Robot`], [`Kinematics`], [`Percept`]),
//! acts only by adding to each robot's [`ForceAccumulator`], schedules its systems into
//! the [`StepSystems`] sets, and learns about collisions from [`CollisionStarted`]
//! messages. It never sees the physics engine.

// What a plugin crate needs besides this one, so that it can depend on `swarmsim-api`
// (and `swarmsim`) alone. `#[derive(Component)]` and `#[derive(Resource)]` find
// `bevy_ecs` by name: `use swarmsim_api::bevy_ecs;` in the deriving module.
pub use bevy_ecs;
pub use rand;
pub use rand_chacha;
pub use rand_distr;
// `#[derive(Serialize, Deserialize)]` for checkpointed state, with
// `#[serde(crate = "swarmsim_api::serde")]`.
pub use serde;
// Summary sections (`SummaryExtras`) are `serde_json::Value`s: `swarmsim_api::serde_json::json!`.
pub use serde_json;
pub use toml;

mod collision;
mod components;
pub mod config_checks;
mod counter_stream;
mod csv_output;
mod flat_summary;
mod neighbor_grid;
mod obstacle_field;
mod output_directory;
mod payload;
mod per_robot;
pub mod physical_bounds;
mod plugin;
mod potential_field;
mod readable_number;
mod removed;
mod robot_entities;
mod robot_kinematics;
mod robot_model;
mod run_failure;
mod run_stop;
mod seeded_rng;
mod sim_clock;
pub mod snapshot;
mod step_systems;

pub use collision::{CollisionKind, CollisionStarted, ContactThresholds};
pub use components::{
    ContactSource, DesiredVelocity, ForceAccumulator, Kinematics, PaperTerms, Percept, Robot,
    SensedContact,
};
pub use counter_stream::{CounterStream, inverse_normal_cdf};
pub use csv_output::CsvOutput;
pub use flat_summary::flatten_summary;
pub use glam::DVec2;
pub use neighbor_grid::NeighborGrid;
pub use obstacle_field::{ObstacleField, Obstacles};
pub use output_directory::OutputDirectory;
pub use payload::{JointKind, Payload, PayloadForce, PayloadJoint, PayloadShape, PayloadState};
pub use per_robot::{BATCHES_PER_THREAD, MIN_PARALLEL_ROBOTS, map_chunks, robot_batching};
pub use plugin::{
    Plugin, PluginConfigError, PluginContext, PluginError, RobotSpawn, ScenarioInfo, SummaryExtras,
};
pub use potential_field::{ForceLaw, PotentialField};
pub use readable_number::readable_number;
pub use removed::Removed;
pub use robot_entities::for_every_robot_entity;
pub use robot_kinematics::{DifferentialDrive, DriveState, KinematicsModel, WheelCommand};
pub use robot_model::{RobotDisk, RobotModel};
pub use run_failure::RunFailure;
pub use run_stop::RunStop;
pub use seeded_rng::{robot_rng, seeded_rng};
pub use sim_clock::{SimClock, not_final_observation, step_time};
pub use snapshot::{OutputPosition, RestoreContext, SnapshotError, SnapshotRegistry};
pub use step_systems::{ActuateSystems, SenseSystems, StepSystems};
