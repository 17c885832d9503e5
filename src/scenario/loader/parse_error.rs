//! Turns a toml parse error, which names only a span, into a scenario error naming the
//! key and the value written there.

use std::path::Path;

use crate::scenario::key_locator::{key_at, line_column, locate, written_value};
use crate::scenario::scenario_error::ScenarioError;

/// A toml error names only a span; this finds the key and the value written there.
pub(crate) fn parse_error(path: &Path, source: &str, error: &toml::de::Error) -> ScenarioError {
    let message = error.message();
    let named_field = field_named_in(message);
    let Some(span) = error.span() else {
        return ScenarioError::new(path, named_field.unwrap_or_default(), message);
    };
    let mut location = Some(line_column(source, span.start));
    // An error about the document itself (a missing top-level key) comes with an empty
    // span at its start, which is also the first table's header when the file begins
    // with one: that table is not where the key is missing from.
    let whole_document = span.start == 0 && span.is_empty();
    let (mut key, mut value) = match key_at(source, span.start) {
        _ if whole_document => (String::new(), None),
        Some(at) if !(at.table || at.path.is_empty()) => (at.path, at.value),
        Some(at) => (at.path, None),
        None => (String::new(), None),
    };
    // Errors about a whole table (a missing key, a key the chosen shape does not take)
    // come with the table's span; the key they name is inside it.
    if let Some(field) = named_field
        && value.is_none()
    {
        key = if key.is_empty() {
            field.to_string()
        } else {
            format!("{key}.{field}")
        };
        if let Some(written) = written_value(source, &key) {
            value = Some(written);
            location = locate(source, &key);
        }
    }
    // A file passed by mistake (credentials, configuration) must not have its values
    // printed: an unknown key that looks like a credential is named without its value.
    if message.starts_with("unknown field")
        && value
            .as_deref()
            .is_some_and(|v| crate::scenario::secret_value::looks_secret(&key, v))
    {
        value = None;
    }
    let mut err = ScenarioError::new(path, key, message).at(location);
    err.value = value;
    err
}

/// The key a serde message such as "missing field `k`" or "unknown field `foo`, ..." names.
fn field_named_in(message: &str) -> Option<&str> {
    let rest = ["missing field `", "unknown field `"]
        .iter()
        .find_map(|prefix| message.strip_prefix(prefix))?;
    rest.split('`').next().filter(|f| !f.is_empty())
}
