//! Hostile-but-fair probes of the `swarmsim` binary: concurrent runs, the last step,
//! numeric and size limits, interrupts, stdout failures and unclear messages. One test
//! per case: the same input, the expected exit code and message.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use nix::sys::signal::{Signal, kill};
use nix::unistd::Pid;
use tempfile::TempDir;

use crate::common::{repo_root, swarmsim_status};

/// One robot crossing open space towards one circle; tests edit one line of it.
pub(crate) const BASE: &str = r#"name = "probe"

[simulation]
dt = 0.01
duration = 0.05
seed = 3
record_every = 1

[robot]
radius = 0.1
mass = 1.0
sensing_range = 0.5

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
"#;

/// `text` with the only line equal to `line` replaced by `replacement`.
pub(crate) fn edit_in(text: &str, line: &str, replacement: &str) -> String {
    assert_eq!(
        text.lines().filter(|l| *l == line).count(),
        1,
        "{line:?} must occur once"
    );
    text.lines()
        .map(|l| if l == line { replacement } else { l })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}

fn edit(line: &str, replacement: &str) -> String {
    edit_in(BASE, line, replacement)
}

/// A scenario in a fresh temporary directory and the output directory beside it.
struct Probe {
    dir: TempDir,
    file: PathBuf,
    out: PathBuf,
}

impl Probe {
    fn new(text: &str) -> Self {
        let dir = TempDir::new().expect("temporary directory");
        let file = dir.path().join("scenario.toml");
        fs::write(&file, text).expect("write the scenario");
        let out = dir.path().join("out");
        Self { dir, file, out }
    }

    fn file(&self) -> &str {
        self.file.to_str().expect("utf-8 path")
    }

    fn out(&self) -> &str {
        self.out.to_str().expect("utf-8 path")
    }

    /// `swarmsim run FILE --out OUT --quiet EXTRA...`.
    fn run(&self, extra: &[&str]) -> (Option<i32>, String, String) {
        let mut args = vec!["run", self.file(), "--out", self.out(), "--quiet"];
        args.extend_from_slice(extra);
        swarmsim_status(&args)
    }

    /// `swarmsim check FILE EXTRA...`.
    fn check(&self, extra: &[&str]) -> (Option<i32>, String, String) {
        let mut args = vec!["check", self.file()];
        args.extend_from_slice(extra);
        swarmsim_status(&args)
    }

    /// Expects `run` to exit 1 with `needle` in stderr and to leave nothing behind.
    fn run_fails_with(&self, needle: &str) -> String {
        let (code, _, stderr) = self.run(&[]);
        assert_eq!(code, Some(1), "{stderr}");
        assert!(stderr.contains(needle), "expected {needle:?} in:\n{stderr}");
        assert!(
            !self.out.exists(),
            "a failed run left {}",
            self.out.display()
        );
        assert_eq!(hidden_run_dirs(self.dir.path()), Vec::<String>::new());
        stderr
    }

    /// Spawns a long run into `OUT` in the background.
    fn spawn_long_run(&self) -> Child {
        self.spawn_long_run_of(Path::new(env!("CARGO_BIN_EXE_swarmsim")))
    }

    /// [`Self::spawn_long_run`] by the program at `binary`.
    fn spawn_long_run_of(&self, binary: &Path) -> Child {
        Command::new(binary)
            .args(["run", self.file(), "--out", self.out(), "--quiet"])
            .args(["--duration", "100000"])
            .current_dir(repo_root())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn swarmsim")
    }

    /// The staging directory of process `pid`.
    fn staging(&self, pid: u32) -> PathBuf {
        self.dir.path().join(format!(".out.partial-{pid}"))
    }

