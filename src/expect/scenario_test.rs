//! One scenario's result under `swarmsim test` (the run layer runs it and fills this in).

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::model::ExpectationOutcome;

use crate::scenario::{Scenario, ScenarioOverrides, load_scenario};

/// What became of one scenario.
#[derive(Clone, Debug, PartialEq)]
pub enum TestOutcome {
    /// It ran; each condition's outcome, and the summary it was checked against.
    Ran {
        /// One per `[expect]` condition, in file order.
        outcomes: Vec<ExpectationOutcome>,
        /// The run's `summary.json` contents.
        summary: Value,
    },
    /// It could not be loaded or run.
    Error(String),
}

/// One scenario's test result.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioTest {
    /// The scenario file.
    pub path: PathBuf,
    /// The scenario's `name` (the file stem when the file cannot be read).
    pub name: String,
    /// Wall time to load and run it (s).
    pub wall_time_s: f64,
    /// What happened.
    pub outcome: TestOutcome,
}

impl ScenarioTest {
    /// Whether it ran and every condition held.
    pub fn passed(&self) -> bool {
        match &self.outcome {
            TestOutcome::Ran { outcomes, .. } => outcomes.iter().all(|o| o.pass),
            TestOutcome::Error(_) => false,
        }
    }

    /// The conditions that failed (none for an error).
    pub fn failures(&self) -> Vec<&ExpectationOutcome> {
        match &self.outcome {
            TestOutcome::Ran { outcomes, .. } => outcomes.iter().filter(|o| !o.pass).collect(),
            TestOutcome::Error(_) => Vec::new(),
        }
    }
}

/// Loads the scenario at `path` for a test run.
pub fn load_for_test(path: &Path) -> Result<Scenario, String> {
    load_scenario(path, ScenarioOverrides::default()).map_err(|e| e.to_string())
}

/// The name used for a scenario that cannot be loaded.
pub fn file_stem(path: &Path) -> String {
    path.file_stem().map_or_else(
        || path.display().to_string(),
        |s| s.to_string_lossy().into_owned(),
    )
}
