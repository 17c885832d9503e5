//! Bad scenario files and bad output directories, through the real `swarmsim` binary:
//! each gets a clear error naming file, key, value and position, a non-zero exit, and
//! leaves no output directory posing as a result.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

use crate::common::swarmsim;
use tempfile::TempDir;

/// A valid, short scenario with one obstacle of each shape; tests edit one line of it.
const BASE: &str = r#"name = "bad-input-base"
description = "one robot, three obstacles, a fraction of a second"

[simulation]
dt = 0.01
duration = 0.05
seed = 3
record_every = 1

[robot]
radius = 0.1
mass = 1.0
sensing_range = 0.5

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]
force_law = "gradient"
avoid_robots = false

[[robots]]
position = [-3.0, 0.05]
velocity = [0.0, 0.0]

[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 1.0

[[obstacles]]
shape = "ellipse"
center = [3.0, 0.0]
semi_axes = [1.0, 0.5]
rotation_deg = 30.0

[[obstacles]]
shape = "superellipse"
center = [6.0, 0.0]
semi_axes = [0.8, 0.6]
exponent = 4.0
rotation_deg = 0.0
"#;

/// `BASE` with the whole line `line` replaced by `replacement` (which may span lines).
fn edit(line: &str, replacement: &str) -> String {
    edit_in(BASE, line, replacement)
}

fn edit_in(text: &str, line: &str, replacement: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let hits = lines.iter().filter(|l| **l == line).count();
    assert_eq!(
        hits, 1,
        "the line {line:?} must occur exactly once in the scenario"
    );
    let edited: Vec<&str> = lines
        .iter()
        .map(|l| if *l == line { replacement } else { l })
        .collect();
    edited.join("\n") + "\n"
}

/// `line:column` (from 1) of `needle` inside the only line equal to `line`.
pub(crate) fn position(text: &str, line: &str, needle: &str) -> String {
    let (number, content) = text
        .lines()
        .enumerate()
        .find(|(_, l)| *l == line)
        .unwrap_or_else(|| panic!("no line {line:?}"));
    let column = content
        .find(needle)
        .unwrap_or_else(|| panic!("{needle:?} not in {line:?}"));
    format!("{}:{}", number + 1, content[..column].chars().count() + 1)
}

/// A scenario written into a fresh temporary directory, and the output directory a run
/// of it would create there.
struct Case {
    dir: TempDir,
    file: PathBuf,
    out: PathBuf,
}

impl Case {
    fn new(text: &str) -> Self {
        let dir = TempDir::new().expect("temporary directory");
        let file = dir.path().join("scenario.toml");
        fs::write(&file, text).expect("write the scenario");
        let out = dir.path().join("out");
        Self { dir, file, out }
    }

    /// Runs `swarmsim run FILE --out OUT --quiet` plus `extra`.
    fn run(&self, extra: &[&str]) -> (bool, String, String) {
        let mut args = vec![
            "run",
            self.file.to_str().expect("utf-8 path"),
            "--out",
            self.out.to_str().expect("utf-8 path"),
            "--quiet",
        ];
        args.extend_from_slice(extra);
        swarmsim(&args)
    }

    /// Runs and expects failure with nothing left behind; returns stderr.
    fn fails(&self) -> String {
        let (ok, stdout, stderr) = self.run(&[]);
        assert!(
            !ok,
            "the run must fail; stdout:\n{stdout}\nstderr:\n{stderr}"
        );
        assert!(
            !self.out.exists(),
            "a failed run left {}",
            self.out.display()
        );
        assert_no_staging(self.dir.path());
        stderr
    }

    /// Runs, expects failure, and checks that stderr names the file with the position,
    /// the key and the value.
    fn fails_naming(&self, key: &str, value: &str, at: &str) -> String {
        let stderr = self.fails();
        let file = self.file.display().to_string();
        assert!(
            stderr.contains(&format!("{file}:{at}:")),
            "stderr must name {file}:{at}; got:\n{stderr}"
        );
        assert!(
            stderr.contains(&format!("`{key}`")),
            "stderr must name the key `{key}`; got:\n{stderr}"
        );
        assert!(
            stderr.contains(&format!("= {value}")),
            "stderr must show the value {value}; got:\n{stderr}"
        );
        stderr
    }
}

/// No `.<name>.partial-*` (or other hidden staging) directory is left in `dir`.
fn assert_no_staging(dir: &Path) {
    let leftovers: Vec<String> = fs::read_dir(dir)
        .expect("list the directory")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.') && (n.contains(".partial-") || n.contains(".replaced-")))
        .collect();
    assert!(
        leftovers.is_empty(),
        "staging directories left in {}: {leftovers:?}",
        dir.display()
    );
}

/// Every file under `dir` with its bytes.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut files = BTreeMap::new();
    for entry in fs::read_dir(dir).expect("list the directory") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            files.extend(snapshot(&path));
        } else {
            files.insert(path.clone(), fs::read(&path).expect("read"));
        }
    }
    files
}

