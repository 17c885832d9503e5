//! One entry of the summary's `groups` array (a run of several robot groups), and the
//! `[expect]` keys that name an entry by its group: `groups.<name>.<key>`.

use serde::Serialize;
use serde_json::Value;
use swarmsim_api::flatten_summary;

use super::summary_keys::is_testable;

/// The section's key in `summary.json`.
pub const GROUPS_SECTION: &str = "groups";

/// Collisions of one group, by kind.
#[derive(Serialize, Clone, Copy, Debug, Default, PartialEq)]
pub struct GroupCollisionCounts {
    /// Engine robot-obstacle collisions of the group's robots.
    pub robot_obstacle: u64,
    /// Engine robot-robot collisions involving the group's robots.
    pub robot_robot: u64,
}

/// One group's share of the run.
#[derive(Serialize, Clone, Debug, Default, PartialEq)]
pub struct GroupSummary {
    /// The group's name.
    pub name: String,
    /// How many robots it holds.
    pub robots: usize,
    /// Its robots' radius (m).
    pub radius: f64,
    /// Its robots' mass (kg).
    pub mass: f64,
    /// Its robots' sensing range (m).
    pub sensing_range: f64,
    /// Its kinematics' name.
    pub kinematics: &'static str,
    /// Engine collisions: a robot-robot collision counts in each group it involves.
    pub collisions: GroupCollisionCounts,
    /// Exact-gap robot-obstacle collisions.
    pub analytic_robot_obstacle: u64,
    /// Exact-gap robot-robot collisions, each pair once in each group it involves (once
    /// when both robots are of this group), as the engine's are counted: the run's
    /// `analytic_collisions.robot_robot` counts each pair once overall.
    pub analytic_robot_robot: u64,
    /// Smallest exact gap of its robots to an obstacle (m).
    pub min_gap: Option<f64>,
    /// Smallest rim-to-rim gap of its robots to another robot (m).
    pub min_robot_gap: Option<f64>,
    /// How many of its robots ended trapped.
    pub trapped: usize,
}

/// The testable keys of one entry (`collisions.robot_robot`, `min_gap`, `trapped`, ...),
/// read off the structure of an empty one.
pub fn group_entry_keys() -> Vec<String> {
    let template = serde_json::to_value(GroupSummary::default()).expect("the entry serializes");
    flatten_summary(&template)
        .into_iter()
        .filter(|(_, leaf)| is_testable(leaf))
        .map(|(key, _)| key)
        .collect()
}

/// The leaves of `summary`'s `groups` array keyed by group name,
/// `groups.<name>.<key>`: the array itself is one leaf to [`flatten_summary`], and
/// `[expect]` names a group, not a position in it.
pub fn group_leaves(summary: &Value) -> Vec<(String, Value)> {
    let Some(groups) = summary.get(GROUPS_SECTION).and_then(Value::as_array) else {
        return Vec::new();
    };
    groups
        .iter()
        .filter_map(|entry| Some((entry.get("name")?.as_str()?, entry)))
        .flat_map(|(name, entry)| {
            flatten_summary(entry)
                .into_iter()
                .map(move |(key, leaf)| (format!("{GROUPS_SECTION}.{name}.{key}"), leaf))
        })
        .collect()
}

/// Every leaf `[expect]` may name in `summary`: [`flatten_summary`]'s, and each group's
/// ([`group_leaves`]).
pub fn expectation_leaves(summary: &Value) -> Vec<(String, Value)> {
    let mut leaves = flatten_summary(summary);
    leaves.extend(group_leaves(summary));
    leaves
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_group_entry_is_named_by_its_group() {
        let summary = serde_json::json!({
            "robots": 3,
            "groups": [
                { "name": "small", "robots": 2, "min_gap": 0.1, "collisions": { "robot_robot": 1 } },
                { "name": "large", "robots": 1, "min_gap": null },
            ],
        });
        let leaves = expectation_leaves(&summary);
        let get = |key: &str| {
            leaves
                .iter()
                .find(|(k, _)| k == key)
                .map(|(_, v)| v.clone())
        };
        assert_eq!(get("robots"), Some(serde_json::json!(3)));
        assert_eq!(get("groups.small.min_gap"), Some(serde_json::json!(0.1)));
        assert_eq!(
            get("groups.small.collisions.robot_robot"),
            Some(serde_json::json!(1))
        );
        assert_eq!(get("groups.large.min_gap"), Some(Value::Null));
        assert_eq!(get("groups.large.collisions.robot_robot"), None);
        let keys = group_entry_keys();
        for key in [
            "min_robot_gap",
            "collisions.robot_robot",
            "trapped",
            "analytic_robot_robot",
        ] {
            assert!(keys.iter().any(|k| k == key), "{key} in {keys:?}");
        }
        assert!(!keys.iter().any(|k| k == "name" || k == "kinematics"));
    }
}
