//! The layers of `src/` (docs/architecture.md (Layers)): every `crate::` path a file names, read from
//! `use` trees (groups expanded), from `super::` paths that leave the module and from
//! inline `crate::x::y` paths, must lead to the file's own layer or a lower one. Comments
//! and string literals are skipped, so doc links and messages do not count.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

use crate::common::repo_root;

/// The layers, lowest first: a module may use its own layer and the layers before it.
const LAYERS: &[(&str, &[&str])] = &[
    ("foundation", &["geometry", "parallel"]),
    ("scenario model", &["model"]),
    ("scenario loading", &["scenario"]),
    ("physics stage", &["physics"]),
    ("sensing stage", &["sensing"]),
    ("plan stage", &["goals"]),
    ("control stage", &["control"]),
    ("noise stage", &["noise"]),
    ("recording stage", &["record"]),
    ("simulation", &["sim"]),
    ("checks and references", &["expect", "theory", "reference"]),
    ("one run", &["run"]),
    ("campaigns", &["campaign"]),
    ("figures", &["plot", "replay"]),
    ("shipped plugin list", &["default_plugins"]),
    ("command line", &["cli"]),
];

/// The layer of the top-level module `name`; items of the crate root (`lib.rs`) are
/// above every layer.
fn layer_of(name: &str) -> Option<usize> {
    LAYERS
        .iter()
        .position(|(_, modules)| modules.contains(&name))
}

