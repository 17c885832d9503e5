//! Arenas through the real simulator and binary: the corner rest point `check` predicts,
//! one collision for a robot sliding along a wall, generated boxes and polygons, plots of
//! the walls, and every bad arena or flat-shape input.

use std::fs;

use glam::DVec2;
use swarmsim::geometry::ObstacleIndex;
use swarmsim::theory::{CheckReport, closest_pair};
use tempfile::TempDir;

use crate::common;

/// The final position of robot 0.
fn final_position(sim: &swarmsim::sim::Simulation) -> DVec2 {
    let (position, _) = sim
        .world()
        .resource::<swarmsim::physics::PhysicsWorld>()
        .robot_state(0);
    position
}

#[test]
fn robot_driven_into_a_corner_rests_where_check_predicts() {
    let scenario = common::load("arena/corner_rest.toml");
    let report = CheckReport::for_scenario(&scenario, None);
    let arena = report.arena.as_ref().expect("an arena report");
    let corner = arena
        .corners
        .iter()
        .find(|c| c.v_des_into_corner)
        .expect("v_des points into one corner");
    assert_eq!(corner.corner, "top-right");
    assert!(!corner.no_trap_bound_applies);
    assert!(report.preconditions_failed.contains(&"convex_free_space"));
    let predicted = DVec2::from(corner.rest_position.expect("a rest point"));
    let gap = corner.rest_gap.expect("a rest gap");
    // sqrt(2) |v_des| against the walls: closer than the head-on delta_e.
    assert!((gap - 0.1698).abs() < 5e-5, "{gap}");
    assert!(gap < report.delta_e);
    let (sim, summary) = common::run(&scenario);
    let rest = final_position(&sim);
    assert!(
        rest.distance(predicted) < 1e-3,
        "rests at {rest}, predicted {predicted}"
    );
    // The head-on balance would put it 0.2043 m from a wall: 0.035 m farther out.
    assert!((rest.x - (3.0 - 0.1 - report.delta_e)).abs() > 0.03);
    assert_eq!(summary.collisions.robot_obstacle, 0);
    assert!(summary.switches > 100, "it chatters between the walls");
    assert_eq!(summary.trapped.count, 1);
}

#[test]
fn corner_rest_gap_follows_the_sum_of_the_components_toward_the_walls() {
    // v_des 30 degrees off the right wall's normal: v_1 + v_2 = |v| (cos 30 + sin 30).
    let speed: f64 = 0.1;
    let v = DVec2::from_angle(30f64.to_radians()) * speed;
    let text = fs::read_to_string(common::scenario_path("arena/corner_rest.toml"))
        .unwrap()
        .replace(
            "v_des = [0.07071067811865475, 0.07071067811865475]",
            &format!("v_des = [{}, {}]", v.x, v.y),
        );
    let scenario = common::parse(&text);
    let report = CheckReport::for_scenario(&scenario, None);
    let corner = report.arena.as_ref().unwrap().corners[2].clone();
    let field = scenario.potential_field();
    let expected = field.equilibrium_gap(1.0, 0.05, v.x + v.y);
    assert!((corner.rest_gap.unwrap() - expected).abs() < 1e-15);
    let (sim, _) = common::run(&scenario);
    let rest = final_position(&sim);
    let predicted = DVec2::from(corner.rest_position.unwrap());
    assert!(rest.distance(predicted) < 1e-3, "{rest} vs {predicted}");
}

#[test]
fn robot_sliding_along_a_wall_is_one_collision() {
    // A robot that barely reacts to obstacles (k_R tiny) driven down-right into the
    // bottom wall: it hits it once, then slides along it for 60 s.
    let text = r#"
name = "wall-slide"
[simulation]
dt = 0.01
duration = 60.0
[controller]
k = 1.0
k_r = 1e-9
p = 0.4
v_des = [0.3, -0.1]
[arena]
kind = "box"
min = [0.0, 0.0]
max = [30.0, 3.0]
[[robots]]
position = [1.0, 1.0]
velocity = [0.3, -0.1]
"#;
    let scenario = common::parse(text);
    let (sim, summary) = common::run(&scenario);
    let end = final_position(&sim);
    assert!(end.x > 15.0, "it slid along the wall to {end}");
    assert!((end.y - 0.1).abs() < 1e-6, "it stays on the wall: {end}");
    assert_eq!(
        summary.collisions.robot_obstacle, 1,
        "{:?}",
        summary.collisions
    );
    assert_eq!(summary.analytic_collisions.robot_obstacle, 1);
}