// ---- unknown keys, wrong types and shapes of values ----

/// One edited line and the error it must produce.
struct KeyCase {
    /// The line of `BASE` to replace.
    line: &'static str,
    /// What replaces it (may span lines; a spawn group is appended when `line` is empty).
    replacement: &'static str,
    /// The key the message must name.
    key: &'static str,
    /// The value the message must show.
    value: &'static str,
    /// The edited line the position points into, and the text the column points at.
    at_line: &'static str,
    at: &'static str,
    /// Text the message must contain besides key, value and position.
    says: &'static str,
}

const SPAWN_WITH_ROWS: &str = "\n[[spawn]]\nkind = \"grid\"\ncount = 4\nmin = [-6.0, -2.0]\nmax = [-4.0, 2.0]\nmin_spacing = 0.5\nrows = 2";

const KEY_CASES: &[KeyCase] = &[
    KeyCase {
        line: "description = \"one robot, three obstacles, a fraction of a second\"",
        replacement: "colour = \"red\"",
        key: "colour",
        value: "\"red\"",
        at_line: "colour = \"red\"",
        at: "colour",
        says: "unknown field",
    },
    KeyCase {
        line: "radius = 1.0",
        replacement: "radius = 1.0\nheight = 2.0",
        key: "obstacles[0].height",
        value: "2.0",
        at_line: "height = 2.0",
        at: "height",
        says: "unknown field",
    },
    KeyCase {
        line: "exponent = 4.0",
        replacement: "exponent = 4.0\nsharpness = 1",
        key: "obstacles[2].sharpness",
        value: "1",
        at_line: "sharpness = 1",
        at: "sharpness",
        says: "",
    },
    // `exponent` exists, but not for an ellipse.
    KeyCase {
        line: "rotation_deg = 30.0",
        replacement: "rotation_deg = 30.0\nexponent = 3.0",
        key: "obstacles[1].exponent",
        value: "3.0",
        at_line: "exponent = 3.0",
        at: "3.0",
        says: "ellipse",
    },
    KeyCase {
        line: "k_r = 0.05",
        replacement: "k_r = 0.05\ngain = 2.0",
        key: "controller.gain",
        value: "2.0",
        at_line: "gain = 2.0",
        at: "gain",
        says: "",
    },
    KeyCase {
        line: "velocity = [0.0, 0.0]",
        replacement: "velocity = [0.0, 0.0]\norientation = 0.5",
        key: "robots[0].orientation",
        value: "0.5",
        at_line: "orientation = 0.5",
        at: "orientation",
        says: "",
    },
    KeyCase {
        line: "",
        replacement: SPAWN_WITH_ROWS,
        key: "spawn[0].rows",
        value: "2",
        at_line: "rows = 2",
        at: "rows",
        says: "",
    },
    KeyCase {
        line: "k = 1.0",
        replacement: "k = \"one\"",
        key: "controller.k",
        value: "\"one\"",
        at_line: "k = \"one\"",
        at: "\"one\"",
        says: "invalid type",
    },
    KeyCase {
        line: "radius = 1.0",
        replacement: "radius = \"big\"",
        key: "obstacles[0].radius",
        value: "\"big\"",
        at_line: "radius = \"big\"",
        at: "\"big\"",
        says: "",
    },
    KeyCase {
        line: "avoid_robots = false",
        replacement: "avoid_robots = 1",
        key: "controller.avoid_robots",
        value: "1",
        at_line: "avoid_robots = 1",
        at: "1",
        says: "",
    },
    KeyCase {
        line: "v_des = [0.1, 0.0]",
        replacement: "v_des = [0.1, 0.0, 0.0]",
        key: "controller.v_des",
        value: "[0.1, 0.0, 0.0]",
        at_line: "v_des = [0.1, 0.0, 0.0]",
        at: "[",
        says: "two numbers",
    },
    KeyCase {
        line: "shape = \"circle\"",
        replacement: "shape = \"square\"",
        key: "obstacles[0].shape",
        value: "\"square\"",
        at_line: "shape = \"square\"",
        at: "\"",
        says: "",
    },
    KeyCase {
        line: "avoid_robots = false",
        replacement: "avoid_robots = false\nlaw = \"rvo\"",
        key: "controller.law",
        value: "\"rvo\"",
        at_line: "law = \"rvo\"",
        at: "\"",
        says: "social_force",
    },
    KeyCase {
        line: "avoid_robots = false",
        replacement: "avoid_robots = false\n[controller.social_force]\nrange = 0.1",
        key: "controller.social_force.range",
        value: "0.1",
        at_line: "range = 0.1",
        at: "range",
        says: "unknown field",
    },
    KeyCase {
        line: "force_law = \"gradient\"",
        replacement: "force_law = \"steepest\"",
        key: "controller.force_law",
        value: "\"steepest\"",
        at_line: "force_law = \"steepest\"",
        at: "\"",
        says: "",
    },
];

