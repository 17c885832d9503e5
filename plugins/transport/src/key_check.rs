//! Key and type checks of a plugin table, run before serde so that every error names its key.

use swarmsim_api::PluginConfigError;

/// The type a key's value must have.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expected {
    /// An integer or a float.
    Number,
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
            Expected::String => value.is_str(),
            Expected::Pair => value
                .as_array()
                .is_some_and(|a| a.len() == 2 && a.iter().all(number)),
            Expected::NumberArray => value.as_array().is_some_and(|a| a.iter().all(number)),
            Expected::Table => value.is_table(),
        }
    }
}

/// Rejects unknown keys and wrongly typed values; `prefix` is prepended to key names in
/// errors (e.g. `"payload."`). serde's own messages name neither key nor value here.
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
            return Err(PluginConfigError::new(
                format!("{prefix}{key}"),
                format!("unknown key; expected one of {}", names.join(", ")),
            ));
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
