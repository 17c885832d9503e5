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

#[test]
fn crowd_bench_reports_the_engine_alone_beside_the_pipeline() {
    let (ok, stdout, stderr) = common::swarmsim(&[
        "bench",
        "--robots",
        "400",
        "--density",
        "crowd",
        "--steps",
        "3",
        "--warmup",
        "1",
        "--runs",
        "1",
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let report: Value = serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("{e}: {stdout}"));
    assert_eq!(report["density"], "crowd");
    assert_eq!(report["robots"], 400);
    assert_eq!(report["obstacles"], 0);
    // Every robot starts 1 mm from its neighbours: all of them are engine bodies.
    assert_eq!(report["engine_robots"], 400);
    let full = report["robot_steps_per_s"].as_f64().unwrap();
    let alone = report["engine_alone_robot_steps_per_s"].as_f64().unwrap();
    assert!(full > 0.0 && alone > 0.0);
    let ratio = report["ratio_to_engine_alone"].as_f64().unwrap();
    assert!(
        (ratio - alone / full).abs() <= 1e-9 * ratio,
        "ratio {ratio}"
    );
    assert_eq!(
        report["runs_engine_alone_robot_steps_per_s"]
            .as_array()
            .unwrap()
            .len(),
        1
    );
}

#[test]
fn sparse_bench_has_no_engine_alone_measure() {
    let (ok, stdout, stderr) = common::swarmsim(&[
        "bench", "--robots", "300", "--steps", "2", "--warmup", "1", "--runs", "1", "--json",
    ]);
    assert!(ok, "{stderr}");
    let report: Value = serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("{e}: {stdout}"));
    assert!(report["engine_alone_robot_steps_per_s"].is_null());
    assert!(report["ratio_to_engine_alone"].is_null());
}

#[test]
fn crowd_bench_rejects_obstacles() {
    let (ok, _, stderr) = common::swarmsim(&[
        "bench",
        "--robots",
        "100",
        "--density",
        "crowd",
        "--obstacles",
        "5",
    ]);
    assert!(!ok);
    assert!(
        stderr.contains("--obstacles 5") && stderr.contains("crowd"),
        "{stderr}"
    );
}
