//! The ray sensor against the exact one, latency, determinism with noise, and noise off
//! leaving runs unchanged, through the real simulator.

use std::path::Path;

use glam::DVec2;
use swarmsim::sensing::{ObstacleGrid, RaySensor, SensorParams, sense_contacts};
use swarmsim_api::{ContactSource, ForceAccumulator, Robot, SensedContact};

use crate::common;

/// One obstacle of every shape, wide apart, and a robot far from all of them.
const SHAPES: &str = r#"name = "ray-shapes"

[simulation]
dt = 0.01
duration = 1.0

[robot]
radius = 0.1
sensing_range = 0.5
{robot}

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]

[[robots]]
position = [-5.0, -5.0]

[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 0.7

[[obstacles]]
shape = "ellipse"
center = [3.0, 0.0]
semi_axes = [1.0, 0.4]
rotation_deg = 30.0

[[obstacles]]
shape = "superellipse"
center = [6.0, 0.0]
semi_axes = [0.8, 0.5]
exponent = 4.0
rotation_deg = 20.0

[[obstacles]]
shape = "box"
center = [0.0, 3.0]
size = [1.2, 0.6]
rotation_deg = 15.0

[[obstacles]]
shape = "segment"
from = [2.5, 3.0]
to = [3.5, 3.6]
thickness = 0.2

[[obstacles]]
shape = "polygon"
vertices = [[5.5, 2.6], [6.6, 2.8], [6.2, 3.7], [5.6, 3.4]]
"#;

fn shapes(robot: &str) -> String {
    SHAPES.replace("{robot}", robot)
}

fn by_obstacle(contacts: &[SensedContact]) -> Vec<(u32, f64)> {
    let mut out: Vec<(u32, f64)> = contacts
        .iter()
        .filter_map(|c| match c.source {
            ContactSource::Obstacle(i) => Some((i, c.gap)),
            ContactSource::Robot(_) => None,
        })
        .collect();
    out.sort_by_key(|(i, _)| *i);
    out
}

#[test]
fn with_3600_beams_and_no_noise_ray_gaps_are_within_1e_3_of_the_exact_gaps() {
    let scenario = common::parse(&shapes(""));
    let params = SensorParams {
        radius: 0.1,
        sensing_range: 0.5,
    };
    let grid = ObstacleGrid::new(scenario.obstacles.clone(), 0.6);
    let sensor = RaySensor::new(3600, false, 1);
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    let mut worst_by_obstacle = [0.0f64; 6];
    for ix in 0..240 {
        for iy in 0..120 {
            let q = DVec2::new(-1.0 + ix as f64 * 0.035, -1.0 + iy as f64 * 0.05);
            let mut exact = Vec::new();
            sense_contacts(0, q, params, &grid, None, &mut exact);
            // Centres inside an obstacle keep their exact contact; skip them here.
            if exact.iter().any(|c| c.gap < -0.1) {
                continue;
            }
            let mut rays = exact.clone();
            sensor.sense(0, q, 0, params, &grid, None, &mut rays);
            let (exact, rays) = (by_obstacle(&exact), by_obstacle(&rays));
            for &(i, gap) in &exact {
                match rays.iter().find(|(j, _)| *j == i) {
                    Some(&(_, ray_gap)) => {
                        // A beam is never shorter than the closest distance.
                        assert!(ray_gap >= gap - 1e-9, "{q}: {ray_gap} < {gap}");
                        worst = worst.max(ray_gap - gap);
                        worst_by_obstacle[i as usize] =
                            worst_by_obstacle[i as usize].max(ray_gap - gap);
                        assert!(
                            ray_gap - gap < 1e-3,
                            "{q}, obstacle {i}: {ray_gap} vs {gap}"
                        );
                        checked += 1;
                    }
                    // Only an obstacle at the very edge of the range may be missed.
                    None => assert!(gap > 0.5 - 1e-3, "{q}: obstacle {i} at {gap} missed"),
                }
            }
            for &(i, _) in &rays {
                assert!(
                    exact.iter().any(|(j, _)| *j == i),
                    "{q}: obstacle {i} not in range"
                );
            }
        }
    }
    assert!(checked > 5000, "only {checked} contacts compared");
    assert!(worst < 1e-3, "{worst}");
    // Second order in the beam spacing on smooth boundaries, first order at corners.
    eprintln!(
        "3600 beams: largest ray gap minus exact gap {worst:.3e} m over {checked} contacts; per obstacle (circle, ellipse, superellipse, box, segment, polygon) {worst_by_obstacle:?}"
    );
}

#[test]
fn few_beams_overestimate_the_gap_and_the_bias_falls_with_the_beam_count() {
    // A robot facing a flat wall at 0.2 m with beams at +-45 degrees of the normal sees
    // it at 0.2 sqrt(2): the ray sensor's bias.
    let text = shapes("");
    let scenario = common::parse(&text);
    let params = SensorParams {
        radius: 0.1,
        sensing_range: 0.5,
    };
    let grid = ObstacleGrid::new(scenario.obstacles.clone(), 0.6);
    // Below the box (centre (0, 3), 0.6 high, rotated 15 degrees): take the exact gap.
    let q = DVec2::new(0.0, 2.2);
    let mut exact = Vec::new();
    sense_contacts(0, q, params, &grid, None, &mut exact);
    let exact_gap = by_obstacle(&exact)[0].1;
    let mut previous = f64::INFINITY;
    for beams in [8, 16, 32, 64, 360] {
        let mut rays = exact.clone();
        RaySensor::new(beams, false, 1).sense(0, q, 0, params, &grid, None, &mut rays);
        let gap = by_obstacle(&rays)[0].1;
        assert!(
            gap >= exact_gap - 1e-12 && gap <= previous + 1e-12,
            "{beams}: {gap}"
        );
        previous = gap;
    }
    assert!(previous - exact_gap < 1e-4);
}

#[test]
fn a_random_phase_turns_each_robots_ring_by_less_than_one_beam_spacing() {
    let sensor = RaySensor::new(32, true, 5);
    let spacing = std::f64::consts::TAU / 32.0;
    let phases: Vec<f64> = (0..1000).map(|id| sensor.phase(id)).collect();
    assert!(phases.iter().all(|p| (0.0..spacing).contains(p)));
    assert_ne!(phases[0], phases[1]);
    assert_eq!(RaySensor::new(32, false, 5).phase(3), 0.0);
}

#[test]
fn the_fig12_run_with_3600_beams_keeps_the_exact_runs_minimum_gap_to_1e_3() {
    let text = std::fs::read_to_string(common::scenario_path("paper/fig12_four_convex.toml"))
        .unwrap()
        .replace(
            "sensing_range = 0.5\n",
            "sensing_range = 0.5\nsensor = \"rays\"\nrays = 3600\n",
        );
    let mut rays = common::parse(&text);
    let mut exact = common::load("paper/fig12_four_convex.toml");
    // The channel passage, where the minimum gap is reached, is over by 60 s.
    rays.steps = 6000;
    exact.steps = 6000;
    let (_, ray_summary) = common::run(&rays);
    let (_, exact_summary) = common::run(&exact);
    let (a, b) = (ray_summary.min_gap.unwrap(), exact_summary.min_gap.unwrap());
    assert!((a - b).abs() < 1e-3, "rays {a} vs exact {b}");
}

/// A robot at `v_des` heading straight at a circle from beyond the sensing range.
fn approach(latency: usize) -> String {
    format!(
        r#"name = "latency"

[simulation]
dt = 0.01
duration = 20.0

[robot]
radius = 0.1
sensing_range = 0.5

[robot.noise]
latency_steps = {latency}

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]

[[robots]]
position = [-2.0, 0.0]
velocity = [0.1, 0.0]

[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 0.5
"#
    )
}

/// The first step whose applied force is not zero.
fn first_force_step(text: &str) -> u64 {
    let scenario = common::parse(text);
    let mut sim = swarmsim::sim::Simulation::new(
        &scenario,
        &swarmsim::default_plugins(),
        swarmsim::sim::SimulationOptions::default(),
    )
    .unwrap();
    for step in 0..sim.steps() {
        sim.step().unwrap();
        let world = sim.world_mut();
        let mut q = world.query::<(&Robot, &ForceAccumulator)>();
        let (_, force) = q.single(world).unwrap();
        if force.force != DVec2::ZERO {
            return step;
        }
    }
    panic!("no force in the whole run");
}

#[test]
fn latency_k_delays_the_first_avoidance_force_by_exactly_k_steps() {
    let s0 = first_force_step(&approach(0));
    // Sensed when the gap 2 - 0.1 - 0.5 - 0.1 t falls to 0.5 m: t = 9 s.
    assert!((895..=905).contains(&s0), "first force at step {s0}");
    for k in [1, 4, 17] {
        assert_eq!(first_force_step(&approach(k)), s0 + k as u64, "latency {k}");
    }
}

/// 1200 robots (enough for the parallel path) in a mixed field with every noise source
/// on and a 32-beam ray sensor with random phases.
fn noisy_swarm(seed: u64) -> String {
    format!(
        r#"name = "noisy-swarm"

[simulation]
dt = 0.01
duration = 3.0
seed = {seed}
record_every = 20

[robot]
radius = 0.1
sensing_range = 0.5
sensor = "rays"
rays = 32
ray_phase = "random"

[robot.noise]
range_sigma = 0.01
range_sigma_rel = 0.02
bearing_sigma_deg = 2.0
velocity_sigma = 0.005
velocity_bias_sigma = 0.002
velocity_bias_walk = 0.001
force_factor_sigma = 0.1
force_bias_sigma = 0.01
latency_steps = 2

[controller]
k = 1.0
k_r = 0.05
p = 0.3
v_des = [0.3, 0.0]
avoid_robots = true

[[spawn]]
kind = "grid"
count = 1200
min = [-8.0, -6.0]
max = [0.0, 6.0]
min_spacing = 0.28

[[spawn]]
kind = "grid"
count = 100
min = [-8.0, 7.0]
max = [0.0, 9.0]
min_spacing = 0.28
noise = {{ range_sigma = 0.03, latency_steps = 0 }}

[[obstacle_field]]
min = [0.8, -6.0]
max = [6.0, 9.0]
count = 40
min_gap = 0.6
size = [0.2, 0.4]
shapes = ["circle", "ellipse", "superellipse", "box", "polygon"]
"#
    )
}

fn run_binary(text: &str, threads: &str, dir: &Path) -> (Vec<u8>, Vec<u8>, String) {
    let file = dir.join(format!("s{threads}.toml"));
    std::fs::write(&file, text).unwrap();
    let out = dir.join(format!("out{threads}"));
    let (ok, _, stderr) = common::swarmsim(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--threads",
        threads,
        "--quiet",
    ]);
    assert!(ok, "{stderr}");
    (
        std::fs::read(out.join("trajectory.csv")).unwrap(),
        std::fs::read(out.join("events.csv")).unwrap(),
        std::fs::read_to_string(out.join("summary.json")).unwrap(),
    )
}

