//! Mixed-radius contacts: rapier (each collider its own radius) and the exact gaps
//! (`||q_i - q_j|| - r_i - r_j`) agree on every robot-robot collision, and the summary's
//! `groups` section splits both by group.

use crate::common;

/// Three pairs that do not avoid each other (v_des = 0): in each, one robot coasts 0.5 m
/// (time constant 1/k) into the other, at rest 0.1 m away rim to rim. Small robots
/// (r = 0.05) hit large ones (r = 0.25, heavier) in the first two rows; a large one hits
/// a small one in the third. Each pair collides once.
const CRASH: &str = r#"
name = "mixed-crash"
[simulation]
dt = 0.01
duration = 10.0
[robot]
radius = 0.05
mass = 0.5
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[[robots]]
position = [0.0, 0.0]
velocity = [0.5, 0.0]
[[robots]]
position = [0.0, 2.0]
velocity = [0.5, 0.0]
[[robots]]
position = [0.4, 4.0]
[[robots]]
position = [0.4, 0.0]
group = "large"
radius = 0.25
mass = 4.0
[[robots]]
position = [0.4, 2.0]
group = "large"
radius = 0.25
mass = 4.0
[[robots]]
position = [0.0, 4.0]
velocity = [0.5, 0.0]
group = "large"
radius = 0.25
mass = 4.0
"#;

#[test]
fn rapier_and_the_exact_gaps_agree_on_mixed_radius_collisions() {
    let scenario = common::parse(CRASH);
    let (_, summary) = common::run(&scenario);
    let total = summary.collisions.robot_robot;
    assert_eq!(total, 3, "one collision per pair: {:?}", summary.collisions);
    assert_eq!(
        summary.analytic_collisions.robot_robot, summary.collisions.robot_robot,
        "the exact gaps see the same contacts"
    );
    // The engine stops each robot on the other's rim: the exact gap there is zero to
    // rounding, not `r_large - r_small` (what a shared radius would give).
    let gap = summary.min_robot_gap.expect("robots met");
    assert!(gap.abs() < 1e-3, "min robot gap {gap}");
    let groups = summary.extras["groups"]
        .as_array()
        .expect("a groups section");
    let counts: Vec<(String, u64, u64, u64)> = groups
        .iter()
        .map(|g| {
            (
                g["name"].as_str().unwrap().to_string(),
                g["robots"].as_u64().unwrap(),
                g["collisions"]["robot_robot"].as_u64().unwrap(),
                g["analytic_robot_robot"].as_u64().unwrap(),
            )
        })
        .collect();
    // Every collision is between the groups, so it counts once in each, exact and
    // engine alike.
    assert_eq!(
        counts,
        [
            ("default".to_string(), 3, total, total),
            ("large".to_string(), 3, total, total)
        ]
    );
}

/// Two robots of one group meeting, and a small robot meeting a large one, with
/// avoidance off so that each pair touches: `[robot]`'s small group holds robots 0, 2
/// and 3, `large` robot 1.
const CONTACTS: &str = r#"
name = "groups-contacts"
[simulation]
dt = 0.01
duration = 3.0
[robot]
radius = 0.05
[controller]
k = 0.5
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
avoid_robots = false
[[robots]]
position = [0.0, 0.0]
velocity = [0.3, 0.0]
group = "small"
[[robots]]
position = [0.5, 0.0]
velocity = [-0.3, 0.0]
group = "large"
radius = 0.15
mass = 2.0
[[robots]]
position = [0.0, 3.0]
velocity = [0.3, 0.0]
group = "small"
[[robots]]
position = [0.3, 3.0]
velocity = [-0.3, 0.0]
group = "small"
"#;

#[test]
fn exact_robot_robot_collisions_count_in_each_group_a_pair_involves() {
    let (_, summary) = common::run(&common::parse(CONTACTS));
    // One small-large pair and one small-small pair touch, once each.
    assert_eq!(summary.analytic_collisions.robot_robot, 2);
    assert_eq!(summary.collisions.robot_robot, 2);
    let groups = summary.extras["groups"].as_array().unwrap();
    let counts: Vec<(&str, u64, u64)> = groups
        .iter()
        .map(|g| {
            (
                g["name"].as_str().unwrap(),
                g["analytic_robot_robot"].as_u64().unwrap(),
                g["collisions"]["robot_robot"].as_u64().unwrap(),
            )
        })
        .collect();
    // The mixed pair counts in both groups, the small pair once in its own; rapier's
    // contacts and the exact gaps agree group by group.
    assert_eq!(counts, [("small", 2, 2), ("large", 1, 1)]);
    for g in groups {
        assert!(g["min_robot_gap"].as_f64().unwrap() <= 0.0, "{g}");
    }
}