    /// Waits until `child` has its staging directory and has written its first rows.
    fn wait_until_running(&self, child: &Child) {
        let trajectory = self.staging(child.id()).join("trajectory.csv");
        let start = Instant::now();
        while !fs::metadata(&trajectory).is_ok_and(|m| m.len() > 10_000) {
            assert!(
                start.elapsed() < Duration::from_secs(60),
                "the run never started"
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

/// Hidden staging (`.partial-`, `.replaced-`) directories in `dir`.
fn hidden_run_dirs(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .expect("list")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".partial-") || n.contains(".replaced-"))
        .collect();
    names.sort();
    names
}

fn signal(child: &Child, signal: Signal) {
    kill(Pid::from_raw(child.id() as i32), signal).expect("send the signal");
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&fs::read_to_string(dir.join("summary.json")).expect("summary.json"))
        .expect("valid JSON")
}

// ---- silently wrong ----

#[test]
fn the_resume_hint_names_the_program_that_ran() {
    let probe = Probe::new(BASE);
    // The same binary under another name, as a program built on `main_with` would be.
    let renamed = probe.dir.path().join("mysim");
    if fs::hard_link(env!("CARGO_BIN_EXE_swarmsim"), &renamed).is_err() {
        fs::copy(env!("CARGO_BIN_EXE_swarmsim"), &renamed).expect("copy the binary");
    }
    let child = probe.spawn_long_run_of(&renamed);
    probe.wait_until_running(&child);
    signal(&child, Signal::SIGINT);
    let out = child.wait_with_output().expect("wait");
    assert_eq!(out.status.code(), Some(130));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(&format!(
            "; `mysim run --resume {}.interrupted` continues it",
            probe.out()
        )),
        "{stderr}"
    );
    assert!(!stderr.contains("swarmsim run --resume"), "{stderr}");
}

#[test]
fn second_run_into_a_locked_out_dir_fails_at_start_naming_the_pid() {
    let probe = Probe::new(BASE);
    let mut first = probe.spawn_long_run();
    probe.wait_until_running(&first);
    let (code, _, stderr) = probe.run(&[]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("in use by another swarmsim run")
            && stderr.contains(&format!("PID {}", first.id())),
        "{stderr}"
    );
    signal(&first, Signal::SIGTERM);
    let status = first.wait().expect("wait");
    assert_eq!(status.code(), Some(143));
    // The second run did not touch the target; the first kept its partial result apart.
    assert!(!probe.out.exists());
    assert!(
        probe
            .dir
            .path()
            .join("out.interrupted/summary.json")
            .is_file()
    );
}

#[test]
fn an_impact_in_the_last_step_is_counted_and_logged() {
    // 5 m/s, 5 cm per step: 3 cm from the rim at the start of the last step (beyond the
    // engine's 2 cm prediction distance), in contact at its end.
    let text = edit_in(
        &edit_in(
            &edit("velocity = [0.0, 0.0]", "velocity = [5.0, 0.0]"),
            "v_des = [0.1, 0.0]",
            "v_des = [5.0, 0.0]",
        ),
        "position = [-3.0, 0.05]",
        "position = [-1.53, 0.0]",
    )
    .replace("sensing_range = 0.5", "sensing_range = 0.01")
    .replace("duration = 0.05", "duration = 0.09");
    let probe = Probe::new(&text);
    let (code, _, stderr) = probe.run(&[]);
    assert_eq!(code, Some(0), "{stderr}");
    let s = summary(&probe.out);
    assert_eq!(s["status"], "completed");
    assert_eq!(s["collisions"]["robot_obstacle"], 1, "{s}");
    assert_eq!(s["analytic_collisions"]["robot_obstacle"], 1, "{s}");
    let events = fs::read_to_string(probe.out.join("events.csv")).expect("events");
    let rows: Vec<&str> = events.lines().skip(1).collect();
    assert_eq!(rows.len(), 1, "{events}");
    assert!(rows[0].starts_with("0.09,robot_obstacle,0,0,"), "{events}");
}

#[test]
fn a_huge_rotated_ellipse_is_rejected() {
    let text = format!(
        "{BASE}\n[[obstacles]]\nshape = \"ellipse\"\ncenter = [0.0, 5.0]\nsemi_axes = [1e154, 1e154]\nrotation_deg = 30.0\n"
    );
    let stderr = Probe::new(&text).run_fails_with("`obstacles[1].semi_axes` = [1e154, 1e154]");
    assert!(stderr.contains("lengths are limited to 1e6 m"), "{stderr}");
}

