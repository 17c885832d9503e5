//! `[[spawn]]` generators: the count, spacing, clearance and region they promise, seeded
//! reproducibility, and a clear error when a group cannot fit.

use std::path::Path;

use glam::DVec2;
use swarmsim::scenario::{Scenario, ScenarioError, ScenarioOverrides, parse_scenario};

/// Everything but the spawn groups: obstacles placed inside the spawn regions used below,
/// so that clearance is actually exercised.
const HEAD: &str = r#"name = "spawn-test"

[simulation]
dt = 0.01
duration = 1.0
seed = 11

[robot]
radius = 0.1

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]

[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 0.9

[[obstacles]]
shape = "ellipse"
center = [2.5, 1.0]
semi_axes = [1.0, 0.4]
rotation_deg = 35.0

[[obstacles]]
shape = "superellipse"
center = [-2.5, -1.0]
semi_axes = [0.7, 0.5]
exponent = 3.5
rotation_deg = 10.0
"#;

const GRID: &str = r#"
[[spawn]]
kind = "grid"
count = 120
min = [-4.0, -3.0]
max = [4.0, 3.0]
min_spacing = 0.35
jitter = 0.05
"#;

const RANDOM: &str = r#"
[[spawn]]
kind = "random"
count = 150
min = [-4.0, -3.0]
max = [4.0, 3.0]
min_spacing = 0.3
"#;

const DISK: &str = r#"
[[spawn]]
kind = "disk"
count = 80
center = [0.5, 0.5]
radius = 3.0
min_spacing = 0.3
"#;

fn parse_with(text: &str, overrides: ScenarioOverrides) -> Result<Scenario, ScenarioError> {
    parse_scenario(Path::new("spawn_test.toml"), text.to_string(), overrides)
}

fn parse(text: &str) -> Scenario {
    parse_with(text, ScenarioOverrides::default()).unwrap_or_else(|e| panic!("{e}"))
}

fn positions(scenario: &Scenario) -> Vec<DVec2> {
    scenario.robots.iter().map(|r| r.position).collect()
}

/// Every pair of centres is at least `spacing` apart.
fn assert_spaced(points: &[DVec2], spacing: f64) {
    for (i, a) in points.iter().enumerate() {
        for (j, b) in points.iter().enumerate().skip(i + 1) {
            let d = (*a - *b).length();
            assert!(
                d >= spacing,
                "robots {i} and {j} are {d} m apart, less than {spacing}"
            );
        }
    }
}

/// Every robot's rim is clear of every obstacle.
fn assert_clear_of_obstacles(scenario: &Scenario) {
    assert_eq!(
        scenario.obstacles.len(),
        3,
        "the test scenario's obstacles were read"
    );
    for (i, r) in scenario.robots.iter().enumerate() {
        for (j, o) in scenario.obstacles.iter().enumerate() {
            let gap = o.project(r.position).signed_distance - scenario.robot_radius;
            assert!(
                gap > swarmsim_api::ContactThresholds::TOUCH,
                "robot {i} has gap {gap} to obstacle {j}"
            );
        }
    }
}

fn assert_in_rectangle(points: &[DVec2], min: DVec2, max: DVec2) {
    for p in points {
        assert!(
            p.cmpge(min).all() && p.cmple(max).all(),
            "{p} is outside [{min}, {max}]"
        );
    }
}

#[test]
fn grid_places_count_robots_spaced_clear_and_inside() {
    let scenario = parse(&format!("{HEAD}{GRID}"));
    let points = positions(&scenario);
    assert_eq!(points.len(), 120);
    assert_spaced(&points, 0.35);
    assert_clear_of_obstacles(&scenario);
    assert_in_rectangle(&points, DVec2::new(-4.0, -3.0), DVec2::new(4.0, 3.0));
}

#[test]
fn random_places_count_robots_spaced_clear_and_inside() {
    let scenario = parse(&format!("{HEAD}{RANDOM}"));
    let points = positions(&scenario);
    assert_eq!(points.len(), 150);
    assert_spaced(&points, 0.3);
    assert_clear_of_obstacles(&scenario);
    assert_in_rectangle(&points, DVec2::new(-4.0, -3.0), DVec2::new(4.0, 3.0));
}

#[test]
fn disk_places_count_robots_spaced_clear_and_inside() {
    let scenario = parse(&format!("{HEAD}{DISK}"));
    let points = positions(&scenario);
    assert_eq!(points.len(), 80);
    assert_spaced(&points, 0.3);
    assert_clear_of_obstacles(&scenario);
    let center = DVec2::new(0.5, 0.5);
    for p in &points {
        assert!((*p - center).length() <= 3.0, "{p} is outside the disk");
    }
}

#[test]
fn grid_jitter_never_pushes_a_robot_out_of_the_region() {
    // 48 robots in 7 m x 5 m: a 9 x 6 grid at about 0.85 m, whose outer columns sit only
    // about 0.08 m inside the region, much less than the jitter asked for.
    let text = format!(
        "{HEAD}\n[[spawn]]\nkind = \"grid\"\ncount = 48\nmin = [-14.0, -2.5]\nmax = [-7.0, 2.5]\nmin_spacing = 0.3\njitter = 0.25\n"
    );
    let scenario = parse(&text);
    let points = positions(&scenario);
    assert_eq!(points.len(), 48);
    assert_spaced(&points, 0.3);
    assert_in_rectangle(&points, DVec2::new(-14.0, -2.5), DVec2::new(-7.0, 2.5));
    let unjittered = positions(&parse(&text.replace("jitter = 0.25", "jitter = 0.0")));
    assert_ne!(points, unjittered, "the jitter must still move robots");
}

#[test]
fn robot_ids_list_robots_first_then_groups_in_order() {
    let text = format!(
        "{HEAD}\n[[robots]]\nposition = [-6.0, 0.0]\n\n[[robots]]\nposition = [-6.0, 1.0]\n{DISK}\n[[spawn]]\nkind = \"random\"\ncount = 30\nmin = [8.0, -2.0]\nmax = [12.0, 2.0]\nmin_spacing = 0.4\n"
    );
    let scenario = parse(&text);
    let points = positions(&scenario);
    assert_eq!(points.len(), 2 + 80 + 30);
    assert_eq!(points[0], DVec2::new(-6.0, 0.0));
    assert_eq!(points[1], DVec2::new(-6.0, 1.0));
    for p in &points[2..82] {
        assert!(
            (*p - DVec2::new(0.5, 0.5)).length() <= 3.0,
            "{p} should belong to spawn[0]"
        );
    }
    assert_in_rectangle(&points[82..], DVec2::new(8.0, -2.0), DVec2::new(12.0, 2.0));
}

#[test]
fn groups_keep_clear_of_listed_robots_and_of_each_other() {
    // Both groups share one region with a listed robot in the middle of it.
    let text = format!(
        "{HEAD}\n[[robots]]\nposition = [-3.0, 2.0]\n{RANDOM}\n[[spawn]]\nkind = \"random\"\ncount = 60\nmin = [-4.0, -3.0]\nmax = [4.0, 3.0]\nmin_spacing = 0.25\n"
    );
    let scenario = parse(&text);
    let points = positions(&scenario);
    assert_eq!(points.len(), 1 + 150 + 60);
    // Within the first group and against the listed robot: 0.3; the second group keeps
    // its own 0.25 from everyone.
    assert_spaced(&points[..151], 0.3);
    assert_spaced(&points, 0.25);
    assert_clear_of_obstacles(&scenario);
}

#[test]
fn the_same_seed_gives_the_same_positions() {
    for group in [GRID, RANDOM, DISK] {
        let text = format!("{HEAD}{group}");
        assert_eq!(
            positions(&parse(&text)),
            positions(&parse(&text)),
            "{group}"
        );
    }
}

#[test]
fn a_different_seed_gives_different_random_positions() {
    for group in [RANDOM, DISK, GRID] {
        let text = format!("{HEAD}{group}");
        let in_file = positions(&parse(&text));
        let reseeded_text = positions(&parse(&text.replace("seed = 11", "seed = 12")));
        let reseeded_flag = positions(
            &parse_with(
                &text,
                ScenarioOverrides {
                    seed: Some(12),
                    ..Default::default()
                },
            )
            .unwrap_or_else(|e| panic!("{e}")),
        );
        assert_eq!(in_file.len(), reseeded_text.len());
        // The grid moves only by its seeded jitter.
        let moved = in_file
            .iter()
            .zip(&reseeded_text)
            .filter(|(a, b)| a != b)
            .count();
        assert!(
            moved > in_file.len() / 2,
            "{group}: only {moved} of {} robots moved",
            in_file.len()
        );
        assert_eq!(
            reseeded_text, reseeded_flag,
            "--seed must act like the file's seed"
        );
    }
}

#[test]
fn a_grid_without_jitter_ignores_the_seed() {
    let text = format!("{HEAD}{}", GRID.replace("jitter = 0.05\n", ""));
    assert_eq!(
        positions(&parse(&text)),
        positions(&parse(&text.replace("seed = 11", "seed = 12")))
    );
}

#[test]
fn a_count_too_large_names_the_count() {
    for (group, count) in [(GRID, "120"), (RANDOM, "150"), (DISK, "80")] {
        let text = format!(
            "{HEAD}{DISK}{}",
            group.replace(&format!("count = {count}"), "count = 5000")
        );
        let error =
            parse_with(&text, ScenarioOverrides::default()).expect_err("5000 robots cannot fit");
        assert_eq!(error.key, "spawn[1].count", "{error}");
        assert_eq!(error.value.as_deref(), Some("5000"), "{error}");
        let line = text
            .lines()
            .position(|l| l == "count = 5000")
            .expect("the line")
            + 1;
        assert_eq!(error.location, Some((line, 9)), "{error}");
        assert!(error.message.contains("cannot place 5000"), "{error}");
        let shown = error.to_string();
        assert!(
            shown.starts_with(&format!(
                "spawn_test.toml:{line}:9: `spawn[1].count` = 5000: "
            )),
            "{shown}"
        );
    }
}

#[test]
fn a_group_missing_its_region_is_an_error() {
    let text = format!("{HEAD}{}", RANDOM.replace("max = [4.0, 3.0]\n", ""));
    let error = parse_with(&text, ScenarioOverrides::default()).expect_err("no region");
    assert_eq!(error.key, "spawn[0].max", "{error}");
    let text = format!(
        "{HEAD}{}",
        DISK.replace("min_spacing = 0.3", "min_spacing = 0.3\nmin = [0.0, 0.0]")
    );
    let error = parse_with(&text, ScenarioOverrides::default()).expect_err("a disk has no min");
    assert_eq!(error.key, "spawn[0].min", "{error}");
}

#[test]
fn a_ring_places_the_listed_circle_swap() {
    // The ring spawn of circle_swap_ring.toml is benchmarks/circle_swap_250.toml, whose
    // positions and goals are printed to six decimals.
    let load = |path: &str| {
        let path = crate::common::repo_root().join(path);
        swarmsim::scenario::load_scenario(&path, ScenarioOverrides::default())
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let ring = load("scenarios/campaigns/circle_swap_ring.toml");
    let listed = load("scenarios/benchmarks/circle_swap_250.toml");
    assert_eq!(ring.robots.len(), 250);
    let goal = |s: &Scenario, i: usize| {
        s.navigation.tasks[i]
            .as_ref()
            .expect("every robot has a goal")
            .goal()
    };
    for i in 0..250 {
        let (a, b) = (ring.robots[i].position, listed.robots[i].position);
        assert!((a - b).length() < 1e-6, "robot {i}: ring {a}, listed {b}");
        assert!(
            (goal(&ring, i) + a).length() < 1e-12,
            "robot {i}: antipodal"
        );
        assert!(
            (goal(&ring, i) - goal(&listed, i)).length() < 1e-6,
            "robot {i}"
        );
    }
}

#[test]
fn a_ring_places_count_robots_evenly_and_refuses_one_that_meets_an_obstacle() {
    // 30 robots on a circle of radius 1.5 m about the circle obstacle of radius 0.9 m:
    // neighbours 2 * 1.5 * sin(pi / 30) = 0.314 m apart, every rim 0.5 m clear of it.
    let ring = "\n[[spawn]]\nkind = \"ring\"\ncount = 30\ncenter = [0.0, 0.0]\nradius = 1.5\nmin_spacing = 0.3\n";
    let scenario = parse(&format!("{HEAD}{ring}"));
    let points = positions(&scenario);
    assert_eq!(points.len(), 30);
    for (n, p) in points.iter().enumerate() {
        let angle = std::f64::consts::TAU * n as f64 / 30.0;
        assert!(
            (*p - 1.5 * DVec2::from_angle(angle)).length() < 1e-12,
            "{n}: {p}"
        );
    }
    assert_spaced(&points, 0.3);
    assert_clear_of_obstacles(&scenario);
    // The same ring of radius 0.95 m passes through the obstacle's rim.
    let text = format!("{HEAD}{}", ring.replace("radius = 1.5", "radius = 0.95"));
    let error = parse_with(&text, ScenarioOverrides::default()).expect_err("meets the circle");
    assert_eq!(error.key, "spawn[0].count", "{error}");
    assert!(
        error.message.contains("on a circle of radius 0.95 m"),
        "{error}"
    );
    // A ring has no rectangle.
    let text = format!(
        "{HEAD}{}",
        ring.replace("min_spacing = 0.3", "min_spacing = 0.3\nmin = [0.0, 0.0]")
    );
    let error = parse_with(&text, ScenarioOverrides::default()).expect_err("a ring has no min");
    assert_eq!(error.key, "spawn[0].min", "{error}");
}
