//! Flocking in free space (scenarios/flocking/open_arena.toml), through the real
//! simulator: at least 100 robots with random initial velocities must end aligned on one
//! heading, in one connected group, without a single collision, with neighbours at the
//! desired spacing, and with less velocity disagreement than they started with.

use crate::common;

use swarmsim_flocking::{FlockMetricsHistory, FlockingConfig};

#[test]
fn open_arena_flock_aligns_stays_connected_and_keeps_its_spacing() {
    let scenario = common::load("flocking/open_arena.toml");
    assert!(
        scenario.robots.len() >= 100,
        "{} robots",
        scenario.robots.len()
    );
    assert!(scenario.obstacles.is_empty());
    let spacing = FlockingConfig::from_toml(scenario.plugins["flocking"].clone())
        .expect("valid plugin table")
        .spacing;
    let (sim, summary) = common::run(&scenario);
    let history = sim.world().resource::<FlockMetricsHistory>();
    let (first, last) = (history.rows.first().unwrap().1, *history.last().unwrap());

    // Random initial velocities: the flock starts with no common heading.
    assert!(first.order < 0.5, "initial order {}", first.order);
    assert!(last.order >= 0.99, "final order {}", last.order);
    assert_eq!(last.components, 1, "final components");
    assert_eq!(last.connectivity, 1.0);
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
    assert_eq!(summary.analytic_collisions.robot_obstacle, 0);
    let closest = history.min_inter_robot_gap.unwrap();
    assert!(
        closest > 0.0,
        "closest rim-to-rim gap over the run {closest}"
    );
    let mean = last.mean_neighbor_distance.unwrap();
    assert!(
        (mean - spacing).abs() <= 0.1 * spacing,
        "mean neighbour distance {mean} not within 10% of d = {spacing}"
    );
    assert!(
        last.velocity_mismatch < first.velocity_mismatch,
        "velocity mismatch {} at the end, {} at the start",
        last.velocity_mismatch,
        first.velocity_mismatch
    );
    // summary.json carries the same final values.
    let section = &summary.extras["flocking"];
    assert_eq!(section["order"].as_f64(), Some(last.order));
    assert_eq!(section["components"].as_u64(), Some(1));
    assert_eq!(section["mean_neighbor_distance"].as_f64(), Some(mean));
}
