//! The conditions of one scenario's `[expect]` table, and their outcome on a run.

use std::collections::BTreeMap;

use serde::Serialize;
use serde_json::Value;
use swarmsim_api::flatten_summary;

use super::condition::Condition;
use super::measured_value::MeasuredValue;

/// One `[expect]` entry.
#[derive(Clone, Debug, PartialEq)]
pub struct Expectation {
    /// The summary key, dotted (`collisions.robot_obstacle`).
    pub key: String,
    /// What it must be.
    pub condition: Condition,
    /// `(line, column)` of the entry in the scenario file.
    pub location: (usize, usize),
}

/// One condition checked against a run, as `summary.json` lists it under `expectations`.
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct ExpectationOutcome {
    /// The summary key.
    pub key: String,
    /// The condition in words: `= 0`, `>= 0.04`, `= 1.0 ± 0.001`.
    pub condition: String,
    /// The condition as written in the scenario (a value or a `{min, max, value, abs,
    /// rel}` object).
    pub expected: Value,
    /// The measured value; `null` when the summary has none.
    pub measured: Value,
    /// Whether the measured value meets the condition.
    pub pass: bool,
}

/// Checks every expectation against `summary` (the run's summary as JSON).
pub fn evaluate(expectations: &[Expectation], summary: &Value) -> Vec<ExpectationOutcome> {
    let leaves: BTreeMap<String, Value> = flatten_summary(summary).into_iter().collect();
    expectations
        .iter()
        .map(|e| {
            let leaf = leaves.get(&e.key);
            ExpectationOutcome {
                key: e.key.clone(),
                condition: e.condition.to_string(),
                expected: e.condition.expected_json(),
                measured: leaf.cloned().unwrap_or(Value::Null),
                pass: e.condition.holds(MeasuredValue::from_json(leaf)),
            }
        })
        .collect()
}

impl ExpectationOutcome {
    /// The measured value in words, for failure messages.
    pub fn measured_text(&self) -> String {
        match &self.measured {
            Value::Null => MeasuredValue::Null.to_string(),
            other => MeasuredValue::from_json(Some(other)).to_string(),
        }
    }
}

/// Checks every expectation against a run's summary.
pub fn evaluate_summary(
    expectations: &[Expectation],
    summary: &crate::record::RunSummary,
) -> Vec<ExpectationOutcome> {
    if expectations.is_empty() {
        return Vec::new();
    }
    let json = serde_json::to_value(summary).expect("the summary serializes");
    evaluate(expectations, &json)
}
