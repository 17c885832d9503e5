//! Checkpoint and resume: a run killed (SIGKILL) after a checkpoint, or interrupted, and
//! resumed with `swarmsim run --resume` writes the same `trajectory.csv`, `events.csv`,
//! plugin files and `summary.json` (wall-time fields aside), byte for byte, as the same
//! scenario run without checkpoints and without a stop. And the bad inputs of `--resume`
//! and `checkpoint_every`.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

use nix::sys::signal::{Signal, kill};
use nix::unistd::Pid;
use tempfile::TempDir;

use crate::common::scenario_path;

/// The test hook of `swarmsim run`: kill the process right after the k-th checkpoint.
pub(crate) const KILL_AFTER: &str = "SWARMSIM_TEST_KILL_AFTER_CHECKPOINT";

/// Output files compared byte for byte when the run writes them.
const COMPARED: [&str; 5] = [
    "trajectory.csv",
    "events.csv",
    "metrics.csv",
    "payload.csv",
    "robots.csv",
];

/// Runs `swarmsim` with `args` in `dir`, with the environment `env` added.
pub(crate) fn swarmsim_in(dir: &Path, args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_swarmsim"));
    command.args(args).current_dir(dir);
    for (k, v) in env {
        command.env(k, v);
    }
    command.output().expect("the swarmsim binary runs")
}

pub(crate) fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// `text` with `[output] checkpoint_every = every` added (the shipped files have no
/// `[output]` table), and `replace` applied.
fn with_checkpoints(text: &str, every: f64, replace: Option<(&str, &str)>) -> String {
    assert!(
        !text.contains("\n[output]"),
        "the file already has [output]"
    );
    let text = match replace {
        Some((from, to)) => {
            assert!(text.contains(from), "{from:?} is in the scenario");
            text.replacen(from, to, 1)
        }
        None => text.to_string(),
    };
    format!("{text}\n[output]\ncheckpoint_every = {every:?}\n")
}

