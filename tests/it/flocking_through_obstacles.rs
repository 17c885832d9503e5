//! A flock of at least 200 robots crosses a field of mixed strictly convex obstacles
//! (scenarios/flocking/through_obstacles.toml) through the real simulator: no collision of
//! either kind, every robot past the field and back at v_des by the end. The number of
//! connected components at the end and the other regression values are pinned in the
//! scenario's own `[expect]` table, checked by `expect_shipped_scenarios`.

use crate::common;

use std::collections::BTreeSet;

use swarmsim_api::{Kinematics, Robot};
use swarmsim_flocking::FlockMetricsHistory;

/// Largest `|v - v_des|` (m/s) a robot may keep after the field: 1% of `|v_des|`, the
/// core's own convergence tolerance.
const SPEED_TOLERANCE: f64 = 1e-3;

#[test]
fn flock_crosses_the_field_without_collisions_and_settles_at_v_des() {
    let scenario = common::load("flocking/through_obstacles.toml");
    assert!(
        scenario.robots.len() >= 200,
        "{} robots",
        scenario.robots.len()
    );
    let shapes: BTreeSet<&str> = scenario.obstacles.iter().map(|o| o.shape.kind()).collect();
    assert_eq!(shapes.len(), 3, "a mixed field: {shapes:?}");
    // The field ends where the farthest obstacle's bounding box does; a robot is past it
    // once it can no longer sense any obstacle.
    let field_end = scenario
        .obstacles
        .iter()
        .map(|o| o.center.x + o.aabb_half_extents().x)
        .fold(f64::NEG_INFINITY, f64::max);
    let past = field_end + scenario.robot_radius + scenario.sensing_range;

    let (mut sim, summary) = common::run(&scenario);
    assert_eq!(
        summary.collisions.robot_robot, 0,
        "engine robot-robot collisions"
    );
    assert_eq!(
        summary.collisions.robot_obstacle, 0,
        "engine robot-obstacle collisions"
    );
    assert_eq!(
        summary.analytic_collisions.robot_robot, 0,
        "exact robot-robot overlaps"
    );
    assert_eq!(
        summary.analytic_collisions.robot_obstacle, 0,
        "exact robot-obstacle touches"
    );

    let v_des = scenario.controller.v_des;
    let world = sim.world_mut();
    let mut robots = world.query::<(&Robot, &Kinematics)>();
    for (robot, k) in robots.iter(world) {
        assert!(
            k.position.x > past,
            "robot {} at {:?} has not cleared the field (x > {past:.2})",
            robot.id,
            k.position
        );
        let error = (k.velocity - v_des).length();
        assert!(
            error < SPEED_TOLERANCE,
            "robot {}: |v - v_des| = {error:.2e} m/s",
            robot.id
        );
    }
    assert_eq!(
        summary.converged, summary.robots,
        "the core's convergence count"
    );

    let history = sim.world().resource::<FlockMetricsHistory>();
    let last = history.last().expect("the final state is recorded");
    println!(
        "through_obstacles: {} components at the end (order {:.5}, cohesion radius {:.3} m)",
        last.components, last.order, last.cohesion_radius
    );
}
