//! `swarmsim test --bless`: rewrites `[expect]` conditions to the measured values,
//! editing the TOML in place so that comments, order and formatting survive.
//!
//! The rule, per form:
//! - an exact value becomes the measured value;
//! - a tolerance `{ value, abs | rel }` is re-centred: `value` becomes the measured value,
//!   the tolerance stays;
//! - a bound `{ min, max }` is a promise, not a measurement: a side the measured value
//!   meets is kept as written; a side it violates moves to the measured value, so the
//!   bound widens just enough to hold.
//!
//! Numbers are written in Rust's shortest round-trip form, so a blessed value reads back
//! as exactly the measured `f64`. A condition on a value the run did not measure (`null`)
//! is left alone and reported.

use std::collections::BTreeMap;

use serde_json::Value as Json;
use toml_edit::{DocumentMut, Item, TableLike, Value};

use crate::model::expectation_leaves;
use crate::scenario::is_condition_table;

/// A scenario's text after `--bless`, and what changed.
#[derive(Clone, Debug, PartialEq)]
pub struct BlessedFile {
    /// The new file text.
    pub text: String,
    /// One line per rewritten number: `key: old -> new`.
    pub changes: Vec<String>,
    /// Keys left as written because the run measured nothing for them.
    pub not_blessed: Vec<String>,
}

/// Why a file could not be blessed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BlessError {
    /// The text is not TOML.
    #[error("cannot parse the file for editing: {0}")]
    Parse(String),
    /// There is no `[expect]` table to rewrite.
    #[error("has no [expect] table")]
    NoTable,
}

/// Rewrites the `[expect]` table of `source` to the values of `summary` (a run's
/// `summary.json` contents).
pub fn bless_source(source: &str, summary: &Json) -> Result<BlessedFile, BlessError> {
    let mut document: DocumentMut = source
        .parse()
        .map_err(|e: toml_edit::TomlError| BlessError::Parse(e.message().to_string()))?;
    let measured: BTreeMap<String, Json> = expectation_leaves(summary).into_iter().collect();
    let table = document
        .get_mut("expect")
        .and_then(Item::as_table_like_mut)
        .ok_or(BlessError::NoTable)?;
    let mut blessing = Blessing {
        measured: &measured,
        changes: Vec::new(),
        not_blessed: Vec::new(),
    };
    blessing.walk(table, "");
    Ok(BlessedFile {
        text: document.to_string(),
        changes: blessing.changes,
        not_blessed: blessing.not_blessed,
    })
}

struct Blessing<'a> {
    measured: &'a BTreeMap<String, Json>,
    changes: Vec<String>,
    not_blessed: Vec<String>,
}

