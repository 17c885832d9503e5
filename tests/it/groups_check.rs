//! `swarmsim check` on a scenario of several groups reports each group's own bounds
//! (`delta_e`, the `p` bound, the head-on clearance) and whether they hold.

use crate::common;

#[test]
fn check_reports_each_group_s_bounds_and_whether_they_hold() {
    let (ok, stdout, stderr) =
        common::swarmsim(&["check", "scenarios/swarm/mixed_sizes.toml", "--json"]);
    assert!(ok, "{stderr}");
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let groups = json["groups"].as_array().expect("a groups array");
    let names: Vec<&str> = groups.iter().map(|g| g["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["small", "large"]);
    let (small, large) = (&groups[0], &groups[1]);
    assert_eq!(small["radius"].as_f64(), Some(0.05));
    assert_eq!(large["radius"].as_f64(), Some(0.15));
    assert_eq!(large["k_r"].as_f64(), Some(0.1));
    // k |v_des| = -k_R phi'(delta_e): a stronger repulsion and a wider range move the
    // equilibrium out, so the groups' delta_e differ.
    let (de_small, de_large) = (
        small["delta_e"].as_f64().unwrap(),
        large["delta_e"].as_f64().unwrap(),
    );
    assert!(de_large > de_small, "{de_small} vs {de_large}");
    // The top-level quantities stay [robot] and [controller]'s: the small group's here.
    assert_eq!(json["delta_e"].as_f64(), Some(de_small));
    for g in groups {
        let failed = g["preconditions_failed"].as_array().unwrap();
        let collides = g["headon_collides"].as_bool().unwrap();
        assert_eq!(
            g["holds"].as_bool(),
            Some(failed.is_empty() && !collides),
            "{g}"
        );
    }
    let (ok, table, _) = common::swarmsim(&["check", "scenarios/swarm/mixed_sizes.toml"]);
    assert!(ok);
    assert!(table.contains("groups (each group's own bounds"), "{table}");
    assert!(table.contains("  large: r = 0.15 m"), "{table}");
    assert!(table.contains("holds: "), "{table}");
}

#[test]
fn check_of_one_group_has_no_groups_key() {
    let (ok, stdout, _) = common::swarmsim(&["check", "scenarios/swarm/crowd_400.toml", "--json"]);
    assert!(ok);
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert!(json.get("groups").is_none());
}

/// One robot of radius 0.1 m before two circles 0.25 m apart: wider than its diameter
/// 0.2 m, narrower than 2 (r + l) = 0.3 m for a hand point l = 0.05 m ahead.
fn narrow_gap(kinematics: &str) -> String {
    format!(
        r#"
name = "narrow-gap"
[simulation]
dt = 0.01
duration = 1.0
[robot]
radius = 0.1
sensing_range = 0.5
{kinematics}
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.2, 0.0]
[[robots]]
position = [-2.0, 0.0]
[[obstacles]]
shape = "circle"
center = [0.0, 0.625]
radius = 0.5
[[obstacles]]
shape = "circle"
center = [0.0, -0.625]
radius = 0.5
"#
    )
}

fn check_json(dir: &std::path::Path, name: &str, text: &str) -> serde_json::Value {
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, text).unwrap();
    let (ok, stdout, stderr) = common::swarmsim(&["check", file.to_str().unwrap(), "--json"]);
    assert!(ok, "{stderr}");
    serde_json::from_str(&stdout).unwrap()
}

#[test]
fn check_grows_a_differential_drive_s_radius_by_its_look_ahead() {
    let dir = tempfile::tempdir().unwrap();
    let holonomic = check_json(dir.path(), "holonomic", &narrow_gap(""));
    let drive = narrow_gap(
        "kinematics = \"differential-drive\"\nwheel_base = 0.15\nmax_wheel_speed = 0.3\nlook_ahead = 0.05",
    );
    let dd = check_json(dir.path(), "drive", &drive);
    assert_eq!(holonomic["look_ahead"], serde_json::Value::Null);
    assert_eq!(holonomic["safety_radius"].as_f64(), Some(0.1));
    assert_eq!(dd["robot_radius"].as_f64(), Some(0.1));
    assert_eq!(dd["look_ahead"].as_f64(), Some(0.05));
    let safety = dd["safety_radius"].as_f64().unwrap();
    assert!((safety - 0.15).abs() < 1e-15, "{safety}");
    let gap = holonomic["min_obstacle_gap"].as_f64().unwrap();
    assert!((gap - 0.25).abs() < 1e-9, "{gap}");
    // The gap admits the body (2r = 0.2 m) but not the disk around the hand point.
    assert_eq!(holonomic["assumption_2_4"].as_bool(), Some(true));
    assert_eq!(dd["assumption_2_4"].as_bool(), Some(false));
    assert!(
        dd["preconditions_failed"]
            .as_array()
            .unwrap()
            .contains(&serde_json::json!("assumption_2_4"))
    );
    // Eq. (49)'s delta_s = r becomes r + l; delta_e and the head-on clearance are gaps of
    // the same dynamics, read for the larger disk.
    assert_eq!(holonomic["delta_s_theorem"].as_f64(), Some(0.1));
    assert_eq!(dd["delta_s_theorem"].as_f64(), Some(safety));
    assert_eq!(dd["delta_e"], holonomic["delta_e"]);
    let file = dir.path().join("drive.toml");
    let (ok, table, _) = common::swarmsim(&["check", file.to_str().unwrap()]);
    assert!(ok);
    assert!(
        table.contains("differential drive: the controllers steer the hand point l = 0.05 m ahead; every bound below is of the disk of radius r + l = 0.15 m around it"),
        "{table}"
    );
    assert!(
        table.contains("min obstacle gap > 2 (r + l) = 0.3 m"),
        "{table}"
    );
}

#[test]
fn check_of_a_mixed_run_grows_only_the_drives_group_radius() {
    let (ok, stdout, stderr) =
        common::swarmsim(&["check", "scenarios/robots/mixed_drives.toml", "--json"]);
    assert!(ok, "{stderr}");
    let json: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let groups = json["groups"].as_array().unwrap();
    let (small, drives) = (&groups[0], &groups[1]);
    assert_eq!(small["name"], "small");
    assert_eq!(small["safety_radius"].as_f64(), Some(0.05));
    assert_eq!(small["look_ahead"], serde_json::Value::Null);
    assert_eq!(drives["name"], "foot-bots");
    assert_eq!(drives["radius"].as_f64(), Some(0.085));
    assert_eq!(drives["look_ahead"].as_f64(), Some(0.05));
    let safety = drives["safety_radius"].as_f64().unwrap();
    assert!((safety - 0.135).abs() < 1e-15, "{safety}");
    let (ok, table, _) = common::swarmsim(&["check", "scenarios/robots/mixed_drives.toml"]);
    assert!(ok);
    assert!(
        table.contains(
            "  foot-bots: r = 0.085 m (differential drive, l = 0.05 m: bounds at r + l = 0.135 m)"
        ),
        "{table}"
    );
    assert!(table.contains("  small: r = 0.05 m, dc"), "{table}");
}