#[test]
fn unknown_keys_and_wrong_types_name_file_position_key_and_value() {
    for case in KEY_CASES {
        let text = if case.line.is_empty() {
            format!("{BASE}{}\n", case.replacement)
        } else {
            edit(case.line, case.replacement)
        };
        let stderr = Case::new(&text).fails_naming(
            case.key,
            case.value,
            &position(&text, case.at_line, case.at),
        );
        assert!(stderr.contains(case.says), "{}: {stderr}", case.key);
    }
}

#[test]
fn missing_required_key() {
    let text = edit("p = 0.4", "");
    let case = Case::new(&text);
    let stderr = case.fails();
    // A missing key has no value; the position is the table it is missing from.
    let at = format!(
        "{}:{}:",
        case.file.display(),
        position(&text, "[controller]", "[")
    );
    assert!(
        stderr.contains(&at),
        "stderr must name {at}; got:\n{stderr}"
    );
    assert!(
        stderr.contains("`controller.p`") && stderr.contains("missing"),
        "{stderr}"
    );
}

#[test]
fn missing_top_level_key_in_a_file_that_starts_with_a_table() {
    // The document's span starts on the first table's header; the error must name the
    // top-level key, not a key of that table.
    let text = BASE.replace("name = \"bad-input-base\"\n", "").replace(
        "description = \"one robot, three obstacles, a fraction of a second\"\n\n",
        "",
    );
    assert!(text.starts_with("[simulation]"), "{text}");
    let stderr = Case::new(&text).fails();
    assert!(
        stderr.contains("`name`: missing field `name`"),
        "stderr must name the top-level key `name`; got:\n{stderr}"
    );
}

#[test]
fn syntax_error() {
    let text = edit("k = 1.0", "k = 1.0 1");
    Case::new(&text).fails_naming(
        "controller.k",
        "1.0 1",
        &position(&text, "k = 1.0 1", "1.0"),
    );
}

// ---- values out of range ----

