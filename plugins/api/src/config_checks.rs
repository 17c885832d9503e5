//! Value checks shared by plugin configurations, with errors naming the key and value.

use crate::PluginConfigError;
use crate::physical_bounds::{length_rule, mass_rule};
use crate::readable_number;

/// `value` if it is finite and greater than zero, else an error about `key`.
pub fn positive(key: &str, value: f64) -> Result<f64, PluginConfigError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(PluginConfigError::new(
            key,
            format!("{value} is not allowed: must be a finite number greater than zero"),
        ))
    }
}

/// `value` if it is a length ([`length_rule`]: 1e-6 m to 1e6 m), else an error about
/// `key` saying why.
pub fn length(key: &str, value: f64) -> Result<f64, PluginConfigError> {
    bounded(key, value, length_rule(value))
}

/// `value` if it is a mass ([`mass_rule`]: 1e-9 kg to 1e9 kg), else an error about `key`
/// saying why.
pub fn mass(key: &str, value: f64) -> Result<f64, PluginConfigError> {
    bounded(key, value, mass_rule(value))
}

/// `value`, or the error `rule` (a physical bound's reason) gives about `key`.
fn bounded(key: &str, value: f64, rule: Option<String>) -> Result<f64, PluginConfigError> {
    match rule {
        None => Ok(value),
        Some(rule) => Err(PluginConfigError::new(
            key,
            format!("{} is not allowed: {rule}", readable_number(value)),
        )),
    }
}

/// `value` if it is finite and zero or more, else an error about `key`.
pub fn non_negative(key: &str, value: f64) -> Result<f64, PluginConfigError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(PluginConfigError::new(
            key,
            format!("{value} is not allowed: must be a finite number, zero or more"),
        ))
    }
}

/// The type a key's value must have.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expected {
    /// An integer or a float.
    Number,
    /// `true` or `false`.
    Bool,
    /// A string.
    String,
    /// Exactly two numbers `[x, y]`.
    Pair,
    /// An array of numbers.
    NumberArray,
    /// A table.
    Table,
}

impl Expected {
    fn describe(self) -> &'static str {
        match self {
            Expected::Number => "a number",
            Expected::Bool => "true or false",
            Expected::String => "a string",
            Expected::Pair => "an array of two numbers [x, y]",
            Expected::NumberArray => "an array of numbers",
            Expected::Table => "a table",
        }
    }

    fn accepts(self, value: &toml::Value) -> bool {
        let number = |v: &toml::Value| v.is_float() || v.is_integer();
        match self {
            Expected::Number => number(value),
            Expected::Bool => value.is_bool(),
            Expected::String => value.is_str(),
            Expected::Pair => value
                .as_array()
                .is_some_and(|a| a.len() == 2 && a.iter().all(number)),
            Expected::NumberArray => value.as_array().is_some_and(|a| a.iter().all(number)),
            Expected::Table => value.is_table(),
        }
    }
}

/// `value` as a table, or an error about `key` (empty for the plugin's own table).
pub fn table<'v>(key: &str, value: &'v toml::Value) -> Result<&'v toml::Table, PluginConfigError> {
    value
        .as_table()
        .ok_or_else(|| PluginConfigError::new(key, format!("must be a table, got {value}")))
}

/// Rejects unknown keys and wrongly typed values before serde sees the table, so that
/// every error names its key (serde's messages name neither key nor position here);
/// `prefix` is prepended to key names in errors (e.g. `"payload."`). The core reports
/// the key as `plugins.<name>.<prefix><key>` at its file:line:column.
pub fn check_keys(
    prefix: &str,
    table: &toml::Table,
    known: &[(&str, Expected)],
) -> Result<(), PluginConfigError> {
    for (key, value) in table {
        let Some(&(_, expected)) = known.iter().find(|(k, _)| k == key) else {
            let names: Vec<String> = known
                .iter()
                .map(|(k, _)| format!("`{prefix}{k}`"))
                .collect();
            let message = if names.is_empty() {
                "unknown key; this table takes no keys".to_string()
            } else {
                format!("unknown key; expected one of {}", names.join(", "))
            };
            return Err(PluginConfigError::new(format!("{prefix}{key}"), message));
        };
        if !expected.accepts(value) {
            return Err(PluginConfigError::new(
                format!("{prefix}{key}"),
                format!("must be {}, got {value}", expected.describe()),
            ));
        }
    }
    Ok(())
}

/// The number under `key` of a table [`check_keys`] accepted (an integer reads as a
/// float), or `default` when the key is absent.
pub fn number_or(table: &toml::Table, key: &str, default: f64) -> f64 {
    match table.get(key) {
        Some(toml::Value::Integer(i)) => *i as f64,
        Some(toml::Value::Float(f)) => *f,
        _ => default,
    }
}
