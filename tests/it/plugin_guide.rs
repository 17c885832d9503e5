//! The plugin guide (plugins/README.md) followed literally: its files, taken from the
//! guide's fenced blocks that name a path (```` ```toml Cargo.toml ````), become a new
//! crate in a temporary directory outside the repository, depending on this
//! repository's crates by absolute path, and it must compile. A guide that no longer
//! compiles fails here.
//!
//! Cargo resolves the crate's manifest offline against a copy of the repository's
//! `Cargo.lock` (`cargo metadata`: the `[package]` section, the edition, the path
//! dependencies, the targets). Its sources are then compiled by rustc, in check mode,
//! against the `swarmsim` and `swarmsim-api` libraries this test binary was linked
//! with, which `cargo test` has just built: a `cargo check` of the crate would first
//! check every dependency again (check artifacts are not build artifacts; on a clean
//! clone that is over a minute of both cores). When that fast path cannot be taken (the
//! manifest asks for features or other crates, or no built library fits), or when it
//! fails, `cargo check` of the crate decides, so an error is always cargo's.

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
    let manifest = resolved_manifest(dir.path());
    if let Some(plan) = CheckPlan::of(&manifest)
        && checks_against_built_libraries(dir.path(), &plan)
    {
        return;
    }
    cargo_check(dir.path());
}

