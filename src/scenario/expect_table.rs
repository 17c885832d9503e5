//! Reads the `[expect]` table: dotted summary keys with an exact value, a bound or a
//! tolerance each, checked against the keys the summary will have.

use std::ops::Range;
use std::path::Path;

use toml_edit::{Item, TableLike, Value};

use super::key_locator::line_column;
use super::scenario_error::ScenarioError;
use swarmsim_api::Plugin;

use super::validated_scenario::Scenario;
use crate::model::{Condition, ExactValue, Expectation, SummaryKeys};

/// The keys a condition table may hold.
pub const CONDITION_KEYS: [&str; 5] = ["min", "max", "value", "abs", "rel"];

/// Whether a table under `[expect]` is one condition (`{ min = 0.04 }`) rather than a
/// level of a dotted key (`[expect.collisions]`, `trapped.count = ...`).
pub fn is_condition_table(table: &dyn TableLike) -> bool {
    table.iter().any(|(key, _)| CONDITION_KEYS.contains(&key))
}

/// The conditions of the `[expect]` table of `source` for a scenario that enables the
/// plugins named `enabled` and has the robot groups `groups` (none for a single group),
/// of which `navigation_groups` hold robots with goals, checked against the keys its
/// summary will have with the linked `plugins`.
pub fn expectations_for<'a>(
    path: &Path,
    source: &str,
    enabled: impl IntoIterator<Item = &'a str>,
    groups: &[&str],
    navigation_groups: &[&str],
    plugins: &[Box<dyn Plugin>],
) -> Result<Vec<Expectation>, ScenarioError> {
    let expectations = read_expect_table(path, source)?;
    check_expectation_keys(
        path,
        &expectations,
        &SummaryKeys::for_plugins(enabled, plugins)
            .with_groups(groups.iter().copied(), navigation_groups.iter().copied()),
    )?;
    Ok(expectations)
}

/// Checks that every key of the scenario's `[expect]` table is one its summary will have
/// when it runs with `plugins`; run before anything is built or written.
pub fn check_scenario_expectations(
    scenario: &Scenario,
    plugins: &[Box<dyn Plugin>],
) -> Result<(), ScenarioError> {
    if scenario.expectations.is_empty() {
        return Ok(());
    }
    let keys = summary_keys_of(scenario, plugins);
    check_expectation_keys(&scenario.path, &scenario.expectations, &keys)
}

/// The keys `scenario`'s summary will have when it runs with `plugins`.
pub fn summary_keys_of(scenario: &Scenario, plugins: &[Box<dyn Plugin>]) -> SummaryKeys {
    let tables = scenario
        .navigation
        .params
        .map(|_| super::GOALS_TABLE)
        .into_iter();
    let enabled = scenario.plugins.keys().map(String::as_str).chain(tables);
    SummaryKeys::for_plugins(enabled, plugins)
        .with_groups(groups_with_robots(scenario), groups_with_goals(scenario))
}

/// The names of `scenario`'s groups that hold robots, when it has several (the entries
/// of the summary's `groups`); none for a single group.
fn groups_with_robots(scenario: &Scenario) -> Vec<&str> {
    if !scenario.heterogeneous() {
        return Vec::new();
    }
    scenario
        .groups
        .iter()
        .enumerate()
        .filter(|(g, _)| scenario.robots.iter().any(|r| r.group as usize == *g))
        .map(|(_, group)| group.name.as_str())
        .collect()
}

/// The names of `scenario`'s groups that hold a robot with a goal, when it has several
/// (the entries of the summary's `navigation.groups`); none for a single group.
fn groups_with_goals(scenario: &Scenario) -> Vec<&str> {
    groups_with_robots(scenario)
        .into_iter()
        .filter(|name| {
            scenario.robots.iter().enumerate().any(|(i, r)| {
                scenario.groups[r.group as usize].name == *name
                    && scenario.navigation.task(i).is_some()
            })
        })
        .collect()
}

/// The conditions of the `[expect]` table of `source`, in file order; empty without one.
/// Their keys are checked against the plugins later, by [`check_expectation_keys`].
pub fn read_expect_table(path: &Path, source: &str) -> Result<Vec<Expectation>, ScenarioError> {
    let document = toml_edit::Document::parse(source)
        .map_err(|e| ScenarioError::new(path, "expect", e.message().to_string()))?;
    let Some(item) = document.get("expect") else {
        return Ok(Vec::new());
    };
    let reader = Reader { path, source };
    let Some(table) = item.as_table_like() else {
        return Err(reader.error("expect", item.span(), "must be a table"));
    };
    let mut expectations = Vec::new();
    reader.walk(table, "", &mut expectations)?;
    Ok(expectations)
}

