//! Every relative link in the user documentation resolves: README.md, docs/, the
//! scenario references and the plugin guides. A link names a file or directory that
//! exists, and a `#fragment` names a heading of the target Markdown file (GitHub's
//! anchor for it).

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

/// The repository's root.
fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The Markdown files whose links are checked.
fn documentation_files() -> Vec<PathBuf> {
    let root = root();
    let mut files = vec![root.join("README.md")];
    for dir in ["docs", "scenarios", "plugins"] {
        collect_markdown(&root.join(dir), &mut files);
    }
    files.sort();
    files
}

fn collect_markdown(dir: &Path, files: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("a directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            collect_markdown(&path, files);
        } else if path.extension().is_some_and(|e| e == "md") {
            files.push(path);
        }
    }
}

/// One link: its target as written and the 1-based line it is on.
#[derive(Debug, PartialEq)]
struct Link {
    target: String,
    line: usize,
}

/// The lines of `text` outside fenced code blocks, with their 1-based numbers.
fn prose_lines(text: &str) -> Vec<(usize, &str)> {
    let mut fence: Option<&str> = None;
    let mut lines = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let trimmed = line.trim_start();
        let marker = ["```", "~~~"].into_iter().find(|m| trimmed.starts_with(m));
        match (fence, marker) {
            (None, Some(m)) => fence = Some(m),
            (Some(open), Some(m)) if open == m => fence = None,
            (None, None) => lines.push((i + 1, line)),
            _ => {}
        }
    }
    lines
}

/// `line` without its inline code spans (backtick runs and what they enclose).
fn without_code_spans(line: &str) -> String {
    let mut out = String::new();
    let mut rest = line;
    while let Some(start) = rest.find('`') {
        out.push_str(&rest[..start]);
        let ticks = rest[start..].chars().take_while(|c| *c == '`').count();
        let after = &rest[start + ticks..];
        match after.find(&"`".repeat(ticks)) {
            Some(end) => rest = &after[end + ticks..],
            None => {
                out.push_str(&rest[start..]);
                return out;
            }
        }
    }
    out.push_str(rest);
    out
}

/// Inline links and images (`[text](target)`, `![alt](target)`) and reference
/// definitions (`[name]: target`) outside code.
fn links(text: &str) -> Vec<Link> {
    let mut found = Vec::new();
    for (number, raw) in prose_lines(text) {
        let line = without_code_spans(raw);
        let mut rest = line.as_str();
        while let Some(at) = rest.find("](") {
            let after = &rest[at + 2..];
            let Some(end) = after.find(')') else { break };
            let inside = &after[..end];
            // `<...>` may hold spaces; otherwise the target ends at the first space (a
            // title may follow).
            let target = match inside.strip_prefix('<').and_then(|t| t.split_once('>')) {
                Some((bracketed, _)) => bracketed,
                None => inside.split_whitespace().next().unwrap_or(""),
            };
            found.push(Link {
                target: target.to_string(),
                line: number,
            });
            rest = &after[end..];
        }
        let trimmed = line.trim_start();
        if let Some(close) = trimmed.strip_prefix('[').and_then(|t| t.find("]: ")) {
            let target = trimmed[close + 4..].split_whitespace().next().unwrap_or("");
            found.push(Link {
                target: target.to_string(),
                line: number,
            });
        }
    }
    found
}

/// GitHub's anchor for a heading's text: lower case, inline code and link syntax
/// dropped to their text, every character but letters, digits, `-`, `_` and spaces
/// removed, spaces turned into `-`.
fn anchor(heading: &str) -> String {
    let mut text = heading.replace('`', "");
    // `[text](target)` keeps `text`.
    while let (Some(open), Some(mid)) = (text.find('['), text.find("](")) {
        let Some(close) = text[mid..].find(')') else {
            break;
        };
        if open > mid {
            break;
        }
        text = format!(
            "{}{}{}",
            &text[..open],
            &text[open + 1..mid],
            &text[mid + close + 1..]
        );
    }
    text.trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, '-' | '_' | ' '))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of every ATX heading of `text`, with GitHub's `-1`, `-2` suffixes for
