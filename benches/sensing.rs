//! Sensing alone: the neighbour-grid rebuild and every robot's exact contacts (obstacles
//! and other robots) for the 10k-robot `swarmsim bench` scenario, on one thread.

#![expect(
    missing_docs,
    reason = "criterion_group! generates an undocumented entry point"
)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use swarmsim::scenario::{BenchDensity, BenchScenarioParams};
use swarmsim::sensing::{ObstacleGrid, SensorParams, sense_contacts};
use swarmsim_api::{NeighborGrid, SensedContact};

fn sensing(c: &mut Criterion) {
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
    let reach = params.radius + params.sensing_range;
    let index = scenario.obstacles.clone();
    let obstacles = ObstacleGrid::new(index.clone(), reach);
    let states: Vec<_> = scenario
        .robots
        .iter()
        .map(|r| (r.position, r.velocity))
        .collect();
    let mut grid = NeighborGrid::default();
    let robot_reach = 2.0 * params.radius + params.sensing_range;
    grid.rebuild(robot_reach, states.iter().copied());

    let mut group = c.benchmark_group("sensing_10k");
    group.throughput(Throughput::Elements(states.len() as u64));
    group.bench_function("neighbor_grid_rebuild", |b| {
        let mut fresh = NeighborGrid::default();
        b.iter(|| fresh.rebuild(robot_reach, black_box(&states).iter().copied()))
    });
    let mut out: Vec<SensedContact> = Vec::new();
    group.bench_function("obstacles_and_robots", |b| {
        b.iter(|| {
            let mut contacts = 0;
            for (id, (q, _)) in states.iter().enumerate() {
                sense_contacts(id as u32, *q, params, &obstacles, Some(&grid), &mut out);
                contacts += out.len();
            }
            contacts
        })
    });
    group.bench_function("obstacles_only", |b| {
        b.iter(|| {
            let mut contacts = 0;
            for (id, (q, _)) in states.iter().enumerate() {
                sense_contacts(id as u32, *q, params, &obstacles, None, &mut out);
                contacts += out.len();
            }
            contacts
        })
    });
    group.bench_function("obstacle_candidates_bvh", |b| {
        b.iter(|| {
            let mut found = 0;
            for (q, _) in &states {
                index.for_each_near(*q, reach, |_, _| found += 1);
            }
            found
        })
    });
    group.bench_function("obstacle_candidates_grid", |b| {
        b.iter(|| {
            let mut found = 0;
            for (q, _) in &states {
                obstacles.for_each_near(*q, reach, |_, _| found += 1);
            }
            found
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    // Plots need fonts the bench machines may not have; the numbers are what matter.
    config = Criterion::default().without_plots();
    targets = sensing
}
criterion_main!(benches);
