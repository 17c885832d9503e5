//! `swarmsim replay` writes one self-contained page that a real headless Chromium plays
//! without errors and with robots on the canvas. Without Chromium the browser test is
//! skipped with a visible message.

use crate::common;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::figure_checks::{pixels_near, png_stats};

/// Browser window (px); the screenshot has this size.
const WINDOW: (u32, u32) = (1280, 800);

/// Height of the control bar above the canvas (px), left out of the canvas checks.
const CONTROL_BAR: u32 = 60;

/// A Chromium that hangs must fail the test, not stall the suite.
const BROWSER_TIMEOUT: Duration = Duration::from_secs(90);

/// 120 robots that do not avoid each other, so the replay has collisions to flash.
const SWARM: &str = r#"
name = "replay-swarm"
[simulation]
dt = 0.01
duration = 10.0
seed = 9
record_every = 10
[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.3, 0.0]
avoid_robots = false
[[spawn]]
kind = "grid"
count = 120
min = [-5.0, -2.5]
max = [-1.0, 2.5]
min_spacing = 0.3
velocity = [0.3, 0.0]
random_speed = 0.4
[[obstacles]]
shape = "circle"
center = [2.0, 0.0]
radius = 1.0
[[obstacles]]
shape = "ellipse"
center = [2.5, 2.6]
semi_axes = [1.0, 0.4]
rotation_deg = 20.0
"#;

/// Runs the swarm and writes its replay; returns the HTML file.
fn replay(dir: &Path) -> PathBuf {
    let scenario = dir.join("swarm.toml");
    std::fs::write(&scenario, SWARM).unwrap();
    let run_dir = dir.join("run");
    let (ok, _, stderr) = common::swarmsim(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        run_dir.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(ok, "swarmsim run: {stderr}");
    let html = dir.join("replay.html");
    let (ok, stdout, stderr) = common::swarmsim(&[
        "replay",
        run_dir.to_str().unwrap(),
        "--out",
        html.to_str().unwrap(),
    ]);
    assert!(ok, "swarmsim replay: {stderr}");
    assert!(stdout.contains("120 robots"), "{stdout}");
    html
}

#[test]
fn replay_is_one_self_contained_page_with_the_data_embedded() {
    let dir = tempfile::tempdir().unwrap();
    let html = std::fs::read_to_string(replay(dir.path())).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    for needle in ["http:", "https:", "src=", "<link", "@import", "url("] {
        assert!(
            !html.contains(needle),
            "the page refers to `{needle}`, so it is not self-contained"
        );
    }
    assert!(html.contains("\"scenario\":\"replay-swarm\""));
    assert!(html.contains("\"robots\":120"));
    assert!(html.contains("<canvas id=\"view\""));
    for control in [
        "id=\"play\"",
        "id=\"scrubber\"",
        "id=\"speed\"",
        "id=\"sensing\"",
        "id=\"fit\"",
    ] {
        assert!(html.contains(control), "missing control {control}");
    }
}

/// The Chromium binary on PATH, if any.
fn chromium() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .flat_map(|dir| ["chromium", "chromium-browser"].map(|name| dir.join(name)))
        .find(|candidate| candidate.is_file())
}

/// Runs headless Chromium on `url` with `extra` flags; returns (stdout, stderr).
fn run_chromium(binary: &Path, url: &str, extra: &[String]) -> (String, String) {
    let profile = tempfile::tempdir().unwrap();
    let out = tempfile::NamedTempFile::new().unwrap();
    let err = tempfile::NamedTempFile::new().unwrap();
    let mut child = Command::new(binary)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--enable-logging=stderr",
            "--v=0",
            "--hide-scrollbars",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg(format!("--window-size={},{}", WINDOW.0, WINDOW.1))
        .arg("--virtual-time-budget=6000")
        // Compositor frames in step with virtual time, so the animation gets its frames
        // however slowly a loaded machine renders them.
        .arg("--run-all-compositor-stages-before-draw")
        .args(extra)
        .arg(url)
        .stdin(Stdio::null())
        .stdout(out.reopen().unwrap())
        .stderr(err.reopen().unwrap())
        .spawn()
        .expect("chromium starts");
    let started = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if started.elapsed() > BROWSER_TIMEOUT {
            child.kill().ok();
            child.wait().ok();
            panic!("chromium did not finish within {BROWSER_TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    (
        std::fs::read_to_string(out.path()).unwrap(),
        std::fs::read_to_string(err.path()).unwrap(),
    )
}

/// The value of `attribute="..."` in the first tag that has it.
fn attribute<'a>(dom: &'a str, attribute: &str) -> Option<&'a str> {
    let start = dom.find(&format!("{attribute}=\""))? + attribute.len() + 2;
    Some(&dom[start..start + dom[start..].find('"')?])
}

