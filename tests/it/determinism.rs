//! The same scenario, seed and thread count give byte-identical trajectory.csv and
//! events.csv; so do one, two and three threads (every parallel stage is per robot, with
//! no cross-thread reduction, and the physics engine runs on one thread).

use crate::common;

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::{Mutex, OnceLock};

fn run_to(scenario: &str, out: &Path, threads: &str, duration: &str) {
    let (ok, _, stderr) = common::swarmsim(&[
        "run",
        scenario,
        "--out",
        out.to_str().unwrap(),
        "--threads",
        threads,
        "--duration",
        duration,
        "--quiet",
    ]);
    assert!(ok, "{scenario}: {stderr}");
}

/// The files the comparisons read.
const COMPARED: [&str; 2] = ["trajectory.csv", "events.csv"];

fn assert_same_files(a: &Path, b: &Path) {
    let left = COMPARED.map(|file| std::fs::read(a.join(file)).unwrap());
    assert_same_as(&left, &a.display().to_string(), b);
}

/// Asserts that `b` holds `left` (the [`COMPARED`] files of the run `a` names).
fn assert_same_as(left: &[Vec<u8>; 2], a: &str, b: &Path) {
    for (file, left) in COMPARED.iter().zip(left) {
        let right = std::fs::read(b.join(file)).unwrap();
        assert!(
            left.len() > 100 || *file == "events.csv",
            "{file} is suspiciously short"
        );
        assert!(
            *left == right,
            "{file} differs between {a} and {}",
            b.display()
        );
    }
}

/// The [`COMPARED`] files of `swarmsim run scenario --threads 2 --duration duration`, run
/// once per test binary: the thread-count test and the engine-membership test of one
/// scenario both compare against this same run; running it for each would repeat a
/// byte-identical run, the determinism the first of them asserts.
fn two_thread_run(scenario: &str, duration: &str) -> &'static [Vec<u8>; 2] {
    type Slot = &'static OnceLock<[Vec<u8>; 2]>;
    static RUNS: Mutex<BTreeMap<String, Slot>> = Mutex::new(BTreeMap::new());
    let slot: Slot = *RUNS
        .lock()
        .unwrap()
        .entry(format!("{scenario} {duration}"))
        .or_insert_with(|| Box::leak(Box::default()));
    // The second test waits here for the first one's run.
    slot.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("2-threads");
        run_to(scenario, &out, "2", duration);
        COMPARED.map(|file| std::fs::read(out.join(file)).unwrap())
    })
}

/// Runs `scenario` twice on one thread and once on each of `threads`; all must match.
fn check_threads(scenario: &str, duration: &str, threads: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let first = dir.path().join("first");
    let again = dir.path().join("again");
    run_to(scenario, &first, "1", duration);
    run_to(scenario, &again, "1", duration);
    assert_same_files(&first, &again);
    for n in threads {
        if *n == "2" {
            let shared = two_thread_run(scenario, duration);
            assert_same_as(shared, "the 2-thread run", &first);
            continue;
        }
        let other = dir.path().join(format!("{n}-threads"));
        run_to(scenario, &other, n, duration);
        assert_same_files(&first, &other);
    }
}

fn check(scenario: &str, duration: &str) {
    check_threads(scenario, duration, &["2"]);
}

#[test]
fn paper_scenario_output_is_byte_identical_across_runs_and_thread_counts() {
    check("scenarios/paper/fig12_four_convex.toml", "150");
}

#[test]
fn swarm_output_is_byte_identical_across_runs_and_thread_counts() {
    // 80 s takes the front of the swarm into the obstacle field, with robots sensing each
    // other throughout.
    check("scenarios/swarm/swarm_600_mixed_field.toml", "80");
}

#[test]
fn crowd_output_is_byte_identical_across_runs_and_thread_counts() {
    // Every robot starts in contact reach of its neighbours, so the engine steps every
    // body and contact while sensing, control and the membership pass run on every worker
    // (three threads are capped at the core count on smaller machines).
    check_threads("scenarios/swarm/crowd_400.toml", "20", &["2", "3"]);
}

#[test]
fn robots_outside_the_engine_move_exactly_as_engine_bodies_would() {
    // `engine_bodies = "all-robots"` keeps every robot a rapier body at every step; the
    // default steps in the engine only the robots a contact could reach. The files must
    // be byte-identical.
    check_against_all_robots("swarm/swarm_600_mixed_field.toml", "80");
}

#[test]
fn crowd_robots_outside_the_engine_move_exactly_as_engine_bodies_would() {
    // Robots that do not avoid each other: the membership rule reads the nearest robot
    // the gap monitor measured to the contact reach, and a few robots leave the engine
    // as the crowd spreads.
    check_against_all_robots("swarm/crowd_400.toml", "20");
}

/// Runs `scenario` (under `scenarios/`) as it is and with `engine_bodies = "all-robots"`
/// for `duration` s on two threads, and asserts byte-identical output.
fn check_against_all_robots(scenario: &str, duration: &str) {
    let dir = tempfile::tempdir().unwrap();
    let source = std::fs::read_to_string(common::scenario_path(scenario)).unwrap();
    let all = source.replacen(
        "[simulation]\n",
        "[simulation]\nengine_bodies = \"all-robots\"\n",
        1,
    );
    assert_ne!(all, source);
    let all_path = dir.path().join("all_robots.toml");
    std::fs::write(&all_path, all).unwrap();
    let all_out = dir.path().join("all-robots");
    let path = format!("scenarios/{scenario}");
    run_to(all_path.to_str().unwrap(), &all_out, "2", duration);
    // The default run is the 2-thread run the thread-count test compares too.
    let near_contacts = two_thread_run(&path, duration);
    assert_same_as(near_contacts, "the default (near-contacts) run", &all_out);
}

#[test]
fn mixed_sizes_output_is_byte_identical_across_runs_and_thread_counts() {
    // Two radii through the obstacle field: robots sense each other by their own radii.
    check("scenarios/swarm/mixed_sizes.toml", "60");
}

#[test]
fn mixed_drives_output_is_byte_identical_across_runs_and_thread_counts() {
    // Double integrators beside differential drives: each robot's model and heading.
    check("scenarios/robots/mixed_drives.toml", "60");
}