/// repeated headings.
fn anchors(text: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    for (_, line) in prose_lines(text) {
        let hashes = line.chars().take_while(|c| *c == '#').count();
        if !(1..=6).contains(&hashes) || !line[hashes..].starts_with(' ') {
            continue;
        }
        let base = anchor(line[hashes..].trim().trim_end_matches('#'));
        let mut candidate = base.clone();
        let mut n = 0;
        while seen.contains(&candidate) {
            n += 1;
            candidate = format!("{base}-{n}");
        }
        seen.insert(candidate);
    }
    seen
}

/// Why `link` in `file` does not resolve, or `None` when it does.
fn broken(file: &Path, link: &Link) -> Option<String> {
    let target = link.target.as_str();
    if target.is_empty() {
        return Some("empty link target".into());
    }
    let external = target.contains("://") || target.starts_with("mailto:");
    if external {
        return None;
    }
    let (path, fragment) = match target.split_once('#') {
        Some((path, fragment)) => (path, Some(fragment)),
        None => (target, None),
    };
    let resolved = if path.is_empty() {
        file.to_path_buf()
    } else if let Some(from_root) = path.strip_prefix('/') {
        root().join(from_root)
    } else {
        file.parent().expect("a file's directory").join(path)
    };
    if !resolved.exists() {
        return Some(format!("{} does not exist", resolved.display()));
    }
    let fragment = fragment?;
    if resolved.extension().is_none_or(|e| e != "md") {
        return None;
    }
    let text = fs::read_to_string(&resolved).expect("a readable Markdown file");
    let known = anchors(&text);
    if known.contains(fragment) {
        None
    } else {
        Some(format!(
            "{} has no heading with anchor #{fragment} (its anchors: {})",
            resolved.display(),
            known.into_iter().collect::<Vec<_>>().join(", ")
        ))
    }
}

#[test]
fn every_relative_link_in_the_documentation_resolves() {
    let files = documentation_files();
    assert!(
        files.len() > 10,
        "found only {} Markdown files: {files:?}",
        files.len()
    );
    let mut problems = Vec::new();
    let mut checked = 0;
    for file in &files {
        let text = fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        for link in links(&text) {
            checked += 1;
            if let Some(why) = broken(file, &link) {
                let shown = file.strip_prefix(root()).unwrap_or(file);
                problems.push(format!(
                    "{}:{}: ({}) {why}",
                    shown.display(),
                    link.line,
                    link.target
                ));
            }
        }
    }
    assert!(checked > 50, "only {checked} links found");
    assert!(
        problems.is_empty(),
        "broken links:\n{}",
        problems.join("\n")
    );
}

#[test]
fn links_outside_code_are_found_and_code_is_skipped() {
    let text = "see [a](a.md) and ![b](img/b.png \"title\")\n\
                `[not](code.md)` but [c](<c d.md#x>)\n\
                ```\n[fenced](no.md)\n```\n\
                [ref]: r.md\n";
    let targets: Vec<String> = links(text).into_iter().map(|l| l.target).collect();
    assert_eq!(targets, ["a.md", "img/b.png", "c d.md#x", "r.md"]);
}

#[test]
fn anchors_follow_github() {
    let text = "# Regression tests: `[expect]` and `swarmsim test`\n\
                ## Fig. 8-9: one ellipse\n## Speed\n## Speed\n\
                ```\n# not a heading\n```\n#hashtag\n";
    let expected = [
        "fig-8-9-one-ellipse",
        "regression-tests-expect-and-swarmsim-test",
        "speed",
        "speed-1",
    ];
    assert_eq!(
        anchors(text).into_iter().collect::<Vec<_>>(),
        expected.map(String::from)
    );
    assert_eq!(anchor("[`robot.noise`](x.md) keys"), "robotnoise-keys");
}

#[test]
fn a_missing_file_or_heading_is_reported() {
    let readme = root().join("README.md");
    let link = |target: &str| Link {
        target: target.into(),
        line: 1,
    };
    assert!(broken(&readme, &link("docs/no_such_page.md")).is_some());
    assert!(broken(&readme, &link("docs/README.md#no-such-heading")).is_some());
    assert!(broken(&readme, &link("docs/README.md")).is_none());
    assert!(broken(&readme, &link("https://example.org/x")).is_none());
}