/// Each key of `expectations` (read from `path`) must be one of `keys.available`; the
/// error lists them, and names the plugin a key belongs to when it is not enabled.
pub fn check_expectation_keys(
    path: &Path,
    expectations: &[Expectation],
    keys: &SummaryKeys,
) -> Result<(), ScenarioError> {
    let Some(e) = expectations
        .iter()
        .find(|e| !keys.available.contains(&e.key))
    else {
        return Ok(());
    };
    let available = keys
        .available
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .join(", ");
    let message = match keys.of_disabled_plugins.get(&e.key) {
        Some(table) => format!(
            "this key needs a {table} table, which this scenario does not have; available keys: {available}"
        ),
        None => format!("not a key of the run's summary; available keys: {available}"),
    };
    Err(ScenarioError::new(path, format!("expect.{}", e.key), message).at(Some(e.location)))
}

struct Reader<'a> {
    path: &'a Path,
    source: &'a str,
}

impl Reader<'_> {
    /// An error about a value: located at it, and showing it as written.
    fn error(
        &self,
        key: &str,
        span: Option<Range<usize>>,
        message: impl Into<String>,
    ) -> ScenarioError {
        let mut error = self.key_error(key, span.clone(), message);
        error.value = span
            .and_then(|s| self.source.get(s))
            .filter(|text| !text.contains('\n'))
            .map(|text| text.trim().to_string());
        error
    }

    /// An error about a key itself (unknown, misplaced): located at the key, no value.
    fn key_error(
        &self,
        key: &str,
        span: Option<Range<usize>>,
        message: impl Into<String>,
    ) -> ScenarioError {
        let location = span.map(|s| line_column(self.source, s.start));
        ScenarioError::new(self.path, key, message).at(location)
    }

    /// A level of dotted keys holding a value under a name one typo from a condition key
    /// (`{ mni = 0.1 }`) is a misspelt condition, not a summary key.
    fn refuse_misspelt_condition(
        &self,
        table: &dyn TableLike,
        label: &str,
    ) -> Result<(), ScenarioError> {
        for (name, item) in table.iter() {
            let Some(meant) = CONDITION_KEYS.iter().find(|c| one_typo_apart(name, c)) else {
                continue;
            };
            if item.is_value() && !item.is_inline_table() {
                return Err(self.key_error(
                    &format!("{label}.{name}"),
                    table.key(name).and_then(|k| k.span()),
                    format!(
                        "not a condition key: did you mean `{meant}`? A condition takes {}",
                        CONDITION_KEYS.join(", ")
                    ),
                ));
            }
        }
        Ok(())
    }

    fn walk(
        &self,
        table: &dyn TableLike,
        prefix: &str,
        out: &mut Vec<Expectation>,
    ) -> Result<(), ScenarioError> {
        for (name, item) in table.iter() {
            let key = if prefix.is_empty() {
                name.to_string()
            } else {
                format!("{prefix}.{name}")
            };
            let key_span = table.key(name).and_then(|k| k.span());
            let label = format!("expect.{key}");
            let location = key_span
                .clone()
                .or_else(|| item.span())
                .map_or((1, 1), |s| line_column(self.source, s.start));
            match item {
                Item::Value(Value::InlineTable(t)) if is_condition_table(t) => {
                    out.push(self.condition(&key, t, location)?);
                }
                Item::Table(t) if is_condition_table(t) => {
                    out.push(self.condition(&key, t, location)?);
                }
                Item::Value(Value::InlineTable(t)) => {
                    self.refuse_misspelt_condition(t, &label)?;
                    self.walk(t, &key, out)?
                }
                Item::Table(t) => {
                    self.refuse_misspelt_condition(t, &label)?;
                    self.walk(t, &key, out)?
                }
                Item::Value(v) => {
                    let exact = self.exact(&label, v)?;
                    out.push(Expectation {
                        key,
                        condition: Condition::Exact(exact),
                        location,
                    });
                }
                Item::ArrayOfTables(a) => {
                    return Err(self.key_error(
                        &label,
                        key_span.or(a.span()),
                        "must be a value or a condition table, not an array of tables",
                    ));
                }
                Item::None => {}
            }
        }
        Ok(())
    }

    fn exact(&self, label: &str, value: &Value) -> Result<ExactValue, ScenarioError> {
        match value {
            Value::Integer(i) => Ok(ExactValue::Integer(*i.value())),
            Value::Float(f) if f.value().is_finite() => Ok(ExactValue::Float(*f.value())),
            Value::Boolean(b) => Ok(ExactValue::Bool(*b.value())),
            _ => Err(self.error(
                label,
                value.span(),
                "must be a finite number, a boolean, or a table `{ min, max }` or `{ value, abs | rel }`",
            )),
        }
    }

    fn number(&self, label: &str, item: &Item) -> Result<f64, ScenarioError> {
        let value = match item {
            Item::Value(Value::Integer(i)) => Some(*i.value() as f64),
            Item::Value(Value::Float(f)) => Some(*f.value()).filter(|v| v.is_finite()),
            _ => None,
        };
        value.ok_or_else(|| self.error(label, item.span(), "must be a finite number"))
    }

    fn condition(
        &self,
        key: &str,
        table: &dyn TableLike,
        location: (usize, usize),
    ) -> Result<Expectation, ScenarioError> {
        let label = format!("expect.{key}");
        let mut found: [Option<(f64, Option<Range<usize>>)>; 5] = Default::default();
        for (name, item) in table.iter() {
            let inner = format!("{label}.{name}");
            let Some(slot) = CONDITION_KEYS.iter().position(|k| *k == name) else {
                return Err(self.key_error(
                    &inner,
                    table.key(name).and_then(|k| k.span()),
                    format!(
                        "unknown condition key; a condition is `{{ min = .., max = .. }}` (either or both) or `{{ value = .., abs = .. }}` / `rel = ..`, keys: {}",
                        CONDITION_KEYS.join(", ")
                    ),
                ));
            };
            let number = self.number(&inner, item)?;
            if matches!(name, "abs" | "rel") && number < 0.0 {
                return Err(self.error(&inner, item.span(), "must be zero or greater"));
            }
            found[slot] = Some((number, item.span()));
        }
        let [min, max, value, abs, rel] = found;
        let span_of =
            |slot: &Option<(f64, Option<Range<usize>>)>| slot.as_ref().and_then(|s| s.1.clone());
        let number_of = |slot: &Option<(f64, Option<Range<usize>>)>| slot.as_ref().map(|s| s.0);
        let condition = match (value, min.is_some() || max.is_some()) {
            (Some(_), true) => {
                return Err(self.error(
                    &label,
                    span_of(&min).or(span_of(&max)),
                    "give a bound (`min`, `max`) or a value with a tolerance (`value`, `abs`, `rel`), not both",
                ));
            }
            (None, true) => {
                if abs.is_some() || rel.is_some() {
                    return Err(self.error(
                        &label,
                        span_of(&abs).or(span_of(&rel)),
                        "`abs` and `rel` are tolerances around `value`; a bound takes only `min` and `max`",
                    ));
                }
                if let (Some(lo), Some(hi)) = (number_of(&min), number_of(&max))
                    && lo > hi
                {
                    return Err(self.error(
                        &format!("{label}.max"),
                        span_of(&max),
                        format!("must be at least `min` = {lo}"),
                    ));
                }
                Condition::Bound {
                    min: number_of(&min),
                    max: number_of(&max),
                }
            }
            (Some((v, _)), false) if abs.is_none() && rel.is_none() => {
                Condition::Exact(ExactValue::Float(v))
            }
            (Some((v, _)), false) => Condition::Tolerance {
                value: v,
                abs: number_of(&abs),
                rel: number_of(&rel),
            },
            (None, false) => {
                return Err(self.error(
                    &label,
                    span_of(&abs).or(span_of(&rel)),
                    "a tolerance needs the `value` it is around",
                ));
            }
        };
        Ok(Expectation {
            key: key.to_string(),
            condition,
            location,
        })
    }
}

/// Whether `a` and `b` differ by one typo: one letter changed, added or dropped, or two
/// neighbours swapped (`mni`, `mn`, `mxa`), but are not equal.
fn one_typo_apart(a: &str, b: &str) -> bool {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    if a == b {
        return false;
    }
    let prefix = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    let (ra, rb) = (&a[prefix..], &b[prefix..]);
    match ra.len() as i64 - rb.len() as i64 {
        0 => {
            ra[1..] == rb[1..]
                || (ra.len() >= 2 && ra[0] == rb[1] && ra[1] == rb[0] && ra[2..] == rb[2..])
        }
        1 => ra[1..] == *rb,
        -1 => *ra == rb[1..],
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::one_typo_apart;

    #[test]
    fn one_typo_apart_finds_misspelt_condition_keys() {
        for (typo, key) in [
            ("mni", "min"),
            ("mn", "min"),
            ("mxa", "max"),
            ("rell", "rel"),
        ] {
            assert!(one_typo_apart(typo, key), "{typo} / {key}");
        }
        for (other, key) in [
            ("min", "min"),
            ("count", "min"),
            ("mean", "max"),
            ("nim", "min"),
        ] {
            assert!(!one_typo_apart(other, key), "{other} / {key}");
        }
    }
}