/// `summary.json` without the fields that measure wall-clock time.
fn summary_without_wall_time(dir: &Path) -> String {
    let text = fs::read_to_string(dir.join("summary.json")).expect("summary.json");
    text.lines()
        .filter(|l| !l.contains("\"wall_time_s\"") && !l.contains("\"robot_steps_per_s\""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Asserts that the run directories `a` and `b` hold the same results.
pub(crate) fn assert_same_results(a: &Path, b: &Path, case: &str) {
    for file in COMPARED {
        let (x, y) = (a.join(file), b.join(file));
        assert_eq!(
            x.exists(),
            y.exists(),
            "{case}: {file} written by one run only"
        );
        if x.exists() {
            let (x, y) = (fs::read(x).expect("read"), fs::read(y).expect("read"));
            assert!(
                x == y,
                "{case}: {file} differs ({} bytes uninterrupted, {} resumed)",
                x.len(),
                y.len()
            );
        }
    }
    assert_eq!(
        summary_without_wall_time(a),
        summary_without_wall_time(b),
        "{case}: summary.json differs"
    );
    for file in ["checkpoint.bin", ".checkpoint.bin.tmp"] {
        assert!(
            !b.join(file).exists(),
            "{case}: a completed run keeps no {file}"
        );
    }
}

/// The staging directories `.<name>.partial-<pid>` beside `target`.
pub(crate) fn staging_dirs(target: &Path) -> Vec<PathBuf> {
    let name = target.file_name().unwrap().to_string_lossy().into_owned();
    let prefix = format!(".{name}.partial-");
    fs::read_dir(target.parent().unwrap())
        .unwrap()
        .filter_map(Result::ok)
        .filter(|e| e.file_name().to_string_lossy().starts_with(&prefix))
        .map(|e| e.path())
        .collect()
}

/// One case: the shipped scenario `relative` for `duration` s on `threads` threads, run
/// through; then with checkpoints every `every` s, killed after the `kill_after`-th,
/// resumed; the results must match.
fn kill_and_resume(
    relative: &str,
    replace: Option<(&str, &str)>,
    duration: &str,
    every: f64,
    kill_after: u32,
    threads: &str,
) {
    let case = format!("{relative} ({replace:?}, {threads} threads)");
    let dir = TempDir::new().unwrap();
    let original = fs::read_to_string(scenario_path(relative)).unwrap();
    let plain = match replace {
        Some((from, to)) => original.replacen(from, to, 1),
        None => original.clone(),
    };
    fs::write(dir.path().join("plain.toml"), &plain).unwrap();
    fs::write(
        dir.path().join("checkpointed.toml"),
        with_checkpoints(&original, every, replace),
    )
    .unwrap();
    let common = ["--duration", duration, "--threads", threads, "--quiet"];
    let through = [&["run", "plain.toml", "--out", "through"][..], &common].concat();
    let out = swarmsim_in(dir.path(), &through, &[]);
    assert!(out.status.success(), "{case}: {}", stderr(&out));

    let killed = [
        &["run", "checkpointed.toml", "--out", "resumed"][..],
        &common,
    ]
    .concat();
    let k = kill_after.to_string();
    let out = swarmsim_in(dir.path(), &killed, &[(KILL_AFTER, &k)]);
    use std::os::unix::process::ExitStatusExt;
    assert_eq!(
        out.status.signal(),
        Some(9),
        "{case}: the run is killed after checkpoint {k}: {}",
        stderr(&out)
    );
    let target = dir.path().join("resumed");
    assert!(!target.exists(), "{case}: the killed run did not finish");
    let staging = staging_dirs(&target);
    assert_eq!(staging.len(), 1, "{case}: the killed run left its staging");
    assert!(staging[0].join("checkpoint.bin").is_file());

    let out = swarmsim_in(dir.path(), &["run", "--resume", "resumed", "--quiet"], &[]);
    assert!(out.status.success(), "{case}: resume: {}", stderr(&out));
    assert!(
        stderr(&out).contains(&format!(
            "resuming resumed at t = {} s",
            every * kill_after as f64
        )),
        "{case}: {}",
        stderr(&out)
    );
    assert!(staging_dirs(&target).is_empty(), "{case}: staging moved");
    assert_same_results(&dir.path().join("through"), &target, &case);
}

/// `run --set` values are part of what the checkpoint holds: a run given them, killed
/// and resumed without them, finishes as the same run given them uninterrupted (and not
/// as the scenario file without them).
#[test]
fn run_set_values_survive_a_kill_and_resume() {
    let dir = TempDir::new().unwrap();
    let scenario = scenario_path("paper/fig08_single_ellipse.toml");
    let scenario = scenario.to_str().unwrap();
    let sets = [
        "--set",
        "controller.p=0.05",
        "--set",
        "output.checkpoint_every=5.0",
    ];
    let run = |out: &str, sets: &[&str], env: &[(&str, &str)]| {
        let args = [
            &["run", scenario, "--out", out, "--duration", "40", "--quiet"][..],
            sets,
        ]
        .concat();
        swarmsim_in(dir.path(), &args, env)
    };
    assert!(run("through", &sets, &[]).status.success());
    assert!(run("plain", &[], &[]).status.success());
    let out = run("resumed", &sets, &[(KILL_AFTER, "3")]);
    use std::os::unix::process::ExitStatusExt;
    assert_eq!(out.status.signal(), Some(9), "{}", stderr(&out));
    let out = swarmsim_in(dir.path(), &["run", "--resume", "resumed", "--quiet"], &[]);
    assert!(out.status.success(), "resume: {}", stderr(&out));
    assert!(
        stderr(&out).contains("resuming resumed at t = 15 s"),
        "{}",
        stderr(&out)
    );
    let (through, resumed) = (dir.path().join("through"), dir.path().join("resumed"));
    assert_same_results(&through, &resumed, "run --set");
    assert_ne!(
        fs::read(dir.path().join("plain/trajectory.csv")).unwrap(),
        fs::read(resumed.join("trajectory.csv")).unwrap(),
        "the resumed run used the --set values"
    );
}

#[test]
fn paper_fig08_resumes_byte_identical() {
    kill_and_resume("paper/fig08_single_ellipse.toml", None, "40", 5.0, 3, "1");
}

#[test]
fn paper_fig10_resumes_byte_identical() {
    kill_and_resume("paper/fig10_six_circles.toml", None, "60", 7.5, 5, "2");
}

#[test]
fn paper_fig12_resumes_byte_identical_on_one_and_two_threads() {
    for threads in ["1", "2"] {
        kill_and_resume("paper/fig12_four_convex.toml", None, "60", 10.0, 4, threads);
    }
}

/// 225 robots without mutual sensing pile into each other from t = 33 s on: the engine's
/// contact graph, manifolds and solver state cross the checkpoint at t = 40 s.
#[test]
fn flocking_contacts_resume_byte_identical_on_one_and_two_threads() {
    for threads in ["1", "2"] {
        kill_and_resume(
            "flocking/through_obstacles.toml",
            Some(("spacing = 0.4\n", "spacing = 0.4\ncontrol = false\n")),
            "50",
            5.0,
            8,
            threads,
        );
    }
}

/// Sensor noise: every robot's random stream crosses the checkpoint.
#[test]
fn flocking_noise_streams_resume_byte_identical() {
    kill_and_resume(
        "flocking/through_obstacles.toml",
        Some((
            "spacing = 0.4\n",
            "spacing = 0.4\nnoise = { range_sd = 0.01, bearing_sd_deg = 1.0, velocity_sd = 0.01 }\n",
        )),
        "20",
        2.0,
        4,
        "2",
    );
}

/// Every noise source of `[robot.noise]` with the ray sensor: the odometry bias's random
/// walk and the latency's delay line cross the checkpoint; the per-step draws are
/// functions of the step and need nothing.
#[test]
fn robot_noise_rays_and_latency_resume_byte_identical() {
    kill_and_resume(
        "paper/fig12_four_convex.toml",
        Some((
            "sensing_range = 0.5\n",
            "sensing_range = 0.5\nsensor = \"rays\"\nrays = 32\nray_phase = \"random\"\n\n\
             [robot.noise]\nrange_sigma = 0.002\nbearing_sigma_deg = 1.0\n\
             velocity_sigma = 0.002\nvelocity_bias_sigma = 0.001\nvelocity_bias_walk = 0.001\n\
             force_factor_sigma = 0.02\nforce_bias_sigma = 0.001\nlatency_steps = 3\n",
        )),
        "60",
        10.0,
        4,
        "2",
    );
}

/// The crowd is still colliding (about 25 robot-robot collisions start in the second
/// after it) when the checkpoint at t = 8 s is written: engine bodies, live contact
/// pairs and open collisions cross it.
#[test]
fn crowd_resumes_byte_identical_on_one_and_two_threads() {
    for threads in ["1", "2"] {
        kill_and_resume("swarm/crowd_400.toml", None, "14", 2.0, 4, threads);
    }
}

/// Two groups of robots of different radius and mass: per-group counts and the robot
/// table cross the checkpoint.
#[test]
fn mixed_sizes_resumes_byte_identical_on_one_and_two_threads() {
    for threads in ["1", "2"] {
        kill_and_resume("swarm/mixed_sizes.toml", None, "40", 10.0, 2, threads);
    }
}

/// Double integrators beside differential drives: each robot's model and the drives'
/// headings cross the checkpoint.
#[test]
fn mixed_drives_resume_byte_identical_on_one_and_two_threads() {
    for threads in ["1", "2"] {
        kill_and_resume("robots/mixed_drives.toml", None, "40", 10.0, 2, threads);
    }
}

/// A payload on fixed joints past obstacles: joints, the payload body, the PI integrals
/// and `payload.csv` cross the checkpoint.
#[test]
fn transport_resumes_byte_identical() {
    kill_and_resume("transport/through_obstacles.toml", None, "40", 5.0, 5, "2");
}

#[test]
fn transport_revolute_joints_resume_byte_identical() {
    kill_and_resume("transport/asymmetric.toml", None, "20", 2.5, 3, "1");
}

/// Robots sensing each other in an arena, with speculative contacts.
#[test]
fn arena_resumes_byte_identical() {
    kill_and_resume("arena/corridor_pillars.toml", None, "30", 5.0, 4, "2");
}

/// SIGTERM leaves `<name>.interrupted/` with a checkpoint at the step reached, whatever
/// that step is; resuming it gives the uninterrupted result.
#[test]
fn interrupted_run_resumes_byte_identical() {
    let dir = TempDir::new().unwrap();
    let text = fs::read_to_string(scenario_path("flocking/through_obstacles.toml")).unwrap();
    fs::write(dir.path().join("s.toml"), &text).unwrap();
    let args = ["--threads", "2", "--quiet"];
    let out = swarmsim_in(
        dir.path(),
        &[&["run", "s.toml", "--out", "through"][..], &args].concat(),
        &[],
    );
    assert!(out.status.success(), "{}", stderr(&out));

    let target = dir.path().join("stopped");
    let child = Command::new(env!("CARGO_BIN_EXE_swarmsim"))
        .args([&["run", "s.toml", "--out", "stopped"][..], &args].concat())
        .current_dir(dir.path())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Signal once the run is stepping: its trajectory has rows past the first record.
    let start = Instant::now();
    loop {
        let stepping = staging_dirs(&target)
            .iter()
            .any(|s| fs::metadata(s.join("trajectory.csv")).is_ok_and(|m| m.len() > 0));
        if stepping || start.elapsed() > Duration::from_secs(60) {
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    kill(Pid::from_raw(child.id() as i32), Signal::SIGTERM).unwrap();
    let out = child.wait_with_output().unwrap();
    let interrupted = dir.path().join("stopped.interrupted");
    // The signal comes about 15 s of 300 into the run (when the trajectory's 1 MiB write
    // buffer first reaches the file): the run is interrupted, not finished.
    assert_eq!(out.status.code(), Some(143), "{}", stderr(&out));
    assert!(interrupted.join("checkpoint.bin").is_file());
    assert!(
        stderr(&out).contains("swarmsim run --resume"),
        "{}",
        stderr(&out)
    );
    let out = swarmsim_in(dir.path(), &["run", "--resume", "stopped", "--quiet"], &[]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        !interrupted.exists(),
        "the interrupted run became the result"
    );
    assert_same_results(&dir.path().join("through"), &target, "interrupted");
}

/// A one-robot scenario that makes checkpoints every 0.1 s over 1 s, in a fresh directory.
pub(crate) struct Small {
    dir: TempDir,
}

impl Small {
    pub(crate) const TEXT: &str = r#"name = "small"

[simulation]
dt = 0.01
duration = 1.0
seed = 3
record_every = 1

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]

[[robots]]
position = [-3.0, 0.05]
velocity = [0.0, 0.0]

[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 1.0

[output]
checkpoint_every = 0.1
"#;

    pub(crate) fn new() -> Self {
        let dir = TempDir::new().unwrap();
        fs::write(dir.path().join("s.toml"), Self::TEXT).unwrap();
        Self { dir }
    }

    pub(crate) fn path(&self) -> &Path {
        self.dir.path()
    }

    pub(crate) fn run(&self, args: &[&str]) -> Output {
        swarmsim_in(self.path(), args, &[])
    }

    /// Runs into `out` and kills the run after its 3rd checkpoint.
    pub(crate) fn killed(&self, out: &str) {
        let run = swarmsim_in(
            self.path(),
            &["run", "s.toml", "--out", out, "--quiet"],
            &[(KILL_AFTER, "3")],
        );
        assert_eq!(run.status.code(), None, "{}", stderr(&run));
    }
}

/// Exit 1 and a message containing every one of `parts`.
pub(crate) fn assert_error(out: &Output, parts: &[&str]) {
    assert_eq!(out.status.code(), Some(1), "{}", stderr(out));
    let text = stderr(out);
    for part in parts {
        assert!(text.contains(part), "{part:?} not in: {text}");
    }
}

#[test]
fn resuming_a_completed_run_is_an_error() {
    let s = Small::new();
    let out = s.run(&["run", "s.toml", "--out", "done", "--quiet"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(!s.path().join("done/checkpoint.bin").exists());
    let out = s.run(&["run", "--resume", "done"]);
    assert_error(&out, &["done is a completed run", "nothing to resume"]);
    // SCENARIO --resume finds the same directory through --out.
    let out = s.run(&["run", "s.toml", "--out", "done", "--resume"]);
    assert_error(&out, &["done is a completed run"]);
}

#[test]
fn resuming_without_a_checkpoint_is_an_error() {
    let s = Small::new();
    let out = s.run(&["run", "--resume", "never"]);
    assert_error(
        &out,
        &[
            "nothing to resume at never",
            "no staging directory of a killed run",
        ],
    );
    // A staging directory of a dead process with output but no checkpoint.
    let staging = s.path().join(".gone.partial-4194000");
    fs::create_dir(&staging).unwrap();
    fs::write(staging.join("trajectory.csv"), "t,robot\n").unwrap();
    let out = s.run(&["run", "--resume", "gone"]);
    assert_error(&out, &[".gone.partial-4194000 holds no checkpoint.bin"]);
    let out = s.run(&["run", "--resume", ".gone.partial-4194000"]);
    assert_error(&out, &["holds no checkpoint.bin"]);
}

#[test]
fn resuming_with_a_changed_scenario_is_an_error() {
    let s = Small::new();
    s.killed("k");
    let changed = Small::TEXT.replace("k_r = 0.05", "k_r = 0.06");
    fs::write(s.path().join("s.toml"), changed).unwrap();
    let out = s.run(&["run", "s.toml", "--out", "k", "--resume"]);
    assert_error(
        &out,
        &[
            "the scenario differs from the one",
            "checkpoint.bin was written for",
        ],
    );
    let out = s.run(&["run", "--resume", "k", "--duration", "2"]);
    assert_error(&out, &["the scenario differs"]);
    let out = s.run(&["run", "--resume", "k", "--seed", "4"]);
    assert_error(&out, &["the scenario differs"]);
    // Nothing was touched: the unchanged scenario still resumes.
    let out = s.run(&["run", "--resume", "k", "--quiet"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(s.path().join("k/summary.json").is_file());
}

#[test]
fn checkpoint_every_must_be_positive_and_finite() {
    let s = Small::new();
    for bad in ["0.0", "-1.0", "nan", "inf", "-inf"] {
        let text = Small::TEXT.replace(
            "checkpoint_every = 0.1",
            &format!("checkpoint_every = {bad}"),
        );
        fs::write(s.path().join("bad.toml"), text).unwrap();
        for args in [&["run", "bad.toml", "--quiet"][..], &["check", "bad.toml"]] {
            let out = s.run(args);
            assert_error(
                &out,
                &[
                    "bad.toml:25:",
                    "output.checkpoint_every",
                    "must be a finite number greater than zero",
                ],
            );
        }
    }
    assert!(!s.path().join("runs").exists(), "nothing was written");
}

/// A Parquet file is closed once, at the end: checkpoints with Parquet records are
/// refused before anything is written, and a resume cannot switch formats.
#[cfg(feature = "parquet")]
#[test]
fn checkpoints_need_csv_records() {
    let s = Small::new();
    let out = s.run(&[
        "run", "s.toml", "--out", "p", "--format", "parquet", "--quiet",
    ]);
    assert_error(
        &out,
        &["output.checkpoint_every", "needs CSV records", "Parquet"],
    );
    let parquet = Small::TEXT.replace(
        "checkpoint_every = 0.1",
        "checkpoint_every = 0.1\nformat = \"parquet\"",
    );
    fs::write(s.path().join("p.toml"), parquet).unwrap();
    let out = s.run(&["run", "p.toml", "--out", "p", "--quiet"]);
    assert_error(&out, &["needs CSV records"]);
    assert!(!s.path().join("p").exists(), "nothing was written");
    assert!(staging_dirs(&s.path().join("p")).is_empty());
    s.killed("c");
    let out = s.run(&["run", "--resume", "c", "--format", "parquet"]);
    assert_error(&out, &["--format cannot change the format"]);
}

#[test]
fn damaged_checkpoints_and_outputs_are_errors() {
    let s = Small::new();
    s.killed("d");
    let staging = staging_dirs(&s.path().join("d")).remove(0);
    let checkpoint = staging.join("checkpoint.bin");
    let good = fs::read(&checkpoint).unwrap();
    fs::write(&checkpoint, b"not a checkpoint").unwrap();
    let out = s.run(&["run", "--resume", "d"]);
    assert_error(&out, &["checkpoint.bin is not a swarmsim checkpoint"]);
    fs::write(&checkpoint, &good[..good.len() / 2]).unwrap();
    let out = s.run(&["run", "--resume", "d"]);
    assert_error(&out, &["checkpoint.bin is not a swarmsim checkpoint"]);
    // The trajectory cut back below what the checkpoint recorded.
    fs::write(&checkpoint, &good).unwrap();
    let staging = staging_dirs(&s.path().join("d")).remove(0);
    fs::write(staging.join("trajectory.csv"), "t,robot\n").unwrap();
    let out = s.run(&["run", "--resume", "d"]);
    assert_error(
        &out,
        &[
            "trajectory.csv holds 8 bytes, fewer than the",
            "was changed after the checkpoint",
        ],
    );
    assert!(!s.path().join("d").exists(), "nothing posed as a result");
    assert!(
        staging.is_dir(),
        "the run to resume is given back as it was"
    );
}

/// A temporary file left by a kill in the middle of writing a checkpoint does not
/// matter: the previous checkpoint is whole.
#[test]
fn a_half_written_checkpoint_leaves_the_previous_one() {
    let s = Small::new();
    let out = s.run(&["run", "s.toml", "--out", "whole", "--quiet"]);
    assert!(out.status.success());
    s.killed("half");
    let staging = staging_dirs(&s.path().join("half")).remove(0);
    fs::write(
        staging.join(".checkpoint.bin.tmp"),
        b"SWSMCKPT\x01\0\0\0cut",
    )
    .unwrap();
    let out = s.run(&["run", "--resume", "half", "--quiet"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_same_results(
        &s.path().join("whole"),
        &s.path().join("half"),
        "half-written",
    );
}

#[test]
fn several_resumable_runs_must_be_named() {
    let s = Small::new();
    s.killed("two");
    let first = staging_dirs(&s.path().join("two")).remove(0);
    let copy = s.path().join(".two.partial-4194001");
    fs::create_dir(&copy).unwrap();
    for entry in fs::read_dir(&first).unwrap() {
        let entry = entry.unwrap();
        fs::copy(entry.path(), copy.join(entry.file_name())).unwrap();
    }
    let out = s.run(&["run", "--resume", "two"]);
    assert_error(
        &out,
        &[
            "more than one run to resume for two",
            "name the one to continue",
        ],
    );
    let out = s.run(&["run", "--resume", ".two.partial-4194001", "--quiet"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(s.path().join("two/summary.json").is_file());
}

/// A plugin that writes `extra.csv` and, if `register`, registers it for checkpoints.
struct ExtraFile {
    register: bool,
}

#[derive(bevy_ecs::prelude::Resource)]
struct ExtraWriter(swarmsim_api::CsvOutput);

impl swarmsim_api::Plugin for ExtraFile {
    fn name(&self) -> &'static str {
        "extra_file"
    }
    fn summary(&self) -> &'static str {
        "writes extra.csv"
    }
    fn example_config(&self) -> &'static str {
        ""
    }
    fn always_built(&self) -> bool {
        true
    }
    fn build(
        &self,
        _config: toml::Value,
        ctx: &mut swarmsim_api::PluginContext<'_>,
    ) -> Result<(), swarmsim_api::PluginError> {
        if let Some(dir) = ctx.output_dir {
            let writer = swarmsim_api::CsvOutput::create(dir, "extra.csv")?;
            ctx.world.insert_resource(ExtraWriter(writer));
            if self.register {
                ctx.snapshot()
                    .csv_output::<ExtraWriter>("extra.csv", |w| &mut w.0);
            }
        }
        Ok(())
    }
}

/// Builds `Small` with `plugins` into `dir`, steps 10 times and checkpoints.
fn checkpoint_with(
    plugins: &[Box<dyn swarmsim_api::Plugin>],
    dir: &Path,
) -> (swarmsim::scenario::Scenario, swarmsim::sim::Checkpoint) {
    use swarmsim::sim::{RunOrigin, Simulation, SimulationOptions};
    let scenario = crate::common::parse(Small::TEXT);
    fs::create_dir_all(dir).unwrap();
    let options = SimulationOptions {
        output_dir: Some(dir.to_path_buf()),
        checkpoints: None,
    };
    let mut sim = Simulation::new(&scenario, plugins, options).unwrap();
    for _ in 0..10 {
        sim.step().unwrap();
    }
    let origin = RunOrigin {
        scenario_path: "inline.toml".into(),
        source: scenario.source.clone(),
        overrides: Default::default(),
        threads: None,
        force: false,
    };
    let checkpoint = sim.checkpoint(origin, 0.0).unwrap();
    (scenario, checkpoint)
}

fn resume_error(
    scenario: &swarmsim::scenario::Scenario,
    plugins: &[Box<dyn swarmsim_api::Plugin>],
    dir: &Path,
    checkpoint: &swarmsim::sim::Checkpoint,
) -> String {
    use swarmsim::sim::{Simulation, SimulationOptions};
    let options = SimulationOptions {
        output_dir: Some(dir.to_path_buf()),
        checkpoints: None,
    };
    match Simulation::resume(scenario, plugins, options, checkpoint) {
        Ok(_) => panic!("the resume was expected to fail"),
        Err(e) => e.to_string(),
    }
}

/// An output file whose writer registers no checkpoint support (a new output format, a
/// plugin that did not opt in) makes a resume an error instead of losing the file.
#[test]
fn an_output_file_without_checkpoint_support_cannot_be_resumed() {
    let dir = TempDir::new().unwrap();
    let mut plugins = swarmsim::default_plugins();
    plugins.push(Box::new(ExtraFile { register: false }));
    let (scenario, checkpoint) = checkpoint_with(&plugins, dir.path());
    let error = resume_error(&scenario, &plugins, dir.path(), &checkpoint);
    assert!(
        error.contains("this run writes extra.csv, which the stage writing it cannot continue"),
        "{error}"
    );
}

/// State saved by a plugin the resuming binary lacks, or lacking state a plugin of the
/// resuming binary registers, is an error naming the entry.
#[test]
fn the_plugin_list_must_match_the_checkpoint() {
    let dir = TempDir::new().unwrap();
    let mut with_extra = swarmsim::default_plugins();
    with_extra.push(Box::new(ExtraFile { register: true }));
    let (scenario, checkpoint) = checkpoint_with(&with_extra, dir.path());
    let error = resume_error(
        &scenario,
        &swarmsim::default_plugins(),
        dir.path(),
        &checkpoint,
    );
    assert!(
        error.contains("output:extra.csv: the checkpoint holds this state, but no stage of this run registers it"),
        "{error}"
    );
    let plain = TempDir::new().unwrap();
    let (scenario, checkpoint) = checkpoint_with(&swarmsim::default_plugins(), plain.path());
    let error = resume_error(&scenario, &with_extra, plain.path(), &checkpoint);
    assert!(
        error.contains(
            "output:extra.csv: this run registers the state, but the checkpoint lacks it"
        ),
        "{error}"
    );
}