#[test]
fn a_huge_unrotated_ellipse_is_rejected_without_a_panic() {
    let text = format!(
        "{BASE}\n[[obstacles]]\nshape = \"ellipse\"\ncenter = [0.0, 5.0]\nsemi_axes = [1e308, 0.5]\n"
    );
    let stderr = Probe::new(&text).run_fails_with("`obstacles[1].semi_axes` = [1e308, 0.5]");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn an_overflowing_speed_is_rejected_by_run_and_check() {
    let probe = Probe::new(&edit("v_des = [0.1, 0.0]", "v_des = [1e200, 0]"));
    let stderr = probe.run_fails_with("`controller.v_des` = [1e200, 0]");
    assert!(stderr.contains("speeds are limited to 1e6 m/s"), "{stderr}");
    let (code, stdout, stderr) = probe.check(&[]);
    assert_eq!(code, Some(1), "{stdout}{stderr}");
    assert!(
        stderr.contains("too fast") && !stdout.contains("inf"),
        "{stderr}"
    );
}

#[test]
fn a_robot_far_from_the_origin_is_rejected() {
    let probe = Probe::new(&edit("position = [-3.0, 0.05]", "position = [1e13, 0.05]"));
    let stderr = probe.run_fails_with("`robots[0].position` = [1e13, 0.05]");
    assert!(
        stderr.contains("coordinates are limited to ±1e9 m"),
        "{stderr}"
    );
}

#[test]
fn a_slow_robot_where_f64_cannot_resolve_its_step_is_rejected() {
    // 1 mm/s at dt = 1 ms is 1 um per step; f64 resolves 1.5e-8 m at 1e8 m.
    let text = edit("position = [-3.0, 0.05]", "position = [1e8, 0.05]")
        .replace("v_des = [0.1, 0.0]", "v_des = [0.001, 0.0]")
        .replace("dt = 0.01", "dt = 0.001")
        .replace("center = [0.0, 0.0]", "center = [1e8, 5.0]");
    let stderr = Probe::new(&text).run_fails_with("too far from the origin for f64");
    assert!(stderr.contains("`robots[0].position`"), "{stderr}");
}

#[test]
fn a_robot_where_f64_resolves_coarsely_gets_a_loud_warning() {
    // At 1e7 m f64 resolves 1.9e-9 m: 1.9e-6 of a 1 mm step.
    let text = edit("position = [-3.0, 0.05]", "position = [1e7, 0.05]")
        .replace("center = [0.0, 0.0]", "center = [1e7, 5.0]");
    let probe = Probe::new(&text);
    let (code, _, stderr) = probe.run(&[]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stderr.contains("warning: robots start up to 1e7 m from the origin"),
        "{stderr}"
    );
    assert_eq!(
        summary(&probe.out)["warnings"][0]["kind"],
        "position-rounding"
    );
    let (code, _, stderr) = probe.check(&["--strict"]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("position_resolution"), "{stderr}");
}

#[test]
fn a_huge_sensing_range_warns_and_fails_strict_check() {
    let probe = Probe::new(&BASE.replace("sensing_range = 0.5", "sensing_range = 1e4"));
    let (code, stdout, stderr) = probe.check(&[]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stdout.contains("gap floor") && !stdout.contains("no warnings"),
        "{stdout}"
    );
    let (code, _, stderr) = probe.check(&["--strict"]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("repulsion_floor"), "{stderr}");
    let (code, _, stderr) = probe.run(&[]);
    assert_eq!(code, Some(0));
    assert!(
        stderr.contains("warning: sensing_range = 10000 m puts the force law's gap floor"),
        "{stderr}"
    );
}

#[test]
fn a_coarse_step_is_warned_by_run_and_fails_strict_check() {
    let probe = Probe::new(
        &BASE
            .replace("dt = 0.01", "dt = 0.5")
            .replace("duration = 0.05", "duration = 1.0"),
    );
    let (code, _, stderr) = probe.run(&[]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stderr.contains("warning: dt = 0.5 s is"), "{stderr}");
    let s = summary(&probe.out);
    assert!(
        s["warnings"]
            .as_array()
            .expect("a list")
            .iter()
            .any(|w| w["kind"] == "stiff-time-step"),
        "{s}"
    );
    let (code, _, stderr) = probe.check(&["--strict"]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("time_step"), "{stderr}");
}

#[test]
fn check_rejects_unknown_keys_in_plugin_tables() {
    let arena =
        fs::read_to_string(repo_root().join("scenarios/flocking/open_arena.toml")).expect("read");
    let text = arena.replace(
        "[plugins.flocking]\n",
        "[plugins.flocking]\nbogus_key = 1\n",
    );
    assert_ne!(text, arena);
    let probe = Probe::new(&text);
    for strict in [&[][..], &["--strict"][..]] {
        let (code, _, stderr) = probe.check(strict);
        assert_eq!(code, Some(1), "{stderr}");
        assert!(stderr.contains("plugins.flocking.bogus_key"), "{stderr}");
    }
}

/// A finished run of `BASE`, for the plot and replay tests to spoil.
fn finished_run() -> Probe {
    let probe = Probe::new(BASE);
    let (code, _, stderr) = probe.run(&[]);
    assert_eq!(code, Some(0), "{stderr}");
    probe
}

/// `plot` and `replay` of `dir` both exit 1 naming `file, line N`.
fn plot_and_replay_reject(probe: &Probe, file: &str, line: usize, needle: &str) {
    let html = probe.dir.path().join("replay.html");
    let plots = probe.dir.path().join("plots");
    for args in [
        vec!["plot", probe.out(), "--out", plots.to_str().expect("utf-8")],
        vec![
            "replay",
            probe.out(),
            "--out",
            html.to_str().expect("utf-8"),
        ],
    ] {
        let (code, _, stderr) = swarmsim_status(&args);
        assert_eq!(code, Some(1), "{args:?}: {stderr}");
        let at = format!("{}, line {line}: ", probe.out.join(file).display());
        assert!(
            stderr.contains(&at) && stderr.contains(needle),
            "{args:?}: {stderr}"
        );
    }
    assert!(!html.exists());
}

#[test]
fn plot_and_replay_reject_a_negative_robot_id() {
    let probe = finished_run();
    let path = probe.out.join("trajectory.csv");
    let text = fs::read_to_string(&path).expect("read");
    let spoiled: Vec<String> = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i == 3 {
                l.replacen(",0,", ",-1,", 1)
            } else {
                l.to_string()
            }
        })
        .collect();
    fs::write(&path, spoiled.join("\n") + "\n").expect("write");
    plot_and_replay_reject(&probe, "trajectory.csv", 4, "`-1`, not an id");
}

