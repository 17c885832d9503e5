//! Every physical size and mass has a lower bound as well as an upper one: lengths from
//! 1e-6 m to 1e6 m, masses from 1e-9 kg to 1e9 kg, by the one shared rule, wherever a
//! scenario or a plugin reads one. Each place is refused with file:line:column, the key
//! and the value.

use std::fs;

use crate::bad_input::position;
use crate::common::swarmsim;
use crate::reliability::edit_in as edit;
use tempfile::TempDir;

/// A valid, short scenario with a listed robot, a spawn group, an obstacle of each shape,
/// an arena and an obstacle field; each case edits one line of it.
const BASE: &str = r#"name = "size-bounds"

[simulation]
dt = 0.01
duration = 0.02
seed = 3
collider_tolerance = 0.0005

[robot]
radius = 0.1
mass = 1.0
sensing_range = 0.5

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]

[arena]
kind = "box"
min = [-20.0, -20.0]
max = [20.0, 20.0]
wall_thickness = 0.2

[[robots]]
position = [-8.0, 0.0]
radius = 0.12
mass = 1.5

[[spawn]]
kind = "grid"
count = 2
min = [-10.0, -10.0]
max = [-8.0, -8.0]
min_spacing = 0.5
jitter = 0.01
robot_radius = 0.11
mass = 2.0
sensing_range = 0.6

[[spawn]]
kind = "disk"
count = 2
center = [10.0, 10.0]
radius = 1.5
min_spacing = 0.6

