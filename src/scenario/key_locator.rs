//! Finds where a dotted key path such as `obstacles[2].radius` is written in a TOML file.

use toml::de::{DeTable, DeValue};

/// Line and column (from 1) of the value at `path` in `source`, or of the closest
/// enclosing table or array element that exists.
pub fn locate(source: &str, path: &str) -> Option<(usize, usize)> {
    let root = DeTable::parse(source).ok()?;
    let mut span = root.span();
    let mut table = Some(root.get_ref());
    let mut value: Option<&DeValue<'_>> = None;
    for segment in path.split('.').filter(|s| !s.is_empty()) {
        let (name, index) = match segment.split_once('[') {
            Some((name, rest)) => (name, rest.trim_end_matches(']').parse::<usize>().ok()),
            None => (segment, None),
        };
        let current = match (table, value) {
            (Some(t), _) => t,
            (None, Some(DeValue::Table(t))) => t,
            _ => break,
        };
        let Some((_, found)) = current.iter().find(|(k, _)| k.get_ref().as_ref() == name) else {
            break;
        };
        span = found.span();
        value = Some(found.get_ref());
        table = None;
        if let Some(i) = index {
            let Some(DeValue::Array(items)) = value else {
                break;
            };
            let Some(item) = items.get(i) else { break };
            span = item.span();
            value = Some(item.get_ref());
        }
    }
    Some(line_column(source, span.start))
}

/// Line and column (from 1) of byte `offset`.
pub fn line_column(source: &str, offset: usize) -> (usize, usize) {
    let before = &source[..offset.min(source.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_nested_keys_and_array_elements() {
        let src = "name = \"x\"\n[simulation]\ndt = 0.01\n\n[[obstacles]]\nshape = \"circle\"\nradius = 1.0\n\n[[obstacles]]\nshape = \"circle\"\nradius = -2.0\n";
        assert_eq!(locate(src, "simulation.dt"), Some((3, 6)));
        assert_eq!(locate(src, "obstacles[1].radius"), Some((11, 10)));
        assert_eq!(locate(src, "name"), Some((1, 8)));
    }
}