#[test]
fn plot_and_replay_reject_an_infinite_position() {
    let probe = finished_run();
    let path = probe.out.join("trajectory.csv");
    let text = fs::read_to_string(&path).expect("read");
    let spoiled: Vec<String> = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i == 2 {
                let mut fields: Vec<&str> = l.split(',').collect();
                fields[2] = "inf";
                fields.join(",")
            } else {
                l.to_string()
            }
        })
        .collect();
    fs::write(&path, spoiled.join("\n") + "\n").expect("write");
    plot_and_replay_reject(&probe, "trajectory.csv", 3, "not a finite number");
}

#[test]
fn plot_and_replay_reject_events_of_robots_that_do_not_exist() {
    let probe = finished_run();
    let path = probe.out.join("events.csv");
    let mut text = fs::read_to_string(&path).expect("read");
    text += "0.01,robot_obstacle,7,0,-1.0,0.0,0.0\n";
    fs::write(&path, text).expect("write");
    plot_and_replay_reject(
        &probe,
        "events.csv",
        2,
        "robot 7, but the scenario has 1 robots",
    );
}

// ---- crashes and hangs ----

#[test]
fn a_billion_robots_are_refused_with_the_memory_estimate() {
    let text = format!(
        "{BASE}\n[[spawn]]\nkind = \"grid\"\ncount = 1000000000\nmin = [-1e5, -1e5]\nmax = [1e5, -2e4]\nmin_spacing = 0.5\n"
    );
    let stderr = Probe::new(&text).run_fails_with("`spawn[0].count` = 1000000000");
    assert!(
        stderr.contains("the run would need about 2.3 TiB of memory")
            && stderr.contains("more than this machine's"),
        "{stderr}"
    );
}

