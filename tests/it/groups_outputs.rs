//! What a run of several groups writes beside the usual outputs: `robots.csv` (each
//! robot's group and body) and the summary's `groups` section; a single-group run writes
//! neither.

use crate::common;

fn run(scenario: &str, out: &std::path::Path) -> serde_json::Value {
    let (ok, _, stderr) = common::swarmsim(&[
        "run",
        scenario,
        "--out",
        out.to_str().unwrap(),
        "--duration",
        "5",
        "--quiet",
    ]);
    assert!(ok, "{scenario}: {stderr}");
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn a_mixed_run_writes_its_robot_table_and_group_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("mixed");
    let summary = run("scenarios/swarm/mixed_sizes.toml", &out);
    let table = std::fs::read_to_string(out.join("robots.csv")).unwrap();
    let mut lines = table.lines();
    assert_eq!(
        lines.next(),
        Some("robot,group,radius,mass,sensing_range,kinematics")
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 40);
    assert_eq!(rows[0], "0,small,0.05,0.5,0.4,double-integrator");
    assert_eq!(rows[24], "24,large,0.15,2.0,0.6,double-integrator");
    let groups = summary["groups"].as_array().expect("a groups section");
    let names: Vec<(&str, u64)> = groups
        .iter()
        .map(|g| (g["name"].as_str().unwrap(), g["robots"].as_u64().unwrap()))
        .collect();
    // Group 0 (`[robot]` itself) has no robot here, so it is left out.
    assert_eq!(names, [("small", 24), ("large", 16)]);
    for g in groups {
        for key in [
            "min_gap",
            "min_robot_gap",
            "trapped",
            "analytic_robot_obstacle",
        ] {
            assert!(!g[key].is_null() || key.starts_with("min"), "{key} in {g}");
        }
    }
}

#[test]
fn a_single_group_run_writes_no_robot_table_and_no_group_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("plain");
    let summary = run("scenarios/swarm/crowd_400.toml", &out);
    assert!(!out.join("robots.csv").exists());
    assert!(summary.get("groups").is_none());
}

/// Three robots of group 0 (`default`) and two large ones each go 2 m to the right.
pub(crate) const GROUPS_GOALS: &str = r#"
name = "groups-goals"
[simulation]
dt = 0.01
duration = 60.0
[robot]
radius = 0.05
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[goals]
v0 = 0.2
[[spawn]]
kind = "grid"
count = 3
min = [0.0, 0.0]
max = [0.0, 2.0]
min_spacing = 0.9
goal = { rule = "offset", offset = [2.0, 0.0] }
[[spawn]]
kind = "grid"
count = 2
min = [0.0, 4.0]
max = [0.0, 5.0]
min_spacing = 0.9
group = "large"
robot_radius = 0.2
goal = { rule = "offset", offset = [2.0, 0.0] }
"#;

#[test]
fn with_goals_the_navigation_metrics_are_broken_down_by_group() {
    let text = GROUPS_GOALS;
    let (_, summary) = common::run(&common::parse(text));
    let navigation = &summary.extras["navigation"];
    assert_eq!(navigation["robots_with_goals"].as_u64(), Some(5));
    let groups = navigation["groups"].as_object().expect("navigation.groups");
    let counts: Vec<(&str, u64, u64)> = groups
        .iter()
        .map(|(name, g)| {
            (
                name.as_str(),
                g["robots_with_goals"].as_u64().unwrap(),
                g["arrived"].as_u64().unwrap(),
            )
        })
        .collect();
    assert_eq!(counts, [("default", 3, 3), ("large", 2, 2)]);
}
