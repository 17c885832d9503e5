//! Checks a scenario's `[expect]` conditions against a run's summary.

use std::collections::BTreeMap;

use crate::model::{
    Expectation, ExpectationOutcome, MeasuredValue, RunSummary, expectation_leaves,
};
use serde_json::Value;

/// Checks every expectation against `summary` (the run's summary as JSON).
pub fn evaluate(expectations: &[Expectation], summary: &Value) -> Vec<ExpectationOutcome> {
    let leaves: BTreeMap<String, Value> = expectation_leaves(summary).into_iter().collect();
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

/// Checks every expectation against a run's summary.
pub fn evaluate_summary(
    expectations: &[Expectation],
    summary: &RunSummary,
) -> Vec<ExpectationOutcome> {
    if expectations.is_empty() {
        return Vec::new();
    }
    let json = serde_json::to_value(summary).expect("the summary serializes");
    evaluate(expectations, &json)
}
