//! `[expect]` through the real binary: conditions pass and fail where they should, a
//! failing one names its key and fails `swarmsim test`, unknown keys are rejected at load
//! time with the available ones listed, `run` records the outcomes without changing its
//! exit code, and `--bless` round-trips with comments intact.

use std::path::Path;

use serde_json::Value;

use crate::common;

/// A one-robot scenario that passes a circle at a known gap; `NAME` and `EXPECT` are
/// replaced by each test.
pub const SCENARIO: &str = r#"name = "NAME"

[simulation]
dt = 0.01
duration = 20.0

[controller]
k = 1.0
k_r = 0.5
p = 1.0
v_des = [0.5, 0.0]

[[robots]]
position = [0.0, 0.0]

[[obstacles]]
shape = "circle"
center = [2.5, 0.45]
radius = 0.5

# The promises.
[expect]
EXPECT"#;

/// Writes `text` to `dir/relative` (creating directories) and returns the path.
pub fn write(dir: &Path, relative: &str, text: &str) -> std::path::PathBuf {
    let path = dir.join(relative);
    std::fs::create_dir_all(path.parent().expect("parent")).expect("dirs");
    std::fs::write(&path, text).expect("write scenario");
    path
}

fn scenario(dir: &Path, expect: &str) -> String {
    let path = write(
        dir,
        "s.toml",
        &SCENARIO.replace("NAME", "probe").replace("EXPECT", expect),
    );
    path.to_str().expect("utf-8").to_string()
}

/// The measured summary of the probe scenario.
fn measured() -> Value {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = scenario(dir.path(), "converged = 1\n");
    let out = dir.path().join("run");
    let (ok, _, stderr) = common::swarmsim(&[
        "run",
        &file,
        "--out",
        out.to_str().expect("utf-8"),
        "--quiet",
    ]);
    assert!(ok, "{stderr}");
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary"))
        .expect("json")
}

fn test_passes(expect: &str) -> (bool, String) {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = scenario(dir.path(), expect);
    let (ok, stdout, stderr) = common::swarmsim(&["test", &file]);
    (ok, format!("{stdout}{stderr}"))
}

#[test]
fn each_condition_form_passes_and_fails_on_a_real_run() {
    let summary = measured();
    let gap = summary["min_gap"].as_f64().expect("a gap was measured");
    let steps = summary["steps"].as_u64().expect("steps");
    assert!(gap > 0.0 && gap < 0.5, "{gap}");
    let cases: Vec<(String, bool)> = vec![
        ("\"collisions.robot_obstacle\" = 0".into(), true),
        ("\"collisions.robot_obstacle\" = 1".into(), false),
        (format!("steps = {steps}"), true),
        (format!("steps = {}", steps + 1), false),
        ("\"trapped.count\" = { max = 0 }".into(), true),
        ("\"trapped.count\" = { min = 1 }".into(), false),
        // Bounds and tolerances at the measured value itself: inclusive.
        (
            format!("min_gap = {{ min = {gap:?}, max = {gap:?} }}"),
            true,
        ),
        (format!("min_gap = {{ min = {:?} }}", gap.next_up()), false),
        (
            format!("min_gap = {{ max = {:?} }}", gap.next_down()),
            false,
        ),
        (
            format!("min_gap = {{ value = {:?}, abs = 0.0 }}", gap),
            true,
        ),
        (
            format!("min_gap = {{ value = {:?}, abs = 1e-3 }}", gap + 2e-3),
            false,
        ),
        (
            format!("min_gap = {{ value = {:?}, abs = 1e-3 }}", gap + 5e-4),
            true,
        ),
        (
            format!("min_gap = {{ value = {:?}, rel = 0.5 }}", gap * 1.9),
            true,
        ),
        (
            format!("min_gap = {{ value = {:?}, rel = 0.1 }}", gap * 1.5),
            false,
        ),
        (format!("min_gap = {:?}", gap), true),
        (format!("min_gap = {:?}", gap.next_up()), false),
        // The trapped count nested as a dotted key, and a sub-table.
        ("trapped.count = { max = 2 }".into(), true),
        ("[expect.collisions]\nrobot_robot = 0".into(), true),
        ("[expect.collisions]\nrobot_robot = 3".into(), false),
    ];
    for (expect, should_pass) in cases {
        let (ok, output) = test_passes(&format!("{expect}\n"));
        assert_eq!(ok, should_pass, "`{expect}`:\n{output}");
    }
}

