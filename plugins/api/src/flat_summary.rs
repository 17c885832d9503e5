//! `summary.json` as dotted keys: the names `[expect]` conditions and campaign columns use.

use serde_json::Value;

/// Flattens a summary (or one plugin section of it) into `(dotted key, leaf)` pairs, in
/// the order the object lists them.
///
/// Objects are walked, their keys joined with `.` (`collisions.robot_obstacle`,
/// `flocking.over_run.max_components`); everything else is a leaf, arrays included, so
/// a summary's key set does not depend on how many robots were trapped. A `null` leaf
/// (an optional measurement that was never taken) is kept.
pub fn flatten_summary(value: &Value) -> Vec<(String, Value)> {
    let mut leaves = Vec::new();
    flatten_into(value, &mut String::new(), &mut leaves);
    leaves
}

fn flatten_into(value: &Value, prefix: &mut String, leaves: &mut Vec<(String, Value)>) {
    match value {
        // An empty nested object is a leaf, so its key is not lost.
        Value::Object(map) if !map.is_empty() || prefix.is_empty() => {
            for (key, child) in map {
                let outer = prefix.len();
                if !prefix.is_empty() {
                    prefix.push('.');
                }
                prefix.push_str(key);
                flatten_into(child, prefix, leaves);
                prefix.truncate(outer);
            }
        }
        _ => leaves.push((prefix.clone(), value.clone())),
    }
}

#[cfg(test)]
mod tests {
    use serde_json::json;

    use super::flatten_summary;

    #[test]
    fn joins_nested_keys_with_dots_and_keeps_arrays_and_nulls_as_leaves() {
        let summary = json!({
            "robots": 3,
            "collisions": { "robot_obstacle": 0, "robot_robot": 1 },
            "min_gap": null,
            "trapped": { "count": 1, "robots": [{ "robot": 2 }] },
            "flocking": { "over_run": { "max_components": 4 } },
        });
        let keys: Vec<String> = flatten_summary(&summary)
            .into_iter()
            .map(|(k, _)| k)
            .collect();
        assert_eq!(
            keys,
            [
                "collisions.robot_obstacle",
                "collisions.robot_robot",
                "flocking.over_run.max_components",
                "min_gap",
                "robots",
                "trapped.count",
                "trapped.robots",
            ]
        );
        let leaves = flatten_summary(&summary);
        assert_eq!(leaves[1].1, json!(1));
        assert_eq!(leaves[6].1, json!([{ "robot": 2 }]));
    }
}
