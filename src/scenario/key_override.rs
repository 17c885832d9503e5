//! Replaces scenario values by dotted key path (`controller.p`, `obstacles.1.center`)
//! in the raw TOML document, before the loader validates it.
//!
//! This is the one implementation of dotted scenario overrides: campaign axes use it, and
//! every other caller that varies a scenario by key (bindings, scripts built on the
//! library) should call [`apply_overrides`] or [`override_text`] rather than edit TOML
//! itself, so that key paths, index syntax and error messages stay the same everywhere.

use std::fmt;

/// A key path that does not lead to a place in the scenario.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{key}`: {message}")]
pub struct KeyOverrideError {
    /// The dotted path as given.
    pub key: String,
    /// What is wrong with it.
    pub message: String,
}

/// One segment of a dotted path: a table key or an array index.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Segment<'a> {
    Key(&'a str),
    Index(usize),
}

impl fmt::Display for Segment<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Segment::Key(k) => write!(f, "{k}"),
            Segment::Index(i) => write!(f, "{i}"),
        }
    }
}

/// Splits `spawn.0.count` or `spawn[0].count` into segments; a number is an index.
fn segments(key: &str) -> Result<Vec<Segment<'_>>, KeyOverrideError> {
    let error = |message: &str| KeyOverrideError {
        key: key.to_string(),
        message: message.to_string(),
    };
    let mut out = Vec::new();
    for part in key.split('.') {
        let (name, index) = match part.split_once('[') {
            Some((name, rest)) => {
                let index = rest
                    .strip_suffix(']')
                    .and_then(|i| i.parse::<usize>().ok())
                    .ok_or_else(|| error("an index must be written `name[N]` or `name.N`"))?;
                (name, Some(index))
            }
            None => (part, None),
        };
        if name.is_empty() {
            return Err(error("empty segment in the key path"));
        }
        match name.parse::<usize>() {
            Ok(i) => out.push(Segment::Index(i)),
            Err(_) => out.push(Segment::Key(name)),
        }
        if let Some(i) = index {
            out.push(Segment::Index(i));
        }
    }
    Ok(out)
}

/// Sets each `(key, value)` in `document`, in order.
///
/// A table key that the document does not have is created (a key or a table left at its
/// default, such as `[robot]`), so the loader, which rejects unknown keys, decides
/// whether the path names a real key. List entries are addressed by index
/// (`obstacles.1.center`, `center.0`) and must exist.
pub fn apply_overrides(
    document: &mut toml::Table,
    overrides: &[(String, toml::Value)],
) -> Result<(), KeyOverrideError> {
    for (key, value) in overrides {
        set_value(document, key, value.clone())?;
    }
    Ok(())
}

/// [`apply_overrides`] on scenario text; returns the new text.
pub fn override_text(
    source: &str,
    overrides: &[(String, toml::Value)],
) -> Result<String, KeyOverrideError> {
    let mut document: toml::Table =
        source
            .parse()
            .map_err(|e: toml::de::Error| KeyOverrideError {
                key: String::new(),
                message: format!("the scenario is not valid TOML: {}", e.message()),
            })?;
    apply_overrides(&mut document, overrides)?;
    Ok(toml::to_string(&document).expect("a TOML table serializes"))
}

