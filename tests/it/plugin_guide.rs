//! The plugin guide (plugins/README.md) followed literally: its files, taken from the
//! guide's fenced blocks that name a path (```` ```toml Cargo.toml ````), become a new
//! crate in a temporary directory outside the repository, depending on this
//! repository's crates by absolute path, and `cargo check` accepts it. A guide that no
//! longer compiles fails here.
//!
//! The crate is checked offline against a copy of the repository's `Cargo.lock`, in the
//! release profile and into the repository's own `target/`: `cargo test` holds no lock on
//! it while tests run, and the dependencies' check artifacts that `cargo clippy --release`
//! left there are reused, so the check costs seconds rather than a build of every
//! dependency.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The repository's root.
fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The files the guide's reader creates, in the order they appear.
const GUIDE_FILES: [&str; 4] = ["Cargo.toml", "src/lib.rs", "src/main.rs", "drag.toml"];

/// Where the guide says swarmsim is: a clone beside the reader's crate.
const GUIDE_SWARMSIM_PATH: &str = "\"../swarmsim";

/// Every fenced block whose info string is a language and a path, as (path, contents).
fn files_in_guide(guide: &str) -> Vec<(String, String)> {
    let mut files = Vec::new();
    let mut open: Option<(String, String)> = None;
    for line in guide.lines() {
        match open.as_mut() {
            None => {
                let Some(info) = line.strip_prefix("```") else {
                    continue;
                };
                let mut words = info.split_whitespace();
                if let (Some(_language), Some(path)) = (words.next(), words.next()) {
                    open = Some((path.to_string(), String::new()));
                }
            }
            Some(_) if line.starts_with("```") => {
                files.push(open.take().expect("an open block"));
            }
            Some((_, contents)) => {
                contents.push_str(line);
                contents.push('\n');
            }
        }
    }
    assert!(open.is_none(), "the guide ends inside a fenced block");
    files
}

/// Writes the guide's files under `dir`, with the guide's `../swarmsim` paths pointing at
/// this repository.
fn write_crate(dir: &Path, files: &[(String, String)]) {
    let repository = root().to_str().expect("a UTF-8 path").to_string();
    for (path, contents) in files {
        let contents = if path == "Cargo.toml" {
            assert!(
                contents.contains(GUIDE_SWARMSIM_PATH),
                "the guide's Cargo.toml no longer names {GUIDE_SWARMSIM_PATH}: update this test"
            );
            contents.replace(GUIDE_SWARMSIM_PATH, &format!("\"{repository}"))
        } else {
            contents.clone()
        };
        let target = dir.join(path);
        fs::create_dir_all(target.parent().expect("a parent")).expect("create a directory");
        fs::write(&target, contents).expect("write a guide file");
    }
    fs::copy(root().join("Cargo.lock"), dir.join("Cargo.lock")).expect("copy Cargo.lock");
}

#[test]
fn the_guide_names_every_file_of_its_crate() {
    let guide = fs::read_to_string(root().join("plugins/README.md")).expect("the guide");
    let paths: Vec<String> = files_in_guide(&guide).into_iter().map(|f| f.0).collect();
    assert_eq!(
        paths, GUIDE_FILES,
        "the guide's files changed: update GUIDE_FILES"
    );
}

#[test]
fn the_plugin_guide_builds_when_followed_literally() {
    let guide = fs::read_to_string(root().join("plugins/README.md")).expect("the guide");
    let files = files_in_guide(&guide);
    let dir = tempfile::tempdir().expect("a temporary directory");
    assert!(
        !dir.path().starts_with(root()),
        "the crate must live outside the repository"
    );
    write_crate(dir.path(), &files);
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(cargo)
        .current_dir(dir.path())
        .args([
            "check",
            "--release",
            "--offline",
            "--quiet",
            "--message-format",
            "short",
            // The repository's release profile, so the check artifacts match its own.
            "--config",
            "profile.release.debug=\"line-tables-only\"",
        ])
        .arg("--target-dir")
        .arg(root().join("target"))
        .output()
        .expect("run cargo check");
    assert!(
        output.status.success(),
        "the guide's crate does not build:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
}
