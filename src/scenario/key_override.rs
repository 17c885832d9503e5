//! Replaces scenario values by dotted key path (`controller.p`, `obstacles[1].center`,
//! `obstacles.1.center.0`) in the scenario text, before the loader validates it.
//!
//! The text is edited in place: every line the overrides do not touch keeps its
//! position, so errors elsewhere in the file keep their `file:line:column`, and an error
//! about an overridden value points at the line that now holds it.
//!
//! This is the one implementation of dotted scenario overrides: campaign axes and the
//! Python bindings call [`override_text`], so key paths, index syntax and error messages
//! are the same everywhere.

use toml_edit::{DocumentMut, Item};

/// A key path that does not lead to a place in the scenario, or a value that is not TOML.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{key}`: {message}")]
pub struct KeyOverrideError {
    /// The dotted path as given.
    pub key: String,
    /// What is wrong with it.
    pub message: String,
}

/// One step of a dotted path: a table key or a list index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Segment<'a> {
    Key(&'a str),
    Index(usize),
}

/// Splits `spawn.0.count` or `spawn[0].count` into segments; a number is an index.
fn segments(key: &str) -> Result<Vec<Segment<'_>>, String> {
    let mut out = Vec::new();
    for part in key.split('.') {
        let (name, index) = match part.split_once('[') {
            Some((name, rest)) => {
                let index = rest
                    .strip_suffix(']')
                    .and_then(|i| i.parse::<usize>().ok())
                    .ok_or("an index must be written `name[N]` or `name.N`")?;
                (name, Some(index))
            }
            None => (part, None),
        };
        match (name.parse::<usize>(), name.is_empty(), index) {
            (_, true, None) => return Err("empty segment in the key path".into()),
            (_, true, Some(_)) => return Err("an index needs a list name before it".into()),
            (Ok(i), false, _) => out.push(Segment::Index(i)),
            (Err(_), false, _) => out.push(Segment::Key(name)),
        }
        if let Some(i) = index {
            out.push(Segment::Index(i));
        }
    }
    Ok(out)
}

/// Returns `source` with each `(key, value)` set, in order.
///
/// A table key the text does not have is created (a key left at its default, or a table
/// such as `[robot]` that is not written), so the loader, which rejects unknown keys,
/// decides whether the path names a real key. List entries are addressed by index and
/// must exist.
pub fn override_text(
    source: &str,
    overrides: &[(String, toml::Value)],
) -> Result<String, KeyOverrideError> {
    let mut document: DocumentMut =
        source
            .parse()
            .map_err(|e: toml_edit::TomlError| KeyOverrideError {
                key: String::new(),
                message: format!("the scenario is not valid TOML: {}", e.message()),
            })?;
    for (key, value) in overrides {
        let error = |message: String| KeyOverrideError {
            key: key.clone(),
            message,
        };
        let path = segments(key).map_err(error)?;
        let new: toml_edit::Value = inline_toml(value)
            .parse()
            .map_err(|e: toml_edit::TomlError| error(format!("not a TOML value: {e}")))?;
        set(document.as_item_mut(), &path, new).map_err(error)?;
    }
    Ok(document.to_string())
}

/// `value` as inline TOML text, which `toml_edit` parses back. Floats are written in
/// their shortest exact form (`1e-300`, not 300 zeros and a one), so a message quoting
/// the value reads as the user wrote it.
pub fn inline_toml(value: &toml::Value) -> String {
    match value {
        toml::Value::Float(x) if x.is_nan() => "nan".to_owned(),
        toml::Value::Float(x) if x.is_infinite() => {
            if *x > 0.0 { "inf" } else { "-inf" }.to_owned()
        }
        // `{:?}` keeps a fractional part or an exponent, so the text stays a TOML float.
        toml::Value::Float(x) => format!("{x:?}"),
        toml::Value::Array(items) => {
            let items: Vec<String> = items.iter().map(inline_toml).collect();
            format!("[{}]", items.join(", "))
        }
        other => other.to_string(),
    }
}

