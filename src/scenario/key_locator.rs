//! Maps between dotted key paths such as `obstacles[2].radius` and places in a TOML file.

use std::ops::Range;

use toml::de::{DeTable, DeValue};

/// Line and column (from 1) of the value at `path` in `source`, or of the closest
/// enclosing table or array element that exists.
pub fn locate(source: &str, path: &str) -> Option<(usize, usize)> {
    let found = find(source, path)?;
    Some(line_column(source, found.span.start))
}

/// The text of the value at `path` exactly as written, when `path` names a plain value
/// (not a table) that is present in `source`.
pub fn written_value(source: &str, path: &str) -> Option<String> {
    let found = find(source, path)?;
    (found.exact && !found.table).then(|| source[found.span].trim().to_string())
}

/// What [`key_at`] found at a byte offset.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct KeyAt {
    /// Dotted key path, e.g. `obstacles[0].radius`; empty for the document itself.
    pub path: String,
    /// The value's text as written; `None` for tables.
    pub value: Option<String>,
    /// Whether the offset is on a table header rather than on a key or a value, as for
    /// errors about a whole table (a missing key, say).
    pub table: bool,
}

/// The deepest key whose name or value covers byte `offset`.
///
/// Used to name the key behind a parse error, which toml reports only as a span. Falls
/// back to reading the key off the offending line when the document does not parse.
pub fn key_at(source: &str, offset: usize) -> Option<KeyAt> {
    let (root, _errors) = DeTable::parse_recoverable(source);
    let mut path = String::new();
    search_table(source, root.get_ref(), offset, &mut path).or_else(|| key_on_line(source, offset))
}

