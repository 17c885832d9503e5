//! Goal rules give the documented points, and bad goals get errors naming the file,
//! key, line and column.

use std::path::Path;

use glam::DVec2;
use swarmsim::scenario::{Scenario, ScenarioOverrides, parse_scenario};

use crate::common::parse;

/// A short scenario with goals; `body` adds robots, groups and obstacles.
fn scenario(body: &str) -> String {
    format!(
        r#"name = "goal-rules"

[simulation]
dt = 0.01
duration = 0.1

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
avoid_robots = true

[goals]
v0 = 0.1

{body}"#
    )
}

fn goals(s: &Scenario) -> Vec<DVec2> {
    (0..s.robots.len())
        .map(|i| s.navigation.task(i).expect("every robot has a goal").goal())
        .collect()
}

fn starts(s: &Scenario) -> Vec<DVec2> {
    s.robots.iter().map(|r| r.position).collect()
}

const GRID: &str = r#"[[spawn]]
kind = "grid"
count = 4
min = [1.0, 2.0]
max = [2.0, 3.0]
min_spacing = 0.3
"#;

#[test]
fn antipodal_mirrors_through_the_given_point_or_the_region_centre() {
    let s = parse(&scenario(&format!(
        "{GRID}goal = {{ rule = \"antipodal\", through = [0.5, -1.0] }}\n"
    )));
    let c = DVec2::new(0.5, -1.0);
    for (g, p) in goals(&s).iter().zip(starts(&s)) {
        assert_eq!(*g, 2.0 * c - p);
    }
    let s = parse(&scenario(&format!(
        "{GRID}goal = {{ rule = \"antipodal\" }}\n"
    )));
    let c = DVec2::new(1.5, 2.5);
    for (g, p) in goals(&s).iter().zip(starts(&s)) {
        assert_eq!(*g, 2.0 * c - p);
    }
}

#[test]
fn mirror_offset_point_region_and_list_give_the_documented_points() {
    let s = parse(&scenario(&format!(
        "{GRID}goal = {{ rule = \"mirror\", axis = \"x\", at = -1.0 }}\n"
    )));
    for (g, p) in goals(&s).iter().zip(starts(&s)) {
        assert_eq!(*g, DVec2::new(-2.0 - p.x, p.y));
    }
    let s = parse(&scenario(&format!(
        "{GRID}goal = {{ rule = \"mirror\", axis = \"y\", at = 0.0 }}\n"
    )));
    for (g, p) in goals(&s).iter().zip(starts(&s)) {
        assert_eq!(*g, DVec2::new(p.x, -p.y));
    }
    let s = parse(&scenario(&format!(
        "{GRID}goal = {{ rule = \"offset\", offset = [3.0, -0.5] }}\n"
    )));
    for (g, p) in goals(&s).iter().zip(starts(&s)) {
        assert_eq!(*g, p + DVec2::new(3.0, -0.5));
    }
    let s = parse(&scenario(&format!(
        "{GRID}goal = {{ rule = \"point\", point = [4.0, 4.0] }}\n"
    )));
    assert!(goals(&s).iter().all(|g| *g == DVec2::new(4.0, 4.0)));
    // Region to region: a 1 m square to a 2 m square; the 2 x 2 grid keeps its pattern,
    // scaled about the regions' corners.
    let s = parse(&scenario(&format!(
        "{GRID}goal = {{ rule = \"region\", min = [10.0, 0.0], max = [12.0, 2.0] }}\n"
    )));
    for (g, p) in goals(&s).iter().zip(starts(&s)) {
        let expected = DVec2::new(10.0, 0.0) + (p - DVec2::new(1.0, 2.0)) * 2.0;
        assert!((*g - expected).length() < 1e-12, "{g} vs {expected}");
    }
    let s = parse(&scenario(&format!(
        "{GRID}goal = {{ rule = \"list\", points = [[5.0, 0.0], [6.0, 0.0], [7.0, 0.0], [8.0, 0.0]] }}\n"
    )));
    assert_eq!(
        goals(&s),
        (5..9)
            .map(|x| DVec2::new(x as f64, 0.0))
            .collect::<Vec<_>>()
    );
}

