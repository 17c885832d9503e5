//! Collective transport through obstacles: the shipped scenario's collision counts
//! (payload and robots) and minimum clearances are pinned in
//! tests/golden/transport_through_obstacles.json. A change in the controller, the
//! sensing or the engine that changes them fails here; if the change is intended,
//! re-bless with `SWARMSIM_BLESS=1 cargo test --release --test it transport_through_obstacles`
//! and commit the file. A second test measures the sensing design: with each robot
//! sensing only its own disk, the payload's nose hits the first obstacle.

use crate::common;

use serde_json::{Value, json};
use swarmsim::default_plugins;
use swarmsim::sim::{Simulation, SimulationOptions};
use swarmsim_transport::{SensingCoverage, TransportControl};

const SCENARIO: &str = "transport/through_obstacles.toml";
const BLESS: &str = "SWARMSIM_BLESS=1 cargo test --release --test it transport_through_obstacles";

/// Runs the shipped scenario with each robot's sensor covering `coverage`.
fn run_with(coverage: SensingCoverage) -> (Value, swarmsim::record::RunSummary) {
    let scenario = common::load(SCENARIO);
    let mut sim = Simulation::new(&scenario, &default_plugins(), SimulationOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    sim.world_mut().resource_mut::<TransportControl>().coverage = coverage;
    let summary = sim.run(|_| {}).unwrap_or_else(|e| panic!("{e}"));
    (summary.extras["transport"].clone(), summary)
}

fn micrometres(value: &Value) -> Option<i64> {
    value.as_f64().map(|m| (m * 1e6).round() as i64)
}

#[test]
fn through_obstacles_counts_and_clearance_match_the_golden_file() {
    let (transport, summary) = run_with(SensingCoverage::Assembly);
    let actual = json!({
        "robots": summary.robots,
        "steps": summary.steps,
        "collisions": summary.collisions,
        "analytic_collisions": summary.analytic_collisions,
        "transport_collisions": {
            "payload_obstacle": transport["payload_collisions"],
            "robot_obstacle": transport["robot_obstacle_collisions"],
            "robot_robot": transport["robot_robot_collisions"],
            "robot_payload": transport["robot_payload_collisions"],
        },
        // Rounded to 1 um: the golden file pins behaviour, not the last bits.
        "min_clearance_um": micrometres(&transport["min_clearance"]),
        "min_payload_clearance_um": micrometres(&transport["min_payload_clearance"]),
        "min_robot_clearance_um": micrometres(&transport["min_robot_clearance"]),
        "trapped": summary.trapped.count,
    });
    // The core's counts and the plugin's must agree whatever the golden numbers are.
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
    let path = common::repo_root().join("tests/golden/transport_through_obstacles.json");
    if std::env::var_os("SWARMSIM_BLESS").is_some() {
        std::fs::write(&path, serde_json::to_string_pretty(&actual).unwrap() + "\n").unwrap();
        return;
    }
    let expected: Value = serde_json::from_str(
        &std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e}; create it with {BLESS}", path.display())),
    )
    .unwrap();
    assert_eq!(
        actual, expected,
        "transport counts or clearances changed; if intended, re-bless with {BLESS}"
    );
}

#[test]
fn sensing_from_the_robot_disks_alone_lets_the_payload_hit() {
    let (assembly, _) = run_with(SensingCoverage::Assembly);
    let (own_disk, summary) = run_with(SensingCoverage::OwnDisk);
    for (label, t) in [("assembly", &assembly), ("own disk", &own_disk)] {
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
