//! Determinism at scale: a generated 3000-robot scenario, large enough that every
//! per-robot stage runs on the worker pool, gives byte-identical trajectory.csv and
//! events.csv on one and on two threads. Robots sense each other, start fast, and collide
//! with obstacles and each other, so robots keep moving into and out of the engine.

use crate::common;

use std::path::Path;

const SCENARIO: &str = r#"name = "determinism-3k"
[simulation]
dt = 0.01
duration = 3.0
seed = 21
record_every = 20
[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.2, 0.0]
avoid_robots = true
max_speed = 1.0
[[obstacle_field]]
min = [0.0, 0.0]
max = [30.0, 30.0]
density = 0.09
min_gap = 0.3
size = [0.3, 0.7]
[[spawn]]
kind = "grid"
count = 3000
min = [0.0, 0.0]
max = [30.0, 30.0]
min_spacing = 0.3
jitter = 0.05
random_speed = 1.0
"#;

fn run(scenario: &Path, out: &Path, threads: &str) -> serde_json::Value {
    let (ok, _, stderr) = common::swarmsim(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--threads",
        threads,
        "--quiet",
    ]);
    assert!(ok, "{stderr}");
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn generated_swarm_output_is_byte_identical_on_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("determinism_3k.toml");
    std::fs::write(&scenario, SCENARIO).unwrap();
    let one = dir.path().join("one");
    let two = dir.path().join("two");
    let summary = run(&scenario, &one, "1");
    run(&scenario, &two, "2");
    let collisions = &summary["collisions"];
    assert!(
        collisions["robot_obstacle"].as_u64().unwrap() > 0
            && collisions["robot_robot"].as_u64().unwrap() > 0,
        "the run must exercise contacts: {collisions}"
    );
    for file in ["trajectory.csv", "events.csv"] {
        let a = std::fs::read(one.join(file)).unwrap();
        let b = std::fs::read(two.join(file)).unwrap();
        assert!(a.len() > 1000, "{file} is suspiciously short");
        assert!(a == b, "{file} differs between one and two threads");
    }
}
