//! swarmsim: potential-field navigation of disk robots, on rapier physics in a bevy_ecs
//! world, run from scenario files.

pub mod campaign;
pub mod cli;
pub mod control;
mod default_plugins;
pub mod expect;
pub mod geometry;
pub mod goals;
pub mod model;
pub mod noise;
pub mod parallel;
pub mod physics;
pub mod plot;
pub mod record;
pub mod reference;
pub mod replay;
pub mod run;
pub mod scenario;
pub mod sensing;
pub mod sim;
pub mod theory;

pub use default_plugins::default_plugins;
pub use swarmsim_api::seeded_rng;