fn transport_with_radius(radius: &str) -> String {
    let text = fs::read_to_string(repo_root().join("scenarios/transport/open_p_vs_pi.toml"))
        .expect("read");
    edit_in(&text, "radius = 0.5", &format!("radius = {radius}"))
}

#[test]
fn a_payload_too_large_to_sample_is_rejected() {
    // Within the length bound the rim's sample count refuses it; beyond, the bound.
    for (radius, says) in [
        ("1e5", "the payload is too large"),
        ("1e9", "lengths are limited to 1e6 m"),
        ("1e308", "lengths are limited to 1e6 m"),
    ] {
        let probe = Probe::new(&transport_with_radius(radius));
        let stderr = probe.run_fails_with("`plugins.transport.payload.radius`");
        assert!(stderr.contains(says), "{radius}: {stderr}");
        assert!(!stderr.contains("panicked"), "{radius}: {stderr}");
    }
}

#[test]
fn an_obstacle_field_that_cannot_fit_fails_at_once_in_run_and_check() {
    let text = format!(
        "{BASE}\n[[obstacle_field]]\ncount = 1000000\nmin = [5.0, -5.0]\nmax = [15.0, 5.0]\nmin_gap = 0.3\nshapes = [\"circle\"]\nsize = [0.1, 0.2]\n"
    );
    let probe = Probe::new(&text);
    probe.run_fails_with("cannot place 1000000 obstacles 0.3 m apart in this region");
    let (code, _, stderr) = probe.check(&[]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("after 0 attempts"), "{stderr}");
}

#[test]
fn a_random_spawn_that_cannot_fit_fails_at_once() {
    let text = format!(
        "{BASE}\n[[spawn]]\nkind = \"random\"\ncount = 1000000\nmin = [-20.0, -5.0]\nmax = [-10.0, 5.0]\nmin_spacing = 0.3\n"
    );
    let stderr = Probe::new(&text)
        .run_fails_with("cannot place 1000000 robots 0.3 m apart in this region after 0 attempts");
    assert!(stderr.contains("`spawn[0].count` = 1000000"), "{stderr}");
}

#[test]
fn a_random_spawn_near_its_packing_bound_gives_up_after_its_budget() {
    // Fewer than the densest packing holds, more than random placement reaches.
    let text = format!(
        "{BASE}\n[[spawn]]\nkind = \"random\"\ncount = 1000\nmin = [-20.0, -5.0]\nmax = [-10.0, 5.0]\nmin_spacing = 0.3\n"
    );
    Probe::new(&text).run_fails_with("cannot place 1000 robots 0.3 m apart in this region clear of obstacles after 201000 attempts");
}

