//! The reference integrator and the engine membership rule against the engine itself.
//!
//! Free motion outside the engine must be the engine's own arithmetic: a run in which the
//! engine steps only robots near a contact must give the same bits as a run in which it
//! steps every robot. And with no contacts at all, the reference integrator (no engine,
//! the same sensing and controller) must follow the pipeline's trajectories to rounding.

use crate::common;

use glam::DVec2;
use swarmsim::default_plugins;
use swarmsim::reference::ReferenceIntegrator;
use swarmsim::scenario::Scenario;
use swarmsim::sim::{Simulation, SimulationOptions};

/// Robots that crash: they do not sense each other, start fast towards obstacles and each
/// other, and collide with both.
const CRASHING: &str = r#"
name = "crashing"
[simulation]
dt = 0.01
duration = 6.0
seed = 5
record_every = 50
[robot]
# Not 1 kg, so free motion must use the engine's own inverse mass to match it.
mass = 1.3
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.3, 0.0]
avoid_robots = false
max_force = 3.0
[[spawn]]
kind = "grid"
count = 240
min = [-6.0, -4.0]
max = [6.0, 4.0]
min_spacing = 0.25
jitter = 0.03
random_speed = 0.8
[[obstacle_field]]
min = [-6.0, -4.0]
max = [6.0, 4.0]
count = 20
min_gap = 0.3
size = [0.3, 0.6]
"#;

fn run_pipeline(
    scenario: &Scenario,
    every_robot_in_engine: bool,
) -> (Vec<(DVec2, DVec2)>, serde_json::Value) {
    let mut sim =
        Simulation::new(scenario, &default_plugins(), SimulationOptions::default()).unwrap();
    if every_robot_in_engine {
        sim.keep_every_robot_in_engine();
    }
    let summary = sim.run(|_| {}).unwrap();
    let mut summary = serde_json::to_value(&summary).unwrap();
    for volatile in ["wall_time_s", "robot_steps_per_s", "threads"] {
        summary.as_object_mut().unwrap().remove(volatile);
    }
    (common::final_states(&mut sim), summary)
}

#[test]
fn engine_for_contacts_only_gives_the_same_bits_as_engine_for_every_robot() {
    assert_contacts_only_engine_matches_every_robot(&common::parse(CRASHING));
}

/// Runs `scenario`, which must make robots hit obstacles and each other, with the engine
/// stepping only robots near a contact and with it stepping every robot, and asserts
/// that both give the same summary and the same final states, bit for bit.
pub(crate) fn assert_contacts_only_engine_matches_every_robot(scenario: &Scenario) {
    let (free, free_summary) = run_pipeline(scenario, false);
    let (engine, engine_summary) = run_pipeline(scenario, true);
    let collisions = &engine_summary["collisions"];
    assert!(
        collisions["robot_obstacle"].as_u64().unwrap() > 0
            && collisions["robot_robot"].as_u64().unwrap() > 0,
        "the scenario must exercise contacts: {collisions}"
    );
    assert_eq!(free_summary, engine_summary);
    for (id, (a, b)) in free.iter().zip(&engine).enumerate() {
        assert!(
            a == b,
            "robot {id}: {a:?} with free motion, {b:?} with every robot in the engine"
        );
    }
}

/// Robots among obstacles, sensing them and each other: repulsion acts, nobody touches.
pub(crate) const SENSING_ONLY: &str = r#"
name = "sensing-only"
[simulation]
dt = 0.01
duration = 15.0
seed = 9
[robot]
mass = MASS
[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.1, 0.02]
avoid_robots = true
[[obstacle_field]]
min = [0.0, 0.0]
max = [24.0, 24.0]
count = 50
min_gap = 0.6
size = [0.3, 0.7]
[[spawn]]
kind = "grid"
count = 500
min = [0.0, 0.0]
max = [24.0, 24.0]
min_spacing = 0.7
jitter = 0.05
"#;

/// The largest distance between the reference integrator's robots and the pipeline's
/// (every robot in the engine) after every step of `scenario`, with the pipeline's summary.
fn largest_deviation(scenario: &Scenario) -> (f64, f64, swarmsim::record::RunSummary) {
    let mut sim =
        Simulation::new(scenario, &default_plugins(), SimulationOptions::default()).unwrap();
    sim.keep_every_robot_in_engine();
    let mut reference = ReferenceIntegrator::new(scenario);
    let mut worst = (0.0f64, 0.0f64);
    for _ in 0..sim.steps() {
        sim.step().unwrap();
        reference.step();
        for (id, (q, v)) in common::final_states(&mut sim).iter().enumerate() {
            worst.0 = worst.0.max((*q - reference.positions()[id]).length());
            worst.1 = worst.1.max((*v - reference.velocities()[id]).length());
        }
    }
    (worst.0, worst.1, sim.summary())
}

#[test]
fn without_contacts_the_reference_follows_the_engine_to_rounding() {
    for mass in ["1.0", "1.7"] {
        let scenario = common::parse(&SENSING_ONLY.replace("MASS", mass));
        let (position, velocity, summary) = largest_deviation(&scenario);
        assert_eq!(
            summary.collisions.robot_obstacle + summary.collisions.robot_robot,
            0,
            "a contact acted"
        );
        assert!(
            summary.min_gap.is_some_and(|g| g < 0.3),
            "obstacles must be sensed: {:?}",
            summary.min_gap
        );
        assert!(
            summary.min_robot_gap.is_some_and(|g| g < 0.5),
            "robots must be sensed"
        );
        // Semi-implicit Euler in both; only the rounding of F/m may differ (by 3e-17 m after
        // 1500 steps when this test was written, exactly 0 for a mass of 1 kg).
        assert!(
            position <= 1e-12,
            "mass {mass}: positions differ by up to {position} m"
        );
        assert!(
            velocity <= 1e-12,
            "mass {mass}: velocities differ by up to {velocity} m/s"
        );
    }
}
