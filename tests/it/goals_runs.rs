//! Goal-seeking runs: path ratio of a lone robot, arrival radius, stuck and trapped
//! robots, the navigation metrics against a hand computation, the stop condition, and
//! byte-identical output over thread counts and checkpoint/resume.

use std::fs;
use std::path::Path;
use std::process::Command;

use glam::DVec2;
use swarmsim::default_plugins;
use swarmsim::goals::{GoalProgress, RobotOutcome, navigation_summary};
use swarmsim::sim::{Simulation, SimulationOptions};
use swarmsim_api::{Kinematics, Robot};
use tempfile::TempDir;

use crate::common::{parse, run};

/// A scenario of `duration` seconds with `[goals] v0 = v0` plus `extra_goals` keys;
/// `body` adds robots and obstacles.
fn scenario(duration: f64, v0: f64, extra_goals: &str, body: &str) -> String {
    format!(
        r#"name = "goal-runs"

[simulation]
dt = 0.01
duration = {duration:?}
record_every = 10

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
avoid_robots = true

[goals]
v0 = {v0:?}
{extra_goals}

{body}"#
    )
}

fn navigation(summary: &swarmsim::record::RunSummary) -> &serde_json::Value {
    summary
        .extras
        .get("navigation")
        .expect("a navigation section")
}

#[test]
fn a_lone_robot_in_free_space_goes_straight_and_stops_the_run() {
    let text = scenario(
        300.0,
        0.1,
        "",
        "[[robots]]\nposition = [-1.0, 0.5]\ngoal = [2.0, 4.5]\n",
    );
    let (_, summary) = run(&parse(&text));
    let nav = navigation(&summary);
    assert_eq!(nav["arrived"], 1);
    assert_eq!(nav["success_rate"], 1.0);
    assert_eq!(nav["ended_by"], "all_arrived");
    let ratio = nav["path_ratio"]["mean"].as_f64().unwrap();
    assert!((ratio - 1.0).abs() < 1e-6, "path ratio {ratio}");
    // The run ends at the arrival, not at its duration.
    let arrival = nav["makespan"].as_f64().unwrap();
    assert!((summary.sim_time - arrival).abs() < 1e-9);
    assert!(summary.sim_time < 300.0);
    // 5 m at 0.1 m/s is 50 s; the start from rest and the slow-down cost the rest.
    let extra = nav["extra_time"]["mean"].as_f64().unwrap();
    assert!(
        (extra - (arrival - 50.0)).abs() < 1e-9 && extra > 0.0,
        "{extra}"
    );
}

#[test]
fn arrival_is_the_first_state_within_the_arrival_radius() {
    let text = scenario(
        300.0,
        0.1,
        "arrival_radius = 0.2\nstop_when_arrived = false",
        "[[robots]]\nposition = [0.0, 0.0]\ngoal = [3.0, 0.0]\n",
    );
    let scenario = parse(&text);
    let mut sim =
        Simulation::new(&scenario, &default_plugins(), SimulationOptions::default()).unwrap();
    let goal = DVec2::new(3.0, 0.0);
    let mut first_within = None;
    let mut last_outside = 0.0;
    // 2.8 m at 0.1 m/s is 28 s; 40 s leaves room for the start from rest.
    for step in 1..=4000u64 {
        sim.step().unwrap();
        let world = sim.world_mut();
        let (k, progress) = world
            .query::<(&Kinematics, &GoalProgress)>()
            .single(world)
            .unwrap();
        let distance = (k.position - goal).length();
        let t = step as f64 * 0.01;
        if distance > 0.2 {
            last_outside = t;
            assert!(progress.arrived_at.is_none(), "arrived outside at t = {t}");
        } else if first_within.is_none() {
            first_within = Some(t);
            assert_eq!(progress.arrived_at, Some(t));
        }
    }
    let first = first_within.expect("it got there");
    assert!((first - last_outside - 0.01).abs() < 1e-9);
}

#[test]
fn a_symmetric_head_on_pair_deadlocks_and_is_stuck_and_trapped() {
    let text = scenario(
        120.0,
        0.1,
        "",
        "[[robots]]\nposition = [-1.5, 0.0]\ngoal = [1.5, 0.0]\n\n[[robots]]\nposition = [1.5, 0.0]\ngoal = [-1.5, 0.0]\n",
    );
    let (_, summary) = run(&parse(&text));
    let nav = navigation(&summary);
    assert_eq!(nav["arrived"], 0);
    assert_eq!(nav["ended_by"], "duration");
    assert_eq!(nav["stuck"]["count"], 2, "{nav}");
    let stuck = nav["stuck"]["robots"].as_array().unwrap();
    assert_eq!(stuck[0]["robot"], 0);
    assert_eq!(stuck[1]["robot"], 1);
    assert!(stuck[0]["x"].as_f64().unwrap() < 0.0 && stuck[1]["x"].as_f64().unwrap() > 0.0);
    // Their own desired speed is v0, though `[controller] v_des` is zero.
    assert_eq!(summary.trapped.count, 2);
    assert_eq!(summary.collisions.robot_robot, 0);
}

