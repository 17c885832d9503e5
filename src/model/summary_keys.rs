//! Which summary keys an `[expect]` table may name, known before anything runs.

use std::collections::{BTreeMap, BTreeSet};

use serde_json::Value;
use swarmsim_api::{Plugin, flatten_summary};

use super::run_summary::RunSummary;

/// The keys a scenario's summary will have, and those it would have with plugins it
/// does not enable.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SummaryKeys {
    /// Keys the summary will have: the core's and those of the enabled plugins.
    pub available: BTreeSet<String>,
    /// Keys of linked plugins the scenario does not enable, with the table that would
    /// enable them (`[plugins.flocking]`, `[goals]`).
    pub of_disabled_plugins: BTreeMap<String, String>,
}

/// Whether a summary leaf is something a condition can test: a number, a boolean, or an
/// optional number (`null` until measured).
pub fn is_testable(leaf: &Value) -> bool {
    leaf.is_number() || leaf.is_boolean() || leaf.is_null()
}

/// The core's testable keys, read off the structure of an empty [`RunSummary`].
pub fn core_summary_keys() -> Vec<String> {
    let template = serde_json::to_value(RunSummary::default()).expect("the summary serializes");
    flatten_summary(&template)
        .into_iter()
        .filter(|(_, leaf)| is_testable(leaf))
        .map(|(key, _)| key)
        .collect()
}

impl SummaryKeys {
    /// The keys for a scenario that enables the plugins named `enabled` (and has the
    /// top-level tables named there, for [`Plugin::summary_table`]), out of the linked
    /// `plugins` (those [`Plugin::always_built`] count as enabled).
    pub fn for_plugins<'a>(
        enabled: impl IntoIterator<Item = &'a str>,
        plugins: &[Box<dyn Plugin>],
    ) -> Self {
        let enabled: BTreeSet<&str> = enabled.into_iter().collect();
        let mut keys = SummaryKeys {
            available: core_summary_keys().into_iter().collect(),
            of_disabled_plugins: BTreeMap::new(),
        };
        for plugin in plugins {
            for key in plugin.summary_keys() {
                let table = plugin.summary_table();
                let built_with_keys = plugin.always_built() && table.is_none();
                if built_with_keys || enabled.contains(table.unwrap_or(plugin.name())) {
                    keys.available.insert(key);
                } else if !keys.available.contains(&key) {
                    let needs = table.map_or_else(
                        || format!("[plugins.{}]", plugin.name()),
                        |t| format!("[{t}]"),
                    );
                    keys.of_disabled_plugins.insert(key, needs);
                }
            }
        }
        // A key two plugins add is available when either is enabled.
        keys.of_disabled_plugins
            .retain(|key, _| !keys.available.contains(key));
        keys
    }

    /// These keys with those of a run of the robot groups named `groups` (the groups
    /// that hold robots): each group's entry of the `groups` array as
    /// `groups.<name>.<key>`, and, when the navigation metrics are available, the same
    /// metrics of the robots of each group in `navigation_groups` (those with a robot
    /// that has a goal, the only ones the summary breaks them down for) as
    /// `navigation.groups.<name>.<key>`.
    pub fn with_groups<'a>(
        mut self,
        groups: impl IntoIterator<Item = &'a str>,
        navigation_groups: impl IntoIterator<Item = &'a str>,
    ) -> Self {
        let entry = super::group_entry_keys();
        let navigation: Vec<String> = self
            .available
            .iter()
            .filter_map(|key| key.strip_prefix(NAVIGATION_PREFIX))
            .map(str::to_string)
            .collect();
        for name in groups {
            for key in &entry {
                self.available
                    .insert(format!("{}.{name}.{key}", super::GROUPS_SECTION));
            }
        }
        for name in navigation_groups {
            for key in &navigation {
                self.available
                    .insert(format!("{NAVIGATION_PREFIX}groups.{name}.{key}"));
            }
        }
        self
    }
}

/// The prefix of the navigation metrics' keys, whose section breaks them down by group.
const NAVIGATION_PREFIX: &str = "navigation.";