#[test]
fn a_failing_expectation_exits_non_zero_and_names_the_key() {
    let (ok, output) = test_passes("\"collisions.robot_obstacle\" = 0\nconverged = 7\n");
    assert!(!ok, "{output}");
    assert!(output.contains("FAIL  probe"), "{output}");
    assert!(output.contains("`converged`"), "{output}");
    assert!(output.contains("expected = 7"), "{output}");
    assert!(output.contains("measured 1"), "{output}");
    assert!(!output.contains("`collisions.robot_obstacle`"), "{output}");
}

#[test]
fn unknown_keys_are_rejected_at_load_time_with_the_available_keys() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = scenario(dir.path(), "converged = 1\ncollisions.robot_obstacl = 0\n");
    for args in [
        vec!["run", file.as_str(), "--out", "/nonexistent/never"],
        vec!["check", file.as_str()],
        vec!["test", file.as_str()],
    ] {
        let (ok, stdout, stderr) = common::swarmsim(&args);
        let output = format!("{stdout}{stderr}");
        assert!(!ok, "{args:?}: {output}");
        let at = format!("{file}:24:12: `expect.collisions.robot_obstacl`");
        assert!(output.contains(&at), "{args:?}: {output}");
        assert!(output.contains("available keys: "), "{output}");
        for key in [
            "collisions.robot_obstacle",
            "trapped.count",
            "min_gap",
            "final_velocity_error_max",
        ] {
            assert!(output.contains(key), "{key} listed: {output}");
        }
    }
    // A plugin's key without the plugin, or a goal metric without goals: the message
    // names the table that would add it.
    for (key, table) in [
        ("flocking.components", "[plugins.flocking]"),
        ("navigation.arrived", "[goals]"),
    ] {
        let file = scenario(dir.path(), &format!("\"{key}\" = 1\n"));
        let (ok, _, stderr) = common::swarmsim(&["check", &file]);
        assert!(!ok);
        assert!(
            stderr.contains(&format!("`expect.{key}`"))
                && stderr.contains(&format!("needs a {table} table")),
            "{stderr}"
        );
    }
    // A malformed condition: named with its position.
    let file = scenario(dir.path(), "min_gap = { min = 0.3, max = 0.1 }\n");
    let (ok, _, stderr) = common::swarmsim(&["check", &file]);
    assert!(!ok);
    assert!(
        stderr.contains(":23:30: `expect.min_gap.max` = 0.1: must be at least `min`"),
        "{stderr}"
    );
    let file = scenario(dir.path(), "min_gap = { value = 0.3, tol = 0.1 }\n");
    let (_, _, stderr) = common::swarmsim(&["check", &file]);
    assert!(
        stderr.contains("`expect.min_gap.tol`: unknown condition key"),
        "{stderr}"
    );
}

#[test]
fn run_records_each_condition_in_the_summary_and_keeps_its_exit_code() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = scenario(dir.path(), "converged = 1\nmin_gap = { min = 5.0 }\n");
    let out = dir.path().join("run");
    let (ok, stdout, stderr) =
        common::swarmsim(&["run", &file, "--out", out.to_str().expect("utf-8")]);
    assert!(ok, "a failed expectation does not fail `run`: {stderr}");
    assert!(
        stdout.contains("expectations: 1 of 2 hold (failed: min_gap)"),
        "{stdout}"
    );
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary"))
            .expect("json");
    let outcomes = summary["expectations"].as_array().expect("expectations");
    assert_eq!(outcomes.len(), 2);
    assert_eq!(outcomes[0]["key"], "converged");
    assert_eq!(outcomes[0]["condition"], "= 1");
    assert_eq!(outcomes[0]["measured"], 1);
    assert_eq!(outcomes[0]["pass"], true);
    assert_eq!(outcomes[1]["key"], "min_gap");
    assert_eq!(outcomes[1]["expected"], serde_json::json!({ "min": 5.0 }));
    assert_eq!(outcomes[1]["measured"], summary["min_gap"]);
    assert_eq!(outcomes[1]["pass"], false);
}

