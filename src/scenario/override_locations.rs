//! Error positions in a scenario whose text `--set` (or Python's `overrides`) changed,
//! mapped back to the file the user wrote.
//!
//! The overrides are applied to the text, so the loader's line:column is a position in
//! the edited text: a key `--set` adds to a table moves every later line down by one,
//! and a value `--set` gave is on no line of the file at all.

use similar::{ChangeTag, TextDiff};

use super::key_locator::{locate, written_value};
use super::key_override::inline_toml;
use super::scenario_error::ScenarioError;

/// `error`, found in `edited` (the file's text `original` with `sets` applied), with its
/// position moved to the same line of `original`. An error about a key `sets` gave points
/// at that key in `original` (when the file has it) and says where the value came from;
/// one on another line the overrides wrote loses its position. `swarmsim run --set` and
/// Python's `overrides` give the same messages.
pub fn relocate_error(
    mut error: ScenarioError,
    original: &str,
    edited: &str,
    sets: &[(String, toml::Value)],
) -> ScenarioError {
    let key = dotted(&error.key);
    if let Some((given, value)) = sets.iter().find(|(k, _)| dotted(k) == key) {
        // Where the file has the key, with the note that the value is not the one
        // written there; a key the file lacks has no place in it.
        error.location = written_value(original, &error.key).and(locate(original, &error.key));
        error.message += &format!(
            " (the value is the override {given}={})",
            inline_toml(value)
        );
        return error;
    }
    let Some((line, column)) = error.location else {
        return error;
    };
    match original_line(original, edited, line) {
        Some(line) => error.location = Some((line, column)),
        None => {
            error.location = None;
            error.message += " (on a line the overrides wrote)";
        }
    }
    error
}

/// `spawn[1].count` and `spawn.1.count` both as `spawn.1.count`.
fn dotted(key: &str) -> String {
    key.replace('[', ".").replace(']', "")
}

/// The line of `original` (from 1) that line `line` of `edited` is, when the edit left
/// it as it was.
fn original_line(original: &str, edited: &str, line: usize) -> Option<usize> {
    let diff = TextDiff::from_lines(original, edited);
    diff.iter_all_changes()
        .find(|c| c.new_index() == Some(line - 1))
        .filter(|c| c.tag() == ChangeTag::Equal)
        .and_then(|c| c.old_index())
        .map(|i| i + 1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn error(key: &str, line: usize) -> ScenarioError {
        ScenarioError::new(Path::new("s.toml"), key, "bad").at(Some((line, 3)))
    }

    #[test]
    fn a_line_below_an_added_key_is_moved_back() {
        let original = "[a]\nx = 1\n[b]\ny = -1\n";
        let edited = "[a]\nx = 1\nz = 2\n[b]\ny = -1\n";
        let sets = [("a.z".to_string(), toml::Value::Integer(2))];
        let moved = relocate_error(error("b.y", 5), original, edited, &sets);
        assert_eq!(moved.location, Some((4, 3)));
        assert_eq!(moved.message, "bad");
    }

    #[test]
    fn a_value_the_overrides_gave_names_them_instead_of_a_line() {
        let original = "[a]\nx = 1\n";
        let edited = "[a]\nx = -1\n";
        let sets = [("a.x".to_string(), toml::Value::Integer(-1))];
        let blamed = relocate_error(error("a.x", 2), original, edited, &sets);
        assert_eq!(blamed.location, Some((2, 5)));
        assert!(
            blamed
                .message
                .ends_with("(the value is the override a.x=-1)")
        );
        let edited = "[a]\nx = 1\n[spawn]\n";
        let sets = [("spawn.0.count".to_string(), toml::Value::Integer(-3))];
        let blamed = relocate_error(error("spawn[0].count", 9), original, edited, &sets);
        assert_eq!(blamed.location, None);
        assert!(
            blamed
                .message
                .ends_with("(the value is the override spawn.0.count=-3)")
        );
        let written = relocate_error(error("a.w", 3), original, edited, &[]);
        assert_eq!(written.location, None);
        assert!(written.message.ends_with("(on a line the overrides wrote)"));
    }
}
