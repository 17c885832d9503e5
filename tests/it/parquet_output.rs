//! Parquet records: `--format` and `[output] format`, conversion both ways bit for bit,
//! the footer of a run that stopped early, plot and replay of a Parquet run, and the
//! error for a format that does not exist; campaigns that keep Parquet records.

use std::fs;
use std::path::{Path, PathBuf};

use swarmsim::record::{
    EventRow, RecordFormat, RecordReader, RecordRow, TrajectoryRow, convert_run,
};

use crate::campaign_fixture::{CampaignFolder, column, table_without_wall_time};
use crate::common::{convert, run_into, scenario_path, swarmsim, try_run_into};

/// Fig. 12's single robot for 30 s: a few hundred rows with gaps both empty and set.
const DURATION: &str = "30";

/// Two swarm robots that meet head-on, so the run has events to carry.
const COLLIDING: &str = r#"
name = "parquet-collisions"
[simulation]
dt = 0.01
duration = 4.0
record_every = 5
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[[robots]]
position = [0.0, 0.0]
velocity = [0.5, 0.0]
[[robots]]
position = [1.0, 0.0]
velocity = [-0.5, 0.0]
[[obstacles]]
shape = "circle"
center = [0.5, 2.0]
radius = 0.5
"#;

fn rows<R: RecordRow>(dir: &Path) -> Vec<R> {
    RecordReader::<R>::find(dir)
        .unwrap()
        .unwrap_or_else(|| panic!("{} has no {} record", dir.display(), R::STEM))
        .map(|r| r.unwrap().1)
        .collect()
}

fn fig12_run(dir: &Path, format: &str) -> PathBuf {
    let out = dir.join(format!("fig12-{format}"));
    run_into(
        &scenario_path("paper/fig12_four_convex.toml"),
        &out,
        &["--duration", DURATION, "--format", format],
    );
    out
}

fn colliding_run(dir: &Path, format: &str) -> PathBuf {
    let scenario = dir.join("colliding.toml");
    fs::write(&scenario, COLLIDING).unwrap();
    let out = dir.join(format!("colliding-{format}"));
    run_into(&scenario, &out, &["--format", format]);
    out
}

/// Copies the files of a run directory (not its subdirectories).
fn copy_run(from: &Path, to: &Path) {
    fs::create_dir_all(to).unwrap();
    for entry in fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        if entry.file_type().unwrap().is_file() {
            fs::copy(entry.path(), to.join(entry.file_name())).unwrap();
        }
    }
}

#[test]
fn parquet_run_holds_the_same_rows_as_the_csv_run_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let csv = fig12_run(dir.path(), "csv");
    let parquet = fig12_run(dir.path(), "parquet");
    assert!(parquet.join("trajectory.parquet").is_file());
    assert!(parquet.join("events.parquet").is_file());
    assert!(!parquet.join("trajectory.csv").exists());
    let from_csv: Vec<TrajectoryRow> = rows(&csv);
    let from_parquet: Vec<TrajectoryRow> = rows(&parquet);
    assert!(from_csv.len() > 300, "{} rows", from_csv.len());
    assert!(from_csv.iter().any(|r| r.gap.is_some()) && from_csv.iter().any(|r| r.gap.is_none()));
    let bits = |r: &TrajectoryRow| {
        [
            r.t,
            r.x,
            r.y,
            r.vx,
            r.vy,
            r.ux,
            r.uy,
            r.gap.unwrap_or(f64::NAN),
        ]
        .map(f64::to_bits)
    };
    assert_eq!(from_csv.len(), from_parquet.len());
    for (a, b) in from_csv.iter().zip(&from_parquet) {
        assert_eq!(bits(a), bits(b), "{a:?} vs {b:?}");
        assert_eq!((a.robot, a.obstacle), (b.robot, b.obstacle));
    }

    let colliding_csv = colliding_run(dir.path(), "csv");
    let colliding_parquet = colliding_run(dir.path(), "parquet");
    let events: Vec<EventRow> = rows(&colliding_csv);
    assert!(!events.is_empty(), "the robots must collide");
    assert_eq!(events, rows::<EventRow>(&colliding_parquet));
}

#[test]
fn output_format_key_selects_parquet() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("keyed.toml");
    fs::write(
        &scenario,
        format!("{COLLIDING}\n[output]\nformat = \"parquet\"\n"),
    )
    .unwrap();
    let out = dir.path().join("keyed");
    run_into(&scenario, &out, &[]);
    assert!(out.join("trajectory.parquet").is_file() && out.join("events.parquet").is_file());
    // `--format` replaces the key.
    let csv = dir.path().join("keyed-csv");
    run_into(&scenario, &csv, &["--format", "csv"]);
    assert!(csv.join("trajectory.csv").is_file() && !csv.join("trajectory.parquet").exists());
}