[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 1.0

[[obstacles]]
shape = "ellipse"
center = [3.0, 0.0]
semi_axes = [1.0, 0.5]

[[obstacles]]
shape = "superellipse"
center = [6.0, 0.0]
semi_axes = [0.8, 0.6]
exponent = 4.0

[[obstacles]]
shape = "box"
center = [0.0, 5.0]
size = [1.0, 2.0]

[[obstacles]]
shape = "segment"
from = [3.0, 5.0]
to = [5.0, 5.0]
thickness = 0.1

[[obstacle_field]]
min = [5.0, -15.0]
max = [15.0, -5.0]
count = 3
min_gap = 0.5
shapes = ["circle"]
size = [0.2, 0.4]
"#;

/// Runs `text` and returns (success, stderr).
fn run(text: &str) -> (bool, String) {
    let dir = TempDir::new().expect("temporary directory");
    let file = dir.path().join("s.toml");
    fs::write(&file, text).expect("write the scenario");
    let out = dir.path().join("out");
    let (ok, _, stderr) = swarmsim(&[
        "run",
        file.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
        "--quiet",
    ]);
    assert!(ok || !out.exists(), "a refused run left {}", out.display());
    (ok, stderr.replace(&file.display().to_string(), "s.toml"))
}

/// `line` of [`BASE`] rewritten by `template` with `value` in place of `{}` is refused
/// at the value's position, naming `key`, the value and `says`.
fn refused(line: &str, template: &str, key: &str, value: &str, says: &str) {
    let new_line = template.replace("{}", value);
    let text = edit(BASE, line, &new_line);
    let (ok, stderr) = run(&text);
    assert!(!ok, "{key} = {value} was accepted");
    let at = position(&text, &new_line, value);
    assert!(
        stderr.contains(&format!("s.toml:{at}: `{key}` = {value}")),
        "{key} = {value}: expected s.toml:{at}: `{key}` = {value}; got:\n{stderr}"
    );
    assert!(
        stderr.contains(says),
        "{key} = {value}: no {says:?} in\n{stderr}"
    );
}

const TOO_SHORT: &str = "too small: lengths must be at least 1e-6 m";
const BAD_MASS: &str = "masses must be between 1e-9 kg and 1e9 kg";

#[test]
fn the_base_scenario_runs() {
    let (ok, stderr) = run(BASE);
    assert!(ok, "{stderr}");
}

/// Every length key of the core scenario, at 1e-300 and just under the bound; the bound
/// itself is accepted.
#[test]
fn tiny_lengths_are_refused_everywhere_they_are_read() {
    let cases: &[(&str, &str, &str)] = &[
        ("radius = 0.1", "radius = {}", "robot.radius"),
        (
            "sensing_range = 0.5",
            "sensing_range = {}",
            "robot.sensing_range",
        ),
        ("radius = 0.12", "radius = {}", "robots[0].radius"),
        (
            "robot_radius = 0.11",
            "robot_radius = {}",
            "spawn[0].robot_radius",
        ),
        (
            "sensing_range = 0.6",
            "sensing_range = {}",
            "spawn[0].sensing_range",
        ),
        ("jitter = 0.01", "jitter = {}", "spawn[0].jitter"),
        (
            "min_spacing = 0.5",
            "min_spacing = {}",
            "spawn[0].min_spacing",
        ),
        ("radius = 1.5", "radius = {}", "spawn[1].radius"),
        ("radius = 1.0", "radius = {}", "obstacles[0].radius"),
        (
            "thickness = 0.1",
            "thickness = {}",
            "obstacles[4].thickness",
        ),
        (
            "wall_thickness = 0.2",
            "wall_thickness = {}",
            "arena.wall_thickness",
        ),
        ("min_gap = 0.5", "min_gap = {}", "obstacle_field[0].min_gap"),
        (
            "collider_tolerance = 0.0005",
            "collider_tolerance = {}",
            "simulation.collider_tolerance",
        ),
    ];
    for (line, template, key) in cases {
        for value in ["1e-300", "9e-7"] {
            refused(line, template, key, value, TOO_SHORT);
        }
    }
}

#[test]
fn tiny_length_pairs_are_refused() {
    let cases: &[(&str, &str, &str, &str)] = &[
        (
            "semi_axes = [1.0, 0.5]",
            "semi_axes = [1.0, {}]",
            "obstacles[1].semi_axes",
            "semi-axes",
        ),
        (
            "semi_axes = [0.8, 0.6]",
            "semi_axes = [{}, 0.6]",
            "obstacles[2].semi_axes",
            "semi-axes",
        ),
        (
            "size = [1.0, 2.0]",
            "size = [{}, 2.0]",
            "obstacles[3].size",
            "side lengths",
        ),
    ];
    for (line, template, key, what) in cases {
        let new_line = template.replace("{}", "1e-300");
        let text = edit(BASE, line, &new_line);
        let (ok, stderr) = run(&text);
        assert!(!ok, "{key} accepted 1e-300");
        let at = position(&text, &new_line, "[");
        assert!(
            stderr.contains(&format!("s.toml:{at}: `{key}` = [")),
            "{key}: {stderr}"
        );
        assert!(
            stderr.contains(&format!("both {what}: each {TOO_SHORT}")),
            "{key}: {stderr}"
        );
    }
    let text = edit(BASE, "size = [0.2, 0.4]", "size = [1e-300, 0.4]");
    let (ok, stderr) = run(&text);
    assert!(!ok);
    assert!(
        stderr.contains("`obstacle_field[0].size`") && stderr.contains("from 1e-6 m to 1e6 m"),
        "{stderr}"
    );
}

#[test]
fn masses_beyond_the_bounds_are_refused() {
    for (line, template, key) in [
        ("mass = 1.0", "mass = {}", "robot.mass"),
        ("mass = 1.5", "mass = {}", "robots[0].mass"),
        ("mass = 2.0", "mass = {}", "spawn[0].mass"),
    ] {
        for value in ["1e-300", "5e-10", "2e9", "1e300"] {
            refused(line, template, key, value, BAD_MASS);
        }
    }
}

#[test]
fn the_bounds_themselves_are_accepted() {
    let text = edit(BASE, "mass = 1.0", "mass = 1e-9");
    let text = edit(&text, "mass = 1.5", "mass = 1e9");
    let text = edit(&text, "jitter = 0.01", "jitter = 1e-6");
    let text = edit(&text, "thickness = 0.1", "thickness = 1e-6");
    let (ok, stderr) = run(&text);
    assert!(ok, "{stderr}");
}

#[test]
fn tiny_controller_lengths_are_refused() {
    for (law, key) in [
        ("orca", "neighbor_dist"),
        ("cbf", "safety_distance"),
        ("social_force", "b"),
    ] {
        let line = format!("{key} = 1e-300");
        let text = edit(
            BASE,
            "v_des = [0.1, 0.0]",
            &format!("v_des = [0.1, 0.0]\nlaw = \"{law}\"\n\n[controller.{law}]\n{line}"),
        );
        let (ok, stderr) = run(&text);
        assert!(!ok, "{law}.{key} accepted 1e-300");
        let at = position(&text, &line, "1e-300");
        assert!(
            stderr.contains(&format!("s.toml:{at}: `controller.{law}.{key}` = 1e-300")),
            "{stderr}"
        );
        assert!(stderr.contains(TOO_SHORT), "{stderr}");
    }
}

/// The transport payload: one robot per attachment, far from everything.
const TRANSPORT: &str = r#"name = "size-bounds-transport"

[simulation]
dt = 0.01
duration = 0.02
seed = 1

[robot]
radius = 0.1
mass = 1.0
sensing_range = 0.5

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]

