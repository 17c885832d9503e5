//! The flocking plugin from the command line: `swarmsim plugins` lists it with a working
//! example, `swarmsim run` writes `metrics.csv` (one row per recorded step) and a
//! `flocking` section in `summary.json`, and a bad `[plugins.flocking]` table is refused
//! with an error naming the file, the key and the value.

use crate::common;

use std::path::Path;

/// The shortest valid scenario text around a `[plugins.flocking]` table.
fn scenario_with(plugin_table: &str) -> String {
    format!(
        "name = \"flocking-cli\"\n\
         [simulation]\ndt = 0.01\nduration = 1.0\nrecord_every = 25\n\
         [controller]\nk = 1.0\nk_r = 0.05\np = 0.32\nv_des = [0.1, 0.0]\n\
         [[spawn]]\nkind = \"grid\"\ncount = 9\nmin = [0.0, 0.0]\nmax = [1.2, 1.2]\nmin_spacing = 0.35\n\
         {plugin_table}"
    )
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn plugins_lists_flocking_with_an_example_that_runs() {
    let (ok, stdout, stderr) = common::swarmsim(&["plugins"]);
    assert!(ok, "{stderr}");
    let start = stdout.find("flocking: ").expect("flocking is listed");
    let listing = &stdout[start..];
    let example_start = listing
        .find("[plugins.flocking]")
        .expect("an example table");
    let example: String = listing[example_start..]
        .lines()
        .take_while(|l| !l.trim().is_empty())
        .map(|l| format!("{l}\n"))
        .collect();
    // The example, pasted into a scenario, must build and run.
    let (_, summary) = common::run(&common::parse(&scenario_with(&example)));
    assert!(summary.extras.contains_key("flocking"), "{example}");
}

#[test]
fn run_writes_one_metrics_row_per_recorded_step_and_the_summary_section() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = write(
        dir.path(),
        "s.toml",
        &scenario_with("[plugins.flocking]\nspacing = 0.4\n"),
    );
    let out = dir.path().join("run");
    let (ok, _, stderr) =
        common::swarmsim(&["run", &scenario, "--out", out.to_str().unwrap(), "--quiet"]);
    assert!(ok, "{stderr}");
    let mut reader = csv::Reader::from_path(out.join("metrics.csv")).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(
        header,
        [
            "t",
            "order",
            "components",
            "connectivity",
            "cohesion_radius",
            "min_inter_robot_gap",
            "mean_neighbor_distance",
            "deviation_energy",
            "velocity_mismatch"
        ]
    );
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    // 100 steps recorded every 25: t = 0, 0.25, 0.5, 0.75, and the final state at 1.0.
    let times: Vec<&str> = rows.iter().map(|r| r.get(0).unwrap()).collect();
    assert_eq!(times, ["0.0", "0.25", "0.5", "0.75", "1.0"]);
    // The trajectory has the same instants.
    let trajectory = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let mut trajectory_times: Vec<&str> = trajectory
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    trajectory_times.dedup();
    assert_eq!(trajectory_times, times);

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let section = &summary["flocking"];
    let last = rows.last().unwrap();
    for (column, key) in [
        (1, "order"),
        (4, "cohesion_radius"),
        (8, "velocity_mismatch"),
    ] {
        let csv_value: f64 = last.get(column).unwrap().parse().unwrap();
        assert_eq!(section[key].as_f64(), Some(csv_value), "{key}");
    }
    assert_eq!(section["components"].as_u64(), Some(1));
    assert_eq!(section["config"]["range"].as_f64(), Some(1.2 * 0.4));
}

#[test]
fn bad_plugin_tables_are_refused_naming_file_key_and_value() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            "[plugins.flocking]\nspacing = 0.4\nspeed = 2.0\n",
            "`plugins.flocking.speed`",
            "unknown key",
        ),
        (
            "[plugins.flocking]\nspacing = 0.4\nrange = 0.3\n",
            "`plugins.flocking.range`",
            "0.3 is not allowed",
        ),
        (
            "[plugins.flocking]\nspacing = 0.15\n",
            "`plugins.flocking.spacing`",
            "robot diameter",
        ),
        (
            "[plugins.flocking]\nspacing = 0.4\nnoise = { range_sd = -1.0 }\n",
            "`plugins.flocking.noise.range_sd`",
            "-1 is not allowed",
        ),
        (
            "[plugins.flocking]\nrange = 0.5\n",
            "`plugins.flocking.spacing`",
            "missing",
        ),
    ];
    for (i, (table, key, message)) in cases.iter().enumerate() {
        let scenario = write(dir.path(), &format!("bad{i}.toml"), &scenario_with(table));
        let out = dir.path().join(format!("out{i}"));
        let (ok, _, stderr) =
            common::swarmsim(&["run", &scenario, "--out", out.to_str().unwrap(), "--quiet"]);
        assert!(!ok, "{table} was accepted");
        assert!(
            stderr.contains(&format!("bad{i}.toml:")),
            "{table}: no file in {stderr}"
        );
        assert!(
            stderr.contains(key) && stderr.contains(message),
            "{table}: {stderr}"
        );
        assert!(!out.exists(), "a refused run left {}", out.display());
    }
}
