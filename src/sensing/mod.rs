//! Sensing: exact collision vectors to obstacles (and robots) within range.

mod contact_sensor;
mod gap_monitor;
mod obstacle_grid;
mod ray_sensor;
mod sensing_plugin;
mod sensing_systems;

pub use crate::model::NearestGaps;
pub use contact_sensor::{NeighborRadii, SensorParams, sense_contacts, sense_contacts_mixed};
pub use gap_monitor::GapMonitor;
pub use obstacle_grid::ObstacleGrid;
pub use ray_sensor::RaySensor;
pub use sensing_plugin::SensingPlugin;
pub use sensing_systems::{MixedRadii, RobotGroups, SensingConfig, rebuild_neighbor_grid, sense};
