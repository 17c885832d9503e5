//! A run whose steps its caller drives ([`OpenRun`], as Python's `Simulation(out=...)`
//! does) writes the directory [`run_scenario`] writes: the same records and summary (but
//! for the wall-clock fields), stopping where it stops; one given up before its end is
//! kept as `<target>.incomplete` without a summary.

use std::path::{Path, PathBuf};

use swarmsim::default_plugins;
use swarmsim::record::RunStatus;
use swarmsim::run::{OpenDirectory, OpenRun, OutputTarget, RunOptions, run_scenario};
use swarmsim::scenario::{Scenario, ScenarioOverrides, load_scenario};
use swarmsim::sim::Simulation;

/// Two robots swapping sides past a pillar: every goal is reached before the duration,
/// so the run stops early (`stop_when_arrived`).
const GOAL_SWAP: &str = include_str!("open_run_swap.toml");

fn target(out: &Path) -> OutputTarget<'static> {
    OutputTarget::Directory {
        open: OpenDirectory::Create {
            target: out.to_path_buf(),
            force: false,
            inputs: Vec::new(),
        },
        finish: None,
    }
}

fn options() -> RunOptions<'static> {
    RunOptions {
        threads: Some(1),
        records: true,
        ..RunOptions::default()
    }
}

fn scenario(dir: &Path) -> Scenario {
    let file = dir.join("swap.toml");
    std::fs::write(&file, GOAL_SWAP).expect("write");
    load_scenario(&file, ScenarioOverrides::default()).expect("a valid scenario")
}

/// The run of `scenario` into `out`, started for the caller to step.
fn open(scenario: &Scenario, out: &Path) -> (OpenRun<'static>, Simulation) {
    OpenRun::start(scenario, &default_plugins(), &options(), target(out)).expect("it starts")
}

fn summary_without_timing(out: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(out.join("summary.json")).expect("summary.json");
    let mut summary: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    let map = summary.as_object_mut().expect("an object");
    map.remove("wall_time_s");
    map.remove("robot_steps_per_s");
    summary
}

fn read(path: PathBuf) -> Vec<u8> {
    std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn a_run_driven_step_by_step_writes_the_directory_run_scenario_writes() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let scenario = scenario(dir.path());
    let plugins = default_plugins();
    let whole = dir.path().join("whole");
    let finished =
        run_scenario(&scenario, &plugins, options(), target(&whole)).expect("the run ends");
    let driven = dir.path().join("driven");
    let (run, mut sim) = open(&scenario, &driven);
    assert_eq!(run.target(), Some(driven.as_path()));
    let mut steps = 0;
    while !sim.ended() {
        sim.advance(|| 0.0).expect("a step");
        steps += 1;
    }
    assert!(
        steps < sim.steps(),
        "every goal is reached before the duration"
    );
    assert_eq!(steps, finished.summary.steps);
    let stepped = sim.finish_run(RunStatus::Completed);
    let ended = run.end(&mut sim, stepped, None).expect("it ends");
    assert_eq!(ended.out.as_deref(), Some(driven.as_path()));
    for file in ["trajectory.csv", "events.csv", "scenario.toml"] {
        assert_eq!(read(driven.join(file)), read(whole.join(file)), "{file}");
    }
    assert_eq!(
        summary_without_timing(&driven),
        summary_without_timing(&whole)
    );
}

#[test]
fn a_run_given_up_is_kept_incomplete_without_a_summary() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let out = dir.path().join("run");
    let (run, mut sim) = open(&scenario(dir.path()), &out);
    for _ in 0..10 {
        sim.advance(|| 0.0).expect("a step");
    }
    let kept = run.abandon(&mut sim, "given up").expect("a directory");
    let incomplete = dir.path().join("run.incomplete");
    assert!(kept.contains(&incomplete.display().to_string()), "{kept}");
    assert!(!out.exists());
    assert!(!incomplete.join("summary.json").exists());
    let why = String::from_utf8(read(incomplete.join("incomplete.txt"))).expect("text");
    assert!(why.contains("given up"), "{why}");
    let rows = String::from_utf8(read(incomplete.join("trajectory.csv"))).expect("text");
    assert!(rows.starts_with("t,robot,"), "{rows}");
}

/// The swap with every stateful kind of percept noise: a velocity bias that walks after
/// each measurement, a delay line, and per-step range and velocity errors.
fn noisy(dir: &Path) -> Scenario {
    let text = GOAL_SWAP.replacen(
        "[controller]",
        "[robot.noise]\nvelocity_sigma = 0.01\nvelocity_bias_walk = 0.02\nrange_sigma = 0.005\nlatency_steps = 3\n\n[controller]",
        1,
    );
    let file = dir.join("noisy.toml");
    std::fs::write(&file, text).expect("write");
    load_scenario(&file, ScenarioOverrides::default()).expect("a valid scenario")
}

#[test]
fn sensing_ahead_between_steps_leaves_the_records_unchanged() {
    // A caller that observes between steps senses the next step ahead of it; the step
    // then skips its Sense stage, so the bias walk and the delay line advance once per
    // step as in a whole run, and the percept observed is the one the controller reads.
    let dir = tempfile::tempdir().expect("temporary folder");
    let scenario = noisy(dir.path());
    let whole = dir.path().join("whole");
    run_scenario(&scenario, &default_plugins(), options(), target(&whole)).expect("ends");
    let driven = dir.path().join("driven");
    let (run, mut sim) = open(&scenario, &driven);
    while !sim.ended() {
        sim.sense_ahead().expect("sensed");
        let observed = percepts(&mut sim);
        sim.sense_ahead()
            .expect("a second call senses nothing more");
        assert_eq!(percepts(&mut sim), observed);
        sim.advance(|| 0.0).expect("a step");
    }
    sim.sense_ahead().expect("the final state sensed");
    let stepped = sim.finish_run(RunStatus::Completed);
    run.end(&mut sim, stepped, None).expect("it ends");
    for file in ["trajectory.csv", "events.csv"] {
        assert_eq!(read(driven.join(file)), read(whole.join(file)), "{file}");
    }
    assert_eq!(
        summary_without_timing(&driven),
        summary_without_timing(&whole)
    );
}

/// Every robot's measured velocity and contact gaps, in entity order.
fn percepts(sim: &mut Simulation) -> Vec<(f64, f64, Vec<f64>)> {
    let world = sim.world_mut();
    world
        .query::<&swarmsim_api::Percept>()
        .iter(world)
        .map(|p| {
            let gaps = p.contacts.iter().map(|c| c.gap).collect();
            (p.velocity.x, p.velocity.y, gaps)
        })
        .collect()
}
