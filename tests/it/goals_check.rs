//! `swarmsim check` with goals: which of the paper's guarantees still hold, and goals
//! placed where repulsion keeps a robot off them.

use crate::common;

fn check_json(text: &str) -> serde_json::Value {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("goals.toml");
    std::fs::write(&path, text).unwrap();
    let (_, stdout, stderr) = common::swarmsim(&["check", path.to_str().unwrap(), "--json"]);
    serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("{e}: {stdout} {stderr}"))
}

fn scenario(goal: [f64; 2]) -> String {
    format!(
        r#"name = "goal-check"
[simulation]
dt = 0.01
duration = 60.0
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[goals]
v0 = 0.2
[[robots]]
position = [-3.0, 0.0]
goal = {goal:?}
[[obstacles]]
shape = "circle"
center = [2.0, 0.0]
radius = 0.5
"#
    )
}

#[test]
fn check_says_obstacle_avoidance_holds_and_goal_reaching_is_not_guaranteed() {
    let json = check_json(&scenario([4.0, 3.0]));
    let goals = &json["goals"];
    assert_eq!(goals["robots_with_goals"], 1, "{json}");
    assert_eq!(goals["v_des_bound"], 0.2);
    assert_eq!(goals["obstacle_avoidance_holds"], true);
    assert_eq!(goals["goal_reaching_guaranteed"], false);
    let warnings = json["warnings"].to_string();
    assert!(warnings.contains("constant v_des"), "{warnings}");
    assert!(
        !warnings.contains("leaves a gap"),
        "a goal far from the obstacle: {warnings}"
    );
    let without = check_json(&scenario([4.0, 3.0]).replace("goal = [4.0, 3.0]\n", ""));
    assert!(
        without["goals"].is_null(),
        "no goals, no goals section: {without}"
    );
}

#[test]
fn a_goal_within_sensing_range_of_an_obstacle_is_warned_about() {
    // 0.3 m from the circle's rim: a gap of 0.2 m for a robot of radius 0.1.
    let json = check_json(&scenario([2.8, 0.0]));
    let warnings = json["warnings"].to_string();
    assert!(
        warnings.contains("robot 0's goal (2.8000, 0.0000) leaves a gap of 0.2000 m to obstacle 0"),
        "{warnings}"
    );
}
