//! The flock of scenarios/flocking/split_rejoin.toml, through the real simulator, must
//! split around a large obstacle (more than one connected component at some recorded
//! step) and rejoin (one component at the end), without collisions.

use crate::common;

use swarmsim_flocking::FlockMetricsHistory;

#[test]
fn flock_splits_around_the_large_obstacle_and_rejoins() {
    let scenario = common::load("flocking/split_rejoin.toml");
    let (sim, summary) = common::run(&scenario);
    let history = sim.world().resource::<FlockMetricsHistory>();
    let components: Vec<(f64, usize)> = history
        .rows
        .iter()
        .map(|(t, m)| (*t, m.components))
        .collect();
    assert_eq!(components[0].1, 1, "the flock starts as one group");
    let split = components.iter().find(|(_, c)| *c > 1);
    assert!(split.is_some(), "the flock never split: {components:?}");
    let (t_split, _) = split.unwrap();
    let rejoined = components.iter().rev().take_while(|(_, c)| *c == 1).last();
    let last = components.last().unwrap();
    assert_eq!(
        last.1, 1,
        "the flock has not rejoined by t = {}: {components:?}",
        last.0
    );
    println!(
        "split_rejoin: split at t = {t_split} s (up to {} components), one group again from t = {} s",
        history.max_components().unwrap(),
        rejoined.unwrap().0
    );
    assert_eq!(
        summary.collisions.robot_robot + summary.collisions.robot_obstacle,
        0,
        "{:?}",
        summary.collisions
    );
    assert_eq!(
        summary.analytic_collisions.robot_robot + summary.analytic_collisions.robot_obstacle,
        0
    );
}
