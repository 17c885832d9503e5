//! The trajectory's `theta` column: written when the robots have a heading (a
//! differential drive), with the heading the velocity points along; absent otherwise;
//! the same rows in CSV and Parquet, and `swarmsim convert` both ways keeps it.

use std::fs;
use std::path::{Path, PathBuf};

use swarmsim::record::{RecordReader, TrajectoryRow};

use crate::common::run_into;

/// Two e-puck-like robots turning from their initial headings toward a goal behind
/// them, and so through every quadrant of the heading.
fn turning(kinematics: &str) -> String {
    format!(
        r#"
name = "heading"
[simulation]
dt = 0.01
duration = 6.0
record_every = 5
[robot]
radius = 0.035
mass = 0.4
sensing_range = 0.3
{kinematics}
[controller]
k = 2.0
k_r = 0.01
p = 0.4
v_des = [-0.1, 0.02]
[[robots]]
position = [0.0, 0.0]
heading = 0.3
[[robots]]
position = [0.0, 0.5]
heading = -2.0
"#
    )
}

/// `text` without its robots' `heading` keys, which only a differential drive takes.
fn without_headings(text: &str) -> String {
    text.replace("heading = 0.3\n", "")
        .replace("heading = -2.0\n", "")
}

const DIFFERENTIAL_DRIVE: &str = "kinematics = \"differential-drive\"\nwheel_base = 0.053\nmax_wheel_speed = 0.15\nmax_wheel_acceleration = 2.0\nlook_ahead = 0.02";

/// Runs `text` into `dir/out` with the extra arguments `extra`.
fn run(dir: &Path, text: &str, out: &str, extra: &[&str]) -> PathBuf {
    let scenario = dir.join(format!("{out}.toml"));
    fs::write(&scenario, text).unwrap();
    let out = dir.join(out);
    run_into(&scenario, &out, extra);
    out
}

fn rows(dir: &Path) -> Vec<TrajectoryRow> {
    RecordReader::<TrajectoryRow>::find(dir)
        .unwrap()
        .expect("a trajectory record")
        .map(|r| r.unwrap().1)
        .collect()
}

fn header(dir: &Path) -> String {
    let text = fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    text.lines().next().unwrap().to_string()
}

#[test]
fn a_differential_drive_run_records_the_heading_its_velocity_points_along() {
    let dir = tempfile::tempdir().unwrap();
    let out = run(dir.path(), &turning(DIFFERENTIAL_DRIVE), "drive", &[]);
    assert_eq!(header(&out), "t,robot,x,y,vx,vy,ux,uy,gap,obstacle,theta");
    let rows = rows(&out);
    assert_eq!(rows.len(), 2 * 121);
    // The initial headings, wrapped into [-pi, pi) (which rounds 0.3 by one ulp).
    for (row, given) in rows[..2].iter().zip([0.3, -2.0]) {
        let theta = row.theta.unwrap();
        assert!(
            (theta - given).abs() < 1e-15,
            "robot {}: {theta}",
            row.robot
        );
    }
    let mut moving = 0;
    for row in &rows {
        let theta = row.theta.expect("every row has a heading");
        assert!((-std::f64::consts::PI..std::f64::consts::PI).contains(&theta));
        let speed = row.vx.hypot(row.vy);
        if speed > 1e-3 {
            moving += 1;
            // No lateral slip in free motion: the velocity is along the recorded heading (forward
            // or back),
            // so the heading is the one of the same instant as the state.
            let lateral = -theta.sin() * row.vx + theta.cos() * row.vy;
            assert!(lateral.abs() < 1e-9, "t = {}: lateral {lateral}", row.t);
        }
    }
    assert!(moving > rows.len() / 2, "{moving} moving rows");
    let last = &rows[rows.len() - 2..];
    for row in last {
        let theta = row.theta.unwrap();
        // Both have turned toward v_des, which points left.
        assert!(theta.cos() < -0.9, "robot {} ends at {theta}", row.robot);
    }
}

#[test]
fn a_run_without_headings_has_no_theta_column() {
    let dir = tempfile::tempdir().unwrap();
    for (kinematics, name) in [
        ("", "double"),
        ("kinematics = \"single-integrator\"", "single"),
    ] {
        let text = without_headings(&turning(kinematics));
        let out = run(dir.path(), &text, name, &[]);
        assert_eq!(
            header(&out),
            "t,robot,x,y,vx,vy,ux,uy,gap,obstacle",
            "{name}"
        );
        let text = fs::read_to_string(out.join("trajectory.csv")).unwrap();
        assert!(text.lines().all(|l| l.split(',').count() == 10), "{name}");
        assert!(rows(&out).iter().all(|r| r.theta.is_none()), "{name}");
    }
}

