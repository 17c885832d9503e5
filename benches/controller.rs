//! The controller alone: the paper's law and the actuator limits on 10k percepts sensed in
//! the `swarmsim bench` scenario, on one thread.

#![expect(
    missing_docs,
    reason = "criterion_group! generates an undocumented entry point"
)]

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::DVec2;
use swarmsim::control::{ActuatorLimits, PaperController};
use swarmsim::scenario::{BenchDensity, BenchScenarioParams};
use swarmsim::sensing::{ObstacleGrid, SensorParams, sense_contacts};
use swarmsim_api::{NeighborGrid, Percept};

fn controller(c: &mut Criterion) {
    let scenario = BenchScenarioParams {
        robots: 10_000,
        obstacles: None,
        density: BenchDensity::Sparse,
        steps: 1,
        arena: false,
    }
    .scenario()
    .expect("the bench scenario is valid");
    let params = SensorParams {
        radius: scenario.robot_radius,
        sensing_range: scenario.sensing_range,
    };
    let obstacles = ObstacleGrid::new(
        scenario.obstacles.clone(),
        params.radius + params.sensing_range,
    );
    let mut grid = NeighborGrid::default();
    grid.rebuild(
        2.0 * params.radius + params.sensing_range,
        scenario.robots.iter().map(|r| (r.position, r.velocity)),
    );
    let percepts: Vec<Percept> = scenario
        .robots
        .iter()
        .enumerate()
        .map(|(id, r)| {
            let mut percept = Percept {
                // Moving, so regulation and the speed limit both act.
                velocity: DVec2::new(0.05, 0.01),
                contacts: Vec::new(),
            };
            sense_contacts(
                id as u32,
                r.position,
                params,
                &obstacles,
                Some(&grid),
                &mut percept.contacts,
            );
            percept
        })
        .collect();
    let c_params = scenario.controller;
    let controller = PaperController {
        k: c_params.k,
        k_r: c_params.k_r,
        field: scenario.potential_field(),
    };
    let limits = ActuatorLimits {
        max_force: Some(0.5),
        max_speed: Some(0.3),
    };
    let (mass, dt) = (scenario.robot_mass, scenario.dt);

    let mut group = c.benchmark_group("controller_10k");
    group.throughput(Throughput::Elements(percepts.len() as u64));
    group.bench_function("paper_law", |b| {
        b.iter(|| {
            percepts
                .iter()
                .map(|p| controller.acceleration(p, c_params.v_des))
                .fold(DVec2::ZERO, |a, u| a + u)
        })
    });
    group.bench_function("paper_law_and_limits", |b| {
        b.iter(|| {
            percepts
                .iter()
                .map(|p| {
                    limits.apply(
                        mass * controller.acceleration(p, c_params.v_des),
                        p.velocity,
                        mass,
                        dt,
                    )
                })
                .fold(DVec2::ZERO, |a, f| a + f)
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    // Plots need fonts the bench machines may not have; the numbers are what matter.
    config = Criterion::default().without_plots();
    targets = controller
}
criterion_main!(benches);