#[test]
fn noisy_runs_are_identical_on_1_and_2_threads_and_the_seed_changes_them() {
    let dir = tempfile::TempDir::new().unwrap();
    let one = run_binary(&noisy_swarm(4), "1", dir.path());
    let two = run_binary(&noisy_swarm(4), "2", dir.path());
    assert!(
        one.0 == two.0,
        "trajectory.csv differs between 1 and 2 threads"
    );
    assert!(one.1 == two.1, "events.csv differs between 1 and 2 threads");
    let summary: serde_json::Value = serde_json::from_str(&one.2).unwrap();
    let noise = &summary["noise"];
    assert_eq!(noise["sensor"]["sensor"], "rays");
    assert_eq!(noise["sensor"]["beams"], 32);
    assert_eq!(noise["robot"]["range_sigma"], 0.01);
    assert_eq!(noise["robot"]["latency_steps"], 2);
    assert_eq!(noise["spawn_groups"][0]["robots"][0], 1200);
    assert_eq!(noise["spawn_groups"][0]["noise"]["range_sigma"], 0.03);
    assert_eq!(noise["spawn_groups"][0]["noise"]["latency_steps"], 0);
    // Inherited from [robot.noise].
    assert_eq!(noise["spawn_groups"][0]["noise"]["bearing_sigma_deg"], 2.0);
    let other = run_binary(&noisy_swarm(5), "3", dir.path());
    assert!(one.0 != other.0, "another seed must draw other noise");
}

