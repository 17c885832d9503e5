//! `swarmsim plot` on real runs: every shipped paper scenario gets its three PNGs at the
//! stated sizes with real content, SVG works, swarms get densities, and collisions show
//! in red, goals and arrivals in green.

use crate::common;

use std::path::{Path, PathBuf};

use crate::figure_checks::{pixels_near, png_stats};
use swarmsim::plot::{
    ARRIVALS_SIZE, COLLISION_RED, COLLISIONS_SIZE, DENSITY_SIZE, GAP_SIZE, GOAL_GREEN,
    OBSTACLE_FILL, REFERENCE, SECOND_REFERENCE, TRAJECTORY_SIZE, VELOCITY_SIZE, robot_colour,
};

/// Long enough for each paper robot to meet its obstacles, short enough to be quick.
const PAPER_DURATION: &str = "60";

/// Runs `scenario` into `dir/run` and returns the run directory.
fn run(scenario: &Path, dir: &Path, duration: Option<&str>) -> PathBuf {
    let out = dir.join("run");
    let extra = duration.map_or(vec![], |d| vec!["--duration", d]);
    common::run_into(scenario, &out, &extra);
    out
}

/// Runs `swarmsim plot run_dir --out dir/plots extra...` and returns the plot directory.
fn plot(run_dir: &Path, dir: &Path, extra: &[&str]) -> PathBuf {
    let plots = dir.join("plots");
    let mut args = vec![
        "plot",
        run_dir.to_str().unwrap(),
        "--out",
        plots.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let (ok, stdout, stderr) = common::swarmsim(&args);
    assert!(ok, "swarmsim plot {}: {stderr}", run_dir.display());
    assert!(
        stdout.contains("wrote"),
        "plot names the files it wrote: {stdout}"
    );
    plots
}

/// Writes an inline scenario into `dir`.
fn scenario_file(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

fn assert_figure(path: &Path, size: (u32, u32)) {
    assert!(path.is_file(), "{} was not written", path.display());
    let stats = png_stats(path, None);
    assert_eq!((stats.width, stats.height), size, "{}", path.display());
    assert!(
        stats.distinct_colours >= 8,
        "{}: only {} colours",
        path.display(),
        stats.distinct_colours
    );
    assert!(
        stats.inked_fraction > 0.01,
        "{}: {:.4} inked",
        path.display(),
        stats.inked_fraction
    );
}

fn rgb(c: plotters::style::RGBColor) -> (u8, u8, u8) {
    (c.0, c.1, c.2)
}

fn paper_scenarios() -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(common::scenario_path("paper"))
        .expect("scenarios/paper exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    paths
}

#[test]
fn every_paper_scenario_gets_trajectory_velocity_and_gap_pngs() {
    let scenarios = paper_scenarios();
    assert!(!scenarios.is_empty(), "no paper scenarios shipped");
    for scenario in scenarios {
        let dir = tempfile::tempdir().unwrap();
        let run_dir = run(&scenario, dir.path(), Some(PAPER_DURATION));
        let plots = plot(&run_dir, dir.path(), &[]);
        let trajectory = plots.join("trajectory.png");
        assert_figure(&trajectory, TRAJECTORY_SIZE);
        assert_figure(&plots.join("velocity.png"), VELOCITY_SIZE);
        assert_figure(&plots.join("gap.png"), GAP_SIZE);
        // The path is drawn in the first robot colour, the obstacles in their fill.
        let name = scenario.display();
        assert!(
            pixels_near(&trajectory, rgb(robot_colour(0)), 0) > 200,
            "{name}: no robot path"
        );
        assert!(
            pixels_near(&trajectory, rgb(OBSTACLE_FILL), 0) > 1000,
            "{name}: no obstacle"
        );
        assert!(
            pixels_near(&plots.join("velocity.png"), rgb(robot_colour(0)), 0) > 200,
            "{name}: no velocity"
        );
        assert!(
            pixels_near(&plots.join("gap.png"), rgb(robot_colour(0)), 0) > 50,
            "{name}: no gap curve"
        );
        // delta_e and the head-on clearance from the theory check, as reference lines.
        let gap = plots.join("gap.png");
        assert!(
            pixels_near(&gap, rgb(REFERENCE), 0) > 200,
            "{name}: no delta_e line"
        );
        assert!(
            pixels_near(&gap, rgb(SECOND_REFERENCE), 0) > 200,
            "{name}: no head-on clearance line"
        );
        assert!(
            !plots.join("density.png").exists(),
            "{name}: a single robot is not a swarm"
        );
    }
}

#[test]
fn svg_and_both_formats_write_the_stated_sizes() {
    let dir = tempfile::tempdir().unwrap();
    let run_dir = run(
        &common::scenario_path("paper/fig08_single_ellipse.toml"),
        dir.path(),
        Some("40"),
    );
    let plots = plot(&run_dir, dir.path(), &["--format", "both"]);
    for (stem, (w, h)) in [
        ("trajectory", TRAJECTORY_SIZE),
        ("velocity", VELOCITY_SIZE),
        ("gap", GAP_SIZE),
    ] {
        assert_figure(&plots.join(format!("{stem}.png")), (w, h));
        let svg = std::fs::read_to_string(plots.join(format!("{stem}.svg"))).unwrap();
        assert!(svg.starts_with("<svg"), "{stem}.svg");
        assert!(
            svg.contains(&format!("width=\"{w}\"")) && svg.contains(&format!("height=\"{h}\"")),
            "{stem}.svg"
        );
        assert!(
            svg.contains("<polyline") || svg.contains("<path"),
            "{stem}.svg draws lines"
        );
    }
}

#[test]
fn collisions_are_marked_in_red_on_the_trajectory() {
    let dir = tempfile::tempdir().unwrap();
    // Robot 0 starts fast behind robot 1 and runs into it before both settle at v_des.
    let scenario = scenario_file(
        dir.path(),
        "catch_up",
        r#"
name = "catch-up"
[simulation]
dt = 0.01
duration = 6.0
record_every = 5
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]
[[robots]]
position = [-1.0, 0.0]
velocity = [1.0, 0.0]
[[robots]]
position = [0.0, 0.0]
[[obstacles]]
shape = "ellipse"
center = [1.5, 1.0]
semi_axes = [0.6, 0.3]
"#,
    );
    let run_dir = run(&scenario, dir.path(), None);
    let events = std::fs::read_to_string(run_dir.join("events.csv")).unwrap();
    assert!(
        events.contains("robot_robot"),
        "the scenario must produce a collision: {events}"
    );
    let plots = plot(&run_dir, dir.path(), &[]);
    let trajectory = plots.join("trajectory.png");
    assert_figure(&trajectory, TRAJECTORY_SIZE);
    assert!(
        pixels_near(&trajectory, rgb(COLLISION_RED), 0) > 10,
        "no red collision marker"
    );
    assert!(
        pixels_near(&trajectory, rgb(robot_colour(1)), 0) > 100,
        "second robot not drawn"
    );
}

/// 64 robots with random initial velocities that do not avoid each other: a small swarm
/// with robot-robot collisions.
const SMALL_SWARM: &str = r#"
name = "small-swarm"
[simulation]
dt = 0.01
duration = 12.0
seed = 5
record_every = 10
[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.3, 0.0]
avoid_robots = false
[[spawn]]
kind = "grid"
count = 64
min = [-4.0, -2.0]
max = [-1.0, 2.0]
min_spacing = 0.3
velocity = [0.3, 0.0]
random_speed = 0.4
[[obstacles]]
shape = "circle"
center = [2.0, 0.0]
radius = 1.0
[[obstacles]]
shape = "superellipse"
center = [3.0, 2.5]
semi_axes = [1.0, 0.4]
exponent = 6.0
rotation_deg = 15.0
"#;

#[test]
fn swarms_get_densities_and_collision_counts_instead_of_every_path() {
    let dir = tempfile::tempdir().unwrap();
    let run_dir = run(
        &scenario_file(dir.path(), "small_swarm", SMALL_SWARM),
        dir.path(),
        None,
    );
    let events = std::fs::read_to_string(run_dir.join("events.csv")).unwrap();
    assert!(
        events.lines().count() > 2,
        "the swarm must collide: {events}"
    );
    let plots = plot(&run_dir, dir.path(), &[]);
    assert!(
        !plots.join("trajectory.png").exists(),
        "a swarm does not draw every path by default"
    );
    assert_figure(&plots.join("density.png"), DENSITY_SIZE);
    assert_figure(&plots.join("collisions.png"), COLLISIONS_SIZE);
    assert_figure(&plots.join("velocity.png"), VELOCITY_SIZE);
    assert_figure(&plots.join("gap.png"), GAP_SIZE);
    assert!(pixels_near(&plots.join("collisions.png"), rgb(COLLISION_RED), 0) > 100);

    let chosen = dir.path().join("chosen");
    std::fs::create_dir(&chosen).unwrap();
    let plots = plot(&run_dir, &chosen, &["--robots", "0-2,7"]);
    assert_figure(&plots.join("trajectory.png"), TRAJECTORY_SIZE);
    for index in 0..4 {
        assert!(
            pixels_near(&plots.join("trajectory.png"), rgb(robot_colour(index)), 0) > 50,
            "selected robot {index} is not drawn in its colour"
        );
    }
}

#[test]
fn a_robot_list_naming_missing_robots_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let run_dir = run(
        &common::scenario_path("paper/fig08_single_ellipse.toml"),
        dir.path(),
        Some("1"),
    );
    let (ok, _, stderr) = common::swarmsim(&["plot", run_dir.to_str().unwrap(), "--robots", "0,4"]);
    assert!(!ok);
    assert!(
        stderr.contains("--robots") && stderr.contains("robot 4"),
        "{stderr}"
    );
}

