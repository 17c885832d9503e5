//! Fixed dotted-key overrides as users write them: `swarmsim run --set KEY=VALUE` and a
//! campaign's `[set]` table. Both end in [`override_text`], the one implementation that
//! campaign axes and the Python bindings use, so paths and messages are the same.

use std::path::Path;

use super::key_override::override_text;
use super::loader::{ScenarioOverrides, parse_scenario};
use super::override_locations::relocate_error;
use super::scenario_error::ScenarioError;
use super::validated_scenario::Scenario;

/// Parses one `--set KEY=VALUE`. VALUE is a TOML value (`0.5`, `true`, `[1.0, 2.0]`,
/// `"text"`); a bare word that is not one (`--set name=trial`) is taken as a string, so
/// the scenario loader, not the shell quoting, decides whether a string belongs there.
pub fn parse_set_argument(text: &str) -> Result<(String, toml::Value), String> {
    let (key, value) = text
        .split_once('=')
        .ok_or_else(|| format!("--set {text}: expected KEY=VALUE, e.g. controller.p=0.05"))?;
    let (key, value) = (key.trim(), value.trim());
    if key.is_empty() {
        return Err(format!("--set {text}: the key before `=` is empty"));
    }
    if value.is_empty() {
        return Err(format!("--set {text}: the value after `=` is empty"));
    }
    Ok((key.to_string(), toml_value(value)))
}

/// `text` as a TOML value, or as a string when it is not one.
fn toml_value(text: &str) -> toml::Value {
    format!("v = {text}")
        .parse::<toml::Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(text.to_string()))
}

/// Flattens a `[set]` table into dotted keys: `simulation.duration = 80.0` (nested
/// tables in TOML) and `"obstacles.1.center" = [..]` (one quoted key) both become the
/// path `obstacles.1.center`. A value that is a table is walked; arrays are leaves.
pub fn flatten_set_table(table: &toml::Table) -> Vec<(String, toml::Value)> {
    let mut out = Vec::new();
    flatten_into(table, "", &mut out);
    out
}

fn flatten_into(table: &toml::Table, prefix: &str, out: &mut Vec<(String, toml::Value)>) {
    for (key, value) in table {
        let path = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        match value {
            toml::Value::Table(inner) if !inner.is_empty() => flatten_into(inner, &path, out),
            other => out.push((path, other.clone())),
        }
    }
}

/// `source` (the scenario at `path`) with every `(key, value)` set; a key path that
/// leads nowhere is reported against the scenario file, by the key as given.
pub fn apply_fixed_overrides(
    path: &Path,
    source: String,
    overrides: &[(String, toml::Value)],
) -> Result<String, ScenarioError> {
    if overrides.is_empty() {
        return Ok(source);
    }
    override_text(&source, overrides).map_err(|e| {
        ScenarioError::new(
            path,
            e.key,
            format!("unknown scenario key path: {}", e.message),
        )
    })
}

/// The scenario `source` (read from `path`) with `sets` applied, parsed and checked. An
/// error gives its position in the file as written, and an error about a value `sets`
/// gave says so.
pub fn parse_with_sets(
    path: &Path,
    source: String,
    sets: &[(String, toml::Value)],
    overrides: ScenarioOverrides,
) -> Result<Scenario, ScenarioError> {
    let edited = apply_fixed_overrides(path, source.clone(), sets)?;
    if sets.is_empty() {
        return parse_scenario(path, edited, overrides);
    }
    parse_scenario(path, edited.clone(), overrides)
        .map_err(|e| relocate_error(e, &source, &edited, sets))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_are_toml_and_bare_words_are_strings() {
        assert_eq!(
            parse_set_argument("controller.p=0.5"),
            Ok(("controller.p".into(), toml::Value::Float(0.5)))
        );
        assert_eq!(
            parse_set_argument("spawn.0.count = 12"),
            Ok(("spawn.0.count".into(), toml::Value::Integer(12)))
        );
        assert_eq!(
            parse_set_argument("name=trial"),
            Ok(("name".into(), toml::Value::String("trial".into())))
        );
        let pair = parse_set_argument("obstacles[1].center=[1.0, 2.0]").expect("a pair");
        assert_eq!(pair.1.as_array().map(Vec::len), Some(2));
        let e = parse_set_argument("controller.p").expect_err("no `=`");
        assert!(e.contains("expected KEY=VALUE"), "{e}");
        let e = parse_set_argument("controller.p=").expect_err("no value");
        assert!(e.contains("value after `=` is empty"), "{e}");
        let e = parse_set_argument("=1").expect_err("no key");
        assert!(e.contains("key before `=` is empty"), "{e}");
    }

    #[test]
    fn nested_and_quoted_keys_flatten_to_the_same_paths() {
        let table: toml::Table =
            "simulation.duration = 80.0\n\"obstacles.1.center\" = [1.0, 2.0]\n[controller]\np = 0.1\n"
                .parse()
                .expect("TOML");
        let mut keys: Vec<String> = flatten_set_table(&table)
            .into_iter()
            .map(|(k, _)| k)
            .collect();
        keys.sort();
        assert_eq!(
            keys,
            ["controller.p", "obstacles.1.center", "simulation.duration"]
        );
    }

    #[test]
    fn a_path_that_leads_nowhere_is_named() {
        let e = apply_fixed_overrides(
            Path::new("s.toml"),
            "[controller]\np = 1.0\n".into(),
            &[("obstacles.3.radius".into(), 1.0.into())],
        )
        .expect_err("no obstacles");
        let text = e.to_string();
        assert!(text.starts_with("s.toml: `obstacles.3.radius`"), "{text}");
        assert!(text.contains("no list `obstacles`"), "{text}");
    }
}
