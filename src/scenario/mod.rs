//! Scenario files: the TOML schema, validation with clear errors, and generators.

mod key_locator;
mod loader;
mod scenario;
mod scenario_error;
mod schema;
mod spawn;

pub use key_locator::locate as locate_key;
pub use loader::{ScenarioOverrides, load_scenario, parse_scenario};
pub use scenario::{ControllerParams, RobotInit, Scenario};
pub use scenario_error::ScenarioError;
pub use schema::{
    ControllerSection, ObstacleEntry, OutputSection, RobotDefaults, RobotEntry, ScenarioFile,
    SimulationSection, SpawnEntry, SpawnKind,
};