/// `text` with comments, string literals and char literals blanked out; line breaks are
/// kept, so positions keep their line numbers.
fn strip(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    let blank_until = |out: &mut String, from: usize, to: usize| {
        out.extend(chars[from..to].iter().filter(|c| **c == '\n'));
    };
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let (start, mut depth) = (i, 1);
            i += 2;
            while i < chars.len() && depth > 0 {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 1;
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 1;
                }
                i += 1;
            }
            blank_until(&mut out, start, i.min(chars.len()));
        } else if c == 'r'
            && (i == 0 || !ident(chars[i - 1]))
            && matches!(next, Some('"') | Some('#'))
            && chars[i + 1..]
                .iter()
                .position(|&c| c != '#')
                .is_some_and(|n| chars[i + 1 + n] == '"')
        {
            let hashes = chars[i + 1..].iter().take_while(|&&c| c == '#').count();
            let start = i;
            i += 2 + hashes;
            let closing: Vec<char> = std::iter::once('"')
                .chain(std::iter::repeat_n('#', hashes))
                .collect();
            while i < chars.len() && !chars[i..].starts_with(&closing) {
                i += 1;
            }
            i = (i + closing.len()).min(chars.len());
            blank_until(&mut out, start, i);
            out.push_str("\"\"");
        } else if c == '"' {
            let start = i;
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                i += if chars[i] == '\\' { 2 } else { 1 };
            }
            i = (i + 1).min(chars.len());
            blank_until(&mut out, start, i.min(chars.len()));
            out.push_str("\"\"");
        } else if c == '\'' {
            // A char literal ('x', '\n', '\u{1F600}'); otherwise a lifetime.
            let end = if next == Some('\\') {
                chars[i + 2..]
                    .iter()
                    .position(|&c| c == '\'')
                    .map(|n| i + 2 + n)
            } else {
                (chars.get(i + 2) == Some(&'\'')).then_some(i + 2)
            };
            match end {
                Some(end) => {
                    out.push_str("' '");
                    i = end + 1;
                }
                None => {
                    out.push(c);
                    i += 1;
                }
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// Reads a use tree (or a plain path) at `s[i..]`: every path it names, and where it
/// ends. `a::{b, c::{d, e as f}, *}` gives `a::b`, `a::c::d`, `a::c::e` and `a`.
fn parse_tree(s: &[char], mut i: usize) -> (Vec<Vec<String>>, usize) {
    let skip_space = |i: &mut usize| {
        while *i < s.len() && s[*i].is_whitespace() {
            *i += 1;
        }
    };
    skip_space(&mut i);
    if s.get(i) == Some(&'{') {
        let mut paths = Vec::new();
        i += 1;
        loop {
            while i < s.len() && (s[i].is_whitespace() || s[i] == ',') {
                i += 1;
            }
            if i >= s.len() || s[i] == '}' {
                return (paths, i + 1);
            }
            let (sub, end) = parse_tree(s, i);
            paths.extend(sub);
            i = end.max(i + 1);
        }
    }
    if s.get(i) == Some(&'*') {
        return (vec![Vec::new()], i + 1);
    }
    if s.get(i) == Some(&'r') && s.get(i + 1) == Some(&'#') {
        i += 2;
    }
    let start = i;
    while i < s.len() && (s[i].is_alphanumeric() || s[i] == '_') {
        i += 1;
    }
    if start == i {
        return (vec![Vec::new()], i);
    }
    let segment: String = s[start..i].iter().collect();
    let mut j = i;
    skip_space(&mut j);
    if s.get(j) == Some(&':') && s.get(j + 1) == Some(&':') {
        j += 2;
        skip_space(&mut j);
        if s.get(j) != Some(&'<') {
            let (sub, end) = parse_tree(s, j);
            let paths = sub
                .into_iter()
                .map(|p| std::iter::once(segment.clone()).chain(p).collect())
                .collect();
            return (paths, end);
        }
    }
    // A renamed import, `e as f`, names `e`: the alias is skipped, not read as a path.
    if s[j..].starts_with(&['a', 's']) && s.get(j + 2).is_some_and(|c| c.is_whitespace()) {
        j += 2;
        skip_space(&mut j);
        while j < s.len() && (s[j].is_alphanumeric() || s[j] == '_') {
            j += 1;
        }
        return (vec![vec![segment]], j);
    }
    (vec![vec![segment]], i)
}

/// `(start, end, name)` of every `mod name { ... }` written inside a file.
fn inline_modules(s: &[char]) -> Vec<(usize, usize, String)> {
    let mut found = Vec::new();
    let mut i = 0;
    while i + 4 < s.len() {
        let boundary = i == 0 || !(s[i - 1].is_alphanumeric() || s[i - 1] == '_');
        if boundary && s[i..].starts_with(&['m', 'o', 'd']) && s[i + 3].is_whitespace() {
            let mut j = i + 3;
            while j < s.len() && s[j].is_whitespace() {
                j += 1;
            }
            let name_start = j;
            while j < s.len() && (s[j].is_alphanumeric() || s[j] == '_') {
                j += 1;
            }
            let name: String = s[name_start..j].iter().collect();
            while j < s.len() && s[j].is_whitespace() {
                j += 1;
            }
            if !name.is_empty() && s.get(j) == Some(&'{') {
                let (body, mut depth) = (j + 1, 1);
                j += 1;
                while j < s.len() && depth > 0 {
                    match s[j] {
                        '{' => depth += 1,
                        '}' => depth -= 1,
                        _ => {}
                    }
                    j += 1;
                }
                found.push((body, j, name));
            }
        }
        i += 1;
    }
    found
}

/// The module path of a file under `src/`: `scenario/loader/mod.rs` is
/// `scenario::loader`; `lib.rs` and `main.rs` are the crate root.
fn module_of(relative: &Path) -> Vec<String> {
    let mut parts: Vec<String> = relative
        .with_extension("")
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    if parts.last().is_some_and(|p| p == "mod")
        || matches!(parts.as_slice(), [p] if p == "lib" || p == "main")
    {
        parts.pop();
    }
    parts
}

/// Every crate path the file at module `here` names, with its line, resolved from the
/// crate root.
fn crate_paths(here: &[String], text: &str) -> Vec<(usize, Vec<String>)> {
    let s: Vec<char> = strip(text).chars().collect();
    let inline = inline_modules(&s);
    let mut found = Vec::new();
    let mut i = 0;
    while i < s.len() {
        let boundary = i == 0 || !(s[i - 1].is_alphanumeric() || s[i - 1] == '_');
        let keyword = ["crate", "super"]
            .into_iter()
            .find(|k| s[i..].starts_with(&k.chars().collect::<Vec<_>>()));
        let Some(keyword) = keyword.filter(|_| boundary) else {
            i += 1;
            continue;
        };
        let mut j = i + keyword.len();
        while j < s.len() && s[j].is_whitespace() {
            j += 1;
        }
        let preceded_by_path = s[..i]
            .iter()
            .rev()
            .find(|c| !c.is_whitespace())
            .is_some_and(|&c| c == ':');
        if !(s.get(j) == Some(&':') && s.get(j + 1) == Some(&':')) || preceded_by_path {
            i = j.max(i + 1);
            continue;
        }
        let line = s[..i].iter().filter(|&&c| c == '\n').count() + 1;
        let mut module: Vec<String> = here.to_vec();
        module.extend(
            inline
                .iter()
                .filter(|(start, end, _)| (*start..*end).contains(&i))
                .map(|(_, _, name)| name.clone()),
        );
        let (paths, end) = parse_tree(&s, j + 2);
        for path in paths {
            let target = if keyword == "crate" {
                path
            } else {
                let mut base = module[..module.len().saturating_sub(1)].to_vec();
                let mut rest = path.as_slice();
                while rest.first().is_some_and(|p| p == "super") {
                    base.pop();
                    rest = &rest[1..];
                }
                base.extend(rest.iter().cloned());
                base
            };
            found.push((line, target));
        }
        i = end.max(i + 1);
    }
    found
}

/// Every `.rs` file under `dir`, sorted.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut pending = vec![dir.to_path_buf()];
    while let Some(d) = pending.pop() {
        for entry in fs::read_dir(&d).expect("src/ is readable") {
            let path = entry.expect("a directory entry").path();
            if path.is_dir() {
                pending.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

/// One message per import that runs from a lower layer to a higher one, per top-level
/// module that has no layer, and the top-level import graph.
fn violations(src: &Path) -> (Vec<String>, BTreeMap<String, BTreeSet<String>>) {
    let mut problems = Vec::new();
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for file in rust_files(src) {
        let relative = file.strip_prefix(src).expect("under src/");
        let here = module_of(relative);
        let Some(top) = here.first() else {
            continue; // the crate root may name every layer
        };
        let text = fs::read_to_string(&file).expect("a source file is UTF-8");
        let Some(own) = layer_of(top) else {
            problems.push(format!(
                "src/{}: module `{top}` has no layer; add it to LAYERS here and to docs/architecture.md (Layers)",
                relative.display()
            ));
            continue;
        };
        for (line, target) in crate_paths(&here, &text) {
            let Some(first) = target.first() else {
                continue;
            };
            if first == top {
                continue;
            }
            graph.entry(top.clone()).or_default().insert(first.clone());
            let allowed = layer_of(first).is_some_and(|layer| layer <= own);
            if !allowed {
                let (to_layer, _) =
                    layer_of(first).map_or(("the crate root", &[][..]), |l| LAYERS[l]);
                problems.push(format!(
                    "src/{}:{line}: `{top}` ({}) imports `crate::{}` ({to_layer}), a higher layer",
                    relative.display(),
                    LAYERS[own].0,
                    target.join("::"),
                ));
            }
        }
    }
    (problems, graph)
}

#[test]
fn no_module_imports_a_higher_layer() {
    let (problems, graph) = violations(&repo_root().join("src"));
    assert!(
        problems.is_empty(),
        "imports against the layers of docs/architecture.md (Layers):\n{}",
        problems.join("\n")
    );
    // The graph must be read at all: the simulation uses the recording stage.
    assert!(
        graph.get("sim").is_some_and(|uses| uses.contains("record")),
        "{graph:?}"
    );
}

#[test]
fn grouped_use_trees_are_expanded() {
    let here = ["sim".to_string(), "simulation".to_string()];
    let paths = crate_paths(
        &here,
        "use crate::{geometry::Obstacle, record::{EventLog, step_time as t}, scenario};",
    );
    let targets: Vec<String> = paths.into_iter().map(|(_, p)| p.join("::")).collect();
    assert_eq!(
        targets,
        [
            "geometry::Obstacle",
            "record::EventLog",
            "record::step_time",
            "scenario"
        ]
    );
}

#[test]
fn super_paths_are_resolved_from_the_file_and_its_inline_modules() {
    let file = [
        "scenario".to_string(),
        "loader".to_string(),
        "checker".to_string(),
    ];
    let text = "use super::super::expect_table::read;\nuse super::Checker;\n\
                mod tests {\n    use super::*;\n    use super::super::Scenario;\n}\n";
    let targets: Vec<(usize, String)> = crate_paths(&file, text)
        .into_iter()
        .map(|(line, p)| (line, p.join("::")))
        .collect();
    assert_eq!(
        targets,
        [
            (1, "scenario::expect_table::read".to_string()),
            (2, "scenario::loader::Checker".to_string()),
            (4, "scenario::loader::checker".to_string()),
            (5, "scenario::loader::Scenario".to_string()),
        ]
    );
}

#[test]
fn inline_paths_count_and_comments_and_strings_do_not() {
    let here = ["physics".to_string(), "physics_systems".to_string()];
    let text = "// use crate::cli::Run;\n/// [`crate::sim::Simulation`]\n\
                let m = \"crate::campaign::x\";\n\
                let t = crate::record::step_time(1, 0.1);\n";
    let targets: Vec<(usize, String)> = crate_paths(&here, text)
        .into_iter()
        .map(|(line, p)| (line, p.join("::")))
        .collect();
    assert_eq!(targets, [(4, "record::step_time".to_string())]);
}

#[test]
fn an_upward_import_is_reported_with_file_and_line() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let src = dir.path();
    fs::create_dir_all(src.join("geometry")).expect("geometry/");
    fs::create_dir_all(src.join("parallel")).expect("parallel/");
    fs::write(src.join("geometry/mod.rs"), "mod shape;\n").expect("write");
    fs::write(
        src.join("geometry/shape.rs"),
        "//! A shape.\n\nuse crate::{model::X, sim::Simulation};\n",
    )
    .expect("write");
    fs::write(src.join("parallel/mod.rs"), "use crate::geometry::Shape;\n").expect("write");
    let (problems, _) = violations(src);
    assert_eq!(problems.len(), 2, "{problems:#?}");
    assert!(
        problems[0].starts_with(
            "src/geometry/shape.rs:3: `geometry` (foundation) imports `crate::model::X`"
        ),
        "{problems:#?}"
    );
    assert!(
        problems[1].contains("`crate::sim::Simulation` (simulation)"),
        "{problems:#?}"
    );
}

#[test]
fn a_module_without_a_layer_is_reported() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    fs::create_dir_all(dir.path().join("unlayered")).expect("unlayered/");
    fs::write(dir.path().join("unlayered/mod.rs"), "").expect("write");
    let (problems, _) = violations(dir.path());
    assert_eq!(problems.len(), 1, "{problems:#?}");
    assert!(
        problems[0].contains("module `unlayered` has no layer"),
        "{problems:#?}"
    );
}