#[test]
fn listed_robots_take_goal_waypoints_and_their_own_v_des() {
    let s = parse(&scenario(
        r#"[[robots]]
position = [0.0, 0.0]
goal = [3.0, 0.0]
waypoints = [[1.0, 1.0], [2.0, -1.0]]
loop = true

[[robots]]
position = [0.0, 2.0]
v_des = [0.05, 0.0]

[[spawn]]
kind = "disk"
count = 3
center = [0.0, 6.0]
radius = 1.0
min_spacing = 0.3
v_des = [0.0, -0.1]
"#,
    ));
    let task = s.navigation.task(0).unwrap();
    assert_eq!(
        task.points,
        vec![
            DVec2::new(1.0, 1.0),
            DVec2::new(2.0, -1.0),
            DVec2::new(3.0, 0.0)
        ]
    );
    assert!(task.looping);
    let legs = 2f64.sqrt() + 5f64.sqrt() + 2f64.sqrt();
    assert!((task.straight_length(DVec2::ZERO) - legs).abs() < 1e-12);
    assert_eq!(s.navigation.constant_v_des(1), Some(DVec2::new(0.05, 0.0)));
    for id in 2..5 {
        assert_eq!(s.navigation.constant_v_des(id), Some(DVec2::new(0.0, -0.1)));
        assert!(s.navigation.task(id).is_none());
    }
}

/// The error of `text`, as the command line prints it.
fn error(text: &str) -> String {
    match parse_scenario(
        Path::new("goals.toml"),
        text.to_string(),
        ScenarioOverrides::default(),
    ) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

fn assert_mentions(message: &str, parts: &[&str]) {
    for part in parts {
        assert!(message.contains(part), "{part:?} not in: {message}");
    }
}

#[test]
fn bad_goals_are_errors_naming_file_key_and_position() {
    let e = error(&scenario(
        "[[robots]]\nposition = [0.0, 0.0]\ngoal = [nan, 1.0]\n",
    ));
    assert_mentions(&e, &["goals.toml:", "robots[0].goal", "finite"]);
    let text = scenario(
        "[[robots]]\nposition = [0.0, 0.0]\ngoal = [3.0, 0.1]\n\n[[obstacles]]\nshape = \"circle\"\ncenter = [3.0, 0.0]\nradius = 0.5\n",
    );
    let line = 1 + text
        .lines()
        .position(|l| l.starts_with("goal = [3.0"))
        .unwrap();
    let e = error(&text);
    assert_mentions(
        &e,
        &[
            &format!("goals.toml:{line}:"),
            "robots[0].goal",
            "inside obstacle 0",
        ],
    );
    let e = error(&scenario(&format!(
        "{GRID}goal = {{ rule = \"list\", points = [[5.0, 0.0], [6.0, 0.0]] }}\n"
    )));
    assert_mentions(
        &e,
        &[
            "goals.toml:",
            "spawn[0].goal.points",
            "2 goals for a group of 4",
        ],
    );
    let e = error(&scenario(&format!(
        "{GRID}goal = {{ rule = \"mirror\", axis = \"x\" }}\n"
    )));
    assert_mentions(&e, &["spawn[0].goal", "needs `at`"]);
    let e = error(&scenario(&format!(
        "{GRID}goal = {{ rule = \"offset\", point = [1.0, 1.0] }}\n"
    )));
    assert_mentions(&e, &["spawn[0].goal.point", "does not use `point`"]);
    let e = error(&scenario(
        "[[robots]]\nposition = [0.0, 0.0]\ngoal = [1.0, 0.0]\nv_des = [0.1, 0.0]\n",
    ));
    assert_mentions(&e, &["robots[0].v_des", "not both"]);
    let without_goals_table = scenario("[[robots]]\nposition = [0.0, 0.0]\ngoal = [1.0, 0.0]\n")
        .replace("[goals]\nv0 = 0.1\n", "");
    let e = error(&without_goals_table);
    assert_mentions(&e, &["goals.toml:", "robots[0].goal", "`[goals]`"]);
    let e = error(
        &scenario("[[robots]]\nposition = [0.0, 0.0]\ngoal = [1.0, 0.0]\n")
            .replace("v0 = 0.1", "v0 = -1.0"),
    );
    assert_mentions(&e, &["goals.v0", "greater than zero"]);
    // An unknown arrival behaviour names the key and both choices.
    let e = error(
        &scenario("[[robots]]\nposition = [0.0, 0.0]\ngoal = [1.0, 0.0]\n")
            .replace("v0 = 0.1", "v0 = 0.1\non_arrival = \"vanish\""),
    );
    assert_mentions(
        &e,
        &["goals.toml:", "on_arrival", "vanish", "hold", "remove"],
    );
    // The radii and the stuck distance are lengths, with the lower bound of every size:
    // an arrival radius of 1e-300 m could never be met.
    for key in ["arrival_radius", "slow_radius", "stuck_distance"] {
        let line = format!("{key} = 1e-300");
        let text = scenario("[[robots]]\nposition = [0.0, 0.0]\ngoal = [1.0, 0.0]\n")
            .replace("v0 = 0.1", &format!("v0 = 0.1\n{line}"));
        let at = 1 + text.lines().position(|l| l == line).unwrap();
        let e = error(&text);
        assert_mentions(
            &e,
            &[
                &format!("goals.toml:{at}:"),
                &format!("goals.{key}"),
                "1e-300",
                "lengths must be at least 1e-6 m",
            ],
        );
    }
}