#[test]
fn csv_to_parquet_to_csv_is_byte_identical() {
    let dir = tempfile::tempdir().unwrap();
    for original in [
        fig12_run(dir.path(), "csv"),
        colliding_run(dir.path(), "csv"),
    ] {
        let copy = dir.path().join(format!(
            "{}-converted",
            original.file_name().unwrap().to_string_lossy()
        ));
        copy_run(&original, &copy);
        let (ok, stdout, stderr) = convert(&copy, "parquet", true);
        assert!(ok, "convert to parquet: {stderr}");
        assert!(stdout.contains("trajectory.parquet"), "{stdout}");
        assert!(stdout.contains("removed"), "{stdout}");
        assert!(copy.join("trajectory.parquet").is_file() && !copy.join("trajectory.csv").exists());
        assert!(copy.join("events.parquet").is_file() && !copy.join("events.csv").exists());
        let (ok, _, stderr) = convert(&copy, "csv", true);
        assert!(ok, "convert back to csv: {stderr}");
        for file in ["trajectory.csv", "events.csv"] {
            assert_eq!(
                fs::read(original.join(file)).unwrap(),
                fs::read(copy.join(file)).unwrap(),
                "{file} changed in the round trip"
            );
        }
        assert!(!copy.join("trajectory.parquet").exists());
        // Converting to the format it already has changes nothing.
        let converted = convert_run(&copy, RecordFormat::Csv, true).unwrap();
        assert!(converted.is_empty());
    }
}

#[test]
fn convert_keeps_the_originals_unless_told_to_replace_them() {
    let dir = tempfile::tempdir().unwrap();
    let original = fig12_run(dir.path(), "csv");
    let copy = dir.path().join("kept");
    copy_run(&original, &copy);
    let (ok, stdout, stderr) = convert(&copy, "parquet", false);
    assert!(ok, "{stderr}");
    for stem in ["trajectory", "events"] {
        let (csv, parquet) = (
            copy.join(format!("{stem}.csv")),
            copy.join(format!("{stem}.parquet")),
        );
        assert!(csv.is_file() && parquet.is_file(), "{stem}: both are kept");
        assert!(
            stdout.contains(&format!("wrote {}", parquet.display()))
                && stdout.contains(&format!("kept {}", csv.display())),
            "{stdout}"
        );
        assert_eq!(
            fs::read(original.join(format!("{stem}.csv"))).unwrap(),
            fs::read(&csv).unwrap()
        );
    }
    // A second conversion reads the kept CSV again, and `--replace` then removes it.
    let (ok, stdout, stderr) = convert(&copy, "parquet", true);
    assert!(ok, "{stderr}");
    assert!(
        stdout.contains(&format!("removed {}", copy.join("events.csv").display())),
        "{stdout}"
    );
    assert!(!copy.join("events.csv").exists() && copy.join("events.parquet").is_file());
}

#[test]
fn parquet_to_csv_matches_the_csv_run() {
    let dir = tempfile::tempdir().unwrap();
    let csv = fig12_run(dir.path(), "csv");
    let parquet = fig12_run(dir.path(), "parquet");
    convert_run(&parquet, RecordFormat::Csv, true).unwrap();
    for file in ["trajectory.csv", "events.csv"] {
        assert_eq!(
            fs::read(csv.join(file)).unwrap(),
            fs::read(parquet.join(file)).unwrap(),
            "{file}"
        );
    }
}

