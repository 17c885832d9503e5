//! The transport plugin from the command line: it is listed with a runnable example,
//! a run writes `payload.csv` and the `transport` summary section, and bad tables are
//! rejected with the key and the value.

use crate::common;

use std::fs;

use tempfile::TempDir;

const HEADER: &str = "name = \"transport-cli\"\n\n[simulation]\ndt = 0.01\nduration = 2.0\nrecord_every = 50\n\n\
                      [controller]\nk = 1.0\nk_r = 0.05\np = 0.4\nv_des = [0.1, 0.0]\n\n";

/// The example table `swarmsim plugins` prints for `transport`.
fn example_table() -> String {
    let (ok, stdout, stderr) = common::swarmsim(&["plugins"]);
    assert!(ok, "{stderr}");
    let start = stdout
        .find("[plugins.transport]")
        .expect("transport is listed with its example");
    let rest = &stdout[start..];
    // The example runs to the next blank line followed by another plugin, or the end.
    let end = rest.find("\n\n").map_or(rest.len(), |i| {
        let after = &rest[i + 2..];
        if after.starts_with("[plugins.transport.payload]") {
            i + 2 + after.find("\n\n").unwrap_or(after.len())
        } else {
            i
        }
    });
    rest[..end].to_string()
}

/// Runs `text` into a fresh directory; returns (success, stderr, the directory, the output path).
fn run(text: &str) -> (bool, String, TempDir, std::path::PathBuf) {
    let dir = TempDir::new().unwrap();
    let file = dir.path().join("scenario.toml");
    fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let (ok, _, stderr) = common::swarmsim(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    (ok, stderr, dir, out)
}

#[test]
fn the_listed_example_runs_and_writes_payload_csv_and_the_summary_section() {
    let example = example_table();
    assert!(example.contains("[plugins.transport.payload]"), "{example}");
    let (ok, stderr, _dir, out) = run(&format!("{HEADER}{example}\n"));
    assert!(ok, "{stderr}");
    let csv = fs::read_to_string(out.join("payload.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t,x,y,theta,vx,vy,omega,speed_error"));
    let times: Vec<f64> = lines
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    // Rows at t = 0, every record_every steps (0.5 s) and for the final state.
    let expected = [0.0, 0.5, 1.0, 1.5, 2.0];
    assert_eq!(times.len(), expected.len(), "{times:?}");
    assert!(
        times
            .iter()
            .zip(expected)
            .all(|(t, e)| (t - e).abs() < 1e-9),
        "{times:?}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let t = &summary["transport"];
    for key in [
        "payload_velocity_error",
        "payload_angular_speed",
        "settling_time",
        "peak_robot_force",
        "payload_collisions",
    ] {
        assert!(t.get(key).is_some(), "summary.transport lacks {key}: {t}");
    }
    assert_eq!(
        summary["robots"], 4,
        "the plugin's four robots are robots of the run"
    );
    assert_eq!(summary["collisions"]["payload_obstacle"], 0);
    // At rest, the first row's speed error is |v_des|.
    let first_error: f64 = csv
        .lines()
        .nth(1)
        .unwrap()
        .rsplit(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((first_error - 0.1).abs() < 1e-12, "{first_error}");
}

#[test]
fn bad_tables_are_rejected_naming_the_key_and_the_value() {
    let example = example_table();
    let cases = [
        (
            "mass = 2.0",
            "mass = -2.0",
            "`plugins.transport.payload.mass`",
            "-2",
        ),
        (
            "kp = 0.5",
            "kp = 0.5\ngain = 3",
            "`plugins.transport.gain`",
            "unknown key",
        ),
        (
            "controller = \"pi\"",
            "controller = \"pid\"",
            "`plugins.transport.controller`",
            "\"pid\"",
        ),
        (
            "radius = 0.5",
            "radius = 0.5\nsize = [1, 1]",
            "`plugins.transport.payload.size`",
            "shape = \"disk\"",
        ),
        (
            "[0.0, 90.0, 180.0, 270.0]",
            "[0.0, 10.0, 180.0]",
            "`plugins.transport.payload.attach_angles_deg`",
            "0° and 10°",
        ),
    ];
    for (from, to, key, value) in cases {
        assert_eq!(
            example.matches(from).count(),
            1,
            "`{from}` must occur once in the example"
        );
        let (ok, stderr, _dir, out) = run(&format!("{HEADER}{}\n", example.replacen(from, to, 1)));
        assert!(
            !ok && !out.exists(),
            "{to}: the run must fail and write nothing; stderr:\n{stderr}"
        );
        assert!(
            stderr.contains(key) && stderr.contains(value),
            "{to}: expected {key} and {value} in:\n{stderr}"
        );
    }
}

#[test]
fn a_payload_that_starts_on_an_obstacle_is_rejected() {
    let example = example_table();
    let obstacle = "[[obstacles]]\nshape = \"circle\"\ncenter = [0.0, 0.0]\nradius = 0.2\n\n";
    let (ok, stderr, _dir, _) = run(&format!("{HEADER}{obstacle}{example}\n"));
    assert!(!ok, "the run must fail");
    assert!(
        stderr.contains("`plugins.transport.payload.center`")
            && stderr.contains("overlapping an obstacle"),
        "{stderr}"
    );
}
