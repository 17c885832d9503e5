//! The new robot models stay deterministic: 1 and 2 threads give byte-identical output,
//! and a run killed after a checkpoint and resumed gives the uninterrupted run's output
//! (the differential drive's heading and wheel speeds are in the checkpoint).

use std::fs;

use tempfile::TempDir;

use crate::checkpoint::{KILL_AFTER, assert_same_results, stderr, swarmsim_in};

/// 1089 robots (over the parallel threshold) in contact reach of each other, with random
/// initial velocities, drifting past a circle; `[robot]` gets `robot`.
fn crowd(robot: &str, checkpoint: bool) -> String {
    let output = if checkpoint {
        "[output]\ncheckpoint_every = 0.5\n"
    } else {
        ""
    };
    format!(
        r#"name = "kinematics-crowd"
[simulation]
dt = 0.01
duration = 2.0
seed = 11
record_every = 5
robot_contacts = true
[robot]
radius = 0.05
mass = 0.4
sensing_range = 0.25
{robot}
[controller]
k = 1.0
k_r = 0.02
p = 0.32
v_des = [0.1, 0.02]
avoid_robots = true
max_force = 3.0
[[spawn]]
kind = "grid"
count = 1089
min = [0.0, 0.0]
max = [3.232, 3.232]
min_spacing = 0.101
random_speed = 0.1
[[obstacles]]
shape = "circle"
center = [3.6, 1.6]
radius = 0.3
{output}"#
    )
}

const MODELS: [&str; 2] = [
    "kinematics = \"single-integrator\"",
    "kinematics = \"differential-drive\"\nwheel_base = 0.053\nmax_wheel_speed = 0.15\nmax_wheel_acceleration = 2.0\nlook_ahead = 0.02",
];

fn run(
    dir: &TempDir,
    file: &str,
    out: &str,
    threads: &str,
    env: &[(&str, &str)],
) -> std::process::Output {
    swarmsim_in(
        dir.path(),
        &[
            "run",
            file,
            "--out",
            out,
            "--threads",
            threads,
            "--quiet",
            "--force",
        ],
        env,
    )
}

/// Per model: 1 and 2 threads give the same records, and the 2-thread run is also the
/// uninterrupted reference of the killed and resumed run (one run serves both checks;
/// a second byte-identical 2-thread run would check nothing more).
#[test]
fn one_and_two_threads_are_byte_identical_and_a_killed_run_resumes_to_the_same_output() {
    for model in MODELS {
        let dir = TempDir::new().unwrap();
        fs::write(dir.path().join("plain.toml"), crowd(model, false)).unwrap();
        fs::write(dir.path().join("checkpointed.toml"), crowd(model, true)).unwrap();
        for (out, threads) in [("one", "1"), ("whole", "2")] {
            let o = run(&dir, "plain.toml", out, threads, &[]);
            assert!(o.status.success(), "{model}: {}", stderr(&o));
        }
        // summary.json names the thread count, so only the records are compared.
        for file in ["trajectory.csv", "events.csv"] {
            let read = |run: &str| fs::read(dir.path().join(run).join(file)).unwrap();
            assert!(read("one") == read("whole"), "{model}: {file} differs");
        }

        let killed = run(
            &dir,
            "checkpointed.toml",
            "resumed",
            "2",
            &[(KILL_AFTER, "2")],
        );
        assert!(!killed.status.success(), "{model}: the run was killed");
        let o = swarmsim_in(dir.path(), &["run", "--resume", "resumed", "--quiet"], &[]);
        assert!(o.status.success(), "{model}: resume: {}", stderr(&o));
        assert_same_results(
            &dir.path().join("whole"),
            &dir.path().join("resumed"),
            model,
        );
        // The differential drive's records carry the heading, resumed as well.
        let trajectory = fs::read_to_string(dir.path().join("resumed/trajectory.csv")).unwrap();
        let header = trajectory.lines().next().unwrap();
        assert_eq!(header.ends_with(",theta"), model.contains("differential"));
    }
}