/// Replaces `line` by `key_line` for each value and expects an error at that value.
fn rejects_values(line: &str, template: &str, key: &str, values: &[&str]) {
    for value in values {
        let new_line = template.replace("{}", value);
        let text = edit(line, &new_line);
        let stderr = Case::new(&text).fails_naming(key, value, &position(&text, &new_line, value));
        assert!(stderr.contains("must be"), "{key} = {value}: {stderr}");
    }
}

/// Lines of `BASE`, the template that replaces them, the key, and values that must be
/// rejected because they are not positive.
const NON_POSITIVE: &[(&str, &str, &str, &[&str])] = &[
    (
        "radius = 0.1",
        "radius = {}",
        "robot.radius",
        &["-0.1", "0.0"],
    ),
    ("dt = 0.01", "dt = {}", "simulation.dt", &["-0.01", "0.0"]),
    (
        "duration = 0.05",
        "duration = {}",
        "simulation.duration",
        &["-1.0", "0.0"],
    ),
    (
        "sensing_range = 0.5",
        "sensing_range = {}",
        "robot.sensing_range",
        &["-0.5", "0.0"],
    ),
    ("k = 1.0", "k = {}", "controller.k", &["-1.0", "0.0"]),
    (
        "k_r = 0.05",
        "k_r = {}",
        "controller.k_r",
        &["-0.05", "0.0"],
    ),
    ("p = 0.4", "p = {}", "controller.p", &["-0.4", "0.0"]),
    (
        "radius = 1.0",
        "radius = {}",
        "obstacles[0].radius",
        &["-1.0", "0.0"],
    ),
    ("mass = 1.0", "mass = {}", "robot.mass", &["-1.0", "0.0"]),
];

#[test]
fn non_positive_social_force_parameters_are_rejected() {
    for key in ["tau", "a", "b", "a_obstacle", "b_obstacle"] {
        for value in ["-0.5", "0.0"] {
            let line = format!("{key} = {value}");
            let table = format!("avoid_robots = false\n\n[controller.social_force]\n{line}");
            let text = edit("avoid_robots = false", &table);
            let stderr = Case::new(&text).fails_naming(
                &format!("controller.social_force.{key}"),
                value,
                &position(&text, &line, value),
            );
            assert!(stderr.contains("must be"), "{key} = {value}: {stderr}");
        }
    }
}

#[test]
fn bad_baseline_parameters_are_rejected() {
    // ORCA's tracking force changes the velocity by dt / tau of the difference per step:
    // below dt it overshoots, and at 1e-300 it overflowed into a panic. The lengths have
    // the bound of every other length.
    let at_least_dt = "must be at least the step";
    let too_long = "lengths are limited to 1e6 m";
    let cases = [
        ("orca", "neighbor_dist", "0.0", "must be"),
        ("orca", "neighbor_dist", "1e300", too_long),
        ("orca", "time_horizon", "-1.0", "must be"),
        ("orca", "time_horizon_obst", "0.0", "must be"),
        ("orca", "max_speed", "-2.0", "must be"),
        ("orca", "tracking_time", "0.0", "must be"),
        ("orca", "tracking_time", "0.005", at_least_dt),
        ("orca", "tracking_time", "1e-300", at_least_dt),
        ("orca", "max_neighbors", "0", "must be"),
        (
            "orca",
            "circle_obstacles",
            "\"tangent\"",
            "must be \"cone\"",
        ),
        (
            "orca",
            "polygon_obstacles",
            "\"vertices\"",
            "must be \"edges\"",
        ),
        ("cbf", "max_acceleration", "0.0", "must be"),
        ("cbf", "safety_distance", "-0.1", "must be"),
        ("cbf", "safety_distance", "1e300", too_long),
        ("cbf", "gamma", "0.0", "must be"),
        ("social_force", "b", "1e300", too_long),
        ("social_force", "b_obstacle", "1e300", too_long),
    ];
    for (law, key, value, why) in cases {
        let line = format!("{key} = {value}");
        let table = format!("avoid_robots = false\n\n[controller.{law}]\n{line}");
        let text = edit("avoid_robots = false", &table);
        let stderr = Case::new(&text).fails_naming(
            &format!("controller.{law}.{key}"),
            value,
            &position(&text, &line, value),
        );
        assert!(stderr.contains(why), "{key} = {value}: {stderr}");
    }
    // A tracking time of exactly one step is the default, and is accepted.
    let text = edit(
        "avoid_robots = false",
        "avoid_robots = false\nlaw = \"orca\"\n\n[controller.orca]\ntracking_time = 0.01",
    );
    let (ok, _, stderr) = Case::new(&text).run(&[]);
    assert!(ok, "{stderr}");
}

