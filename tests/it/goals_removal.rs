//! `[goals] on_arrival = "remove"`: a robot that reached its last goal leaves the world.
//! Another robot crossing its goal spot neither senses nor touches it (with `hold` it is
//! deflected, or hits it); it writes no trajectory rows from its arrival on; the summary
//! still counts it; a circle swap with removal in free space; byte-identical output over
//! thread counts and checkpoint/resume.

use std::fs;
use std::path::Path;

use swarmsim_api::bevy_ecs::prelude::Has;
use swarmsim_api::{Kinematics, Removed, Robot};
use tempfile::TempDir;

use crate::common::{parse, run};
use crate::goals_runs::{read, swarmsim_in};

/// Robot 0 goes 1 m to `[1.05, 0]` and arrives after about 11 s; robot 1 then drives up
/// the line x = 1 from y = -3 to y = 3, through robot 0's goal spot, arriving after about
/// 60 s. `avoid_robots` decides whether robots sense each other.
fn crossing(on_arrival: &str, avoid_robots: bool, duration: f64) -> String {
    format!(
        r#"name = "removal-crossing"

[simulation]
dt = 0.01
duration = {duration:?}
record_every = 10

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
avoid_robots = {avoid_robots}

[goals]
v0 = 0.1
on_arrival = "{on_arrival}"

[[robots]]
position = [0.05, 0.0]
goal = [1.05, 0.0]

[[robots]]
position = [1.0, -3.0]
goal = [1.0, 3.0]
"#
    )
}

fn navigation(summary: &swarmsim::record::RunSummary) -> &serde_json::Value {
    summary
        .extras
        .get("navigation")
        .expect("a navigation section")
}

/// Robot `id`'s final position and whether it was removed.
fn final_state(sim: &mut swarmsim::sim::Simulation, id: u32) -> (glam::DVec2, bool) {
    let world = sim.world_mut();
    world
        .query::<(&Robot, &Kinematics, Has<Removed>)>()
        .iter(world)
        .find(|(r, _, _)| r.id == id)
        .map(|(_, k, removed)| (k.position, removed))
        .expect("every robot keeps its entity")
}

#[test]
fn a_robot_crosses_the_goal_of_a_removed_robot_without_sensing_it() {
    let (mut sim, summary) = run(&parse(&crossing("remove", true, 120.0)));
    let nav = navigation(&summary);
    assert_eq!(nav["arrived"], 2, "{nav}");
    assert_eq!(nav["ended_by"], "all_arrived");
    assert_eq!(summary.robots, 2, "removed robots still count");
    // Robot 1's desired velocity has no x component and nothing pushes it sideways: it
    // stays on x = 1 to the bit.
    let (end, removed) = final_state(&mut sim, 1);
    assert!(removed, "robot 1 left too, once it arrived");
    assert_eq!(end.x, 1.0, "robot 1 was deflected: {end}");
    let (at_goal, removed) = final_state(&mut sim, 0);
    assert!(removed);
    assert!((at_goal - glam::DVec2::new(1.05, 0.0)).length() <= 0.05);
    // The path ratio of both is that of a straight line.
    let ratio = nav["path_ratio"]["max"].as_f64().unwrap();
    assert!((ratio - 1.0).abs() < 1e-6, "path ratio {ratio}");

    // With hold the same crossing is deflected by robot 0 sitting on its goal.
    let (mut sim, summary) = run(&parse(&crossing("hold", true, 120.0)));
    let (end, removed) = final_state(&mut sim, 1);
    assert!(!removed);
    assert!(
        (end.x - 1.0).abs() > 1e-3,
        "robot 1 was not deflected: {end}"
    );
    assert!(navigation(&summary)["path_ratio"]["max"].as_f64().unwrap() > 1.0 + 1e-6);
}