#[test]
fn run_that_stops_early_leaves_a_readable_parquet_file_and_no_result() {
    // p = 1000 overflows (dc / delta)^(p + 1) below a gap of about 0.25 m. At 30 m/s the
    // robot first senses the obstacle at a gap of 0.22 m, 21 steps in: the force is
    // non-finite and the run stops.
    let text = r#"
name = "runaway"
[simulation]
dt = 0.01
duration = 10.0
record_every = 1
[robot]
radius = 0.1
sensing_range = 0.5
[controller]
k = 1.0
k_r = 0.05
p = 1000
v_des = [30.0, 0.0]
[[robots]]
position = [-7.62, 0.05]
velocity = [30.0, 0.0]
[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 1.0
"#;
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("runaway.toml");
    fs::write(&scenario, text).unwrap();
    let out = dir.path().join("runaway");
    let (ok, _, stderr) = try_run_into(&scenario, &out, &["--format", "parquet"]);
    assert!(!ok, "the run must fail");
    assert!(stderr.contains("non-finite"), "{stderr}");
    assert!(
        !out.exists(),
        "a failed run must not leave {}",
        out.display()
    );
    let kept = dir.path().join("runaway.incomplete");
    assert!(stderr.contains(&kept.display().to_string()), "{stderr}");
    assert!(!kept.join("summary.json").exists());
    assert!(
        fs::read_to_string(kept.join("incomplete.txt"))
            .unwrap()
            .contains("non-finite")
    );
    let recorded: Vec<TrajectoryRow> = rows(&kept);
    // Steps 0 to 20; step 21's non-finite force is not written.
    assert_eq!(recorded.len(), 21, "the rows before the failure are there");
    assert!(recorded.iter().all(|r| r.non_finite().is_none()));
    assert!(recorded.windows(2).all(|w| w[0].t < w[1].t));
    assert!(rows::<EventRow>(&kept).is_empty());

    // A later successful run into the same target removes the leftovers.
    let fine = text.replace("p = 1000", "p = 0.4");
    fs::write(&scenario, fine).unwrap();
    run_into(&scenario, &out, &["--duration", "0.5"]);
    assert!(out.join("summary.json").is_file());
    assert!(
        !kept.exists(),
        "stale {} left beside a result",
        kept.display()
    );
}

#[test]
fn plot_and_replay_read_a_parquet_run() {
    let dir = tempfile::tempdir().unwrap();
    let run = colliding_run(dir.path(), "parquet");
    let plots = dir.path().join("plots");
    let (ok, stdout, stderr) = swarmsim(&[
        "plot",
        run.to_str().unwrap(),
        "--out",
        plots.to_str().unwrap(),
    ]);
    assert!(ok, "plot: {stderr}");
    assert!(stdout.contains("trajectory.png"), "{stdout}");
    let html = dir.path().join("replay.html");
    let (ok, stdout, stderr) = swarmsim(&[
        "replay",
        run.to_str().unwrap(),
        "--out",
        html.to_str().unwrap(),
    ]);
    assert!(ok, "replay: {stderr}");
    assert!(stdout.contains("2 robots"), "{stdout}");

    // The same pictures and page as from the CSV run.
    let csv_run = colliding_run(dir.path(), "csv");
    let csv_html = dir.path().join("replay-csv.html");
    let (ok, _, stderr) = swarmsim(&[
        "replay",
        csv_run.to_str().unwrap(),
        "--out",
        csv_html.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    assert_eq!(fs::read(&html).unwrap(), fs::read(&csv_html).unwrap());
    let record = swarmsim::plot::RunRecord::load(&run).unwrap();
    assert!(!record.collisions.is_empty());
    assert!(record.trajectory.unwrap().frames() > 10);
}

#[test]
fn bad_format_value_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("s.toml");
    fs::write(&scenario, COLLIDING).unwrap();
    let out = dir.path().join("out");
    let (ok, _, stderr) = swarmsim(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--format",
        "xlsx",
    ]);
    assert!(!ok);
    assert!(
        stderr.contains("xlsx") && stderr.contains("--format"),
        "{stderr}"
    );
    assert!(
        stderr.contains("parquet") && stderr.contains("csv"),
        "{stderr}"
    );
    assert!(!out.exists());

    let keyed = dir.path().join("keyed.toml");
    let text = format!("{COLLIDING}\n[output]\nformat = \"xlsx\"\n");
    fs::write(&keyed, &text).unwrap();
    let (ok, _, stderr) = swarmsim(&[
        "run",
        keyed.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok);
    let line = text.lines().position(|l| l.starts_with("format")).unwrap() + 1;
    assert!(
        stderr.contains(&format!("{}:{line}:", keyed.display())) && stderr.contains("xlsx"),
        "{stderr}"
    );
    assert!(!out.exists());

    let (ok, _, stderr) = swarmsim(&["convert", dir.path().to_str().unwrap(), "--to", "xlsx"]);
    assert!(!ok && stderr.contains("xlsx"), "{stderr}");
}

/// A campaign over [`COLLIDING`] that keeps its records in `format`.
fn colliding_campaign(format: &str) -> CampaignFolder {
    let campaign = format!(
        r#"
scenario = "base.toml"
seed = 3
replicates = 2
[[axis]]
key = "controller.k_r"
values = [0.05, 0.1]
[output]
trajectory = true
events = true
format = "{format}"
"#
    );
    CampaignFolder::new(&campaign, Some(COLLIDING))
}

#[test]
fn sweep_keeps_parquet_records_and_merges_them_as_it_merges_csv_runs() {
    let parquet = colliding_campaign("parquet");
    let (ok, stdout, stderr) = parquet.sweep("out", &["--jobs", "2"]);
    assert!(ok, "{stdout}{stderr}");
    let csv = colliding_campaign("csv");
    let (ok, stdout, stderr) = csv.sweep("out", &["--jobs", "2"]);
    assert!(ok, "{stdout}{stderr}");
    for run in ["r00000", "r00001", "r00002", "r00003"] {
        let parquet_run = parquet.out("out").join("runs").join(run);
        let csv_run = csv.out("out").join("runs").join(run);
        assert!(parquet_run.join("trajectory.parquet").is_file(), "{run}");
        assert!(!parquet_run.join("trajectory.csv").exists(), "{run}");
        assert_eq!(
            rows::<TrajectoryRow>(&parquet_run),
            rows::<TrajectoryRow>(&csv_run),
            "{run}"
        );
        let events = rows::<EventRow>(&parquet_run);
        assert!(!events.is_empty(), "{run}: the robots must collide");
        assert_eq!(events, rows::<EventRow>(&csv_run), "{run}");
    }
    let merged = table_without_wall_time(&parquet.out("out"));
    assert_eq!(merged.len(), 1 + 4);
    assert_eq!(column(&merged, "status"), ["completed"; 4]);
    assert_eq!(merged, table_without_wall_time(&csv.out("out")));
}