#[test]
fn non_positive_values_are_rejected() {
    for (line, template, key, values) in NON_POSITIVE {
        rejects_values(line, template, key, values);
    }
}

#[test]
fn duration_from_the_command_line_is_checked() {
    let case = Case::new(BASE);
    let (ok, _, stderr) = case.run(&["--duration=-1"]);
    assert!(!ok, "{stderr}");
    assert!(
        stderr.contains("`simulation.duration` = -1") && stderr.contains("--duration"),
        "{stderr}"
    );
    assert!(!case.out.exists());
    assert_no_staging(case.dir.path());
}

#[test]
fn ellipse_with_a_zero_semi_axis() {
    for axes in ["[1.0, 0.0]", "[0.0, 0.5]"] {
        let line = format!("semi_axes = {axes}");
        let text = edit("semi_axes = [1.0, 0.5]", &line);
        let stderr = Case::new(&text).fails_naming(
            "obstacles[1].semi_axes",
            axes,
            &position(&text, &line, "["),
        );
        assert!(stderr.contains("greater than zero"), "{stderr}");
    }
}

#[test]
fn superellipse_exponent_at_most_one() {
    for exponent in ["1.0", "1", "0.5", "-2.0"] {
        let line = format!("exponent = {exponent}");
        let text = edit("exponent = 4.0", &line);
        let stderr = Case::new(&text).fails_naming(
            "obstacles[2].exponent",
            exponent,
            &position(&text, &line, exponent),
        );
        assert!(stderr.contains("greater than 1"), "{stderr}");
    }
}

#[test]
fn not_a_number_and_infinity() {
    for (line, new_line, key, value) in [
        ("dt = 0.01", "dt = nan", "simulation.dt", "nan"),
        ("k = 1.0", "k = inf", "controller.k", "inf"),
        ("p = 0.4", "p = -inf", "controller.p", "-inf"),
        (
            "radius = 1.0",
            "radius = +inf",
            "obstacles[0].radius",
            "+inf",
        ),
        (
            "rotation_deg = 30.0",
            "rotation_deg = nan",
            "obstacles[1].rotation_deg",
            "nan",
        ),
        (
            "position = [-3.0, 0.05]",
            "position = [nan, 0.05]",
            "robots[0].position",
            "[nan, 0.05]",
        ),
        (
            "v_des = [0.1, 0.0]",
            "v_des = [inf, 0.0]",
            "controller.v_des",
            "[inf, 0.0]",
        ),
    ] {
        let text = edit(line, new_line);
        let needle = new_line.split(" = ").nth(1).expect("a value");
        let stderr = Case::new(&text).fails_naming(key, value, &position(&text, new_line, needle));
        assert!(stderr.contains("finite"), "{new_line}: {stderr}");
    }
}

// ---- start positions ----

#[test]
fn robot_starting_inside_an_obstacle() {
    let line = "position = [0.5, 0.0]";
    let text = edit("position = [-3.0, 0.05]", line);
    let stderr = Case::new(&text).fails_naming(
        "robots[0].position",
        "[0.5, 0.0]",
        &position(&text, line, "["),
    );
    assert!(stderr.contains("inside obstacle 0"), "{stderr}");
}

