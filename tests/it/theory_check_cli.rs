//! `swarmsim check` end to end: the stable JSON keys on every shipped paper scenario,
//! the human table's equation references, `--strict`, and each kind of warning.

use crate::common;

use serde_json::Value;

const STABLE_KEYS: [&str; 11] = [
    "delta_e",
    "delta_e_as_printed_eq5",
    "min_obstacle_gap",
    "assumption_2_4",
    "p_max_theorem",
    "p_max_geometric",
    "p_ok",
    "headon_min_gap",
    "headon_v0",
    "max_repulsive_force",
    "warnings",
];

fn check_file(path: &str, extra: &[&str]) -> (bool, Value, String) {
    let mut args = vec!["check", path, "--json"];
    args.extend_from_slice(extra);
    let (ok, stdout, stderr) = common::swarmsim(&args);
    let json =
        serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("{path}: {e}: {stdout}\n{stderr}"));
    (ok, json, stderr)
}

fn check_text(text: &str, extra: &[&str]) -> (bool, Value, String) {
    let dir = tempfile::tempdir().expect("temporary directory");
    let path = dir.path().join("scenario.toml");
    std::fs::write(&path, text).expect("writes");
    check_file(path.to_str().expect("utf-8"), extra)
}

fn warning_kinds(json: &Value) -> Vec<String> {
    json["warnings"]
        .as_array()
        .expect("warnings is an array")
        .iter()
        .map(|w| w["kind"].as_str().expect("kind").to_string())
        .collect()
}

fn scenario_with(controller: &str, simulation: &str, obstacles: &str) -> String {
    format!(
        r#"
name = "check-cli"
[simulation]
duration = 10.0
{simulation}
[controller]
v_des = [0.1, 0.0]
{controller}
[[robots]]
position = [-5.0, 0.0]
{obstacles}
"#
    )
}

const PAPER_GAINS: &str = "k = 1.0\nk_r = 0.05\np = 0.4";
const ONE_CIRCLE: &str = "[[obstacles]]\nshape = \"circle\"\ncenter = [0.0, 0.0]\nradius = 0.5";

#[test]
fn every_paper_scenario_reports_the_stable_keys() {
    let dir = common::scenario_path("paper");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("scenarios/paper exists")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(!files.is_empty());
    for path in files {
        let path = path.to_str().expect("utf-8").to_string();
        let (ok, json, stderr) = check_file(&path, &[]);
        assert!(ok, "{path}: {stderr}");
        for key in STABLE_KEYS {
            assert!(json.get(key).is_some(), "{path}: missing key {key}");
        }
        let scenario =
            swarmsim::scenario::load_scenario(std::path::Path::new(&path), Default::default())
                .expect("loads");
        let c = scenario.controller;
        let delta_e = json["delta_e"].as_f64().expect("number");
        let balance = c.k * c.v_des.length() + c.k_r * scenario.potential_field().slope(delta_e);
        assert!(
            balance.abs() < 1e-12,
            "{path}: delta_e does not balance Eq. (4): {balance}"
        );
        assert!(
            json["headon_min_gap"].as_f64().expect("number") > 0.0,
            "{path}"
        );
        assert!(json["warnings"].is_array());
        let obstacles = scenario.obstacles.len();
        assert_eq!(json["min_obstacle_gap"].is_null(), obstacles < 2, "{path}");
    }
}

#[test]
fn human_table_names_the_equations() {
    let (ok, stdout, _) = common::swarmsim(&["check", "scenarios/paper/fig08_single_ellipse.toml"]);
    assert!(ok);
    for source in [
        "Eq. (5)",
        "Assumption 2.4",
        "Eq. (49)",
        "Eq. (26)",
        "Eq. (39)",
        "ERRATA",
    ] {
        assert!(
            stdout.contains(source),
            "the table must cite {source}:\n{stdout}"
        );
    }
}

#[test]
fn strict_fails_exactly_when_a_precondition_fails() {
    let safe = scenario_with(PAPER_GAINS, "dt = 0.01", ONE_CIRCLE);
    let (ok, json, _) = check_text(&safe, &["--strict"]);
    assert!(ok, "{json}");
    assert_eq!(
        json["preconditions_failed"].as_array().map(Vec::len),
        Some(0)
    );

    let touching = "[[obstacles]]\nshape = \"circle\"\ncenter = [0.0, 0.6]\nradius = 0.5\n\
                    [[obstacles]]\nshape = \"circle\"\ncenter = [0.0, -0.6]\nradius = 0.5";
    let (ok, json, stderr) = check_text(
        &scenario_with(PAPER_GAINS, "dt = 0.01", touching),
        &["--strict"],
    );
    assert!(!ok);
    assert!(stderr.contains("assumption_2_4"), "{stderr}");
    assert_eq!(json["assumption_2_4"].as_bool(), Some(false));
    assert!((json["min_obstacle_gap"].as_f64().unwrap() - 0.2).abs() < 1e-12);
    assert!(
        warning_kinds(&json).contains(&"assumption-2-4".to_string()),
        "{:?}",
        warning_kinds(&json)
    );
    // Without --strict the same report exits zero.
    assert!(check_text(&scenario_with(PAPER_GAINS, "dt = 0.01", touching), &[]).0);
}

#[test]
fn warns_about_a_time_step_too_large_for_the_stiffness() {
    let (_, fine, _) = check_text(&scenario_with(PAPER_GAINS, "dt = 0.01", ONE_CIRCLE), &[]);
    assert!(!warning_kinds(&fine).contains(&"stiff-time-step".to_string()));
    let (_, coarse, _) = check_text(
        &scenario_with(PAPER_GAINS, "dt = 0.1", ONE_CIRCLE),
        &["--v0", "0.5"],
    );
    assert!(
        warning_kinds(&coarse).contains(&"stiff-time-step".to_string()),
        "{coarse}"
    );
    let fraction = coarse["stiffness"]["dt_fraction"].as_f64().unwrap();
    let period = coarse["stiffness"]["period"].as_f64().unwrap();
    assert!((fraction - 0.1 / period).abs() < 1e-12);
}

#[test]
fn warns_about_flat_shapes_and_saturated_forces() {
    let boxy = "[[obstacles]]\nshape = \"superellipse\"\ncenter = [0.0, 0.0]\nsemi_axes = [1.0, 0.6]\nexponent = 20.0";
    let (_, json, _) = check_text(&scenario_with(PAPER_GAINS, "dt = 0.01", boxy), &[]);
    let kinds = warning_kinds(&json);
    assert!(
        kinds.contains(&"not-strictly-convex".to_string()),
        "{kinds:?}"
    );
    assert!(
        kinds.contains(&"degenerate-curvature".to_string()),
        "{kinds:?}"
    );

    let saturated = format!("{PAPER_GAINS}\nmax_force = 0.05");
    let (ok, json, _) = check_text(
        &scenario_with(&saturated, "dt = 0.01", ONE_CIRCLE),
        &["--strict"],
    );
    assert!(!ok);
    assert!(
        warning_kinds(&json).contains(&"force-saturation".to_string()),
        "{json}"
    );
}

#[test]
fn rejects_a_negative_entry_speed() {
    let (ok, _, stderr) = common::swarmsim(&[
        "check",
        "scenarios/paper/fig08_single_ellipse.toml",
        "--v0=-1",
    ]);
    assert!(!ok);
    assert!(stderr.contains("--v0"), "{stderr}");
}
