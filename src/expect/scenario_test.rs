//! One scenario as `swarmsim test` runs it: load, run in memory, check `[expect]`.

use std::path::{Path, PathBuf};
use std::time::Instant;

use serde_json::Value;

use super::expectation::evaluate;
use crate::model::ExpectationOutcome;
use swarmsim_api::Plugin;

use crate::scenario::{Scenario, ScenarioOverrides, load_scenario};
use crate::sim::{Simulation, SimulationOptions};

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

/// Runs a loaded scenario with `plugins` in memory (writing no files) and checks its
/// conditions.
pub fn run_loaded(scenario: &Scenario, plugins: &[Box<dyn Plugin>]) -> TestOutcome {
    let result = Simulation::new(scenario, plugins, SimulationOptions::default())
        .and_then(|mut sim| sim.run(|_| {}));
    match result {
        Ok(summary) => {
            let summary = serde_json::to_value(&summary).expect("the summary serializes");
            TestOutcome::Ran {
                outcomes: evaluate(&scenario.expectations, &summary),
                summary,
            }
        }
        Err(e) => TestOutcome::Error(e.to_string()),
    }
}

/// Loads, runs with `plugins` and checks the scenario at `path`.
pub fn run_scenario_test(path: &Path, plugins: &[Box<dyn Plugin>]) -> ScenarioTest {
    let start = Instant::now();
    let (name, outcome) = match load_for_test(path) {
        Ok(scenario) => (scenario.name.clone(), run_loaded(&scenario, plugins)),
        Err(e) => (file_stem(path), TestOutcome::Error(e)),
    };
    ScenarioTest {
        path: path.to_path_buf(),
        name,
        wall_time_s: start.elapsed().as_secs_f64(),
        outcome,
    }
}

/// The name used for a scenario that cannot be loaded.
pub fn file_stem(path: &Path) -> String {
    path.file_stem().map_or_else(
        || path.display().to_string(),
        |s| s.to_string_lossy().into_owned(),
    )
}