#[test]
fn explicit_zero_noise_runs_exactly_as_no_noise_table_and_real_noise_changes_the_run() {
    let base =
        std::fs::read_to_string(common::scenario_path("paper/fig12_four_convex.toml")).unwrap();
    let with = |noise: &str| {
        let text = base.replace(
            "sensing_range = 0.5\n",
            &format!("sensing_range = 0.5\nsensor = \"exact\"\n\n[robot.noise]\n{noise}\n"),
        );
        let mut s = common::parse(&text);
        s.steps = 3000;
        s
    };
    let mut plain = common::load("paper/fig12_four_convex.toml");
    plain.steps = 3000;
    let zeros = with(
        "range_sigma = 0.0\nrange_sigma_rel = 0.0\nbearing_sigma_deg = 0.0\ndetection_probability = 1.0\nrange_bias_sigma = 0.0\nvelocity_sigma = 0.0\nvelocity_bias_sigma = 0.0\nvelocity_bias_walk = 0.0\nforce_factor_sigma = 0.0\nforce_bias_sigma = 0.0\nlatency_steps = 0",
    );
    let state = |s: &swarmsim::scenario::Scenario| {
        let (mut sim, summary) = common::run(s);
        let world = sim.world_mut();
        let mut q = world.query::<&swarmsim_api::Kinematics>();
        (
            *q.single(world).unwrap(),
            summary.min_gap,
            summary.extras.contains_key("noise"),
        )
    };
    let (k_plain, gap_plain, noted_plain) = state(&plain);
    let (k_zeros, gap_zeros, noted_zeros) = state(&zeros);
    assert_eq!(k_plain, k_zeros);
    assert_eq!(gap_plain, gap_zeros);
    assert!(
        !noted_plain && !noted_zeros,
        "no noise section without noise"
    );
    let (k_noisy, _, noted) = state(&with("range_sigma = 0.005"));
    assert_ne!(k_plain, k_noisy);
    assert!(noted);
}
