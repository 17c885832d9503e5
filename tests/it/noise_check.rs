//! `swarmsim check` on noisy robots: the range-error bound, the head-on clearance under
//! it, and the warnings when noise or latency make the paper's assumptions false.

use swarmsim::theory::{TheoryParams, headon_clearance, headon_clearance_under_range_error};

use crate::common;

fn check_json(robot: &str) -> serde_json::Value {
    let base =
        std::fs::read_to_string(common::scenario_path("paper/fig12_four_convex.toml")).unwrap();
    let text = base.replace(
        "sensing_range = 0.5\n",
        &format!("sensing_range = 0.5\n{robot}\n"),
    );
    let dir = tempfile::TempDir::new().unwrap();
    let file = dir.path().join("s.toml");
    std::fs::write(&file, text).unwrap();
    let (ok, stdout, stderr) = common::swarmsim(&["check", file.to_str().unwrap(), "--json"]);
    assert!(ok, "{stderr}");
    serde_json::from_str(&stdout).unwrap()
}

fn kinds(report: &serde_json::Value) -> Vec<String> {
    report["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w["kind"].as_str().unwrap().to_string())
        .collect()
}

#[test]
fn exact_robots_get_no_noise_section_and_a_zero_error_clearance_is_the_exact_one() {
    let report = check_json("");
    assert!(report.get("noise").is_none());
    let scenario = common::load("paper/fig12_four_convex.toml");
    let params = TheoryParams::of(&scenario);
    let exact = headon_clearance(&params, 0.1);
    assert_eq!(headon_clearance_under_range_error(&params, 0.1, 0.0), exact);
    // A gap reported too large weakens the repulsion: the true clearance shrinks, and
    // by at least the error once it exceeds the clearance.
    let under = headon_clearance_under_range_error(&params, 0.1, 0.01);
    assert!(
        under.min_gap < exact.min_gap - 0.005,
        "{} vs {}",
        under.min_gap,
        exact.min_gap
    );
    assert!(headon_clearance_under_range_error(&params, 0.1, 0.2).collides);
}

#[test]
fn small_noise_passes_and_large_noise_latency_and_misses_warn() {
    let quiet = check_json("[robot.noise]\nrange_sigma = 0.001\nlatency_steps = 1");
    let noise = &quiet["noise"];
    assert!((noise["range_error"]["noise_3_sigma"].as_f64().unwrap() - 0.003).abs() < 1e-12);
    assert!((noise["range_error"]["latency_travel"].as_f64().unwrap() - 0.001).abs() < 1e-12);
    assert_eq!(noise["headon_under_error"]["collides"], false);
    let k = kinds(&quiet);
    assert!(
        !k.iter().any(|k| k == "noisy-range" || k == "latency"),
        "{k:?}"
    );

    let loud = check_json(
        "[robot.noise]\nrange_sigma = 0.01\nlatency_steps = 20\ndetection_probability = 0.8",
    );
    let k = kinds(&loud);
    for kind in ["noisy-range", "latency", "missed-detection"] {
        assert!(k.iter().any(|k| k == kind), "{kind} missing from {k:?}");
    }
    assert!(
        loud["preconditions_failed"]
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p == "noise_bounds")
    );

    let rays = check_json("sensor = \"rays\"\nrays = 4");
    assert!(kinds(&rays).iter().any(|k| k == "noisy-range"));
    let spacing = rays["noise"]["range_error"]["ray_spacing"]
        .as_f64()
        .unwrap();
    assert!(
        (spacing - 0.6 * (2f64.sqrt() - 1.0)).abs() < 1e-12,
        "{spacing}"
    );
}
