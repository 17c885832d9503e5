//! The plugin trait: how a crate under `plugins/` adds behaviour to a simulation.

use std::path::Path;

use bevy_ecs::prelude::{Resource, Schedule, World};
use glam::DVec2;

/// What a plugin may know about the scenario it is built into.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioInfo {
    /// Scenario name.
    pub name: String,
    /// Time step (s).
    pub dt: f64,
    /// Scenario seed; plugins derive their own named random streams from it.
    pub seed: u64,
    /// Number of robots.
    pub robots: usize,
    /// `[controller] v_des` (m/s).
    pub desired_velocity: DVec2,
    /// `[controller] k`.
    pub k: f64,
    /// `[controller] k_r`.
    pub k_r: f64,
    /// Default robot radius (m).
    pub robot_radius: f64,
    /// Default sensing range (m).
    pub sensing_range: f64,
    /// Robot mass (kg).
    pub robot_mass: f64,
    /// The scenario's potential field (`p`, `delta_c`, force law).
    pub potential: crate::PotentialField,
    /// Contact thresholds of the run.
    pub contact_thresholds: crate::ContactThresholds,
}

/// A robot a plugin adds to the scenario, created by the core like every other robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotSpawn {
    /// Initial position (m).
    pub position: DVec2,
    /// Initial velocity (m/s).
    pub velocity: DVec2,
    /// Rotation locked (the default for robots); unlock it for robots welded to a
    /// payload that turns.
    pub rotation_locked: bool,
}

/// Everything a plugin touches while it installs itself.
///
/// The core stages install themselves through this same context: whatever they do here,
/// any plugin can do.
pub struct PluginContext<'a> {
    /// Ids of the robots this plugin asked for in [`Plugin::extra_robots`], in order.
    pub own_robots: Vec<u32>,
    /// Every robot of the run at the start, in id order: the scenario's, then those every
    /// plugin asked for.
    pub robots: &'a [RobotSpawn],
    /// The world; the robots are already spawned with [`crate::Robot`],
    /// [`crate::Kinematics`], [`crate::DesiredVelocity`], [`crate::Percept`] and
    /// [`crate::ForceAccumulator`]. It holds [`crate::SimClock`], [`crate::RobotModel`],
    /// [`crate::RunFailure`], [`SummaryExtras`], the [`crate::SnapshotRegistry`] and the
    /// core's resolved scenario, plus
    /// whatever the plugins before this one installed.
    pub world: &'a mut World,
    /// The step schedule: add systems only into [`crate::StepSystems`] sets.
    pub step: &'a mut Schedule,
    /// Runs once after the last step: flush files, fill [`SummaryExtras`].
    pub finish: &'a mut Schedule,
    /// The scenario.
    pub scenario: &'a ScenarioInfo,
    /// Where the run writes its files; `None` when nothing is written (benchmarks).
    pub output_dir: Option<&'a Path>,
}

impl PluginContext<'_> {
    /// The checkpoint registry: register here the state this plugin carries from one
    /// step to the next (see [`crate::snapshot`]).
    pub fn snapshot(&mut self) -> bevy_ecs::prelude::Mut<'_, crate::SnapshotRegistry> {
        self.world.resource_mut::<crate::SnapshotRegistry>()
    }
}

/// A configuration problem, reported against `plugins.<name>.<key>` in the scenario.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key}: {message}")]
pub struct PluginConfigError {
    /// The key inside the plugin's table (empty for the table itself).
    pub key: String,
    /// What is wrong, naming the offending value.
    pub message: String,
}

impl PluginConfigError {
    /// An error about `key`.
    pub fn new(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            key: key.into(),
            message: message.into(),
        }
    }
}

/// Why a plugin could not be installed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PluginError {
    /// Its configuration is wrong; reported at `plugins.<name>.<key>` in the scenario.
    #[error(transparent)]
    Config(#[from] PluginConfigError),
    /// An output file could not be created; the message names the path.
    #[error("{0}")]
    Output(String),
}

/// A plugin: a small description plus a `build` that adds systems into the shared sets.
///
/// A simulation is built from a list of plugins, in list order. The core stages
/// (sensing, the paper's controller, physics, recording) are plugins of this trait too;
/// they are [`Plugin::always_built`].
pub trait Plugin: Send + Sync {
    /// The name under `[plugins.<name>]` in a scenario.
    fn name(&self) -> &'static str;
    /// One line for `swarmsim plugins`.
    fn summary(&self) -> &'static str;
    /// A complete example `[plugins.<name>]` table, valid TOML (empty when the plugin
    /// takes no configuration).
    fn example_config(&self) -> &'static str;
    /// Built for every scenario, with its `[plugins.<name>]` table or an empty one (the
    /// core stages); otherwise built only for scenarios that have the table.
    fn always_built(&self) -> bool {
        false
    }
    /// Robots the plugin needs beyond the scenario's, created before [`Plugin::build`];
    /// their ids follow the scenario's robots and arrive in [`PluginContext::own_robots`].
    fn extra_robots(
        &self,
        _config: &toml::Value,
        _scenario: &ScenarioInfo,
    ) -> Result<Vec<RobotSpawn>, PluginConfigError> {
        Ok(Vec::new())
    }

    /// The dotted `summary.json` keys (as [`crate::flatten_summary`] names them) that
    /// appear because this plugin is in the scenario: its own section's, and core keys
    /// that exist only with what it adds. `[expect]` tables may name only these and the
    /// core's keys, checked before anything runs.
    fn summary_keys(&self) -> Vec<String> {
        Vec::new()
    }

    /// The top-level scenario table without which this always-built stage adds none of
    /// its [`Plugin::summary_keys`] (the goal stage's `goals`, for `[goals]`); `None`
    /// when its keys come with the plugin. The table's name then counts as an enabled
    /// plugin name for the `[expect]` key check.
    fn summary_table(&self) -> Option<&'static str> {
        None
    }

    /// Parses `config` (unknown keys are errors, see [`crate::config_checks`]) and
    /// installs the plugin.
    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError>;
}

/// Sections plugins add to `summary.json`, keyed by section name.
#[derive(Resource, Debug, Default, Clone, PartialEq)]
pub struct SummaryExtras(pub std::collections::BTreeMap<String, serde_json::Value>);
