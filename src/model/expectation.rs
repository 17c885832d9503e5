//! The conditions of one scenario's `[expect]` table, and their outcome on a run.

use serde::Serialize;
use serde_json::Value;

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

impl ExpectationOutcome {
    /// The measured value in words, for failure messages.
    pub fn measured_text(&self) -> String {
        match &self.measured {
            Value::Null => MeasuredValue::Null.to_string(),
            other => MeasuredValue::from_json(Some(other)).to_string(),
        }
    }
}