#[test]
fn a_slow_robot_that_keeps_moving_is_not_stuck() {
    // 0.02 m/s over the 10 s window is 0.2 m, twice the default threshold (one radius).
    let text = scenario(
        60.0,
        0.02,
        "",
        "[[robots]]\nposition = [0.0, 0.0]\ngoal = [10.0, 0.0]\n",
    );
    let (_, summary) = run(&parse(&text));
    let nav = navigation(&summary);
    assert_eq!(nav["arrived"], 0);
    assert_eq!(nav["stuck"]["count"], 0, "{nav}");
    assert_eq!(nav["stuck"]["threshold_m"], 0.1);
    assert_eq!(summary.trapped.count, 0);
}

#[test]
fn a_robot_at_the_saddle_behind_a_circle_is_trapped_by_its_own_desired_velocity() {
    // On the axis of a circle, exactly behind it: the robot settles at the saddle where
    // repulsion balances regulation. `[controller] v_des` is zero; the robot's own is v0.
    let text = scenario(
        200.0,
        0.1,
        "",
        "[[robots]]\nposition = [-2.0, 0.0]\ngoal = [2.0, 0.0]\n\n[[obstacles]]\nshape = \"circle\"\ncenter = [0.0, 0.0]\nradius = 0.5\n",
    );
    let (_, summary) = run(&parse(&text));
    assert_eq!(summary.trapped.count, 1, "{:?}", summary.trapped);
    assert_eq!(summary.trapped.robots[0].robot, 0);
    assert_eq!(navigation(&summary)["stuck"]["count"], 1);
    assert_eq!(summary.collisions.robot_obstacle, 0);
}

#[test]
fn the_metrics_equal_a_hand_computation() {
    let outcome = |robot: u32, straight: f64, path: f64, arrived: Option<f64>| RobotOutcome {
        robot,
        start: DVec2::ZERO,
        goal: DVec2::new(straight, 0.0),
        straight,
        path_length: path,
        arrived_at: arrived,
        arrival_point: arrived.map(|_| DVec2::new(straight, 0.0)),
        final_position: DVec2::new(if arrived.is_some() { straight } else { 0.5 }, 0.0),
        looping: false,
        window_displacement: Some(if arrived.is_some() { 1.0 } else { 0.01 }),
    };
    let outcomes = [
        outcome(0, 1.0, 1.0, Some(12.0)),
        outcome(1, 2.0, 3.0, Some(30.0)),
        outcome(2, 4.0, 5.0, Some(50.0)),
        outcome(3, 2.0, 0.6, None),
    ];
    let s = navigation_summary(&outcomes, 0.1, "duration", 10.0, 0.1);
    assert_eq!(s.arrived, 3);
    assert_eq!(s.success_rate, Some(0.75));
    // Times 12, 30, 50: mean 92/3, median 30, p90 at rank 1.8: 30 + 0.8 * 20 = 46.
    assert_eq!(s.time_to_goal.mean, Some(92.0 / 3.0));
    assert_eq!(s.time_to_goal.median, Some(30.0));
    assert!((s.time_to_goal.p90.unwrap() - 46.0).abs() < 1e-12);
    assert_eq!(s.time_to_goal.max, Some(50.0));
    assert_eq!(s.makespan, None, "one robot never arrived");
    // Extra time over straight / v0: 2, 10, 10.
    assert!((s.extra_time.mean.unwrap() - 22.0 / 3.0).abs() < 1e-12);
    assert!((s.extra_time.p90.unwrap() - 10.0).abs() < 1e-12);
    // Ratios 1, 1.5, 1.25: mean 1.25, p90 at rank 1.8 of [1, 1.25, 1.5]: 1.45.
    assert!((s.path_ratio.mean.unwrap() - 1.25).abs() < 1e-12);
    assert!((s.path_ratio.p90.unwrap() - 1.45).abs() < 1e-12);
    assert_eq!(s.stuck.count, 1);
    assert_eq!(s.stuck.robots[0].robot, 3);
    assert_eq!(s.stuck.robots[0].x, 0.5);
}

