//! `[expect]` keys of robot groups: `groups.<name>.<key>` for each group's entry of the
//! summary's `groups` array and `navigation.groups.<name>.<key>` for its navigation
//! metrics, declared before a run exactly as a real summary has them, checked by
//! `swarmsim test` (pass and fail), and refused with the file, line and column of the key
//! when the group does not exist.

use crate::common;

// Three robots of group 0 (`default`) and two of group `large`, each with a goal.
use crate::groups_outputs::GROUPS_GOALS as GROUPS;

#[test]
fn declared_group_keys_are_the_group_keys_of_a_real_summary() {
    let scenario = common::parse(GROUPS);
    let (measured, declared) =
        crate::expect_summary_keys::measured_and_declared(&scenario, &["default", "large"]);
    assert_eq!(declared.available, measured);
    for key in [
        "groups.default.min_robot_gap",
        "groups.large.collisions.robot_robot",
        "groups.large.trapped",
        "groups.default.analytic_robot_robot",
        "navigation.groups.large.arrived",
        "navigation.groups.default.time_to_goal.max",
    ] {
        assert!(declared.available.contains(key), "{key}");
    }
}

/// `GROUPS` with the `[expect]` lines `expect`, written to `dir/groups.toml`.
fn with_expect(dir: &std::path::Path, expect: &str) -> String {
    let file = dir.join("groups.toml");
    std::fs::write(&file, format!("{GROUPS}[expect]\n{expect}")).unwrap();
    file.to_str().unwrap().to_string()
}

#[test]
fn swarmsim_test_checks_group_keys_and_fails_a_group_that_misses() {
    let dir = tempfile::tempdir().unwrap();
    let passing = "\"groups.default.robots\" = 3\n\"groups.large.collisions.robot_robot\" = 0\n\"groups.large.trapped\" = 0\n\"groups.default.analytic_robot_robot\" = { max = 0 }\n\"navigation.groups.large.arrived\" = 2\n";
    let file = with_expect(dir.path(), passing);
    let (ok, stdout, stderr) = common::swarmsim(&["test", &file]);
    assert!(ok, "{stdout}{stderr}");
    // The large group's robots arrive, but not three of them.
    let file = with_expect(
        dir.path(),
        "\"groups.default.robots\" = 3\n\"navigation.groups.large.arrived\" = 3\n",
    );
    let (ok, stdout, stderr) = common::swarmsim(&["test", &file]);
    let output = format!("{stdout}{stderr}");
    assert!(!ok, "{output}");
    assert!(
        output.contains("`navigation.groups.large.arrived`"),
        "{output}"
    );
    assert!(output.contains("measured 2"), "{output}");
    assert!(!output.contains("`groups.default.robots`"), "{output}");
}

#[test]
fn a_key_of_a_group_the_scenario_lacks_is_refused_at_its_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let file = with_expect(
        dir.path(),
        "\"groups.default.robots\" = 3\n\"groups.huge.min_gap\" = { min = 0.0 }\n",
    );
    let lines = GROUPS.lines().count();
    for args in [vec!["check", file.as_str()], vec!["test", file.as_str()]] {
        let (ok, stdout, stderr) = common::swarmsim(&args);
        let output = format!("{stdout}{stderr}");
        assert!(!ok, "{args:?}: {output}");
        let at = format!("{file}:{}:1: `expect.groups.huge.min_gap`", lines + 3);
        assert!(output.contains(&at), "{args:?}: {output}");
        assert!(output.contains("groups.default.min_gap"), "{output}");
    }
}