#[test]
fn obstacle_fields_place_boxes_and_polygons_with_their_gap() {
    let text = r#"
name = "flat-field"
[simulation]
dt = 0.01
duration = 0.1
seed = 5
[controller]
k = 1.0
k_r = 0.05
p = 0.1
v_des = [0.1, 0.0]
[arena]
kind = "box"
min = [-1.0, -1.0]
max = [21.0, 21.0]
[[obstacle_field]]
min = [0.0, 0.0]
max = [20.0, 20.0]
count = 60
min_gap = 0.3
shapes = ["box", "polygon"]
size = [0.3, 0.7]
sides = [3, 7]
"#;
    let scenario = common::parse(text);
    let kinds: Vec<&str> = scenario.obstacles.iter().map(|o| o.shape.kind()).collect();
    assert_eq!(kinds.len(), 64);
    assert!(kinds[..60].contains(&"box") && kinds[..60].contains(&"polygon"));
    assert!(kinds[60..].iter().all(|k| *k == "box"), "four walls last");
    assert_eq!(scenario.max_collider_deviation, 0.0);
    let index = ObstacleIndex::new(scenario.obstacles[..60].to_vec());
    let closest = closest_pair(&index, 0.3).expect("pairs");
    assert!(closest.gap >= 0.3 - 1e-9, "{closest:?}");
    // And from the walls.
    let walls = &scenario.obstacles[60..];
    for o in &scenario.obstacles[..60] {
        for w in walls {
            let g = swarmsim::theory::obstacle_gap(0, o, 1, w).gap;
            assert!(g >= 0.3 - 1e-9, "{g}");
        }
    }
}

