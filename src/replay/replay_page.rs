//! The replay page: the viewer (`replay_viewer.html`) with a run's data filled in.

use super::base64_text::base64_encode;
use super::replay_data::ReplayData;

/// The viewer: HTML, CSS and a canvas animation in plain JavaScript, with placeholders
/// for the data. Nothing in it refers to the network.
const VIEWER: &str = include_str!("replay_viewer.html");

/// The placeholders, in the order they appear in [`VIEWER`].
const PLACEHOLDERS: [&str; 4] = [
    "__REPLAY_TITLE__",
    "__REPLAY_META__",
    "__REPLAY_POSITIONS__",
    "__REPLAY_SPEED_ERRORS__",
];

/// The complete, self-contained HTML page for `data`.
pub fn replay_page(data: &ReplayData) -> String {
    let meta = serde_json::to_string(&data.meta).expect("the replay description serialises");
    let values = [
        escape_html(&data.meta.scenario),
        // JSON inside <script>: "</" could close the element early; "<\/" means the same.
        meta.replace("</", "<\\/"),
        base64_encode(&data.positions),
        base64_encode(&data.speed_errors),
    ];
    let mut page =
        String::with_capacity(VIEWER.len() + values.iter().map(String::len).sum::<usize>());
    let mut rest = VIEWER;
    // One pass in template order, so that data can never be mistaken for a placeholder.
    for (placeholder, value) in PLACEHOLDERS.iter().zip(&values) {
        let (before, after) = rest
            .split_once(placeholder)
            .expect("the viewer holds every placeholder once, in order");
        page.push_str(before);
        page.push_str(value);
        rest = after;
    }
    page.push_str(rest);
    page
}

fn escape_html(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viewer_has_each_placeholder_once_and_no_network_reference() {
        for placeholder in PLACEHOLDERS {
            assert_eq!(VIEWER.matches(placeholder).count(), 1, "{placeholder}");
        }
        for needle in ["http:", "https:", "src=", "href=", "@import", "url("] {
            assert!(!VIEWER.contains(needle), "the viewer refers to `{needle}`");
        }
    }
}