#[test]
fn goals_and_arrivals_are_drawn_and_counted_over_time() {
    let dir = tempfile::tempdir().unwrap();
    // Two robots swap places around each other; the third patrols and never arrives.
    let scenario = scenario_file(
        dir.path(),
        "swap",
        r#"
name = "swap"
[simulation]
dt = 0.01
duration = 40.0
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
"#,
    );
    let run_dir = run(&scenario, dir.path(), None);
    let goals = std::fs::read_to_string(run_dir.join("goals.csv")).unwrap();
    assert_eq!(goals.lines().count(), 4, "{goals}");
    let plots = plot(&run_dir, dir.path(), &[]);
    let trajectory = plots.join("trajectory.png");
    assert_figure(&trajectory, TRAJECTORY_SIZE);
    assert!(
        pixels_near(&trajectory, rgb(GOAL_GREEN), 0) > 50,
        "no green goal squares or arrival dots"
    );
    let arrivals = plots.join("arrivals.png");
    assert_figure(&arrivals, ARRIVALS_SIZE);
    assert!(
        pixels_near(&arrivals, rgb(GOAL_GREEN), 0) > 100,
        "no arrivals curve"
    );
    // A run without goals gets no arrivals figure.
    let plain = tempfile::tempdir().unwrap();
    let plain_run = run(
        &common::scenario_path("paper/fig12_four_convex.toml"),
        plain.path(),
        Some("5"),
    );
    let plain_plots = plot(&plain_run, plain.path(), &[]);
    assert!(!plain_plots.join("arrivals.png").exists());
}
