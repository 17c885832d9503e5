//! `swarmsim bench --json`: the stable keys, the generated scenario's size, and a stage
//! split that accounts for the work. No timing is asserted, only that times were measured.

use crate::common;

use serde_json::Value;

#[test]
fn bench_json_has_the_stable_keys_and_consistent_numbers() {
    let (ok, stdout, stderr) = common::swarmsim(&[
        "bench",
        "--robots",
        "1500",
        "--steps",
        "4",
        "--warmup",
        "1",
        "--runs",
        "1",
        "--threads",
        "2",
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let report: Value = serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("{e}: {stdout}"));
    for key in [
        "robots",
        "obstacles",
        "threads",
        "steps",
        "dt",
        "robot_steps_per_s",
        "reference_robot_steps_per_s",
        "ratio_to_reference",
        "peak_rss_mb",
        "stages_us_per_robot_step",
    ] {
        assert!(report.get(key).is_some(), "missing key {key}: {report}");
    }
    assert_eq!(report["robots"], 1500);
    // One obstacle per 11.56 m^2 of robot area (1 m^2 per robot when sparse).
    assert_eq!(report["obstacles"], (1500.0f64 / 11.56).round() as u64);
    assert_eq!(report["threads"], 2);
    assert_eq!(report["steps"], 4);
    assert_eq!(report["dt"], 0.01);
    let stages = report["stages_us_per_robot_step"].as_object().unwrap();
    let names: Vec<&str> = stages.keys().map(String::as_str).collect();
    for stage in [
        "sense",
        "plan",
        "control",
        "actuate",
        "physics",
        "writeback",
        "events",
        "record",
    ] {
        assert!(names.contains(&stage), "missing stage {stage}");
    }
    let full = report["robot_steps_per_s"].as_f64().unwrap();
    let reference = report["reference_robot_steps_per_s"].as_f64().unwrap();
    assert!(full > 0.0 && reference > 0.0);
    let ratio = report["ratio_to_reference"].as_f64().unwrap();
    assert!(
        (ratio - reference / full).abs() <= 1e-9 * ratio,
        "ratio {ratio}"
    );
    // The stages are timed inside the timed steps: with one run their sum cannot exceed
    // the whole step's time.
    let per_robot_step = 1e6 / full;
    let staged: f64 = stages.values().map(|v| v.as_f64().unwrap()).sum();
    assert!(
        staged > 0.0 && staged <= per_robot_step * 1.0001,
        "{staged} of {per_robot_step}"
    );
    assert!(report["peak_rss_mb"].as_f64().unwrap() > 1.0);
    assert!(report["engine_robots"].as_u64().unwrap() <= 1500);
}

#[test]
fn bench_rejects_an_empty_run() {
    let (ok, _, stderr) = common::swarmsim(&["bench", "--robots", "0"]);
    assert!(!ok);
    assert!(stderr.contains("--robots"), "{stderr}");
}
