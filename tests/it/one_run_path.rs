//! `swarmsim run`, `swarmsim sweep` and `swarmsim test` finish a run the same way: one
//! scenario with an `[expect]` table and a run-time warning gives the same summary
//! through each (but for the wall-clock fields), warnings and expectations included; a
//! campaign's `runs/` holds only runs. (Python's `run()` is compared in
//! python/tests/test_run.py.)

use std::collections::BTreeSet;
use std::path::Path;

use serde_json::Value;

use crate::common::swarmsim;

/// A scenario whose every run warns (dt = 0.5 s is stiff at the head-on clearance), with
/// an `[expect]` table that holds and `seed = 1`.
const SCENARIO: &str = include_str!("one_run_path.toml");

/// [`SCENARIO`] with another seed.
fn with_seed(seed: u64) -> String {
    assert!(SCENARIO.contains("\nseed = 1\n"));
    SCENARIO.replace("\nseed = 1\n", &format!("\nseed = {seed}\n"))
}

/// One point, one replicate: the run is the scenario with the campaign's seed for it.
const CAMPAIGN: &str = r#"scenario = "base.toml"
replicates = 1
seed = 11
[[axis]]
key = "controller.p"
values = [0.4]
"#;

/// The summary without the fields that depend on the machine and the moment.
fn summary_without_timing(file: &Path) -> Value {
    let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    let mut summary: Value = serde_json::from_str(&text).expect("valid JSON");
    let map = summary.as_object_mut().expect("an object");
    for key in ["wall_time_s", "robot_steps_per_s"] {
        assert!(map.remove(key).is_some(), "{key} in {}", file.display());
    }
    summary
}

fn names(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .expect("readable directory")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect()
}

fn arg(path: &Path) -> &str {
    path.to_str().expect("a UTF-8 path")
}

#[test]
fn run_sweep_and_test_write_the_same_summary() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let root = dir.path();
    std::fs::write(root.join("base.toml"), SCENARIO).expect("write");
    std::fs::write(root.join("campaign.toml"), CAMPAIGN).expect("write");
    let campaign_out = root.join("campaign");
    let (ok, _, stderr) = swarmsim(&[
        "sweep",
        arg(&root.join("campaign.toml")),
        "--out",
        arg(&campaign_out),
        "--jobs",
        "1",
        "--quiet",
    ]);
    assert!(ok, "{stderr}");
    let runs = campaign_out.join("runs");
    assert_eq!(names(&runs), BTreeSet::from(["r00000".to_string()]));
    let swept = summary_without_timing(&runs.join("r00000/summary.json"));
    let seed = swept["seed"].as_u64().expect("a seed");

    // The same scenario as a file of its own, with the seed the campaign gave the run.
    let file = root.join("same.toml");
    std::fs::write(&file, with_seed(seed)).expect("write");
    let run_out = root.join("run");
    let (ok, _, stderr) = swarmsim(&[
        "run",
        arg(&file),
        "--out",
        arg(&run_out),
        "--threads",
        "1",
        "--quiet",
    ]);
    assert!(ok, "{stderr}");
    assert!(stderr.contains("warning: dt = 0.5 s is"), "{stderr}");
    let ran = summary_without_timing(&run_out.join("summary.json"));
    let summaries = root.join("summaries");
    let (ok, stdout, stderr) = swarmsim(&[
        "test",
        arg(&file),
        "--jobs",
        "1",
        "--summaries",
        arg(&summaries),
    ]);
    assert!(ok, "{stdout}{stderr}");
    let tested = summary_without_timing(&summaries.join("same.summary.json"));

    let warnings = ran["warnings"].as_array().expect("a list");
    assert!(
        warnings.iter().any(|w| w["kind"] == "stiff-time-step"),
        "{ran}"
    );
    let expectations = ran["expectations"].as_array().expect("a list");
    assert_eq!(expectations.len(), 3, "{ran}");
    assert!(expectations.iter().all(|e| e["pass"] == true), "{ran}");
    assert_eq!(swept, ran);
    assert_eq!(tested, ran);
    // Nothing is left beside the run directory but the run.
    assert_eq!(
        names(root),
        [
            "base.toml",
            "campaign",
            "campaign.toml",
            "run",
            "same.toml",
            "summaries"
        ]
        .map(String::from)
        .into()
    );
}

#[test]
fn zero_jobs_are_refused_by_sweep_and_test_alike() {
    let dir = tempfile::tempdir().expect("temporary folder");
    let root = dir.path();
    std::fs::write(root.join("base.toml"), SCENARIO).expect("write");
    std::fs::write(root.join("campaign.toml"), CAMPAIGN).expect("write");
    let (sweep_ok, _, sweep_err) = swarmsim(&[
        "sweep",
        arg(&root.join("campaign.toml")),
        "--out",
        arg(&root.join("campaign")),
        "--jobs",
        "0",
    ]);
    let (test_ok, _, test_err) = swarmsim(&["test", arg(&root.join("base.toml")), "--jobs", "0"]);
    assert!(!sweep_ok && !test_ok);
    let message = "error: --jobs must be at least 1";
    assert!(sweep_err.contains(message), "{sweep_err}");
    assert!(test_err.contains(message), "{test_err}");
    assert!(!root.join("campaign").exists());
}
