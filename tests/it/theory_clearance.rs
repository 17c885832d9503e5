//! Appendix B corrected (ERRATA item 4): the head-on clearance that `swarmsim check`
//! integrates from Eq. (26) is the minimum gap the simulator reaches when a robot enters
//! the sensing range of a circle head-on at `v0`.
//!
//! The simulator integrates with semi-implicit Euler, whose error in the minimum gap is
//! first order in `dt`: for the paper's gains at `v0 = 0.5` m/s it is 1.3e-3 m at
//! `dt = 0.01` s and 1.3e-4 m at `dt = 0.001` s. These runs use `dt = 0.001` so the
//! 2e-3 m tolerance has a tenfold margin over the discretisation error.

use crate::common;

use serde_json::Value;

/// A circle of radius 0.5 m at the origin and a robot on its head-on line whose gap is
/// exactly `dc`, moving at `v0` toward it.
fn head_on_text(v0: f64, law: &str) -> String {
    format!(
        r#"
name = "head-on"
[simulation]
dt = 0.001
duration = 12.0
record_every = 1000
[robot]
radius = 0.1
sensing_range = 0.5
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]
force_law = "{law}"
[[robots]]
position = [-1.1, 0.0]
velocity = [{v0}, 0.0]
[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 0.5
"#
    )
}

/// `swarmsim check --json` on `text`, with `extra` arguments.
fn check_json(text: &str, extra: &[&str]) -> (bool, Value) {
    let dir = tempfile::tempdir().expect("temporary directory");
    let path = dir.path().join("head_on.toml");
    std::fs::write(&path, text).expect("writes the scenario");
    let mut args = vec!["check", path.to_str().expect("utf-8 path"), "--json"];
    args.extend_from_slice(extra);
    let (ok, stdout, stderr) = common::swarmsim(&args);
    let json = serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("{e}: {stdout}\n{stderr}"));
    (ok, json)
}

#[test]
fn simulated_minimum_gap_matches_the_head_on_clearance() {
    for v0 in [0.1, 0.3, 0.5] {
        let text = head_on_text(v0, "gradient");
        let (ok, json) = check_json(&text, &["--v0", &v0.to_string()]);
        assert!(ok);
        assert_eq!(json["headon_v0"].as_f64(), Some(v0));
        assert_eq!(json["headon_collides"].as_bool(), Some(false));
        let predicted = json["headon_min_gap"].as_f64().expect("a number");
        let error = json["headon_error_estimate"].as_f64().expect("a number");
        assert!(error < 1e-6, "integration error estimate {error}");
        let (_, summary) = common::run(&common::parse(&text));
        let simulated = summary.min_gap.expect("the circle is sensed");
        assert!(
            (simulated - predicted).abs() < 2e-3,
            "v0 = {v0}: simulated {simulated}, Eq. (26) {predicted}"
        );
        assert_eq!(summary.collisions.robot_obstacle, 0);
    }
}

#[test]
fn default_entry_speed_is_the_fastest_initial_speed() {
    let (_, fast) = check_json(&head_on_text(0.3, "gradient"), &[]);
    assert_eq!(fast["headon_v0"].as_f64(), Some(0.3));
    // A robot slower than v_des reaches v_des before it senses anything.
    let (_, slow) = check_json(&head_on_text(0.05, "gradient"), &[]);
    assert_eq!(slow["headon_v0"].as_f64(), Some(0.1));
}

#[test]
fn printed_law_at_half_a_metre_per_second_reaches_the_obstacle() {
    let text = head_on_text(0.5, "as-printed");
    let (ok, json) = check_json(&text, &["--strict"]);
    assert!(!ok, "--strict must fail when the head-on robot collides");
    assert_eq!(json["headon_collides"].as_bool(), Some(true));
    assert_eq!(json["headon_min_gap"].as_f64(), Some(0.0));
    assert!(json["max_repulsive_force"].is_null());
    let kinds: Vec<&str> = json["warnings"]
        .as_array()
        .expect("an array")
        .iter()
        .filter_map(|w| w["kind"].as_str())
        .collect();
    assert!(kinds.contains(&"stopping-distance"), "{kinds:?}");
    // In the simulator the field cannot stop the robot: only the contact solver does,
    // a hair from the boundary (under the gradient law the gap stays near 0.089 m).
    let (_, summary) = common::run(&common::parse(&text));
    let gap = summary.min_gap.expect("sensed");
    assert!(
        gap < 1e-5,
        "the robot must reach the obstacle, min gap {gap}"
    );
}

#[test]
fn printed_law_collision_is_reported_in_the_summary() {
    let (_, summary) = common::run(&common::parse(&head_on_text(0.5, "as-printed")));
    assert!(
        summary.collisions.robot_obstacle >= 1,
        "the robot hits the circle at about 0.11 m/s, the summary reports {:?} (min gap {:?})",
        summary.collisions,
        summary.min_gap
    );
}
