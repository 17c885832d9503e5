//! Messages made safe to print: text from files and command lines (a quoted TOML key,
//! a path) may hold control characters that a terminal would act on.

use std::borrow::Cow;

/// `text` with every control character but newline and tab written as an escape
/// (`\u{1b}` for ESC, `\0` for NUL), so printing it cannot move the cursor, ring the
/// bell or change the terminal's colours.
pub fn printable(text: &str) -> Cow<'_, str> {
    let unsafe_char = |c: char| c.is_control() && c != '\n' && c != '\t';
    if !text.chars().any(unsafe_char) {
        return Cow::Borrowed(text);
    }
    let mut escaped = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if unsafe_char(c) {
            escaped.extend(c.escape_debug());
        } else {
            escaped.push(c);
        }
    }
    Cow::Owned(escaped)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_are_escaped_and_lines_kept() {
        assert_eq!(
            printable("a\u{1b}[31mb\u{7}c\0d"),
            "a\\u{1b}[31mb\\u{7}c\\0d"
        );
        assert_eq!(printable("line one\n\tline two"), "line one\n\tline two");
        assert!(matches!(printable("plain"), Cow::Borrowed("plain")));
        assert_eq!(printable("\u{9b}2J"), "\\u{9b}2J");
    }
}