#[test]
fn a_removed_robot_has_no_engine_contacts() {
    // Robots that do not sense each other: robot 1 drives straight into where robot 0
    // holds, and the engine reports the contact; removed, robot 0 is not there.
    let (_, held) = run(&parse(&crossing("hold", false, 80.0)));
    assert!(held.collisions.robot_robot >= 1, "{:?}", held.collisions);
    let (mut sim, removed) = run(&parse(&crossing("remove", false, 80.0)));
    assert_eq!(
        removed.collisions.robot_robot, 0,
        "{:?}",
        removed.collisions
    );
    assert_eq!(removed.analytic_collisions.robot_robot, 0);
    assert_eq!(navigation(&removed)["arrived"], 2);
    assert_eq!(final_state(&mut sim, 1).0.x, 1.0);
    let physics = sim.world().resource::<swarmsim::physics::PhysicsWorld>();
    assert_eq!(
        physics.robots_in_engine(),
        0,
        "no removed body is in the engine"
    );
}

fn ok(out: &std::process::Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `(robot, t)` of every trajectory row in `dir`.
fn rows(dir: &Path) -> Vec<(u32, f64)> {
    let mut reader = csv::Reader::from_path(dir.join("trajectory.csv")).unwrap();
    let header = reader.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (t, robot) = (col("t"), col("robot"));
    reader
        .records()
        .map(|r| {
            let r = r.unwrap();
            (r[robot].parse().unwrap(), r[t].parse().unwrap())
        })
        .collect()
}

/// `(robot, time_to_goal_s)` from `dir/goals.csv`.
fn arrivals(dir: &Path) -> Vec<(u32, Option<f64>)> {
    swarmsim::record::read_goal_table(dir)
        .unwrap()
        .expect("a goals table")
        .iter()
        .map(|r| (r.robot, r.time_to_goal_s))
        .collect()
}

#[test]
fn a_removed_robot_writes_no_rows_from_its_arrival_on() {
    let dir = TempDir::new().unwrap();
    fs::write(dir.path().join("c.toml"), crossing("remove", true, 120.0)).unwrap();
    ok(&swarmsim_in(
        dir.path(),
        &["run", "c.toml", "--out", "out", "--quiet"],
        &[],
    ));
    let out = dir.path().join("out");
    let rows = rows(&out);
    let record_interval = 0.1;
    for (robot, arrived) in arrivals(&out) {
        let arrived = arrived.expect("both arrive");
        let last = rows
            .iter()
            .filter(|(r, _)| *r == robot)
            .map(|(_, t)| *t)
            .fold(f64::NEG_INFINITY, f64::max);
        // The last row is the last record step before the arrival.
        assert!(
            last < arrived && last >= arrived - record_interval - 1e-9,
            "robot {robot}: last row at {last} s, arrived at {arrived} s"
        );
    }
    // Robot 1 keeps writing rows after robot 0 left.
    let arrived_0 = arrivals(&out)[0].1.unwrap();
    assert!(rows.iter().any(|&(r, t)| r == 1 && t > arrived_0 + 10.0));
}

/// Robots evenly on a circle of radius `radius` swap to the antipodal points.
fn circle_swap(count: usize, radius: f64, on_arrival: &str, extra: &str) -> String {
    let mut text = format!(
        r#"name = "removal-circle"

[simulation]
dt = 0.01
duration = 200.0
record_every = 50

[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.0, 0.0]
avoid_robots = true

[goals]
v0 = 0.1
on_arrival = "{on_arrival}"
{extra}
"#
    );
    for i in 0..count {
        let a = std::f64::consts::TAU * i as f64 / count as f64;
        let (x, y) = (radius * a.cos(), radius * a.sin());
        text += &format!(
            "\n[[robots]]\nposition = [{x:?}, {y:?}]\ngoal = [{:?}, {:?}]\n",
            -x, -y
        );
    }
    text
}

#[test]
fn a_circle_swap_with_removal_in_free_space_arrives_without_collisions() {
    let (mut sim, summary) = run(&parse(&circle_swap(12, 1.0, "remove", "")));
    let nav = navigation(&summary);
    assert_eq!(nav["arrived"], 12, "{nav}");
    assert_eq!(nav["success_rate"], 1.0);
    assert_eq!(nav["ended_by"], "all_arrived");
    assert_eq!(summary.collisions.robot_robot, 0);
    assert_eq!(summary.analytic_collisions.robot_robot, 0);
    assert_eq!(summary.trapped.count, 0);
    assert_eq!(nav["stuck"]["count"], 0);
    let makespan = nav["makespan"].as_f64().unwrap();
    assert!((summary.sim_time - makespan).abs() < 1e-9);
    for id in 0..12 {
        assert!(final_state(&mut sim, id).1, "robot {id} was not removed");
    }
}

/// 1100 robots (above the size at which the stages run in parallel) in a 10 x 110
/// grid go 1 m to the right, arriving at many different steps, over 4 s.
fn many(dir: &Path, checkpoint: bool) -> String {
    let mut text = r#"name = "removal-many"

[simulation]
dt = 0.01
duration = 4.0
record_every = 5

[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.0, 0.0]
avoid_robots = true

[goals]
v0 = 0.5
slow_radius = 0.2
arrival_radius = 0.1
on_arrival = "remove"

[[spawn]]
kind = "random"
count = 1100
min = [0.0, 0.0]
max = [14.0, 14.0]
min_spacing = 0.3
goal = { rule = "offset", offset = [1.0, 0.2] }
"#
    .to_string();
    if checkpoint {
        text += "\n[output]\ncheckpoint_every = 1.5\n";
    }
    let name = if checkpoint { "ck.toml" } else { "plain.toml" };
    fs::write(dir.join(name), &text).unwrap();
    name.to_string()
}

#[test]
fn removal_is_byte_identical_on_one_and_two_threads_and_after_resume() {
    let dir = TempDir::new().unwrap();
    let plain = many(dir.path(), false);
    let ck = many(dir.path(), true);
    for threads in ["1", "2"] {
        ok(&swarmsim_in(
            dir.path(),
            &[
                "run",
                &plain,
                "--out",
                threads,
                "--threads",
                threads,
                "--quiet",
            ],
            &[],
        ));
    }
    let out = swarmsim_in(
        dir.path(),
        &["run", &ck, "--out", "resumed", "--quiet"],
        &[("SWARMSIM_TEST_KILL_AFTER_CHECKPOINT", "2")],
    );
    use std::os::unix::process::ExitStatusExt;
    assert_eq!(out.status.signal(), Some(9));
    ok(&swarmsim_in(
        dir.path(),
        &["run", "--resume", "resumed", "--quiet"],
        &[],
    ));
    for f in ["trajectory.csv", "events.csv", "goals.csv"] {
        let one = read(&dir.path().join("1"), f);
        assert!(one == read(&dir.path().join("2"), f), "{f} differs");
        assert!(
            one == read(&dir.path().join("resumed"), f),
            "{f} differs after resume"
        );
    }
    let summary = |d: &str| -> serde_json::Value {
        serde_json::from_slice(&read(&dir.path().join(d), "summary.json")).unwrap()
    };
    assert_eq!(summary("1")["navigation"], summary("resumed")["navigation"]);
    // Removals happened before the checkpoint at 3 s and after it.
    let times: Vec<f64> = arrivals(&dir.path().join("1"))
        .iter()
        .filter_map(|(_, t)| *t)
        .collect();
    assert!(
        times.iter().any(|&t| t < 3.0) && times.iter().any(|&t| t > 3.0),
        "{times:?}"
    );
}

#[test]
fn no_control_law_senses_a_removed_robot() {
    // Under every law robot 1 drives straight up x = 1 through the spot where robot 0
    // left the world; held there, robot 0 turns each law's robot 1 aside.
    for law in ["social_force", "orca", "cbf"] {
        let with_law = |on_arrival: &str| {
            crossing(on_arrival, true, 120.0).replace(
                "avoid_robots = true\n",
                &format!("avoid_robots = true\nlaw = \"{law}\"\n"),
            )
        };
        let (mut sim, summary) = run(&parse(&with_law("remove")));
        assert_eq!(navigation(&summary)["arrived"], 2, "{law}");
        assert_eq!(
            final_state(&mut sim, 1).0.x,
            1.0,
            "{law}: robot 1 was deflected"
        );
        let (mut sim, _) = run(&parse(&with_law("hold")));
        let end = final_state(&mut sim, 1).0;
        assert!(
            (end.x - 1.0).abs() > 1e-6,
            "{law}: robot 1 passed a held robot: {end}"
        );
    }
}