#[cfg(feature = "parquet")]
#[test]
fn parquet_holds_the_csv_headings_and_convert_keeps_them_byte_for_byte() {
    use swarmsim::record::{RecordFormat, convert_run};
    let dir = tempfile::tempdir().unwrap();
    let text = turning(DIFFERENTIAL_DRIVE);
    let csv = run(dir.path(), &text, "csv", &[]);
    let parquet = run(dir.path(), &text, "parquet", &["--format", "parquet"]);
    assert!(!parquet.join("trajectory.csv").exists());
    let bits = |rows: Vec<TrajectoryRow>| -> Vec<(u32, u64, Option<u64>)> {
        rows.into_iter()
            .map(|r| (r.robot, r.x.to_bits(), r.theta.map(f64::to_bits)))
            .collect()
    };
    let from_csv = bits(rows(&csv));
    assert!(from_csv.iter().all(|r| r.2.is_some()));
    assert_eq!(bits(rows(&parquet)), from_csv);
    // Parquet to CSV gives the CSV run's file, and CSV to Parquet and back the same.
    convert_run(&parquet, RecordFormat::Csv, true).unwrap();
    let original = fs::read(csv.join("trajectory.csv")).unwrap();
    assert!(fs::read(parquet.join("trajectory.csv")).unwrap() == original);
    convert_run(&csv, RecordFormat::Parquet, true).unwrap();
    assert_eq!(bits(rows(&csv)), from_csv);
    convert_run(&csv, RecordFormat::Csv, true).unwrap();
    assert!(fs::read(csv.join("trajectory.csv")).unwrap() == original);
}

#[test]
fn the_replay_and_the_figures_draw_each_heading_at_the_robots_own_radius() {
    use swarmsim::plot::{RobotMark, RunRecord};
    use swarmsim::replay::{ReplayData, quantise_heading};
    let dir = tempfile::tempdir().unwrap();
    let out = run(dir.path(), &turning(DIFFERENTIAL_DRIVE), "drive", &[]);
    let record = RunRecord::load(&out).unwrap();
    let table = record.trajectory.as_ref().unwrap();
    assert!(table.has_headings());
    let data = ReplayData::pack(&record, table);
    assert_eq!(data.headings.len(), data.speed_errors.len());
    let rows = rows(&out);
    for (row, &embedded) in rows.iter().zip(&data.headings) {
        assert_eq!(
            embedded,
            quantise_heading(row.theta.unwrap()),
            "t = {}",
            row.t
        );
    }
    // The heading line of the last frame ends on the rim, along the recorded heading.
    let last = rows.last().unwrap();
    let frame = table.frames() - 1;
    let mark = RobotMark::of(&record, 1, table.sample(frame, 1)).unwrap();
    let tip = mark.heading_tip.expect("a heading mark") - mark.center;
    assert!((tip.length() - 0.035).abs() < 1e-12);
    let theta = last.theta.unwrap() as f32;
    assert!((tip.y.atan2(tip.x) as f32 - theta).abs() < 1e-6);
    assert_eq!(mark.sensing, 0.035 + 0.3);
    // Without headings: no mark, nothing embedded.
    let text = without_headings(&turning(""));
    let plain = RunRecord::load(&run(dir.path(), &text, "plain", &[])).unwrap();
    let table = plain.trajectory.as_ref().unwrap();
    assert!(ReplayData::pack(&plain, table).headings.is_empty());
    assert_eq!(
        RobotMark::of(&plain, 0, table.sample(0, 0))
            .unwrap()
            .heading_tip,
        None
    );
}

#[test]
fn robots_of_two_sizes_are_drawn_at_their_radii_from_robots_csv() {
    use swarmsim::plot::{RobotMark, RunRecord};
    use swarmsim::replay::ReplayData;
    let dir = tempfile::tempdir().unwrap();
    let text = fs::read_to_string(crate::common::scenario_path("swarm/mixed_sizes.toml"))
        .unwrap()
        .replacen("duration = 120.0", "duration = 1.0", 1);
    let out = run(dir.path(), &text, "mixed", &[]);
    let table_text = fs::read_to_string(out.join("robots.csv")).unwrap();
    let expected: Vec<f64> = table_text
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(2).unwrap().parse().unwrap())
        .collect();
    let distinct: std::collections::BTreeSet<u64> = expected.iter().map(|r| r.to_bits()).collect();
    assert!(distinct.len() >= 2, "two sizes: {expected:?}");
    let record = RunRecord::load(&out).unwrap();
    assert_eq!(record.radii, expected);
    let table = record.trajectory.as_ref().unwrap();
    for (robot, &radius) in expected.iter().enumerate() {
        let mark = RobotMark::of(&record, robot, table.sample(0, robot)).unwrap();
        assert_eq!(mark.radius, radius, "robot {robot}");
    }
    let data = ReplayData::pack(&record, table);
    assert_eq!(data.meta.radii, expected);
    assert_eq!(
        data.meta.radius,
        expected.iter().copied().fold(0.0, f64::max)
    );
    // A run of one group writes no robots.csv: every robot has `[robot] radius`.
    let one = run(dir.path(), &without_headings(&turning("")), "one", &[]);
    assert!(!one.join("robots.csv").exists());
    let record = RunRecord::load(&one).unwrap();
    assert!(record.radii.is_empty());
    assert_eq!(record.radius(1), 0.035);
}
