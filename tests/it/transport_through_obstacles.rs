//! Collective transport through obstacles: the core's collision counts and the plugin's
//! agree, and the payload crosses the field and settles. The counts and clearances
//! themselves are pinned in the scenario's `[expect]` table (`expect_shipped_scenarios`).
//! A second test measures the sensing design: with each robot sensing only its own disk,
//! the payload's nose hits the first obstacle.

use crate::common;

use std::sync::OnceLock;

use serde_json::Value;
use swarmsim::default_plugins;
use swarmsim::record::RunSummary;
use swarmsim::sim::{Simulation, SimulationOptions};
use swarmsim_transport::{SensingCoverage, TransportControl};

const SCENARIO: &str = "transport/through_obstacles.toml";

/// Runs the shipped scenario with each robot's sensor covering `coverage`.
fn run_with(coverage: SensingCoverage) -> (Value, RunSummary) {
    let scenario = common::load(SCENARIO);
    let mut sim = Simulation::new(&scenario, &default_plugins(), SimulationOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    sim.world_mut().resource_mut::<TransportControl>().coverage = coverage;
    let summary = sim.run(|_| {}).unwrap_or_else(|e| panic!("{e}"));
    (summary.extras["transport"].clone(), summary)
}

/// The run with the shipped sensing ([`SensingCoverage::Assembly`]), made once per test
/// binary: both tests read it, and a second run would be byte for byte the same.
fn assembly_run() -> &'static (Value, RunSummary) {
    static RUN: OnceLock<(Value, RunSummary)> = OnceLock::new();
    RUN.get_or_init(|| run_with(SensingCoverage::Assembly))
}

#[test]
fn through_obstacles_counts_agree_and_the_payload_crosses_and_settles() {
    let (transport, summary) = assembly_run();
    // The core's counts and the plugin's must agree.
    assert_eq!(
        summary.collisions.payload_obstacle,
        transport["payload_collisions"].as_u64()
    );
    assert_eq!(
        summary.collisions.robot_payload,
        transport["robot_payload_collisions"].as_u64()
    );
    assert_eq!(
        Some(summary.collisions.robot_obstacle),
        transport["robot_obstacle_collisions"].as_u64()
    );
    // The payload did cross the field (the last obstacle ends before x = 14.2 m) and
    // settled on v_des after it.
    let x = transport["final_position"][0].as_f64().unwrap();
    assert!(x > 15.0, "payload stopped at x = {x}");
    assert!(
        transport["payload_velocity_error"].as_f64().unwrap() < 1e-3,
        "{transport}"
    );
    assert!(
        transport["payload_angular_speed"].as_f64().unwrap() < 1e-3,
        "{transport}"
    );
    // The clearance was measured, and the rim, not only the disks, drove the obstacle term.
    assert!(transport["min_clearance"].is_f64(), "{transport}");
    assert!(
        transport["rim_sensed_robot_steps"].as_u64().unwrap() > 0,
        "{transport}"
    );
}

#[test]
fn sensing_from_the_robot_disks_alone_lets_the_payload_hit() {
    let (assembly, _) = assembly_run();
    let (own_disk, summary) = run_with(SensingCoverage::OwnDisk);
    for (label, t) in [("assembly", assembly), ("own disk", &own_disk)] {
        eprintln!(
            "{label} sensing: payload-obstacle collisions {}, robot-obstacle collisions {}, min payload clearance {}, \
             min robot clearance {}",
            t["payload_collisions"],
            t["robot_obstacle_collisions"],
            t["min_payload_clearance"],
            t["min_robot_clearance"]
        );
    }
    assert_eq!(assembly["payload_collisions"], 0, "{assembly}");
    assert!(
        own_disk["payload_collisions"].as_u64().unwrap() > 0,
        "{own_disk}"
    );
    assert_eq!(
        summary.collisions.payload_obstacle,
        own_disk["payload_collisions"].as_u64()
    );
    assert_eq!(own_disk["rim_sensed_robot_steps"], 0, "{own_disk}");
}
