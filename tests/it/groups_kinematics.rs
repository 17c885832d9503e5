//! Kinematics per robot group: a group's `kinematics`, wheel keys and `preset` reach its
//! robots and no others, a double integrator in a mixed run moves as it does alone, and
//! wheel keys or a heading on robots without a drive are located errors; a mixed run
//! records the drives' headings and leaves the others' empty.

use std::path::Path;

use swarmsim::scenario::{ScenarioOverrides, parse_scenario};
use swarmsim_api::{DifferentialDrive, KinematicsModel};

use crate::common;

/// A scenario with `robot` under `[robot]` and the `[[robots]]` entries `robots`.
fn scenario(robot: &str, robots: &str) -> String {
    format!(
        "name = \"group-kinematics\"\n[simulation]\ndt = 0.01\nduration = 2.0\n[robot]\n{robot}\n[controller]\nk = 1.0\nk_r = 0.05\np = 0.4\nv_des = [0.3, 0.1]\nmax_force = 2.0\n{robots}"
    )
}

fn parse(text: &str) -> Result<swarmsim::scenario::Scenario, String> {
    parse_scenario(
        Path::new("groups.toml"),
        text.to_string(),
        ScenarioOverrides::default(),
    )
    .map_err(|e| e.to_string())
}

const TWO_KINDS: &str = "[[robots]]\nposition = [0.0, 0.0]\n[[robots]]\nposition = [0.0, 5.0]\nkinematics = \"differential-drive\"\nwheel_base = 0.12\nmax_wheel_speed = 0.25\n";

#[test]
fn a_group_kinematics_reaches_its_robots_and_no_others() {
    let s = parse(&scenario("radius = 0.1", TWO_KINDS)).unwrap();
    assert_eq!(s.kinematics_of(0), KinematicsModel::DoubleIntegrator);
    assert_eq!(
        s.kinematics_of(1),
        KinematicsModel::DifferentialDrive(DifferentialDrive {
            wheel_base: 0.12,
            max_wheel_speed: Some(0.25),
            max_wheel_acceleration: None,
            look_ahead: 0.05,
        })
    );
    assert!(s.any_robot_has_heading(), "robot 1 has one");
    assert_eq!(
        s.kinematics,
        KinematicsModel::DoubleIntegrator,
        "[robot]'s own"
    );
}

#[test]
fn a_group_preset_fills_its_body_and_drive_and_robot_keys_fill_the_rest() {
    let robots = "[[robots]]\nposition = [0.0, 0.0]\n[[robots]]\nposition = [0.0, 5.0]\npreset = \"foot-bot\"\n";
    let s = parse(&scenario(
        "radius = 0.05\nmass = 0.5\nkinematics = \"single-integrator\"",
        robots,
    ))
    .unwrap();
    let foot_bot = &s.groups[s.robots[1].group as usize];
    assert_eq!((foot_bot.body.radius, foot_bot.body.mass), (0.085, 1.6));
    let KinematicsModel::DifferentialDrive(d) = foot_bot.kinematics else {
        panic!("{:?}", foot_bot.kinematics)
    };
    assert_eq!((d.wheel_base, d.max_wheel_speed), (0.14, Some(0.3)));
    assert_eq!(s.kinematics_of(0), KinematicsModel::SingleIntegrator);

    // A group that changes one wheel key keeps `[robot]`'s drive for the others.
    let robots = "[[robots]]\nposition = [0.0, 0.0]\n[[robots]]\nposition = [0.0, 5.0]\nmax_wheel_speed = 0.05\n";
    let s = parse(&scenario("preset = \"e-puck\"", robots)).unwrap();
    let KinematicsModel::DifferentialDrive(d) = s.kinematics_of(1) else {
        panic!()
    };
    assert_eq!((d.wheel_base, d.max_wheel_speed), (0.053, Some(0.05)));
}

