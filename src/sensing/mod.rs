//! Sensing: exact collision vectors to obstacles (and robots) within range.

mod contact_sensor;
mod sensing_systems;

pub use contact_sensor::{SensorParams, sense_contacts};
pub use sensing_systems::{SensingConfig, monitor_gaps, rebuild_neighbor_grid, sense};