#[test]
fn robot_starting_touching_an_obstacle() {
    // Rim on the circle of radius 1 at the origin: the centre is r = 0.1 outside it.
    let line = "position = [-1.1, 0.0]";
    let text = edit("position = [-3.0, 0.05]", line);
    let stderr = Case::new(&text).fails_naming(
        "robots[0].position",
        "[-1.1, 0.0]",
        &position(&text, line, "["),
    );
    assert!(stderr.contains("obstacle 0"), "{stderr}");
}

#[test]
fn robot_starting_touching_a_curved_obstacle() {
    // On the superellipse's flattest point, x = 6 - 0.8 - r.
    let line = "position = [5.1, 0.0]";
    let text = edit("position = [-3.0, 0.05]", line);
    let stderr = Case::new(&text).fails_naming(
        "robots[0].position",
        "[5.1, 0.0]",
        &position(&text, line, "["),
    );
    assert!(stderr.contains("obstacle 2"), "{stderr}");
}

#[test]
fn robot_starting_touching_another_robot() {
    let text = edit(
        "velocity = [0.0, 0.0]",
        "velocity = [0.0, 0.0]\n\n[[robots]]\nposition = [-2.8, 0.05]",
    );
    let stderr = Case::new(&text).fails_naming(
        "robots[1].position",
        "[-2.8, 0.05]",
        &position(&text, "position = [-2.8, 0.05]", "["),
    );
    assert!(stderr.contains("robot 0"), "{stderr}");
}

#[test]
fn robot_starting_inside_another_robot() {
    let text = edit(
        "velocity = [0.0, 0.0]",
        "velocity = [0.0, 0.0]\n\n[[robots]]\nposition = [-2.95, 0.05]",
    );
    let stderr = Case::new(&text).fails_naming(
        "robots[1].position",
        "[-2.95, 0.05]",
        &position(&text, "position = [-2.95, 0.05]", "["),
    );
    assert!(stderr.contains("inside robot 0"), "{stderr}");
}

// ---- spawn ----

#[test]
fn spawn_that_cannot_fit() {
    for kind in ["grid", "random"] {
        let text = format!(
            "{BASE}\n[[spawn]]\nkind = \"{kind}\"\ncount = 500\nmin = [-6.0, -2.0]\nmax = [-4.0, 2.0]\nmin_spacing = 0.5\n"
        );
        let stderr = Case::new(&text).fails_naming(
            "spawn[0].count",
            "500",
            &position(&text, "count = 500", "500"),
        );
        assert!(stderr.contains("cannot place"), "{kind}: {stderr}");
    }
    let text = format!(
        "{BASE}\n[[spawn]]\nkind = \"disk\"\ncount = 200\ncenter = [-6.0, 0.0]\nradius = 1.0\nmin_spacing = 0.3\n"
    );
    let stderr = Case::new(&text).fails_naming(
        "spawn[0].count",
        "200",
        &position(&text, "count = 200", "200"),
    );
    assert!(stderr.contains("cannot place"), "disk: {stderr}");
}

#[test]
fn spawn_spacing_below_the_robot_diameter() {
    let text = format!(
        "{BASE}\n[[spawn]]\nkind = \"grid\"\ncount = 4\nmin = [-6.0, -2.0]\nmax = [-4.0, 2.0]\nmin_spacing = 0.2\n"
    );
    Case::new(&text).fails_naming(
        "spawn[0].min_spacing",
        "0.2",
        &position(&text, "min_spacing = 0.2", "0.2"),
    );
}

// ---- files and directories ----

#[test]
fn missing_scenario_file() {
    let case = Case::new(BASE);
    let missing = case.dir.path().join("no_such_scenario.toml");
    let (ok, _, stderr) = swarmsim(&[
        "run",
        missing.to_str().expect("utf-8"),
        "--out",
        case.out.to_str().expect("utf-8"),
        "--quiet",
    ]);
    assert!(!ok);
    assert!(stderr.contains(&missing.display().to_string()), "{stderr}");
    assert!(stderr.contains("cannot read"), "{stderr}");
    assert!(!case.out.exists());
    assert_no_staging(case.dir.path());
}