/// A scenario with waypoints, a patrol and a group, 6 s long, written to `dir`.
fn waypoint_scenario(dir: &Path, checkpoint: bool) -> String {
    let output = if checkpoint {
        "\n[output]\ncheckpoint_every = 2.0\n"
    } else {
        ""
    };
    let text = scenario(
        6.0,
        0.5,
        "arrival_radius = 0.1\nslow_radius = 0.2",
        r#"[[robots]]
position = [0.0, 0.0]
waypoints = [[0.6, 0.4], [1.2, -0.3]]
goal = [1.6, 0.0]

[[robots]]
position = [0.0, 1.5]
waypoints = [[0.5, 1.5]]
goal = [0.5, 2.0]
loop = true

[[spawn]]
kind = "grid"
count = 16
min = [-3.0, -1.0]
max = [-2.0, 0.0]
min_spacing = 0.3
goal = { rule = "antipodal", through = [-0.5, 0.5] }
"#,
    ) + output;
    let name = if checkpoint { "ck.toml" } else { "plain.toml" };
    fs::write(dir.join(name), &text).unwrap();
    name.to_string()
}

/// Runs the binary in `dir` with `args` and the environment `env`.
pub(crate) fn swarmsim_in(dir: &Path, args: &[&str], env: &[(&str, &str)]) -> std::process::Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_swarmsim"));
    command.args(args).current_dir(dir);
    for (k, v) in env {
        command.env(k, v);
    }
    command.output().expect("the swarmsim binary runs")
}

/// The bytes of `dir/file`.
pub(crate) fn read(dir: &Path, file: &str) -> Vec<u8> {
    fs::read(dir.join(file)).unwrap_or_else(|e| panic!("{}: {e}", dir.join(file).display()))
}

#[test]
fn goals_are_byte_identical_on_one_and_two_threads() {
    let dir = TempDir::new().unwrap();
    let file = waypoint_scenario(dir.path(), false);
    for threads in ["1", "2"] {
        let out = swarmsim_in(
            dir.path(),
            &[
                "run",
                &file,
                "--out",
                threads,
                "--threads",
                threads,
                "--quiet",
            ],
            &[],
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    for f in ["trajectory.csv", "events.csv", "goals.csv"] {
        assert!(
            read(&dir.path().join("1"), f) == read(&dir.path().join("2"), f),
            "{f} differs"
        );
    }
    let goals = String::from_utf8(read(&dir.path().join("1"), "goals.csv")).unwrap();
    assert_eq!(goals.lines().count(), 19, "a header and one row per robot");
}

#[test]
fn goals_and_waypoints_resume_byte_identical() {
    let dir = TempDir::new().unwrap();
    let plain = waypoint_scenario(dir.path(), false);
    let ck = waypoint_scenario(dir.path(), true);
    let out = swarmsim_in(
        dir.path(),
        &["run", &plain, "--out", "through", "--quiet"],
        &[],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = swarmsim_in(
        dir.path(),
        &["run", &ck, "--out", "resumed", "--quiet"],
        &[("SWARMSIM_TEST_KILL_AFTER_CHECKPOINT", "1")],
    );
    use std::os::unix::process::ExitStatusExt;
    assert_eq!(out.status.signal(), Some(9));
    let out = swarmsim_in(dir.path(), &["run", "--resume", "resumed", "--quiet"], &[]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for f in ["trajectory.csv", "events.csv", "goals.csv"] {
        assert!(
            read(&dir.path().join("through"), f) == read(&dir.path().join("resumed"), f),
            "{f} differs after resume"
        );
    }
    let summary = |d: &str| -> serde_json::Value {
        serde_json::from_slice(&read(&dir.path().join(d), "summary.json")).unwrap()
    };
    assert_eq!(
        summary("through")["navigation"],
        summary("resumed")["navigation"]
    );
}

#[test]
fn waypoints_are_visited_in_order_and_a_patrol_never_arrives() {
    let dir = TempDir::new().unwrap();
    waypoint_scenario(dir.path(), false);
    let text = fs::read_to_string(dir.path().join("plain.toml")).unwrap();
    let scenario = parse(&text.replace("duration = 6.0", "duration = 20.0"));
    let (mut sim, summary) = run(&scenario);
    let world = sim.world_mut();
    let mut rows: Vec<(u32, GoalProgress)> = world
        .query::<(&Robot, &GoalProgress)>()
        .iter(world)
        .map(|(r, p)| (r.id, *p))
        .collect();
    rows.sort_by_key(|r| r.0);
    assert!(rows[0].1.arrived_at.is_some(), "{:?}", rows[0]);
    assert_eq!(rows[0].1.next, 2, "at its last point");
    assert!(rows[1].1.arrived_at.is_none(), "a patrol never arrives");
    let nav = navigation(&summary);
    assert_eq!(nav["robots_with_goals"], 18);
    assert_eq!(nav["robots_with_final_goals"], 17);
}