/// Walks `path` from `item` and stores `value` at its end, keeping the comment and
/// spacing around a value it replaces.
fn set(item: &mut Item, path: &[Segment<'_>], mut value: toml_edit::Value) -> Result<(), String> {
    let Some((&first, rest)) = path.split_first() else {
        if let Item::Value(old) = &*item {
            *value.decor_mut() = old.decor().clone();
        }
        *item = Item::Value(value);
        return Ok(());
    };
    let next = match first {
        Segment::Key(name) => {
            let inline = item.is_inline_table();
            let Some(table) = item.as_table_like_mut() else {
                return Err(format!("`{name}` is looked up in a {}", item.type_name()));
            };
            if table.get(name).is_none() {
                let created = match rest.first() {
                    None => {
                        table.insert(name, Item::Value(value));
                        return Ok(());
                    }
                    Some(Segment::Key(_)) if inline => {
                        Item::Value(toml_edit::InlineTable::new().into())
                    }
                    Some(Segment::Key(_)) => Item::Table(toml_edit::Table::new()),
                    Some(Segment::Index(_)) => {
                        return Err(format!("the scenario has no list `{name}`"));
                    }
                };
                table.insert(name, created);
            }
            table.get_mut(name).expect("present or just inserted")
        }
        Segment::Index(i) => {
            let len = match &*item {
                Item::ArrayOfTables(a) => a.len(),
                Item::Value(toml_edit::Value::Array(a)) => a.len(),
                other => return Err(format!("index {i} is used on a {}", other.type_name())),
            };
            item.get_mut(i)
                .ok_or_else(|| format!("index {i} is out of range: the list has {len} entries"))?
        }
    };
    set(next, rest, value)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SOURCE: &str = "name = \"x\"\n[controller]\np = 1.0 # a comment\n[[obstacles]]\ncenter = [0.0, 1.0]\n[[obstacles]]\ncenter = [2.0, 3.0]\n";

    fn apply(key: &str, value: toml::Value) -> Result<toml::Table, KeyOverrideError> {
        let text = override_text(SOURCE, &[(key.to_string(), value)])?;
        Ok(text.parse().expect("valid TOML"))
    }

    #[test]
    fn sets_tables_list_entries_and_pair_elements() {
        let doc = apply("controller.p", 0.5.into()).expect("set");
        assert_eq!(doc["controller"]["p"].as_float(), Some(0.5));
        let doc = apply("obstacles.1.center.0", 7.0.into()).expect("set");
        assert_eq!(doc["obstacles"][1]["center"][0].as_float(), Some(7.0));
        let pair = toml::Value::Array(vec![1.0.into(), 2.0.into()]);
        let doc = apply("obstacles[0].center", pair).expect("set");
        assert_eq!(doc["obstacles"][0]["center"][1].as_float(), Some(2.0));
        let doc = apply("controller.avoid_robots", true.into()).expect("a new leaf key");
        assert_eq!(doc["controller"]["avoid_robots"].as_bool(), Some(true));
        let doc = apply("robot.sensing_range", 1.0.into()).expect("[robot] is created");
        assert_eq!(doc["robot"]["sensing_range"].as_float(), Some(1.0));
    }

    #[test]
    fn lines_the_overrides_do_not_touch_stay_where_they_were() {
        let text = override_text(SOURCE, &[("controller.p".into(), 0.25.into())]).expect("set");
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[2], "p = 0.25 # a comment");
        assert_eq!(
            SOURCE
                .lines()
                .enumerate()
                .filter(|(i, l)| lines[*i] != *l)
                .count(),
            1
        );
    }

    #[test]
    fn floats_are_written_as_short_as_they_are_exact() {
        for (x, text) in [
            (1e-300, "1e-300"),
            (0.005, "0.005"),
            (2.0, "2.0"),
            (1e20, "1e20"),
        ] {
            assert_eq!(inline_toml(&toml::Value::Float(x)), text);
            let back: toml_edit::Value = text.parse().expect("TOML");
            assert_eq!(back.as_float(), Some(x));
        }
        let pair = toml::Value::Array(vec![toml::Value::Float(-1e-9), toml::Value::Float(3.5)]);
        assert_eq!(inline_toml(&pair), "[-1e-9, 3.5]");
        assert_eq!(inline_toml(&toml::Value::Float(f64::NEG_INFINITY)), "-inf");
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
        let e = apply("spawn.0.count", 1.into()).expect_err("no [[spawn]]");
        assert!(e.message.contains("no list `spawn`"), "{e}");
        let e = apply("controller.p.x", 1.0.into()).expect_err("p is a number");
        assert!(e.message.contains("looked up in a float"), "{e}");
        let e = apply("controller..p", 1.0.into()).expect_err("empty");
        assert!(e.message.contains("empty segment"), "{e}");
    }
}