#[test]
fn wheel_keys_or_a_heading_without_a_drive_are_located_errors() {
    let robots = "[[robots]]\nposition = [0.0, 0.0]\n[[robots]]\nposition = [0.0, 5.0]\nkinematics = \"single-integrator\"\nwheel_base = 0.1\n";
    let e = parse(&scenario("radius = 0.1", robots)).unwrap_err();
    assert!(
        e.contains("robots[1].wheel_base") && e.contains("0.1"),
        "{e}"
    );
    assert!(e.contains("is a differential-drive key"), "{e}");

    let robots = "[[robots]]\nposition = [0.0, 0.0]\nheading = 1.0\n[[robots]]\nposition = [0.0, 5.0]\nkinematics = \"differential-drive\"\nwheel_base = 0.1\nmax_wheel_speed = 0.2\n";
    let e = parse(&scenario("radius = 0.1", robots)).unwrap_err();
    assert!(e.contains("robots[0].heading"), "{e}");

    let robots = "[[robots]]\nposition = [0.0, 0.0]\npreset = \"roomba\"\n";
    let e = parse(&scenario("radius = 0.1", robots)).unwrap_err();
    assert!(
        e.contains("robots[0].preset") && e.contains("\"roomba\""),
        "{e}"
    );
}

#[test]
fn a_drive_without_a_wheel_base_or_a_wheel_speed_limit_is_a_located_error() {
    let e = parse(&scenario(
        "kinematics = \"differential-drive\"\nmax_wheel_speed = 0.2",
        "[[robots]]\nposition = [0.0, 0.0]\n",
    ))
    .unwrap_err();
    assert!(
        e.contains("`robot.kinematics` = \"differential-drive\"")
            && e.contains("needs `wheel_base`"),
        "{e}"
    );

    // A listed robot's own drive names its own key; `[robot]` stays a double integrator.
    let robots = "[[robots]]\nposition = [0.0, 0.0]\n[[robots]]\nposition = [0.0, 5.0]\nkinematics = \"differential-drive\"\nwheel_base = 0.1\n";
    let e = parse(&scenario("radius = 0.1", robots)).unwrap_err();
    assert!(
        e.contains("`robots[1].kinematics` = \"differential-drive\"")
            && e.contains("needs `max_wheel_speed`"),
        "{e}"
    );

    // A bad wheel figure is named at its key, with its value.
    let robots = "[[robots]]\nposition = [0.0, 0.0]\nlook_ahead = 0.02\n";
    let e = parse(&scenario(
        "kinematics = \"differential-drive\"\nwheel_base = 0.1\nmax_wheel_speed = -0.2",
        robots,
    ))
    .unwrap_err();
    assert!(e.contains("`robot.max_wheel_speed` = -0.2"), "{e}");
}

#[test]
fn a_double_integrator_in_a_mixed_run_moves_as_it_does_alone() {
    // The robots are 5 m apart and sense nothing: robot 0 must follow the same path
    // whether robot 1 is a differential drive or absent.
    let alone = common::parse(&scenario(
        "radius = 0.1",
        "[[robots]]\nposition = [0.0, 0.0]\n",
    ));
    let mixed = common::parse(&scenario("radius = 0.1", TWO_KINDS));
    let (mut a, _) = common::run(&alone);
    let (mut m, _) = common::run(&mixed);
    let a = common::final_states(&mut a);
    let m = common::final_states(&mut m);
    assert_eq!(a[0], m[0]);
    // Robot 1 is driven as a differential drive: it starts at rest facing +x and must
    // turn towards v_des, so its displacement differs from the holonomic robot's.
    let displacement = m[1].0 - glam::DVec2::new(0.0, 5.0);
    assert!((displacement - a[0].0).length() > 1e-3, "{displacement}");
    assert!(m[1].1.length() > 0.05, "{:?}", m[1]);
}

/// Runs `scenarios/robots/mixed_drives.toml` for `duration` seconds into `out`, with the
/// extra arguments `extra`.
fn run_mixed_drives(out: &Path, duration: &str, extra: &[&str]) -> std::path::PathBuf {
    let set = format!("simulation.duration={duration}");
    let mut args = vec![
        "run",
        "scenarios/robots/mixed_drives.toml",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
        "--set",
        &set,
    ];
    args.extend_from_slice(extra);
    let (ok, _, stderr) = common::swarmsim(&args);
    assert!(ok, "{stderr}");
    out.to_path_buf()
}

