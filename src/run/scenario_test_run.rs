//! One scenario as `swarmsim test` runs it: in memory, through [`run_scenario`], its
//! `[expect]` conditions checked against the summary.

use std::path::Path;
use std::time::Instant;

use swarmsim_api::Plugin;

use super::{OutputTarget, RunOptions, run_scenario};
use crate::expect::{ScenarioTest, TestOutcome, file_stem, load_for_test};
use crate::scenario::Scenario;

/// Runs a loaded scenario with `plugins` in memory (writing no files) on one thread and
/// checks its conditions.
pub fn run_loaded(scenario: &Scenario, plugins: &[Box<dyn Plugin>]) -> TestOutcome {
    let options = RunOptions {
        threads: Some(1),
        ..RunOptions::default()
    };
    match run_scenario(scenario, plugins, options, OutputTarget::Memory) {
        Ok(finished) => TestOutcome::Ran {
            outcomes: finished.summary.expectations.clone(),
            summary: serde_json::to_value(&finished.summary).expect("the summary serializes"),
        },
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
