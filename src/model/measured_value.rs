//! A summary value as a condition sees it.

use std::fmt;

use serde_json::Value;

/// One measured summary value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MeasuredValue {
    /// A number (NaN never reaches `summary.json`, but a condition still fails on it).
    Number(f64),
    /// A boolean.
    Bool(bool),
    /// `null`: an optional measurement that was never taken (no obstacle ever sensed, say).
    Null,
    /// The summary has no such key, or a value no condition applies to (text, a list).
    Missing,
}

impl MeasuredValue {
    /// The value of a summary leaf; `None` for a key the summary does not have.
    pub fn from_json(value: Option<&Value>) -> Self {
        match value {
            Some(Value::Number(n)) => n
                .as_f64()
                .map_or(MeasuredValue::Missing, MeasuredValue::Number),
            Some(Value::Bool(b)) => MeasuredValue::Bool(*b),
            Some(Value::Null) => MeasuredValue::Null,
            _ => MeasuredValue::Missing,
        }
    }
}

impl fmt::Display for MeasuredValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeasuredValue::Number(v) => f.write_str(&number_text(*v)),
            MeasuredValue::Bool(v) => write!(f, "{v}"),
            MeasuredValue::Null => write!(f, "null (not measured)"),
            MeasuredValue::Missing => write!(f, "missing from the summary"),
        }
    }
}

/// A number as messages show it: counts without a fractional part, other values in
/// Rust's shortest round-trip form.
pub fn number_text(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{v:.0}")
    } else {
        format!("{v:?}")
    }
}