#[test]
fn too_many_threads_are_capped_with_a_warning() {
    let probe = Probe::new(BASE);
    let (code, _, stderr) = probe.run(&["--threads", "10000"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stderr.contains("warning: --threads 10000 is more than the"),
        "{stderr}"
    );
    let threads = summary(&probe.out)["threads"].as_u64().expect("threads");
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
    assert!(threads <= cores, "{threads} threads on {cores} cores");
}

#[test]
fn a_closed_stdout_pipe_is_a_quiet_exit() {
    let probe = Probe::new(BASE);
    let mut child = Command::new(env!("CARGO_BIN_EXE_swarmsim"))
        .args(["run", probe.file(), "--out", probe.out()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    drop(child.stdout.take());
    let out = child.wait_with_output().expect("wait");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(
        !stderr.contains("panicked") && !stderr.contains("error"),
        "{stderr}"
    );
    assert!(probe.out.join("summary.json").is_file());
}

#[test]
fn a_full_stdout_is_an_error_message() {
    let probe = Probe::new(BASE);
    let full = fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let out = Command::new(env!("CARGO_BIN_EXE_swarmsim"))
        .args(["run", probe.file(), "--out", probe.out()])
        .stdout(full)
        .output()
        .expect("run");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("error: cannot write to standard output: No space left on device"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
}

// ---- interrupts and signals ----

/// Interrupts a long run with `sig`; checks the exit code and the interrupted result.
fn interrupt_with(sig: Signal, code: i32, name: &str) {
    let probe = Probe::new(BASE);
    let mut child = probe.spawn_long_run();
    probe.wait_until_running(&child);
    signal(&child, sig);
    let status = child.wait().expect("wait");
    assert_eq!(status.code(), Some(code));
    assert!(
        !probe.out.exists(),
        "an interrupted run is not moved into the target"
    );
    assert_eq!(hidden_run_dirs(probe.dir.path()), Vec::<String>::new());
    let kept = probe.dir.path().join("out.interrupted");
    let s = summary(&kept);
    assert_eq!(s["status"], "interrupted");
    assert_eq!(s["interrupted_by"], name);
    let reached = s["sim_time"].as_f64().expect("sim_time");
    assert!(reached > 0.0 && reached < 100000.0, "{reached}");
    let trajectory = fs::read_to_string(kept.join("trajectory.csv")).expect("trajectory");
    assert!(trajectory.ends_with('\n'), "cut mid-row");
    assert!(
        trajectory.lines().all(|l| l.split(',').count() == 10),
        "a partial row"
    );
    let last_t: f64 = trajectory
        .lines()
        .last()
        .and_then(|l| l.split(',').next())
        .and_then(|t| t.parse().ok())
        .expect("a last row");
    assert!(
        (last_t - reached).abs() < 1e-9,
        "last row at {last_t}, summary at {reached}"
    );
    // plot and replay label the run as interrupted.
    let html = probe.dir.path().join("replay.html");
    let (rc, stdout, stderr) = swarmsim_status(&[
        "replay",
        kept.to_str().expect("utf-8"),
        "--out",
        html.to_str().expect("utf-8"),
    ]);
    assert_eq!(rc, Some(0), "{stderr}");
    assert!(stdout.contains("(interrupted at t = "), "{stdout}");
    let plots = probe.dir.path().join("plots");
    let (rc, stdout, stderr) = swarmsim_status(&[
        "plot",
        kept.to_str().expect("utf-8"),
        "--out",
        plots.to_str().expect("utf-8"),
        "--format",
        "svg",
    ]);
    assert_eq!(rc, Some(0), "{stderr}");
    assert!(stdout.contains("is interrupted at t = "), "{stdout}");
    let svg = fs::read_to_string(plots.join("trajectory.svg")).expect("trajectory.svg");
    assert!(
        svg.contains("interrupted at t = "),
        "the figure title is not labelled"
    );
}

#[test]
fn sigint_finishes_the_step_and_keeps_an_interrupted_result() {
    interrupt_with(Signal::SIGINT, 130, "SIGINT");
}

#[test]
fn sigterm_finishes_the_step_and_keeps_an_interrupted_result() {
    interrupt_with(Signal::SIGTERM, 143, "SIGTERM");
}

#[test]
fn a_second_signal_exits_at_once_and_the_next_run_removes_its_staging() {
    let probe = Probe::new(BASE);
    let mut child = probe.spawn_long_run();
    probe.wait_until_running(&child);
    let pid = child.id();
    signal(&child, Signal::SIGINT);
    signal(&child, Signal::SIGTERM);
    let status = child.wait().expect("wait");
    assert!(matches!(status.code(), Some(130 | 143)), "{status:?}");
    assert!(
        !probe.dir.path().join("out.interrupted").exists(),
        "the second signal must not wait for the output to be finished"
    );
    // What a killed run leaves is detected and removed by the next run.
    assert!(probe.staging(pid).is_dir());
    let (code, _, stderr) = probe.run(&[]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stderr.contains(&format!("removed {}", probe.staging(pid).display()))
            && stderr.contains("no longer running"),
        "{stderr}"
    );
    assert_eq!(hidden_run_dirs(probe.dir.path()), Vec::<String>::new());
}

#[test]
fn a_staging_dir_of_a_live_process_is_reported_and_left() {
    let probe = Probe::new(BASE);
    // PID 1 always runs.
    let live = probe.staging(1);
    fs::create_dir(&live).expect("create");
    let (code, _, stderr) = probe.run(&[]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stderr.contains(&format!(
            "{} belongs to process 1, which is still running",
            live.display()
        )),
        "{stderr}"
    );
    assert!(live.is_dir());
}

#[test]
fn a_fatal_error_during_the_run_leaves_no_staging() {
    // p = 1000 overflows (dc / delta)^(p + 1) as soon as the obstacle is sensed.
    let text = BASE
        .replace("p = 0.4", "p = 1000")
        .replace("position = [-3.0, 0.05]", "position = [-1.3, 0.05]");
    let stderr = Probe::new(&text).run_fails_with("non-finite force");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

// ---- unclear messages made clear ----

#[test]
fn a_huge_dt_blames_dt() {
    let stderr = Probe::new(&BASE.replace("dt = 0.01", "dt = 1e300"))
        .run_fails_with("`simulation.dt` = 1e300: is longer than the whole run");
    assert!(!stderr.contains("shorter than one time step"), "{stderr}");
}

#[test]
fn out_under_a_regular_file_says_so() {
    let probe = Probe::new(BASE);
    let file = probe.dir.path().join("plain");
    fs::write(&file, "x").expect("write");
    let out = file.join("run");
    let (code, _, stderr) =
        swarmsim_status(&["run", probe.file(), "--out", out.to_str().expect("utf-8")]);
    assert_eq!(code, Some(1));
    assert!(
        stderr.contains(&format!("{} is a file, not a directory", file.display()))
            && !stderr.contains("os error 17"),
        "{stderr}"
    );
}

#[test]
fn out_root_fails_at_start() {
    // A run of 10^5 s would take minutes; the refusal comes before it.
    let probe = Probe::new(&BASE.replace("duration = 0.05", "duration = 100000"));
    let start = Instant::now();
    let (code, _, stderr) = swarmsim_status(&["run", probe.file(), "--out", "/", "--force"]);
    assert_eq!(code, Some(1));
    assert!(
        stderr.contains("output directory / cannot be replaced by a run"),
        "{stderr}"
    );
    assert!(start.elapsed() < Duration::from_secs(30));
}

#[test]
fn an_unwritable_parent_is_named() {
    // /sys refuses new directories even to root.
    let probe = Probe::new(BASE);
    let (code, _, stderr) =
        swarmsim_status(&["run", probe.file(), "--out", "/sys/swarmsim-probe/run"]);
    assert_eq!(code, Some(1));
    assert!(
        stderr.contains("its parent directory /sys/swarmsim-probe is not writable"),
        "{stderr}"
    );
}

#[test]
fn threads_zero_is_rejected() {
    let (code, _, stderr) = Probe::new(BASE).run(&["--threads", "0"]);
    assert_eq!(code, Some(2));
    assert!(
        stderr.contains("must be at least 1; leave --threads out to use every core"),
        "{stderr}"
    );
}

#[test]
fn a_negative_seed_says_seeds_are_non_negative() {
    let (code, _, stderr) = Probe::new(BASE).run(&["--seed", "-1"]);
    assert_eq!(code, Some(2));
    assert!(
        stderr.contains("seeds are non-negative integers"),
        "{stderr}"
    );
    assert!(!stderr.contains("-- -1"), "{stderr}");
}

#[test]
fn a_device_as_scenario_file_is_refused() {
    let (code, _, stderr) = swarmsim_status(&["check", "/dev/zero"]);
    assert_eq!(code, Some(1));
    assert!(
        stderr.contains("/dev/zero: the scenario file is a device, not a regular file"),
        "{stderr}"
    );
}