/// JavaScript errors Chromium reports on stderr, whatever the page itself recorded.
fn script_errors(stderr: &str) -> Vec<&str> {
    stderr
        .lines()
        .filter(|l| {
            l.contains("Uncaught") || (l.contains(":CONSOLE") && l.to_lowercase().contains("error"))
        })
        .collect()
}

#[test]
fn replay_plays_in_headless_chromium_without_errors() {
    let Some(binary) = chromium() else {
        // Straight to stderr: the test harness captures `eprintln!` of passing tests, and
        // this message must be seen.
        writeln!(
            std::io::stderr(),
            "SKIPPED replay_plays_in_headless_chromium_without_errors: chromium is not installed \
             (apt-get install -y chromium)"
        )
        .ok();
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let html = replay(dir.path());
    let url = format!("file://{}", html.display());

    // rAF frames in headless Chromium come from the compositor in real time while the
    // virtual-time budget runs down: on a machine loaded by the rest of the suite a
    // launch has been seen to end after one frame. The page is what is under test, so
    // the browser gets up to three launches to show that it animates.
    let mut attempt = 0;
    let (dom, stderr) = loop {
        attempt += 1;
        let (dom, stderr) = run_chromium(&binary, &url, &["--dump-dom".to_string()]);
        let frames = attribute(&dom, "data-frames-drawn").and_then(|f| f.parse::<u64>().ok());
        if attempt == 3 || frames.is_some_and(|f| f >= 2) {
            break (dom, stderr);
        }
        writeln!(
            std::io::stderr(),
            "replay_browser: launch {attempt} drew {frames:?} frames; launching again"
        )
        .ok();
    };
    assert!(
        dom.contains("swarmsim replay"),
        "no page in the dump:\n{dom}\n{stderr}"
    );
    assert!(
        script_errors(&stderr).is_empty(),
        "console errors: {:?}",
        script_errors(&stderr)
    );
    assert_eq!(
        attribute(&dom, "data-replay-errors"),
        Some(""),
        "the page recorded errors"
    );
    let frames: u64 = attribute(&dom, "data-frames-drawn")
        .unwrap()
        .parse()
        .unwrap();
    let sim_time: f64 = attribute(&dom, "data-sim-time").unwrap().parse().unwrap();
    assert!(
        frames >= 2,
        "only {frames} frames drawn: the animation did not run"
    );
    assert!(sim_time > 0.0, "simulated time did not advance: {sim_time}");

    let screenshot = dir.path().join("screenshot.png");
    let (_, stderr) = run_chromium(
        &binary,
        &url,
        &[format!("--screenshot={}", screenshot.display())],
    );
    assert!(
        script_errors(&stderr).is_empty(),
        "console errors: {:?}",
        script_errors(&stderr)
    );
    let canvas = (0, CONTROL_BAR, WINDOW.0, WINDOW.1 - CONTROL_BAR);
    let stats = png_stats(&screenshot, Some(canvas));
    assert_eq!((stats.width, stats.height), WINDOW);
    // Obstacles, 120 robots in speed-error colours and the overlays: far from blank.
    assert!(
        stats.distinct_colours >= 20,
        "canvas has only {} colours",
        stats.distinct_colours
    );
    assert!(
        stats.inked_fraction > 0.02,
        "canvas is nearly blank: {:.4} inked",
        stats.inked_fraction
    );
    // The viewer fills obstacles with #cdcdd2.
    assert!(
        pixels_near(&screenshot, (205, 205, 210), 2) > 1000,
        "no obstacle on the canvas"
    );
}