#[test]
fn a_run_mixing_drives_and_double_integrators_records_the_drives_headings_only() {
    use swarmsim::record::{RecordReader, TrajectoryRow};
    let dir = tempfile::tempdir().unwrap();
    let run = |name: &str, extra: &[&str]| run_mixed_drives(&dir.path().join(name), "3.0", extra);
    let csv = run("csv", &[]);
    let kinds: Vec<bool> = std::fs::read_to_string(csv.join("robots.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.ends_with(",differential-drive"))
        .collect();
    assert_eq!(kinds.iter().filter(|&&d| d).count(), 16, "{kinds:?}");
    let trajectory = std::fs::read_to_string(csv.join("trajectory.csv")).unwrap();
    let mut lines = trajectory.lines();
    assert_eq!(
        lines.next(),
        Some("t,robot,x,y,vx,vy,ux,uy,gap,obstacle,theta")
    );
    let mut rows = 0;
    for line in lines {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), 11, "{line}");
        let robot: usize = fields[1].parse().unwrap();
        let theta = fields[10];
        if kinds[robot] {
            let theta: f64 = theta.parse().unwrap();
            assert!((-std::f64::consts::PI..std::f64::consts::PI).contains(&theta));
        } else {
            // No heading: an empty field, never NaN.
            assert_eq!(theta, "", "{line}");
        }
        rows += 1;
    }
    assert_eq!(rows, 40 * 7, "frames at 0, 0.5, ..., 3 s");
    let read = |out: &std::path::Path| -> Vec<TrajectoryRow> {
        RecordReader::<TrajectoryRow>::find(out)
            .unwrap()
            .unwrap()
            .map(|r| r.unwrap().1)
            .collect()
    };
    let from_csv = read(&csv);
    assert!(
        from_csv
            .iter()
            .all(|r| r.theta.is_some() == kinds[r.robot as usize])
    );
    // Parquet holds nulls where the CSV is empty, and convert goes both ways byte for byte.
    #[cfg(feature = "parquet")]
    {
        use swarmsim::record::{RecordFormat, convert_run};
        let parquet = run("parquet", &["--format", "parquet"]);
        assert_eq!(read(&parquet), from_csv);
        convert_run(&parquet, RecordFormat::Csv, true).unwrap();
        let written = std::fs::read(csv.join("trajectory.csv")).unwrap();
        assert!(std::fs::read(parquet.join("trajectory.csv")).unwrap() == written);
        let original_parquet =
            std::fs::read(run("again", &["--format", "parquet"]).join("trajectory.parquet"))
                .unwrap();
        convert_run(&csv, RecordFormat::Parquet, true).unwrap();
        assert!(std::fs::read(csv.join("trajectory.parquet")).unwrap() == original_parquet);
        convert_run(&csv, RecordFormat::Csv, true).unwrap();
        assert!(std::fs::read(csv.join("trajectory.csv")).unwrap() == written);
    }
}

#[test]
fn a_mixed_record_draws_heading_lines_for_the_drives_only() {
    use swarmsim::plot::{RobotMark, RunRecord};
    use swarmsim::replay::ReplayData;
    let dir = tempfile::tempdir().unwrap();
    let out = run_mixed_drives(&dir.path().join("mixed"), "1.0", &[]);
    let record = RunRecord::load(&out).unwrap();
    let table = record.trajectory.as_ref().unwrap();
    assert!(table.has_headings());
    // The 24 small double integrators come first (the first spawn group).
    let small: Vec<usize> = (0..24).collect();
    assert_eq!(table.robots_without_heading(), small);
    let data = ReplayData::pack(&record, table);
    assert_eq!(data.meta.without_heading, small);
    assert_eq!(data.headings.len(), data.speed_errors.len());
    for robot in 0..40 {
        let mark = RobotMark::of(&record, robot, table.sample(0, robot)).unwrap();
        assert_eq!(mark.heading_tip.is_some(), robot >= 24, "robot {robot}");
    }
}
