//! The reference integrator on robots of several groups and kinematics: each robot with
//! its own radius, mass, gains and drive, so that without contacts it follows the
//! pipeline to rounding, and its per-group gap figures are the pipeline's.

use crate::common;

use swarmsim::default_plugins;
use swarmsim::reference::ReferenceIntegrator;
use swarmsim::scenario::Scenario;
use swarmsim::sim::{Simulation, SimulationOptions};
use swarmsim_api::{DriveState, Robot};

/// Every robot's heading in the pipeline, by id (0 without one).
fn headings(sim: &mut Simulation) -> Vec<f64> {
    let world = sim.world_mut();
    let mut rows: Vec<(u32, f64)> = world
        .query::<(&Robot, Option<&DriveState>)>()
        .iter(world)
        .map(|(r, d)| (r.id, d.map_or(0.0, |d| d.heading)))
        .collect();
    rows.sort_by_key(|r| r.0);
    rows.into_iter().map(|(_, h)| h).collect()
}

/// The worst position, velocity and heading differences between `reference` and the
/// pipeline (every robot in the engine) over every step of `scenario`, with the
/// pipeline's summary as JSON.
fn deviation(
    scenario: &Scenario,
    reference: &mut ReferenceIntegrator,
) -> ([f64; 3], serde_json::Value) {
    let mut sim =
        Simulation::new(scenario, &default_plugins(), SimulationOptions::default()).unwrap();
    sim.keep_every_robot_in_engine();
    let mut worst = [0.0f64; 3];
    for _ in 0..sim.steps() {
        sim.step().unwrap();
        reference.step();
        for (id, (q, v)) in common::final_states(&mut sim).iter().enumerate() {
            worst[0] = worst[0].max((*q - reference.positions()[id]).length());
            worst[1] = worst[1].max((*v - reference.velocities()[id]).length());
        }
        if let Some(theirs) = reference.headings() {
            for (a, b) in headings(&mut sim).iter().zip(theirs) {
                worst[2] = worst[2].max((a - b).abs());
            }
        }
    }
    (worst, serde_json::to_value(sim.summary()).unwrap())
}

/// `relative`'s shipped scenario cut to 30 s, its robots closer, with `edit` applied to
/// its text: the robots reach the field's first obstacles and sense each other, and
/// nothing touches.
fn shipped(relative: &str, edit: impl Fn(String) -> String) -> Scenario {
    let text = std::fs::read_to_string(common::scenario_path(relative)).unwrap();
    // Closer than shipped, so that robots of both groups sense their neighbours.
    let text = text
        .replace("duration = 120.0", "duration = 30.0")
        .replace("max = [-2.0, 4.0]", "max = [-4.0, 2.4]")
        .replace("max = [-2.0, -0.5]", "max = [-2.0, -2.0]")
        .replace("min_spacing = 0.5", "min_spacing = 0.4")
        .replace("min_spacing = 0.9", "min_spacing = 0.7");
    // The [expect] table pins the full run; this one is shorter.
    let text = text.split("[expect]").next().unwrap().to_string();
    common::parse(&edit(text))
}

/// Checks that the reference follows the pipeline on `scenario` and that its per-group
/// figures are the summary's; returns the figures' (name, radius) pairs.
fn follows_the_pipeline(label: &str, scenario: &Scenario) -> Vec<(String, f64)> {
    let mut reference = ReferenceIntegrator::new(scenario);
    let (worst, summary) = deviation(scenario, &mut reference);
    let collisions = &summary["collisions"];
    assert_eq!(
        collisions["robot_obstacle"].as_u64().unwrap()
            + collisions["robot_robot"].as_u64().unwrap(),
        0,
        "{label}: a contact acted"
    );
    // Semi-implicit Euler in both; only the rounding of F/m may differ.
    assert!(
        worst[0] <= 1e-12,
        "{label}: positions differ by {}",
        worst[0]
    );
    assert!(
        worst[1] <= 1e-12,
        "{label}: velocities differ by {}",
        worst[1]
    );
    assert!(
        worst[2] <= 1e-12,
        "{label}: headings differ by {}",
        worst[2]
    );
    let figures = reference.group_figures().expect("the per-robot path");
    let groups = summary["groups"].as_array().expect("a groups section");
    assert_eq!(figures.len(), groups.len(), "{label}");
    for (mine, theirs) in figures.iter().zip(groups) {
        assert_eq!(mine.name, theirs["name"].as_str().unwrap(), "{label}");
        assert_eq!(mine.robots as u64, theirs["robots"].as_u64().unwrap());
        assert_eq!(mine.kinematics, theirs["kinematics"].as_str().unwrap());
        for (key, value) in [
            ("min_gap", mine.min_gap),
            ("min_robot_gap", mine.min_robot_gap),
        ] {
            let expected = theirs[key]
                .as_f64()
                .unwrap_or_else(|| panic!("{label}: no {key} measured in {theirs}"));
            let got = value.unwrap_or_else(|| panic!("{label}: {} has no {key}", mine.name));
            assert!(
                (got - expected).abs() <= 1e-12,
                "{label}: {} {key} {got} against the pipeline's {expected}",
                mine.name
            );
            // Sensed: the repulsion of this group's law acted.
            let range = theirs["sensing_range"].as_f64().unwrap();
            assert!(got < range, "{label}: {} {key} {got}", mine.name);
        }
    }
    figures.into_iter().map(|f| (f.name, f.radius)).collect()
}