fn set_value(
    document: &mut toml::Table,
    key: &str,
    value: toml::Value,
) -> Result<(), KeyOverrideError> {
    let path = segments(key)?;
    let error = |depth: usize, message: String| KeyOverrideError {
        key: key.to_string(),
        message: format!(
            "{message} (at `{}`)",
            path[..=depth]
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(".")
        ),
    };
    let last = path.len() - 1;
    let (first, rest) = match path[0] {
        Segment::Key(k) => (k, &path[1..]),
        Segment::Index(_) => return Err(error(0, "the scenario is a table, not a list".into())),
    };
    if rest.is_empty() {
        document.insert(first.to_string(), value);
        return Ok(());
    }
    if !matches!(rest[0], Segment::Key(_)) && !document.contains_key(first) {
        return Err(error(0, "the scenario has no such list".into()));
    }
    let mut current = document.entry(first).or_insert_with(new_table);
    for (offset, segment) in rest.iter().enumerate() {
        let depth = offset + 1;
        let is_last = depth == last;
        current = match (current, segment) {
            (toml::Value::Table(table), Segment::Key(k)) => {
                if is_last {
                    table.insert((*k).to_string(), value);
                    return Ok(());
                }
                if !matches!(rest.get(offset + 1), Some(Segment::Key(_))) && !table.contains_key(*k)
                {
                    return Err(error(depth, "the scenario has no such list".into()));
                }
                table.entry(*k).or_insert_with(new_table)
            }
            (toml::Value::Array(items), Segment::Index(i)) => {
                let len = items.len();
                let item = items.get_mut(*i).ok_or_else(|| {
                    error(
                        depth,
                        format!("index {i} is out of range: the list has {len} entries"),
                    )
                })?;
                if is_last {
                    *item = value;
                    return Ok(());
                }
                item
            }
            (toml::Value::Table(_), Segment::Index(i)) => {
                return Err(error(depth, format!("a table has no index {i}")));
            }
            (toml::Value::Array(_), Segment::Key(k)) => {
                return Err(error(
                    depth,
                    format!("a list has no key `{k}`; use an index"),
                ));
            }
            (other, _) => {
                return Err(error(
                    depth,
                    format!("`{other}` is a {}, not a table or list", other.type_str()),
                ));
            }
        };
    }
    unreachable!("the last segment returns inside the loop")
}

fn new_table() -> toml::Value {
    toml::Value::Table(toml::Table::new())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SOURCE: &str = "[controller]\np = 1.0\n[[obstacles]]\ncenter = [0.0, 1.0]\n[[obstacles]]\ncenter = [2.0, 3.0]\n";

    fn apply(key: &str, value: toml::Value) -> Result<toml::Table, KeyOverrideError> {
        let mut doc: toml::Table = SOURCE.parse().expect("valid");
        apply_overrides(&mut doc, &[(key.to_string(), value)])?;
        Ok(doc)
    }

    #[test]
    fn sets_tables_list_entries_and_pair_elements() {
        let doc = apply("controller.p", 0.5.into()).expect("set");
        assert_eq!(doc["controller"]["p"].as_float(), Some(0.5));
        let doc = apply("obstacles.1.center.0", 7.0.into()).expect("set");
        assert_eq!(doc["obstacles"][1]["center"][0].as_float(), Some(7.0));
        let doc = apply(
            "obstacles[0].center",
            toml::Value::Array(vec![1.0.into(), 2.0.into()]),
        )
        .expect("set");
        assert_eq!(doc["obstacles"][0]["center"][1].as_float(), Some(2.0));
        let doc = apply("controller.avoid_robots", true.into()).expect("a new leaf key");
        assert_eq!(doc["controller"]["avoid_robots"].as_bool(), Some(true));
    }

    #[test]
    fn names_the_path_that_does_not_exist() {
        let e = apply("obstacles.5.center", 1.0.into()).expect_err("out of range");
        assert_eq!(e.key, "obstacles.5.center");
        assert!(
            e.message
                .contains("index 5 is out of range: the list has 2 entries"),
            "{e}"
        );
        let doc = apply("robot.sensing_range", 1.0.into()).expect("[robot] is created");
        assert_eq!(doc["robot"]["sensing_range"].as_float(), Some(1.0));
        let e = apply("spawn.0.count", 1.into()).expect_err("no [[spawn]]");
        assert!(e.message.contains("no such list (at `spawn`)"), "{e}");
        let e = apply("controller.p.x", 1.0.into()).expect_err("p is a number");
        assert!(e.message.contains("is a float"), "{e}");
    }
}
