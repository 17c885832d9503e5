//! Per-group keys on `[[spawn]]` and `[[robots]]`: each reaches the robots of the entry
//! that sets it and no others, and a bad value is an error naming file, position, key
//! and value.

use std::path::Path;

use swarmsim::control::GroupControl;
use swarmsim::scenario::{ScenarioOverrides, parse_scenario};
use swarmsim::sim::{Simulation, SimulationOptions};
use swarmsim_api::{Robot, RobotDisk};

use crate::common;

/// Two listed robots (the second its own group), a default spawn group and a heavier,
/// larger, faster-regulating one.
const GROUPS: &str = r#"
name = "groups"
[simulation]
dt = 0.01
duration = 0.1
[robot]
radius = 0.1
mass = 1.0
sensing_range = 0.5
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]
[[robots]]
position = [-5.0, 5.0]
[[robots]]
position = [-5.0, 6.0]
radius = 0.2
sensing_range = 0.7
[[spawn]]
kind = "grid"
count = 4
min = [0.0, 0.0]
max = [2.0, 2.0]
min_spacing = 0.5
[[spawn]]
kind = "grid"
count = 3
min = [0.0, 4.0]
max = [3.0, 4.0]
min_spacing = 0.9
group = "heavy"
robot_radius = 0.3
mass = 3.0
k = 2.0
max_speed = 0.5
"#;