/// Line and column (from 1) of byte `offset`.
pub fn line_column(source: &str, offset: usize) -> (usize, usize) {
    let before = &source[..offset.min(source.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

/// Where a key path was found: `exact` when every segment exists.
struct Found {
    span: Range<usize>,
    exact: bool,
    table: bool,
}

fn find(source: &str, path: &str) -> Option<Found> {
    let root = DeTable::parse(source).ok()?;
    let mut span = root.span();
    let mut table = Some(root.get_ref());
    let mut value: Option<&DeValue<'_>> = None;
    let mut exact = true;
    for segment in path.split('.').filter(|s| !s.is_empty()) {
        let (name, index) = match segment.split_once('[') {
            Some((name, rest)) => (name, rest.trim_end_matches(']').parse::<usize>().ok()),
            None => (segment, None),
        };
        let current = match (table, value) {
            (Some(t), _) => t,
            (None, Some(DeValue::Table(t))) => t,
            _ => {
                exact = false;
                break;
            }
        };
        let Some((_, found)) = current.iter().find(|(k, _)| k.get_ref().as_ref() == name) else {
            exact = false;
            break;
        };
        span = found.span();
        value = Some(found.get_ref());
        table = None;
        if let Some(i) = index {
            let Some(item) = value
                .and_then(DeValue::as_array)
                .and_then(|items| items.get(i))
            else {
                exact = false;
                break;
            };
            span = item.span();
            value = Some(item.get_ref());
        }
    }
    let is_table = table.is_some() || matches!(value, Some(DeValue::Table(_)));
    Some(Found {
        span,
        exact,
        table: is_table,
    })
}

fn search_table(
    source: &str,
    table: &DeTable<'_>,
    offset: usize,
    path: &mut String,
) -> Option<KeyAt> {
    for (key, value) in table.iter() {
        let outer = path.len();
        if !path.is_empty() {
            path.push('.');
        }
        path.push_str(key.get_ref());
        let on_key = key.span().contains(&offset);
        let hit = search_value(source, value.get_ref(), value.span(), offset, path).or_else(|| {
            on_key.then(|| KeyAt {
                path: path.clone(),
                value: plain_text(source, value.get_ref(), value.span()),
                table: false,
            })
        });
        path.truncate(outer);
        if hit.is_some() {
            return hit;
        }
    }
    None
}

/// Searches inside `value` first, so the deepest match wins.
fn search_value(
    source: &str,
    value: &DeValue<'_>,
    span: Range<usize>,
    offset: usize,
    path: &mut String,
) -> Option<KeyAt> {
    match value {
        DeValue::Table(t) => search_table(source, t, offset, path).or_else(|| {
            span.contains(&offset).then(|| KeyAt {
                path: path.clone(),
                value: None,
                table: true,
            })
        }),
        DeValue::Array(items) => {
            for (i, item) in items.iter().enumerate() {
                let outer = path.len();
                path.push_str(&format!("[{i}]"));
                let hit = search_value(source, item.get_ref(), item.span(), offset, path);
                path.truncate(outer);
                if hit.is_some() {
                    return hit;
                }
            }
            span.contains(&offset).then(|| KeyAt {
                path: path.clone(),
                value: Some(source[span].trim().to_string()),
                table: false,
            })
        }
        _ => span.contains(&offset).then(|| KeyAt {
            path: path.clone(),
            value: Some(source[span].trim().to_string()),
            table: false,
        }),
    }
}

fn plain_text(source: &str, value: &DeValue<'_>, span: Range<usize>) -> Option<String> {
    (!matches!(value, DeValue::Table(_))).then(|| source[span].trim().to_string())
}

/// For text toml cannot parse: the `key = value` on the offset's line, prefixed by the
/// last table header above it.
fn key_on_line(source: &str, offset: usize) -> Option<KeyAt> {
    let offset = offset.min(source.len());
    let line_start = source[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = source[offset..]
        .find('\n')
        .map_or(source.len(), |i| offset + i);
    let (key, value) = source[line_start..line_end].split_once('=')?;
    let key = key.trim();
    if key.is_empty() || key.starts_with('#') {
        return None;
    }
    let header = source[..line_start].lines().rev().find_map(|l| {
        let l = l.trim();
        l.starts_with('[').then(|| {
            l.trim_start_matches('[')
                .split(']')
                .next()
                .unwrap_or("")
                .trim()
                .to_string()
        })
    });
    let path = match header {
        Some(h) if !h.is_empty() => format!("{h}.{key}"),
        _ => key.to_string(),
    };
    Some(KeyAt {
        path,
        value: Some(value.trim().to_string()),
        table: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SOURCE: &str = "name = \"x\"\n[simulation]\ndt = 0.01\n\n[[obstacles]]\nshape = \"circle\"\nradius = 1.0\n\n[[obstacles]]\nshape = \"circle\"\nradius = -2.0\ncenter = [0.0, 1.5]\n";

    #[test]
    fn finds_nested_keys_and_array_elements() {
        assert_eq!(locate(SOURCE, "simulation.dt"), Some((3, 6)));
        assert_eq!(locate(SOURCE, "obstacles[1].radius"), Some((11, 10)));
        assert_eq!(locate(SOURCE, "name"), Some((1, 8)));
        assert_eq!(
            written_value(SOURCE, "obstacles[1].radius").as_deref(),
            Some("-2.0")
        );
        assert_eq!(written_value(SOURCE, "obstacles[1]"), None);
        assert_eq!(written_value(SOURCE, "obstacles[1].missing"), None);
    }

    #[test]
    fn names_the_key_under_an_offset() {
        let at = |needle: &str| key_at(SOURCE, SOURCE.find(needle).expect("needle in source"));
        let radius = at("-2.0").expect("found");
        assert_eq!(radius.path, "obstacles[1].radius");
        assert_eq!(radius.value.as_deref(), Some("-2.0"));
        assert_eq!(at("1.5").expect("found").path, "obstacles[1].center[1]");
        let key = at("dt").expect("found");
        assert_eq!(
            (key.path.as_str(), key.value.as_deref()),
            ("simulation.dt", Some("0.01"))
        );
        assert!(at("[simulation]").expect("found").table);
    }

    #[test]
    fn reads_the_key_off_a_line_that_does_not_parse() {
        let source = "[controller]\nk = 1.0 1\n";
        let at = key_at(source, source.find("1.0").expect("needle")).expect("found");
        assert_eq!(at.path, "controller.k");
        assert_eq!(at.value.as_deref(), Some("1.0 1"));
    }
}
