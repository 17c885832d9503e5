//! The keys `[expect]` accepts, known before a run (from the summary's structure and
//! what each plugin declares), are exactly the testable keys a real run's summary has.

use std::collections::BTreeSet;

use swarmsim::default_plugins;
use swarmsim::expect::{SummaryKeys, is_testable};
use swarmsim::model::expectation_leaves;
use swarmsim::scenario::{GOALS_TABLE, Scenario, ScenarioOverrides, load_scenario};

use crate::common;

fn keys_match(relative: &str) {
    let scenario = load_scenario(
        &common::scenario_path(relative),
        ScenarioOverrides {
            duration: Some(0.5),
            seed: None,
        },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let (measured, declared) = measured_and_declared(&scenario, &[]);
    assert_eq!(declared.available, measured, "{relative}");
    for key in &declared.available {
        assert!(!declared.of_disabled_plugins.contains_key(key), "{key}");
    }
}

/// The testable keys of a run of `scenario`'s summary, and the keys declared for it
/// before the run with its robot groups `groups`.
pub(crate) fn measured_and_declared(
    scenario: &Scenario,
    groups: &[&str],
) -> (BTreeSet<String>, SummaryKeys) {
    let (_, summary) = common::run(scenario);
    let json = serde_json::to_value(&summary).expect("summary");
    let measured: BTreeSet<String> = expectation_leaves(&json)
        .into_iter()
        .filter(|(_, leaf)| is_testable(leaf))
        .map(|(k, _)| k)
        .collect();
    let goals = scenario.navigation.params.map(|_| GOALS_TABLE);
    let declared = SummaryKeys::for_plugins(
        scenario.plugins.keys().map(String::as_str).chain(goals),
        &default_plugins(),
    )
    .with_groups(groups.iter().copied(), groups.iter().copied());
    (measured, declared)
}

#[test]
fn declared_keys_are_the_keys_of_a_real_summary() {
    keys_match("paper/fig08_single_ellipse.toml");
    keys_match("flocking/open_arena.toml");
    keys_match("transport/open_p_vs_pi.toml");
    keys_match("benchmarks/field_traverse.toml");
}

#[test]
fn plugin_keys_are_known_but_unavailable_without_the_plugin() {
    let keys = SummaryKeys::for_plugins([], &default_plugins());
    assert_eq!(
        keys.of_disabled_plugins.get("flocking.components"),
        Some(&"[plugins.flocking]".to_string())
    );
    assert_eq!(
        keys.of_disabled_plugins.get("transport.settling_time"),
        Some(&"[plugins.transport]".to_string())
    );
    assert_eq!(
        keys.of_disabled_plugins.get("collisions.payload_obstacle"),
        Some(&"[plugins.transport]".to_string())
    );
    assert_eq!(
        keys.of_disabled_plugins.get("navigation.arrived"),
        Some(&"[goals]".to_string())
    );
    assert!(keys.available.contains("collisions.robot_obstacle"));
    assert!(!keys.available.contains("scenario"), "text is not testable");
    assert!(
        !keys.available.contains("trapped.robots"),
        "lists are not testable"
    );
}
