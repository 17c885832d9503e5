//! The flock of scenarios/flocking/split_rejoin.toml must start as one group, split
//! around a large obstacle (more than one connected component at some recorded step)
//! and rejoin (one component at the end), without collisions.
//!
//! The full run is the one `swarmsim test scenarios/` makes (`expect_shipped_scenarios`):
//! its `[expect]` table checks the split, the rejoin and the collisions on that run's
//! summary. This test checks that the table still asks for exactly that, and the start,
//! which no summary key holds, on the first step alone: a second 260 s run would check
//! nothing more.

use crate::common;

use swarmsim::model::{Condition, MeasuredValue};
use swarmsim::scenario::{ScenarioOverrides, load_scenario};
use swarmsim_flocking::FlockMetricsHistory;

/// Whether `condition` accepts the count `n`.
fn accepts(condition: &Condition, n: u32) -> bool {
    condition.holds(MeasuredValue::Number(f64::from(n)))
}

#[test]
fn the_expect_table_pins_the_split_the_rejoin_and_no_collisions() {
    let scenario = common::load("flocking/split_rejoin.toml");
    let condition = |key: &str| {
        scenario
            .expectations
            .iter()
            .find(|e| e.key == key)
            .map(|e| e.condition)
            .unwrap_or_else(|| panic!("split_rejoin.toml's [expect] no longer checks {key}"))
    };
    // Every condition accepts an interval of values, so its two ends around a count
    // decide which counts it accepts.
    let split = condition("flocking.over_run.max_components");
    assert!(
        !accepts(&split, 0) && !accepts(&split, 1),
        "{split}: the flock must split"
    );
    let end = condition("flocking.components");
    assert!(
        accepts(&end, 1) && !accepts(&end, 0) && !accepts(&end, 2),
        "{end}: the flock must end as one group"
    );
    for key in [
        "collisions.robot_robot",
        "collisions.robot_obstacle",
        "analytic_collisions.robot_robot",
        "analytic_collisions.robot_obstacle",
    ] {
        let none = condition(key);
        assert!(
            accepts(&none, 0) && !accepts(&none, 1),
            "{key} {none}: no collision"
        );
    }
}

#[test]
fn the_flock_starts_as_one_group() {
    let path = common::scenario_path("flocking/split_rejoin.toml");
    let dt = common::load("flocking/split_rejoin.toml").dt;
    let one_step = ScenarioOverrides {
        duration: Some(dt),
        ..ScenarioOverrides::default()
    };
    let scenario = load_scenario(&path, one_step).unwrap_or_else(|e| panic!("{e}"));
    let (sim, _) = common::run(&scenario);
    let history = sim.world().resource::<FlockMetricsHistory>();
    let (t, first) = history.rows.first().expect("the start is recorded");
    assert_eq!(*t, 0.0, "the first row is the start");
    assert_eq!(first.components, 1, "the flock starts as one group");
}