fn disks(text: &str) -> (Simulation, Vec<RobotDisk>) {
    let scenario = common::parse(text);
    let mut sim = Simulation::new(
        &scenario,
        &swarmsim::default_plugins(),
        SimulationOptions::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let world = sim.world_mut();
    let mut rows: Vec<(u32, RobotDisk)> = world
        .query::<(&Robot, &RobotDisk)>()
        .iter(world)
        .map(|(r, d)| (r.id, *d))
        .collect();
    rows.sort_by_key(|r| r.0);
    (sim, rows.into_iter().map(|(_, d)| d).collect())
}

#[test]
fn each_entry_s_keys_reach_its_robots_and_no_others() {
    let scenario = common::parse(GROUPS);
    let names: Vec<&str> = scenario.groups.iter().map(|g| g.name.as_str()).collect();
    assert_eq!(names, ["default", "robots[1]", "heavy"]);
    let groups: Vec<u32> = scenario.robots.iter().map(|r| r.group).collect();
    assert_eq!(groups, [0, 1, 0, 0, 0, 0, 2, 2, 2]);
    let (mut sim, disks) = disks(GROUPS);
    for (id, disk) in disks.iter().enumerate() {
        let expected = match id {
            1 => (0.2, 1.0, 0.7, 1),
            6..=8 => (0.3, 3.0, 0.5, 2),
            _ => (0.1, 1.0, 0.5, 0),
        };
        assert_eq!(
            (disk.radius, disk.mass, disk.sensing_range, disk.group),
            expected,
            "robot {id}"
        );
    }
    // Gains and limits are per group: the heavy group's alone changed.
    let control = sim.world_mut().resource::<GroupControl>().clone();
    let gains: Vec<(f64, Option<f64>)> = control
        .0
        .iter()
        .map(|c| (c.controller.k, c.limits.max_speed))
        .collect();
    assert_eq!(gains, [(1.0, None), (1.0, None), (2.0, Some(0.5))]);
    assert_eq!(control.0[1].controller.field.sensing_range, 0.7);
}

#[test]
fn a_file_without_per_group_keys_has_one_group_and_no_group_table() {
    let text = GROUPS
        .replace("radius = 0.2\nsensing_range = 0.7\n", "")
        .replace(
            "group = \"heavy\"\nrobot_radius = 0.3\nmass = 3.0\nk = 2.0\nmax_speed = 0.5\n",
            "",
        );
    let scenario = common::parse(&text);
    assert_eq!(scenario.groups.len(), 1);
    assert!(!scenario.heterogeneous());
    let (mut sim, disks) = disks(&text);
    assert!(disks.iter().all(|d| d.group == 0 && d.radius == 0.1));
    assert!(sim.world_mut().get_resource::<GroupControl>().is_none());
}

#[test]
fn groups_of_the_shared_gains_and_mass_run_the_shared_control_path() {
    // Robot 1 differs in radius and sensing range only, but its sensing range is its
    // potential field's, so keep that shared: then only radii (and a drive) differ.
    let shared = GROUPS
        .replace("sensing_range = 0.7\n", "")
        .replace("mass = 3.0\nk = 2.0\nmax_speed = 0.5\n", "");
    let drives = shared.replace(
        "group = \"heavy\"\n",
        "group = \"heavy\"\nkinematics = \"differential-drive\"\nwheel_base = 0.2\nmax_wheel_speed = 0.3\n",
    );
    for text in [&shared, &drives] {
        let scenario = common::parse(text);
        assert!(scenario.heterogeneous(), "{text}");
        let (mut sim, disks) = disks(text);
        assert_eq!(disks[1].radius, 0.2);
        assert_eq!(disks[6].radius, 0.3);
        assert!(sim.world_mut().get_resource::<GroupControl>().is_none());
    }
    // One group's mass alone keeps the per-group path (the force is its own mass times
    // the acceleration), as does one group's gain.
    for extra in ["mass = 3.0\n", "k_r = 0.1\n", "max_speed = 0.5\n"] {
        let text = shared.replace(
            "group = \"heavy\"\n",
            &format!("group = \"heavy\"\n{extra}"),
        );
        let (mut sim, _) = disks(&text);
        assert!(
            sim.world_mut().get_resource::<GroupControl>().is_some(),
            "{extra}"
        );
    }
}

/// The error `text` gives, as printed.
fn error(text: &str) -> String {
    parse_scenario(
        Path::new("groups.toml"),
        text.to_string(),
        ScenarioOverrides::default(),
    )
    .map(|_| ())
    .expect_err("the file must be rejected")
    .to_string()
}

/// `GROUPS` with `line` replaced; the error must name the file and `line`'s position,
/// `key`, the value as written and `says`.
fn rejects(line: &str, replacement: &str, key: &str, value: &str, says: &str) {
    assert!(GROUPS.contains(line), "{line:?}");
    let text = GROUPS.replacen(line, replacement, 1);
    let row = text
        .lines()
        .position(|l| l == replacement.lines().last().unwrap())
        .unwrap()
        + 1;
    let message = error(&text);
    for part in [
        format!("groups.toml:{row}:"),
        format!("`{key}`"),
        format!("= {value}"),
        says.to_string(),
    ] {
        assert!(message.contains(&part), "{part:?} not in {message}");
    }
}

#[test]
fn bad_per_group_values_name_file_position_key_and_value() {
    rejects(
        "mass = 3.0",
        "mass = -3.0",
        "spawn[1].mass",
        "-3.0",
        "greater than zero",
    );
    rejects(
        "radius = 0.2",
        "radius = 0.0",
        "robots[1].radius",
        "0.0",
        "greater than zero",
    );
    rejects(
        "sensing_range = 0.7",
        "sensing_range = inf",
        "robots[1].sensing_range",
        "inf",
        "finite",
    );
    rejects(
        "k = 2.0",
        "k = 0.0",
        "spawn[1].k",
        "0.0",
        "greater than zero",
    );
    rejects(
        "max_speed = 0.5",
        "max_speed = -1.0",
        "spawn[1].max_speed",
        "-1.0",
        "greater than zero",
    );
    rejects(
        "group = \"heavy\"",
        "group = \"a b\"",
        "spawn[1].group",
        "\"a b\"",
        "ASCII letters",
    );
}

#[test]
fn spacing_is_checked_against_the_group_s_own_radius() {
    // 0.5 m clears two 0.2 m robots but not two 0.3 m ones.
    let text = GROUPS.replacen("robot_radius = 0.3", "robot_radius = 0.45", 1);
    let message = error(&text);
    assert!(
        message.contains("`spawn[1].min_spacing`") && message.contains("2r = 0.9"),
        "{message}"
    );
}

#[test]
fn one_group_name_with_different_values_is_an_error() {
    let text = GROUPS.replacen(
        "min_spacing = 0.5\n",
        "min_spacing = 0.5\ngroup = \"heavy\"\n",
        1,
    );
    // spawn[0] names "heavy" first with the defaults; spawn[1] then differs.
    let message = error(&text);
    assert!(
        message.contains("`spawn[1].group`")
            && message.contains("names a group whose robots differ"),
        "{message}"
    );
    // It names each value that differs, and only those.
    for difference in [
        "`radius` = 0.3 (earlier: 0.1)",
        "`mass` = 3.0 (earlier: 1.0)",
        "`k` = 2.0 (earlier: 1.0)",
        "`max_speed` = 0.5 (earlier: none)",
    ] {
        assert!(message.contains(difference), "{difference}: {message}");
    }
    assert!(!message.contains("sensing_range"), "{message}");
}

#[test]
fn a_small_robot_may_start_closer_to_a_large_one_than_two_large_ones_could() {
    // Centres 0.35 m apart: clear for radii 0.1 + 0.2 = 0.3, not for 2 x 0.2.
    let text = GROUPS.replacen("position = [-5.0, 6.0]", "position = [-5.0, 5.35]", 1);
    assert!(common::parse(&text).heterogeneous());
    let touching = text.replacen("position = [-5.0, 5.35]", "position = [-5.0, 5.29]", 1);
    let message = error(&touching);
    assert!(
        message.contains("`robots[1].position`") && message.contains("the sum of their radii 0.3"),
        "{message}"
    );
}
