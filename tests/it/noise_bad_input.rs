//! Bad noise and sensor settings, through the real `swarmsim` binary: each names the
//! file, the line and column, the key and the value, says what is wrong, exits non-zero
//! and writes no output directory.

use crate::common::swarmsim;

pub(crate) const BASE: &str = r#"name = "noise-bad-input"

[simulation]
dt = 0.01
duration = 0.05

[robot]
radius = 0.1
sensing_range = 0.5
#SENSOR

[robot.noise]
range_sigma = 0.01
#NOISE

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]

[[spawn]]
kind = "grid"
count = 4
min = [-3.0, -1.0]
max = [-2.0, 1.0]
min_spacing = 0.3
#SPAWN

[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 1.0
"#;

pub(crate) struct Case {
    pub(crate) sensor: &'static str,
    pub(crate) noise: &'static str,
    pub(crate) spawn: &'static str,
    pub(crate) key: &'static str,
    pub(crate) value: &'static str,
    /// The line the position points into, and the text the column points at.
    pub(crate) at_line: &'static str,
    pub(crate) at: &'static str,
    pub(crate) says: &'static str,
}

pub(crate) fn check(case: &Case) {
    let text = BASE
        .replace("#SENSOR", case.sensor)
        .replace("#NOISE", case.noise)
        .replace("#SPAWN", case.spawn);
    let (number, line) = text
        .lines()
        .enumerate()
        .find(|(_, l)| *l == case.at_line)
        .unwrap_or_else(|| panic!("no line {:?}", case.at_line));
    let column = line
        .find(case.at)
        .expect("the position text is on its line")
        + 1;
    let dir = tempfile::TempDir::new().unwrap();
    let file = dir.path().join("scenario.toml");
    std::fs::write(&file, &text).unwrap();
    let out = dir.path().join("out");
    let (ok, _, stderr) = swarmsim(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(!ok, "{}: the run must fail", case.key);
    assert!(!out.exists(), "{}: a failed run left output", case.key);
    let expected = format!(
        "{}:{}:{column}: `{}` = {}: ",
        file.display(),
        number + 1,
        case.key,
        case.value
    );
    assert!(
        stderr.contains(&expected),
        "expected {expected:?} in:\n{stderr}"
    );
    assert!(
        stderr.contains(case.says),
        "expected {:?} in:\n{stderr}",
        case.says
    );
}

#[test]
fn each_bad_noise_or_sensor_setting_is_named_with_its_position() {
    let cases = [
        Case {
            sensor: "",
            noise: "bearing_sigma_deg = -2.0",
            spawn: "",
            key: "robot.noise.bearing_sigma_deg",
            value: "-2.0",
            at_line: "bearing_sigma_deg = -2.0",
            at: "-2.0",
            says: "standard deviation, zero or greater",
        },
        Case {
            sensor: "",
            noise: "detection_probability = 1.5",
            spawn: "",
            key: "robot.noise.detection_probability",
            value: "1.5",
            at_line: "detection_probability = 1.5",
            at: "1.5",
            says: "must be a probability, from 0 to 1",
        },
        Case {
            sensor: "",
            noise: "detection_probability = -0.1",
            spawn: "",
            key: "robot.noise.detection_probability",
            value: "-0.1",
            at_line: "detection_probability = -0.1",
            at: "-0.1",
            says: "must be a probability, from 0 to 1",
        },
        Case {
            sensor: "sensor = \"rays\"\nrays = 0",
            noise: "",
            spawn: "",
            key: "robot.rays",
            value: "0",
            at_line: "rays = 0",
            at: "0",
            says: "must be a number of beams from 1 to",
        },
        Case {
            sensor: "",
            noise: "latency_steps = -3",
            spawn: "",
            key: "robot.noise.latency_steps",
            value: "-3",
            at_line: "latency_steps = -3",
            at: "-3",
            says: "must be a whole number of steps from 0 to",
        },
        Case {
            sensor: "sensor = \"rays\"\nrays = 16",
            noise: "detection_probability = 0.9",
            spawn: "",
            key: "robot.noise.detection_probability",
            value: "0.9",
            at_line: "detection_probability = 0.9",
            at: "0.9",
            says: "applies only to the exact sensor",
        },
        Case {
            sensor: "sensor = \"rays\"\nrays = 16",
            noise: "range_bias_sigma = 0.01",
            spawn: "",
            key: "robot.noise.range_bias_sigma",
            value: "0.01",
            at_line: "range_bias_sigma = 0.01",
            at: "0.01",
            says: "applies only to the exact sensor",
        },
        Case {
            sensor: "rays = 16",
            noise: "",
            spawn: "",
            key: "robot.rays",
            value: "16",
            at_line: "rays = 16",
            at: "16",
            says: "applies only to the ray sensor",
        },
        Case {
            sensor: "ray_phase = \"random\"",
            noise: "",
            spawn: "",
            key: "robot.ray_phase",
            value: "\"random\"",
            at_line: "ray_phase = \"random\"",
            at: "\"random\"",
            says: "applies only to the ray sensor",
        },
        Case {
            sensor: "sensor = \"rays\"",
            noise: "",
            spawn: "",
            key: "robot.sensor",
            value: "\"rays\"",
            at_line: "sensor = \"rays\"",
            at: "\"rays\"",
            says: "needs `robot.rays`",
        },
        Case {
            sensor: "",
            noise: "",
            spawn: "noise = { velocity_sigma = -0.5 }",
            key: "spawn[0].noise.velocity_sigma",
            value: "-0.5",
            at_line: "noise = { velocity_sigma = -0.5 }",
            at: "-0.5",
            says: "standard deviation, zero or greater",
        },
        Case {
            sensor: "sensor = \"rays\"\nrays = 8",
            noise: "",
            spawn: "noise = { detection_probability = 0.5 }",
            key: "spawn[0].noise.detection_probability",
            value: "0.5",
            at_line: "noise = { detection_probability = 0.5 }",
            at: "0.5",
            says: "applies only to the exact sensor",
        },
        Case {
            sensor: "",
            noise: "range_sigma_rel = inf",
            spawn: "",
            key: "robot.noise.range_sigma_rel",
            value: "inf",
            at_line: "range_sigma_rel = inf",
            at: "inf",
            says: "standard deviation, zero or greater",
        },
    ];
    for case in &cases {
        check(case);
    }
}

#[test]
fn unknown_noise_keys_and_sensor_names_are_parse_errors_at_their_position() {
    for (edit, key, says) in [
        ("range_sd = 0.1", "range_sd", "unknown field `range_sd`"),
        ("sensor = \"lidar\"", "lidar", "unknown variant `lidar`"),
    ] {
        let text = if edit.starts_with("sensor") {
            BASE.replace("#SENSOR", edit)
        } else {
            BASE.replace("#NOISE", edit)
        };
        let dir = tempfile::TempDir::new().unwrap();
        let file = dir.path().join("scenario.toml");
        std::fs::write(&file, &text).unwrap();
        let (ok, _, stderr) = swarmsim(&["check", file.to_str().unwrap()]);
        assert!(!ok, "{edit}");
        let number = text.lines().position(|l| l == edit).unwrap() + 1;
        assert!(
            stderr.contains(&format!("{}:{number}:", file.display())),
            "{key}: {stderr}"
        );
        assert!(stderr.contains(says), "{stderr}");
    }
}