[plugins.transport]
controller = "p"
kp = 0.5
v_des = [0.1, 0.0]

[plugins.transport.payload]
shape = "disk"
center = [0.0, 0.0]
radius = 0.5
mass = 2.0
attach_angles_deg = [0.0, 180.0]
"#;

#[test]
fn transport_payload_sizes_and_masses_are_bounded() {
    let (ok, stderr) = run(TRANSPORT);
    assert!(ok, "{stderr}");
    let disk = [
        (
            "radius = 0.5",
            "radius = 1e-300",
            "payload.radius",
            TOO_SHORT,
        ),
        ("mass = 2.0", "mass = 1e-300", "payload.mass", BAD_MASS),
        ("mass = 2.0", "mass = 1e12", "payload.mass", BAD_MASS),
    ];
    for (line, new_line, key, says) in disk {
        let text = edit(TRANSPORT, line, new_line);
        let (ok, stderr) = run(&text);
        assert!(!ok, "{new_line} was accepted");
        let value = new_line.split(" = ").nth(1).expect("a value");
        let at = position(&text, new_line, value);
        assert!(
            stderr.contains(&format!("s.toml:{at}: `plugins.transport.{key}`")),
            "{stderr}"
        );
        assert!(
            stderr.contains(&format!("{value} is not allowed")) && stderr.contains(says),
            "{stderr}"
        );
    }
    for (shape, line) in [
        ("rectangle", "size = [1.0, 1e-300]"),
        ("ellipse", "semi_axes = [1e-300, 0.5]"),
    ] {
        let text = edit(
            TRANSPORT,
            "shape = \"disk\"",
            &format!("shape = \"{shape}\""),
        );
        let text = edit(&text, "radius = 0.5", line);
        let (ok, stderr) = run(&text);
        assert!(!ok, "{line} was accepted");
        let key = line.split(" = ").next().expect("a key");
        assert!(
            stderr.contains(&format!("`plugins.transport.payload.{key}`"))
                && stderr.contains("1e-300 is not allowed")
                && stderr.contains(TOO_SHORT),
            "{stderr}"
        );
    }
}

#[test]
fn flocking_spacing_and_range_are_bounded() {
    let flocking = edit(
        BASE,
        "v_des = [0.1, 0.0]",
        "v_des = [0.1, 0.0]\n\n[plugins.flocking]\nspacing = 1e-300",
    );
    let (ok, stderr) = run(&flocking);
    assert!(!ok, "spacing = 1e-300 was accepted");
    assert!(
        stderr.contains("`plugins.flocking.spacing`")
            && stderr.contains("1e-300 is not allowed")
            && stderr.contains(TOO_SHORT),
        "{stderr}"
    );
}