#[test]
fn bless_rewrites_values_keeps_comments_and_then_the_test_passes() {
    let dir = tempfile::tempdir().expect("temp dir");
    let expect = "\"collisions.robot_obstacle\" = 3   # none, ever\n\
                  \"trapped.count\" = { max = 2 }     # satisfied: kept\n\
                  min_gap = { min = 0.49 }          # violated: widened\n\
                  # the step count, exact\n\
                  steps = 5\n\
                  final_velocity_error_max = { value = 9.0, abs = 1e-3 }\n";
    let file = scenario(dir.path(), expect);
    let before = std::fs::read_to_string(&file).expect("scenario");
    let (ok, _) = (common::swarmsim(&["test", &file]).0, ());
    assert!(!ok, "fails before blessing");
    let (ok, stdout, stderr) = common::swarmsim(&["test", &file, "--bless"]);
    assert!(ok, "blessed conditions hold: {stdout}{stderr}");
    let after = std::fs::read_to_string(&file).expect("scenario");
    let summary = measured();
    let gap = summary["min_gap"].as_f64().expect("gap");
    let error = summary["final_velocity_error_max"].as_f64().expect("error");
    // Everything outside the rewritten numbers is byte for byte the same.
    let expected = before
        .replace("= 3   # none", "= 0   # none")
        .replace("{ min = 0.49 }", &format!("{{ min = {gap:?} }}"))
        .replace("steps = 5", "steps = 2000")
        .replace("value = 9.0", &format!("value = {error:?}"));
    assert_eq!(after, expected);
    for comment in [
        "# The promises.",
        "# none, ever",
        "# satisfied: kept",
        "# the step count, exact",
    ] {
        assert!(after.contains(comment), "{comment}");
    }
    // The diff names what changed, and only that.
    assert!(
        stdout.contains("\n-steps = 5\n") && stdout.contains("\n+steps = 2000\n"),
        "{stdout}"
    );
    assert!(!stdout.contains("-\"trapped.count\""), "{stdout}");
    let (ok, stdout, _) = common::swarmsim(&["test", &file]);
    assert!(ok, "{stdout}");
    // Blessing again changes nothing.
    let (ok, stdout, _) = common::swarmsim(&["test", &file, "--bless"]);
    assert!(ok && !stdout.contains("+++"), "{stdout}");
    assert_eq!(std::fs::read_to_string(&file).expect("scenario"), after);
}

#[test]
fn test_takes_directories_skips_files_without_expect_and_filters() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(
        dir.path(),
        "a/one.toml",
        &SCENARIO
            .replace("NAME", "one")
            .replace("EXPECT", "converged = 1\n"),
    );
    write(
        dir.path(),
        "a/b/two.toml",
        &SCENARIO
            .replace("NAME", "two")
            .replace("EXPECT", "converged = 0\n"),
    );
    write(
        dir.path(),
        "plain.toml",
        &SCENARIO
            .replace("NAME", "plain")
            .replace("\n# The promises.\n[expect]\nEXPECT", ""),
    );
    let root = dir.path().to_str().expect("utf-8");
    let (ok, stdout, _) = common::swarmsim(&["test", root, "--jobs", "2"]);
    assert!(!ok, "{stdout}");
    assert!(stdout.contains("pass  one"), "{stdout}");
    assert!(stdout.contains("FAIL  two"), "{stdout}");
    assert!(!stdout.contains("plain"), "{stdout}");
    assert!(
        stdout.contains("1 passed, 1 failed, of 2 scenarios (1 without [expect] skipped)"),
        "{stdout}"
    );
    let (ok, stdout, _) = common::swarmsim(&["test", root, "--filter", "one"]);
    assert!(ok, "{stdout}");
    assert!(!stdout.contains("two"), "{stdout}");
    let (ok, _, stderr) = common::swarmsim(&["test", root, "--filter", "nothing-matches"]);
    assert!(!ok);
    assert!(
        stderr.contains("no scenario with an [expect] table matching `nothing-matches`"),
        "{stderr}"
    );
    let (ok, _, stderr) = common::swarmsim(&["test", "no/such/dir"]);
    assert!(
        !ok && stderr.contains("no/such/dir: no such file or directory"),
        "{stderr}"
    );
}
