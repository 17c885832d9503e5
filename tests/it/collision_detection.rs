//! Collisions are real contacts: engine manifolds at distance <= 0, cross-checked by
//! exact geometry. Near-misses inside the engine's prediction distance do not count.

use crate::common;

use swarmsim::physics::CollisionDetector;
use swarmsim_api::ContactThresholds;

/// A robot that ignores obstacles (k_R tiny) moving at `v` from `start`.
fn blind_robot(
    start: [f64; 2],
    v: [f64; 2],
    obstacle: &str,
    extra_robot: Option<([f64; 2], [f64; 2])>,
) -> String {
    let second = extra_robot.map_or(String::new(), |(p, v)| {
        format!(
            "[[robots]]\nposition = [{}, {}]\nvelocity = [{}, {}]\n",
            p[0], p[1], v[0], v[1]
        )
    });
    format!(
        r#"
name = "collision"
[simulation]
dt = 0.01
duration = 30.0
record_every = 10
[controller]
k = 1.0
k_r = 1e-9
p = 0.4
v_des = [{vx}, {vy}]
[[robots]]
position = [{x}, {y}]
velocity = [{vx}, {vy}]
{second}
{obstacle}
"#,
        x = start[0],
        y = start[1],
        vx = v[0],
        vy = v[1],
    )
}

const CIRCLE: &str = "[[obstacles]]\nshape = \"circle\"\ncenter = [0.0, 0.0]\nradius = 1.0\n";

#[test]
fn head_on_impact_is_one_engine_collision_and_one_analytic_collision() {
    let scenario = common::parse(&blind_robot([-3.0, 0.0], [0.3, 0.0], CIRCLE, None));
    let (_, summary) = common::run(&scenario);
    assert_eq!(
        summary.collisions.robot_obstacle, 1,
        "{:?}",
        summary.collisions
    );
    assert_eq!(summary.analytic_collisions.robot_obstacle, 1);
    // The engine stops the robot exactly on the surface (gap ~1e-16 m).
    assert!(summary.min_gap.unwrap() <= ContactThresholds::TOUCH);
}

#[test]
fn impact_on_a_curved_obstacle_polygon_is_counted_by_both_methods() {
    let ellipse = "[[obstacles]]\nshape = \"ellipse\"\ncenter = [0.0, 0.0]\nsemi_axes = [1.0, 0.5]\nrotation_deg = 30.0\n";
    let scenario = common::parse(&blind_robot([-3.0, 0.2], [0.3, 0.0], ellipse, None));
    let (_, summary) = common::run(&scenario);
    assert_eq!(summary.collisions.robot_obstacle, 1);
    assert_eq!(summary.analytic_collisions.robot_obstacle, 1);
}

#[test]
fn near_miss_inside_the_prediction_distance_is_not_a_collision() {
    // Passes the circle tangentially with a 1 cm gap: inside rapier's 2 cm prediction
    // distance, so the engine reports the pair, but no manifold point reaches zero.
    let scenario = common::parse(&blind_robot([-3.0, 1.11], [0.3, 0.0], CIRCLE, None));
    let (sim, summary) = common::run(&scenario);
    let detector = sim.world().resource::<CollisionDetector>();
    assert!(
        detector.proximity_events() >= 1,
        "the engine must have seen the near pair"
    );
    assert_eq!(summary.collisions.robot_obstacle, 0);
    assert_eq!(summary.analytic_collisions.robot_obstacle, 0);
    let gap = summary.min_gap.unwrap();
    assert!((gap - 0.01).abs() < 1e-3, "closest approach {gap}");
}

#[test]
fn robots_that_do_not_avoid_each_other_collide_once() {
    // v_des = 0: the first robot coasts 0.5 m (time constant 1/k) into the second,
    // 0.1 m away rim to rim, which is at rest.
    let text = r#"
name = "robot-robot"
[simulation]
dt = 0.01
duration = 10.0
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[[robots]]
position = [0.0, 0.0]
velocity = [0.5, 0.0]
[[robots]]
position = [0.3, 0.0]
"#;
    let (_, summary) = common::run(&common::parse(text));
    assert_eq!(
        summary.collisions.robot_robot, 1,
        "{:?}",
        summary.collisions
    );
    assert_eq!(summary.analytic_collisions.robot_robot, 1);
    assert_eq!(summary.collisions.robot_obstacle, 0);
}

#[test]
fn a_crowd_in_contact_reach_counts_engine_and_analytic_collisions_alike() {
    // 400 robots start 1 mm apart and jostle at random: most pairs the engine reports are
    // near-misses, and the collisions are pushes between neighbours. Every analytic
    // collision (exact gap <= 1 nm) is an engine collision too; the engine counts in
    // addition the speculative stops, which leave the exact gap a hair positive.
    let text = std::fs::read_to_string(common::scenario_path("swarm/crowd_400.toml")).unwrap();
    assert!(
        text.contains("duration = 20.0"),
        "the crowd's duration moved"
    );
    let text = text.replace("duration = 20.0", "duration = 6.0");
    let (sim, summary) = common::run(&common::parse(&text));
    let detector = sim.world().resource::<CollisionDetector>();
    let (engine, analytic) = (
        summary.collisions.robot_robot,
        summary.analytic_collisions.robot_robot,
    );
    assert!(analytic > 0, "{:?}", summary.analytic_collisions);
    assert!(analytic <= engine, "analytic {analytic}, engine {engine}");
    assert!(
        detector.proximity_events() > engine,
        "near-misses outnumber collisions: {} events, {engine} collisions",
        detector.proximity_events()
    );
}
