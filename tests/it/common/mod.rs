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

/// `swarmsim run SCENARIO --out OUT --quiet EXTRA...`: (ok, stdout, stderr).
pub fn try_run_into(scenario: &Path, out: &Path, extra: &[&str]) -> (bool, String, String) {
    let mut args = vec![
        "run",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ];
    args.extend_from_slice(extra);
    swarmsim(&args)
}

/// [`try_run_into`], which must succeed.
pub fn run_into(scenario: &Path, out: &Path, extra: &[&str]) {
    let (ok, _, stderr) = try_run_into(scenario, out, extra);
    assert!(ok, "swarmsim run {}: {stderr}", scenario.display());
}

/// `swarmsim convert RUN_DIR --to FORMAT [--replace]`: (ok, stdout, stderr).
pub fn convert(run: &Path, format: &str, replace: bool) -> (bool, String, String) {
    let mut args = vec!["convert", run.to_str().unwrap(), "--to", format];
    if replace {
        args.push("--replace");
    }
    swarmsim(&args)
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

/// A scenario of a few robots and obstacles under `[controller] law = law` (the
/// paper's gains and `avoid_robots = true`; `[robot]` defaults: radius 0.1 m, mass
/// 1 kg, sensing range 0.5 m), for the laws' known-answer tests.
pub fn law_scenario(law: &str, robots: &str, obstacles: &str, duration: f64) -> String {
    format!(
        r#"name = "law-test"
[simulation]
dt = 0.01
duration = {duration}

[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.1, 0.0]
avoid_robots = true
law = "{law}"
{robots}
{obstacles}"#
    )
}

/// Runs `swarmsim run scenario --set controller.law=law --duration duration` on one
/// thread twice and on two threads once, asserts that the trajectory and event records
/// are byte-identical, and returns the first run's directory (inside `dir`).
pub fn assert_law_runs_identical(dir: &Path, scenario: &str, law: &str, duration: &str) -> PathBuf {
    let set = format!("controller.law={law}");
    let run = |name: &str, threads: &str| {
        let out = dir.join(name);
        let (ok, _, stderr) = swarmsim(&[
            "run",
            scenario,
            "--set",
            &set,
            "--out",
            out.to_str().unwrap(),
            "--threads",
            threads,
            "--duration",
            duration,
            "--quiet",
        ]);
        assert!(ok, "{stderr}");
        out
    };
    let (first, again, two) = (run("first", "1"), run("again", "1"), run("two", "2"));
    for file in ["trajectory.csv", "events.csv"] {
        let a = std::fs::read(first.join(file)).unwrap();
        assert!(file == "events.csv" || a.len() > 100, "{file} too short");
        assert!(
            a == std::fs::read(again.join(file)).unwrap(),
            "{file}: rerun"
        );
        assert!(
            a == std::fs::read(two.join(file)).unwrap(),
            "{file}: threads"
        );
    }
    first
}

/// A run directory's `summary.json`.
pub fn summary_json(dir: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join("summary.json")).unwrap()).unwrap()
}

/// Two robots on the x axis 2 m apart, heading at each other at 0.1 m/s.
pub const HEAD_ON_PAIR: &str = "[[robots]]\nposition = [-1.0, 0.0]\nv_des = [0.1, 0.0]\n\
                                [[robots]]\nposition = [1.0, 0.0]\nv_des = [-0.1, 0.0]\n";
/// One robot at the origin (at the scenario's `v_des`, 0.1 m/s along x).
pub const ONE_ROBOT: &str = "[[robots]]\nposition = [0.0, 0.0]\n";
/// A wall whose face is at x = 1.0 (a 0.2 m thick box centred at x = 1.1).
pub const WALL_AHEAD: &str =
    "[[obstacles]]\nshape = \"box\"\ncenter = [1.1, 0.0]\nsize = [0.2, 4.0]\n";

/// Runs [`law_scenario`] in memory: the final `(position, velocity)` of every robot and
/// the summary.
pub fn run_law(
    law: &str,
    robots: &str,
    obstacles: &str,
    duration: f64,
) -> (Vec<(glam::DVec2, glam::DVec2)>, RunSummary) {
    let (mut sim, summary) = run(&parse(&law_scenario(law, robots, obstacles, duration)));
    (final_states(&mut sim), summary)
}

/// Two robots on the x axis 2 m apart heading at each other at 0.1 m/s: the left one of
/// `[robot]` (r = 0.1 m, m = 1 kg), the right one of a group of its own, r = 0.2 m,
/// m = 4 kg.
pub const MIXED_HEAD_ON_PAIR: &str = "[[robots]]\nposition = [-1.0, 0.0]\nv_des = [0.1, 0.0]\n\
                                      [[robots]]\nposition = [1.0, 0.0]\nv_des = [-0.1, 0.0]\n\
                                      group = \"large\"\nradius = 0.2\nmass = 4.0\n";
