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

/// A group without goals has no navigation metrics: its `navigation.groups` keys are
/// refused when the scenario is read, not left to fail as "not measured" after the run;
/// the scenario's own key list equals a real summary's.
#[test]
fn a_group_without_goals_has_no_navigation_keys() {
    let without = GROUPS.replacen(
        "group = \"large\"\nrobot_radius = 0.2\ngoal = { rule = \"offset\", offset = [2.0, 0.0] }\n",
        "group = \"large\"\nrobot_radius = 0.2\n",
        1,
    );
    assert_ne!(without, GROUPS, "the large group's goal rule was removed");
    let scenario = common::parse(&without);
    let declared = swarmsim::scenario::summary_keys_of(&scenario, &swarmsim::default_plugins());
    assert!(
        declared
            .available
            .contains("navigation.groups.default.arrived")
    );
    assert!(
        !declared
            .available
            .contains("navigation.groups.large.arrived")
    );
    assert!(declared.available.contains("groups.large.min_robot_gap"));
    let (_, summary) = common::run(&scenario);
    let groups = summary.extras["navigation"]["groups"]
        .as_object()
        .expect("navigation.groups");
    assert_eq!(groups.keys().collect::<Vec<_>>(), ["default"]);
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("groups.toml");
    std::fs::write(
        &file,
        format!("{without}[expect]\n\"navigation.groups.large.arrived\" = 0\n"),
    )
    .unwrap();
    let file = file.to_str().unwrap();
    let lines = without.lines().count();
    for args in [vec!["check", file], vec!["test", file]] {
        let (ok, stdout, stderr) = common::swarmsim(&args);
        let output = format!("{stdout}{stderr}");
        assert!(!ok, "{args:?}: {output}");
        let at = format!(
            "{file}:{}:1: `expect.navigation.groups.large.arrived`",
            lines + 2
        );
        assert!(output.contains(&at), "{args:?}: {output}");
    }
}