#[test]
fn the_reference_runs_each_group_with_its_own_radius_and_gains() {
    let two_sizes = shipped("swarm/mixed_sizes.toml", |t| t);
    let groups = follows_the_pipeline("two sizes", &two_sizes);
    assert_eq!(
        groups,
        [("small".to_string(), 0.05), ("large".to_string(), 0.15)]
    );
    // The check can fail: with `[robot]`'s body and gains for every robot (the large
    // group's keys dropped) the reference leaves the pipeline's trajectories.
    let one_size = shipped("swarm/mixed_sizes.toml", |t| {
        let large = t.find("group = \"large\"").unwrap();
        let field = t.find("[[obstacle_field]]").unwrap();
        let kept: String = t[large..field]
            .lines()
            .filter(|l| {
                !["robot_radius", "mass", "sensing_range", "k_r"]
                    .iter()
                    .any(|k| l.starts_with(k))
            })
            .map(|l| format!("{l}\n"))
            .collect();
        format!("{}{kept}{}", &t[..large], &t[field..])
    });
    assert_eq!(one_size.group_of(24).body.radius, 0.05);
    let mut shared = ReferenceIntegrator::new(&one_size);
    let mut sim =
        Simulation::new(&two_sizes, &default_plugins(), SimulationOptions::default()).unwrap();
    let mut apart = 0.0f64;
    for _ in 0..sim.steps() {
        sim.step().unwrap();
        shared.step();
    }
    for (id, (q, _)) in common::final_states(&mut sim).iter().enumerate() {
        apart = apart.max((*q - shared.positions()[id]).length());
    }
    assert!(apart > 1e-3, "one body for all robots moved them the same");
}

#[test]
fn the_reference_drives_single_integrators_and_differential_drives_as_the_pipeline() {
    let velocity_input = shipped("swarm/mixed_sizes.toml", |t| {
        t.replace(
            "group = \"large\"",
            "group = \"large\"\nkinematics = \"single-integrator\"\nmax_speed = 0.25",
        )
    });
    let groups = follows_the_pipeline("single integrators", &velocity_input);
    assert_eq!(groups.len(), 2);
    let drives = shipped("robots/mixed_drives.toml", |t| t);
    let groups = follows_the_pipeline("differential drives", &drives);
    assert_eq!(groups[1].0, "foot-bots");
}

#[test]
fn one_group_on_the_per_robot_path_gives_the_shared_loops_bits() {
    // Speed-limited, so that the limits' arithmetic is compared too.
    let text = crate::reference_integrator::SENSING_ONLY
        .replace("MASS", "1.7")
        .replace(
            "avoid_robots = true",
            "avoid_robots = true\nmax_speed = 0.12",
        );
    let scenario = common::parse(&text);
    let mut shared = ReferenceIntegrator::new(&scenario);
    assert!(
        shared.group_figures().is_none(),
        "one group keeps the shared loop"
    );
    let mut per_robot = ReferenceIntegrator::recording_gaps(&scenario);
    for _ in 0..scenario.steps {
        shared.step();
        per_robot.step();
    }
    assert_eq!(shared.positions(), per_robot.positions());
    assert_eq!(shared.velocities(), per_robot.velocities());
    let figures = per_robot.group_figures().unwrap();
    assert_eq!(figures.len(), 1);
    assert_eq!(
        (figures[0].name.as_str(), figures[0].robots),
        ("default", 500)
    );
    let gap = figures[0].min_gap.expect("obstacles are sensed");
    assert!(gap > 0.0 && gap < 0.3, "{gap}");
    let moved: f64 = shared
        .positions()
        .iter()
        .zip(&scenario.robots)
        .map(|(q, r)| (*q - r.position).length())
        .fold(0.0, f64::max);
    assert!(moved > 0.3 && moved < 0.12 * 15.0 + 1e-9, "{moved}");
}
