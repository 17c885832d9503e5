//! Scenario files: the TOML schema, validation with clear errors, and generators.

mod arena_record;
mod bench_scenario;
mod bounded_text;
mod cbf_params;
mod controller_law;
mod expect_table;
mod fixed_overrides;
mod goal_rules;
mod goal_schema;
mod key_locator;
mod key_override;
mod loader;
mod navigation_plan;
pub mod numeric_limits;
mod obstacle_field;
mod orca_params;
mod override_locations;
mod pair_field;
mod robot_group;
mod robot_presets;
mod scenario_error;
mod schema;
mod secret_value;
mod social_force_params;
mod spawn;
mod spawn_goal_rule;
mod validated_scenario;

pub use bench_scenario::{BenchDensity, BenchScenarioParams};
pub use bounded_text::read_bounded_text;
pub use cbf_params::CbfParams;
pub use controller_law::ControllerLaw;
pub use expect_table::{
    CONDITION_KEYS, check_expectation_keys, check_scenario_expectations, expectations_for,
    is_condition_table, read_expect_table, summary_keys_of,
};
pub use fixed_overrides::{
    apply_fixed_overrides, flatten_set_table, parse_set_argument, parse_with_sets,
};
pub use goal_schema::{
    GOALS_TABLE, GoalRuleEntry, GoalRuleKind, GoalsSection, MirrorAxis, OnArrival,
};
pub use key_locator::{locate as locate_key, written_value};
pub use key_override::{KeyOverrideError, override_text};
pub(crate) use loader::parse_error;
pub use loader::{ScenarioOverrides, load_scenario, parse_scenario, read_scenario_source};
pub use navigation_plan::{GoalParams, NavigationPlan, RobotTask};
pub use orca_params::OrcaParams;
pub use override_locations::relocate_error;
pub use robot_group::{DEFAULT_GROUP, GroupGains, RobotGroup};
pub use robot_presets::{ROBOT_PRESETS, RobotPreset, preset_names, robot_preset};
pub use scenario_error::ScenarioError;
pub use schema::{
    CbfSection, ControllerSection, EngineBodies, ObstacleEntry, ObstacleFieldEntry, ObstacleFields,
    OrcaSection, OutputSection, RobotDefaults, RobotEntry, ScenarioFile, ShapeKind,
    SimulationSection, SocialForceSection, SpawnEntry, SpawnKind,
};
pub use social_force_params::SocialForceParams;
pub use validated_scenario::{ControllerParams, RobotInit, Scenario, SimulationParams};