/// `cargo metadata` of the crate in `dir`: the manifest parsed and its dependencies
/// resolved offline, or the test fails with cargo's message.
///
/// The resolve is filtered to the host platform: without the filter cargo reads the
/// manifest of every package in the lock file, other platforms' too (`anstyle-wincon`
/// for Windows terminals), and a fresh machine's `cargo test` has downloaded only the
/// host's.
fn resolved_manifest(dir: &Path) -> serde_json::Value {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let host = host_triple();
    let output = Command::new(cargo)
        .current_dir(dir)
        .args(["metadata", "--offline", "--format-version", "1"])
        .args(["--filter-platform", &host])
        .output()
        .expect("run cargo metadata");
    assert!(
        output.status.success(),
        "cargo does not accept the guide's Cargo.toml:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let metadata: serde_json::Value =
        serde_json::from_slice(&output.stdout).expect("cargo metadata prints JSON");
    let root_id = metadata["resolve"]["root"].clone();
    metadata["packages"]
        .as_array()
        .expect("packages")
        .iter()
        .find(|p| p["id"] == root_id)
        .expect("the guide's package")
        .clone()
}

/// The target triple rustc builds for by default (`rustc -vV`'s `host:` line).
fn host_triple() -> String {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let output = Command::new(rustc)
        .arg("-vV")
        .output()
        .expect("run rustc -vV");
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .find_map(|l| l.strip_prefix("host: "))
        .expect("rustc -vV names its host")
        .trim()
        .to_string()
}

/// How to compile the guide's crate with rustc: what cargo would pass it.
struct CheckPlan {
    /// The package's name and version, which cargo gives rustc (and derive macros such
    /// as bevy's read) in the environment.
    package: (String, String),
    edition: String,
    /// The library's crate name and source file.
    lib: (String, PathBuf),
    /// The binaries' source files.
    bins: Vec<PathBuf>,
}

impl CheckPlan {
    /// The plan for `package` (from `cargo metadata`), or `None` when rustc alone
    /// would not do what cargo does: any dependency other than `swarmsim` and
    /// `swarmsim-api` with their default features, or a target other than one library
    /// and binaries (a build script, say).
    fn of(package: &serde_json::Value) -> Option<Self> {
        let mut names: Vec<&str> = Vec::new();
        for dep in package["dependencies"].as_array()? {
            let plain = dep["kind"].is_null()
                && dep["rename"].is_null()
                && dep["uses_default_features"] == true
                && dep["features"].as_array().is_some_and(Vec::is_empty)
                && dep["optional"] == false;
            if !plain {
                return None;
            }
            names.push(dep["name"].as_str()?);
        }
        names.sort_unstable();
        if names != ["swarmsim", "swarmsim-api"] || !package["features"].as_object()?.is_empty() {
            return None;
        }
        let (mut lib, mut bins) = (None, Vec::new());
        for target in package["targets"].as_array()? {
            let src = PathBuf::from(target["src_path"].as_str()?);
            match target["kind"].as_array()?.as_slice() {
                [kind] if kind == "lib" && lib.is_none() => {
                    lib = Some((target["name"].as_str()?.replace('-', "_"), src));
                }
                [kind] if kind == "bin" => bins.push(src),
                _ => return None,
            }
        }
        Some(Self {
            package: (
                package["name"].as_str()?.to_string(),
                package["version"].as_str()?.to_string(),
            ),
            edition: package["edition"].as_str()?.to_string(),
            lib: lib?,
            bins,
        })
    }
}

/// Every `lib<name>-*.rlib` in `deps` with its modification time, newest first.
fn built_libraries(deps: &Path, name: &str) -> Vec<(std::time::SystemTime, PathBuf)> {
    let prefix = format!("lib{name}-");
    let mut found: Vec<(std::time::SystemTime, PathBuf)> = fs::read_dir(deps)
        .into_iter()
        .flatten()
        .flatten()
        .filter(|e| {
            let file = e.file_name();
            let file = file.to_string_lossy();
            file.starts_with(&prefix) && file.ends_with(".rlib")
        })
        .filter_map(|e| Some((e.metadata().ok()?.modified().ok()?, e.path())))
        .collect();
    found.sort_by_key(|f| std::cmp::Reverse(f.0));
    found
}

/// Compiles the guide's crate with rustc in check mode against the `swarmsim` library
/// this test binary was linked with (the newest one built before it, in its own
/// `deps/`), trying each built `swarmsim-api` until one is the library that `swarmsim`
/// was built with; `true` when the crate compiles.
fn checks_against_built_libraries(dir: &Path, plan: &CheckPlan) -> bool {
    let exe = std::env::current_exe().expect("the test binary");
    let Some(deps) = exe.parent() else {
        return false;
    };
    let Some(linked) = exe.metadata().and_then(|m| m.modified()).ok() else {
        return false;
    };
    let Some((built, swarmsim)) = built_libraries(deps, "swarmsim")
        .into_iter()
        .find(|(time, _)| *time <= linked)
    else {
        return false;
    };
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = dir.join("check-out");
    fs::create_dir_all(&out).expect("an output directory");
    let compile = |api: &Path, crate_type: &str, src: &Path, lib: Option<&Path>| {
        let mut command = Command::new(&rustc);
        command
            .current_dir(dir)
            // What cargo sets; the test's own values name the repository.
            .env("CARGO_MANIFEST_DIR", dir)
            .env("CARGO_MANIFEST_PATH", dir.join("Cargo.toml"))
            .env("CARGO_PKG_NAME", &plan.package.0)
            .env("CARGO_PKG_VERSION", &plan.package.1)
            .env("CARGO_CRATE_NAME", &plan.lib.0)
            .args(["--edition", &plan.edition, "--crate-type", crate_type])
            .args([
                "--crate-name",
                &plan.lib.0,
                "--emit=metadata",
                "--error-format=short",
            ])
            .arg("-L")
            .arg(format!("dependency={}", deps.display()))
            .arg("--extern")
            .arg(format!("swarmsim={}", swarmsim.display()))
            .arg("--extern")
            .arg(format!("swarmsim_api={}", api.display()))
            .arg("--out-dir")
            .arg(&out)
            .arg(src);
        if let Some(lib) = lib {
            command
                .arg("--extern")
                .arg(format!("{}={}", plan.lib.0, lib.display()));
        }
        command.output().is_ok_and(|o| o.status.success())
    };
    let rmeta = out.join(format!("lib{}.rmeta", plan.lib.0));
    built_libraries(deps, "swarmsim_api")
        .into_iter()
        .filter(|(time, _)| *time <= built)
        .any(|(_, api)| {
            compile(&api, "lib", &plan.lib.1, None)
                && plan
                    .bins
                    .iter()
                    .all(|bin| compile(&api, "bin", bin, Some(&rmeta)))
        })
}

/// `cargo check` of the crate in `dir`, in the release profile and into the
/// repository's own `target/` (`cargo test` holds no lock on it while tests run): the
/// verdict whenever the fast path does not pass.
fn cargo_check(dir: &Path) {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(cargo)
        .current_dir(dir)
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