#[test]
fn plot_and_replay_draw_the_walls() {
    let dir = TempDir::new().unwrap();
    let run = dir.path().join("run");
    let run_s = run.to_str().unwrap();
    let (ok, _, err) = common::swarmsim(&[
        "run",
        "scenarios/arena/corner_rest.toml",
        "--out",
        run_s,
        "--quiet",
        "--duration",
        "5",
    ]);
    assert!(ok, "{err}");
    let summary: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(run.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["arena"]["walls"], serde_json::json!([0, 1, 2, 3]));
    assert_eq!(summary["arena"]["max"], serde_json::json!([3.0, 3.0]));
    let figures = dir.path().join("figures");
    let (ok, _, err) = common::swarmsim(&["plot", run_s, "--out", figures.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(fs::read_dir(&figures).unwrap().count() > 0);
    let page = dir.path().join("replay.html");
    let (ok, _, err) = common::swarmsim(&["replay", run_s, "--out", page.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(fs::metadata(&page).unwrap().len() > 1000);
}

/// Runs `text` through the binary and returns stderr, asserting failure and that no
/// output directory was left.
fn rejected(text: &str) -> String {
    let dir = TempDir::new().unwrap();
    let file = dir.path().join("scenario.toml");
    fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let (ok, _, err) = common::swarmsim(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(!ok, "accepted:\n{text}");
    assert!(!out.exists());
    assert!(err.contains("scenario.toml:"), "{err}");
    err
}

const HEAD: &str = r#"name = "bad-arena"
[simulation]
dt = 0.01
duration = 0.05
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]
"#;

const ARENA: &str = "[arena]\nkind = \"box\"\nmin = [0.0, 0.0]\nmax = [4.0, 4.0]\n";

/// Asserts `err` names `key` at `line:column` and says `why`.
fn names(err: &str, line_column: &str, key: &str, why: &str) {
    assert!(
        err.contains(&format!("scenario.toml:{line_column}: `{key}`")),
        "{err}"
    );
    assert!(err.contains(why), "{err}");
}

#[test]
fn non_convex_polygon_names_the_vertex() {
    let text = format!(
        "{HEAD}[[robots]]\nposition = [-3.0, 0.0]\n[[obstacles]]\nshape = \"polygon\"\nvertices = [[0.0, 0.0], [2.0, 0.0], [1.0, 0.5], [2.0, 2.0], [0.0, 2.0]]\n"
    );
    let err = rejected(&text);
    names(
        &err,
        "14:37",
        "obstacles[0].vertices[2]",
        "vertex 2 is a reflex corner",
    );
}

#[test]
fn self_intersecting_polygon_is_rejected() {
    let text = format!(
        "{HEAD}[[robots]]\nposition = [-3.0, 0.0]\n[[obstacles]]\nshape = \"polygon\"\nvertices = [[1.0, 0.0], [-0.809, 0.588], [0.309, -0.951], [0.309, 0.951], [-0.809, -0.588]]\n"
    );
    let err = rejected(&text);
    assert!(err.contains("`obstacles[0].vertices["), "{err}");
    assert!(err.contains("crosses itself"), "{err}");
}

#[test]
fn polygon_with_fewer_than_three_vertices_is_rejected() {
    let text = format!(
        "{HEAD}[[robots]]\nposition = [-3.0, 0.0]\n[[obstacles]]\nshape = \"polygon\"\nvertices = [[0.0, 0.0], [2.0, 0.0]]\n"
    );
    let err = rejected(&text);
    names(
        &err,
        "14:12",
        "obstacles[0].vertices",
        "at least 3 vertices, got 2",
    );
}

#[test]
fn zero_length_segment_is_rejected() {
    let text = format!(
        "{HEAD}[[robots]]\nposition = [-3.0, 0.0]\n[[obstacles]]\nshape = \"segment\"\nfrom = [1.0, 2.0]\nto = [1.0, 2.0]\nthickness = 0.2\n"
    );
    let err = rejected(&text);
    names(&err, "15:6", "obstacles[0].to", "length greater than zero");
}

#[test]
fn robot_outside_the_arena_is_rejected() {
    let text = format!("{HEAD}{ARENA}[[robots]]\nposition = [5.0, 2.0]\n");
    let err = rejected(&text);
    names(
        &err,
        "15:12",
        "robots[0].position",
        "starts outside the arena",
    );
}

#[test]
fn robot_touching_a_wall_is_rejected() {
    let text = format!("{HEAD}{ARENA}[[robots]]\nposition = [0.1, 2.0]\n");
    let err = rejected(&text);
    names(
        &err,
        "15:12",
        "robots[0].position",
        "touching an arena wall",
    );
}

#[test]
fn spawned_robots_outside_the_arena_are_rejected() {
    let text = format!(
        "{HEAD}{ARENA}[[spawn]]\nkind = \"grid\"\ncount = 4\nmin = [3.0, 1.0]\nmax = [6.0, 3.0]\nmin_spacing = 0.5\n"
    );
    let err = rejected(&text);
    assert!(
        err.contains("`spawn[0]`") && err.contains("outside the arena"),
        "{err}"
    );
}

#[test]
fn arena_smaller_than_a_robot_is_rejected() {
    let text = format!(
        "{HEAD}[arena]\nkind = \"box\"\nmin = [0.0, 0.0]\nmax = [0.15, 4.0]\n[[robots]]\nposition = [0.07, 2.0]\n"
    );
    let err = rejected(&text);
    names(
        &err,
        "13:7",
        "arena.max",
        "a robot of diameter 0.2 m needs more than",
    );
}

#[test]
fn fields_cannot_generate_segments() {
    let text = format!(
        "{HEAD}[[obstacle_field]]\nmin = [0.0, 0.0]\nmax = [5.0, 5.0]\ncount = 3\nmin_gap = 0.3\nshapes = [\"segment\"]\nsize = [0.3, 0.5]\n"
    );
    let err = rejected(&text);
    assert!(err.contains("`obstacle_field[0].shapes`"), "{err}");
}

#[test]
fn check_reports_walls_corners_and_flat_shapes_without_nan() {
    let (_, out, err) =
        common::swarmsim(&["check", "scenarios/arena/corridor_pillars.toml", "--json"]);
    let report: serde_json::Value =
        serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {err}"));
    // Every pair involving a pillar has a finite gap and bound; two walls are not a pair.
    let pairs = report["obstacle_pairs"].as_array().unwrap();
    assert!(!pairs.is_empty());
    for pair in pairs {
        assert!(pair["gap"].as_f64().unwrap().is_finite(), "{pair}");
        assert!(pair["p_max"].as_f64().is_some_and(f64::is_finite), "{pair}");
        assert!(pair["a"].as_u64().unwrap() < 6, "{pair}");
    }
    assert!(report["min_obstacle_gap"].as_f64().unwrap() > 0.2);
    let arena = &report["arena"];
    assert_eq!(arena["corners"].as_array().unwrap().len(), 4);
    assert_eq!(arena["facing_walls"][0]["gap"], serde_json::json!(6.0));
    let failed: Vec<&str> = report["preconditions_failed"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|v| v.as_str())
        .collect();
    assert!(failed.contains(&"convex_free_space") && failed.contains(&"strictly_convex"));
    let kinds: Vec<&str> = report["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|w| w["kind"].as_str())
        .collect();
    for kind in [
        "concave-corner",
        "not-strictly-convex",
        "degenerate-curvature",
    ] {
        assert!(kinds.contains(&kind), "{kind} in {kinds:?}");
    }
    assert!(!out.contains("NaN") && !out.contains("null,\n      \"p_ok\": true"));
}