#[test]
fn output_dir_under_a_regular_file() {
    let case = Case::new(BASE);
    let file = case.dir.path().join("plain_file");
    fs::write(&file, "not a directory").expect("write");
    let out = file.join("run");
    let (ok, _, stderr) = swarmsim(&[
        "run",
        case.file.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
        "--quiet",
    ]);
    assert!(!ok);
    assert!(
        stderr.contains(&out.display().to_string())
            && stderr.contains("is a file, not a directory"),
        "{stderr}"
    );
    assert_eq!(fs::read_to_string(&file).expect("read"), "not a directory");
    assert_no_staging(case.dir.path());
}

#[test]
fn output_dir_that_is_a_regular_file() {
    let case = Case::new(BASE);
    fs::write(&case.out, "keep me").expect("write");
    let (ok, _, stderr) = case.run(&["--force"]);
    assert!(!ok);
    assert!(
        stderr.contains(&case.out.display().to_string()) && stderr.contains("not a directory"),
        "{stderr}"
    );
    assert_eq!(fs::read_to_string(&case.out).expect("read"), "keep me");
    assert_no_staging(case.dir.path());
}

#[test]
fn output_dir_under_proc() {
    let case = Case::new(BASE);
    let out = Path::new("/proc/swarmsim-bad-input-test/run");
    let (ok, _, stderr) = swarmsim(&[
        "run",
        case.file.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
        "--quiet",
    ]);
    assert!(!ok);
    assert!(
        stderr.contains(&out.display().to_string()) && stderr.contains("not writable"),
        "{stderr}"
    );
    assert!(!out.exists());
}

#[test]
fn non_empty_output_dir_needs_force() {
    let case = Case::new(BASE);
    // An earlier run, which --force may replace (a directory no run wrote it may not).
    let (ok, _, stderr) = case.run(&[]);
    assert!(ok, "{stderr}");
    fs::write(case.out.join("notes.txt"), "an earlier result").expect("write");
    let before = snapshot(&case.out);

    let (ok, _, stderr) = case.run(&[]);
    assert!(!ok);
    assert!(
        stderr.contains(&case.out.display().to_string()) && stderr.contains("--force"),
        "{stderr}"
    );
    assert_eq!(
        snapshot(&case.out),
        before,
        "a refused run must leave the directory unchanged"
    );
    assert_no_staging(case.dir.path());

    let (ok, _, stderr) = case.run(&["--force"]);
    assert!(ok, "--force must allow the run: {stderr}");
    assert!(
        !case.out.join("notes.txt").exists(),
        "--force replaces the directory"
    );
    for file in [
        "trajectory.csv",
        "events.csv",
        "summary.json",
        "scenario.toml",
    ] {
        assert!(
            case.out.join(file).is_file(),
            "{file} missing after --force"
        );
    }
    assert_eq!(
        fs::read_to_string(case.out.join("scenario.toml")).expect("read"),
        BASE
    );
    assert_no_staging(case.dir.path());
}

#[test]
fn empty_output_dir_is_used_without_force() {
    let case = Case::new(BASE);
    fs::create_dir(&case.out).expect("create");
    let (ok, _, stderr) = case.run(&[]);
    assert!(ok, "{stderr}");
    assert!(case.out.join("summary.json").is_file());
    assert_no_staging(case.dir.path());
}

#[test]
fn failure_after_the_output_dir_is_prepared_leaves_nothing() {
    // The plugin table is checked only when the world is built, after the staging
    // directory exists.
    let text = format!("{BASE}\n[plugins.no_such_plugin]\nx = 1\n");
    let case = Case::new(&text);
    let stderr = case.fails();
    assert!(
        stderr.contains("`plugins.no_such_plugin`") && stderr.contains("unknown plugin"),
        "{stderr}"
    );
}
