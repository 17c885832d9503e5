//! The goals table follows the run's record format (`goals.csv` or `goals.parquet`) and
//! every reader takes both: `swarmsim plot` (goals on the trajectory figure, the arrivals
//! figure), `replay`, `convert` (both ways, byte for byte, refusing two differing files).

use std::fs;
use std::path::{Path, PathBuf};

use swarmsim::record::read_goal_table;

use crate::common::{convert, run_into, swarmsim};

/// Two robots swap places; the third patrols and never arrives.
const SWAP: &str = r#"
name = "goals-table"
[simulation]
dt = 0.01
duration = 30.0
record_every = 10
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[goals]
v0 = 0.3
stop_when_arrived = false
[[robots]]
position = [-1.0, 0.1]
goal = [1.0, 0.1]
[[robots]]
position = [1.0, -0.4]
goal = [-1.0, -0.4]
[[robots]]
position = [0.0, 2.0]
waypoints = [[1.0, 2.0]]
goal = [0.0, 2.0]
loop = true
"#;

fn swap_run(dir: &Path, format: &str) -> PathBuf {
    let scenario = dir.join("swap.toml");
    fs::write(&scenario, SWAP).unwrap();
    let out = dir.join(format!("swap-{format}"));
    run_into(&scenario, &out, &["--format", format]);
    out
}

#[test]
fn a_parquet_run_writes_goals_parquet_with_the_csv_runs_rows() {
    let dir = tempfile::tempdir().unwrap();
    let csv = swap_run(dir.path(), "csv");
    let parquet = swap_run(dir.path(), "parquet");
    assert!(csv.join("goals.csv").is_file() && !csv.join("goals.parquet").exists());
    assert!(parquet.join("goals.parquet").is_file() && !parquet.join("goals.csv").exists());
    let from_csv = read_goal_table(&csv).unwrap().unwrap();
    let from_parquet = read_goal_table(&parquet).unwrap().unwrap();
    assert_eq!(from_csv.len(), 3);
    assert_eq!(from_csv, from_parquet);
    // Empty cells (the patrol's arrival) come back empty, set ones bit for bit.
    assert!(from_parquet[2].time_to_goal_s.is_none() && from_parquet[2].looping == 1);
    assert!(from_parquet[0].time_to_goal_s.is_some());
    assert_eq!(
        from_csv[0].path_length_m.to_bits(),
        from_parquet[0].path_length_m.to_bits()
    );
}

#[test]
fn plot_and_replay_read_the_goals_of_a_parquet_run() {
    let dir = tempfile::tempdir().unwrap();
    let parquet = swap_run(dir.path(), "parquet");
    let plots = dir.path().join("plots");
    let (ok, _, stderr) = swarmsim(&[
        "plot",
        parquet.to_str().unwrap(),
        "--out",
        plots.to_str().unwrap(),
    ]);
    assert!(ok, "plot: {stderr}");
    assert!(plots.join("arrivals.png").is_file(), "no arrivals figure");
    let record = swarmsim::plot::RunRecord::load(&parquet).unwrap();
    assert_eq!(record.goals.len(), 3);
    // The replay page of the Parquet run is the CSV run's, goals included.
    let csv = swap_run(dir.path(), "csv");
    let page = |run: &Path, name: &str| {
        let html = dir.path().join(name);
        let (ok, _, stderr) = swarmsim(&[
            "replay",
            run.to_str().unwrap(),
            "--out",
            html.to_str().unwrap(),
        ]);
        assert!(ok, "replay: {stderr}");
        fs::read_to_string(html).unwrap()
    };
    let from_parquet = page(&parquet, "p.html");
    assert_eq!(from_parquet, page(&csv, "c.html"));
    assert!(
        from_parquet.contains("\"goals\":[[0"),
        "the page has no goals"
    );
}

#[test]
fn convert_round_trips_the_goals_table_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let csv = swap_run(dir.path(), "csv");
    let original = fs::read(csv.join("goals.csv")).unwrap();
    let (ok, stdout, stderr) = convert(&csv, "parquet", true);
    assert!(ok, "{stderr}");
    assert!(stdout.contains("goals.parquet"), "{stdout}");
    assert!(csv.join("goals.parquet").is_file() && !csv.join("goals.csv").exists());
    let (ok, _, stderr) = convert(&csv, "csv", true);
    assert!(ok, "{stderr}");
    assert_eq!(fs::read(csv.join("goals.csv")).unwrap(), original);
    assert!(!csv.join("goals.parquet").exists());
    // A Parquet run converted to CSV holds the CSV run's bytes.
    let parquet = swap_run(dir.path(), "parquet");
    let (ok, _, stderr) = convert(&parquet, "csv", true);
    assert!(ok, "{stderr}");
    assert_eq!(fs::read(parquet.join("goals.csv")).unwrap(), original);
}

#[test]
fn convert_refuses_two_differing_goals_tables() {
    let dir = tempfile::tempdir().unwrap();
    let csv = swap_run(dir.path(), "csv");
    // Keep both: the same rows twice is fine, and converts again.
    let (ok, _, stderr) = convert(&csv, "parquet", false);
    assert!(ok, "{stderr}");
    assert!(csv.join("goals.csv").is_file() && csv.join("goals.parquet").is_file());
    let (ok, _, stderr) = convert(&csv, "parquet", false);
    assert!(ok, "{stderr}");
    // Another run's table beside this one's Parquet file is refused, naming both.
    let text = fs::read_to_string(csv.join("goals.csv")).unwrap();
    let changed: String = text.replacen("\n0,", "\n7,", 1);
    assert_ne!(changed, text);
    fs::write(csv.join("goals.csv"), changed).unwrap();
    let (ok, _, stderr) = convert(&csv, "parquet", false);
    assert!(!ok, "a differing pair was converted");
    assert!(
        stderr.contains("goals.csv") && stderr.contains("goals.parquet"),
        "{stderr}"
    );
    assert!(stderr.contains("data row 1 differs"), "{stderr}");
}