impl Blessing<'_> {
    fn walk(&mut self, table: &mut dyn TableLike, prefix: &str) {
        let names: Vec<String> = table.iter().map(|(name, _)| name.to_string()).collect();
        for name in names {
            let key = if prefix.is_empty() {
                name.clone()
            } else {
                format!("{prefix}.{name}")
            };
            let Some(item) = table.get_mut(&name) else {
                continue;
            };
            match item {
                Item::Value(Value::InlineTable(t)) if is_condition_table(t) => {
                    self.condition(t, &key);
                }
                Item::Table(t) if is_condition_table(t) => self.condition(t, &key),
                Item::Value(Value::InlineTable(t)) => self.walk(t, &key),
                Item::Table(t) => self.walk(t, &key),
                Item::Value(value) => {
                    if let Some(measured) = self.measured_scalar(&key) {
                        self.set(value, &measured, &key);
                    }
                }
                Item::ArrayOfTables(_) | Item::None => {}
            }
        }
    }

    /// The measured value of `key` when it is a number or a boolean.
    fn measured_scalar(&mut self, key: &str) -> Option<Json> {
        match self.measured.get(key) {
            Some(v) if v.is_number() || v.is_boolean() => Some(v.clone()),
            _ => {
                self.not_blessed.push(key.to_string());
                None
            }
        }
    }

    fn condition(&mut self, table: &mut dyn TableLike, key: &str) {
        let Some(measured) = self.measured_scalar(key) else {
            return;
        };
        let Some(m) = measured.as_f64() else {
            self.not_blessed.push(key.to_string());
            return;
        };
        if table.contains_key("value") {
            self.set_entry(table, "value", &measured, key);
            return;
        }
        let bound = |table: &dyn TableLike, side: &str| {
            table.get(side).and_then(|item| {
                item.as_float()
                    .or_else(|| item.as_integer().map(|i| i as f64))
            })
        };
        if bound(table, "min").is_some_and(|lo| m < lo) {
            self.set_entry(table, "min", &measured, &format!("{key}.min"));
        }
        if bound(table, "max").is_some_and(|hi| m > hi) {
            self.set_entry(table, "max", &measured, &format!("{key}.max"));
        }
    }

    fn set_entry(&mut self, table: &mut dyn TableLike, name: &str, measured: &Json, key: &str) {
        if let Some(Item::Value(value)) = table.get_mut(name) {
            self.set(value, measured, key);
        }
    }

    /// Replaces `value` by `measured`, keeping the whitespace and comments around it;
    /// an equal value (`0` for a measured `0.0`) is left as written.
    fn set(&mut self, value: &mut Value, measured: &Json, key: &str) {
        let old = value.clone().decorated("", "").to_string();
        let unchanged = match (&*value, measured) {
            (Value::Boolean(b), Json::Bool(m)) => b.value() == m,
            (Value::Integer(i), Json::Number(m)) => m.as_f64() == Some(*i.value() as f64),
            (Value::Float(f), Json::Number(m)) => m.as_f64() == Some(*f.value()),
            _ => false,
        };
        if unchanged {
            return;
        }
        let text = match measured {
            Json::Number(n) if n.is_f64() => format!("{:?}", n.as_f64().unwrap_or_default()),
            other => other.to_string(),
        };
        let Ok(mut new) = text.parse::<Value>() else {
            self.not_blessed.push(key.to_string());
            return;
        };
        *new.decor_mut() = value.decor().clone();
        *value = new;
        self.changes.push(format!("{key}: {old} -> {text}"));
    }
}

#[cfg(test)]
mod tests {
    use serde_json::json;

    use super::*;

    const SOURCE: &str = r#"name = "x"

# The promises.
[expect]
"collisions.robot_obstacle" = 3   # none, ever
trapped.count = { max = 2 }
min_gap = { min = 0.04, max = 1.0 } # clearance
final_velocity_error_max = { value = 0.5, abs = 1e-3 }
converged = { value = 10, rel = 0.1 }
flag = false

[expect.flocking]
order = { min = 0.999 }
"#;

    #[test]
    fn rewrites_exact_values_and_tolerance_centres_and_widens_only_violated_bounds() {
        let summary = json!({
            "collisions": { "robot_obstacle": 0 },
            "trapped": { "count": 1 },
            "min_gap": 0.0391,
            "final_velocity_error_max": 6.9e-16,
            "converged": 11,
            "flag": true,
            "flocking": { "order": 0.98 },
        });
        let blessed = bless_source(SOURCE, &summary).expect("blessed");
        let expected = r#"name = "x"

# The promises.
[expect]
"collisions.robot_obstacle" = 0   # none, ever
trapped.count = { max = 2 }
min_gap = { min = 0.0391, max = 1.0 } # clearance
final_velocity_error_max = { value = 6.9e-16, abs = 1e-3 }
converged = { value = 11, rel = 0.1 }
flag = true

[expect.flocking]
order = { min = 0.98 }
"#;
        assert_eq!(blessed.text, expected);
        assert_eq!(blessed.changes.len(), 6, "{:?}", blessed.changes);
        assert!(blessed.not_blessed.is_empty());
    }

    #[test]
    fn leaves_unmeasured_values_alone_and_says_so() {
        let summary = json!({ "collisions": { "robot_obstacle": 3 }, "min_gap": null });
        let source = "[expect]\n\"collisions.robot_obstacle\" = 3\nmin_gap = { min = 0.04 }\n";
        let blessed = bless_source(source, &summary).expect("blessed");
        assert_eq!(blessed.text, source);
        assert!(blessed.changes.is_empty());
        assert_eq!(blessed.not_blessed, ["min_gap"]);
    }
}
