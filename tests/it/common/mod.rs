//! Helpers shared by the integration tests: run scenarios through the real simulator.

#![allow(dead_code, reason = "each test binary uses a different subset")]

use std::path::{Path, PathBuf};
use std::process::Command;

use swarmsim::default_plugins;
use swarmsim::record::RunSummary;
use swarmsim::scenario::{Scenario, ScenarioOverrides, load_scenario, parse_scenario};
use swarmsim::sim::{Simulation, SimulationOptions};

/// The repository root.
pub fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A shipped scenario by path relative to `scenarios/`.
pub fn scenario_path(relative: &str) -> PathBuf {
    repo_root().join("scenarios").join(relative)
}

/// Loads a shipped scenario.
pub fn load(relative: &str) -> Scenario {
    load_scenario(&scenario_path(relative), ScenarioOverrides::default())
        .unwrap_or_else(|e| panic!("{relative}: {e}"))
}

/// Parses scenario text (for tests that build scenarios inline).
pub fn parse(text: &str) -> Scenario {
    parse_scenario(
        Path::new("inline.toml"),
        text.to_string(),
        ScenarioOverrides::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

/// Runs a scenario in memory, writing nothing.
pub fn run(scenario: &Scenario) -> (Simulation, RunSummary) {
    let mut sim = Simulation::new(scenario, &default_plugins(), SimulationOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    let summary = sim.run(|_| {}).unwrap_or_else(|e| panic!("{e}"));
    (sim, summary)
}

/// Final `(position, velocity)` of every robot, by id.
pub fn final_states(sim: &mut Simulation) -> Vec<(glam::DVec2, glam::DVec2)> {
    use swarmsim_api::{Kinematics, Robot};
    let world = sim.world_mut();
    let mut rows: Vec<(u32, glam::DVec2, glam::DVec2)> = world
        .query::<(&Robot, &Kinematics)>()
        .iter(world)
        .map(|(r, k)| (r.id, k.position, k.velocity))
        .collect();
    rows.sort_by_key(|r| r.0);
    rows.into_iter().map(|(_, p, v)| (p, v)).collect()
}

/// Runs the `swarmsim` binary with `args`; returns (exit success, stdout, stderr).
pub fn swarmsim(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_swarmsim"))
        .args(args)
        .current_dir(repo_root())
        .output()
        .expect("the swarmsim binary runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs the `swarmsim` binary with `args`; returns (exit code, stdout, stderr). The code
/// is `None` when a signal ended the process.
pub fn swarmsim_status(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_swarmsim"))
        .args(args)
        .current_dir(repo_root())
        .output()
        .expect("the swarmsim binary runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}
