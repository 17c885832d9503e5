//! One step of the full pipeline and of the reference integrator, at N = 1k, 10k and 100k
//! robots in the generated `swarmsim bench` scenario (sparse field, robots sensing and
//! colliding with each other); and one step of the crowd (every robot in contact reach)
//! through the full pipeline and through rapier alone, at the same sizes.

#![expect(
    missing_docs,
    reason = "criterion_group! generates an undocumented entry point"
)]

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use swarmsim::default_plugins;
use swarmsim::physics::EngineAlone;
use swarmsim::reference::ReferenceIntegrator;
use swarmsim::scenario::{BenchDensity, BenchScenarioParams, Scenario};
use swarmsim::sim::{Simulation, SimulationOptions, init_thread_pool};

/// The generated bench scenario of `robots` robots packed as `density`.
fn bench_scenario(robots: usize, density: BenchDensity) -> Scenario {
    BenchScenarioParams {
        robots,
        obstacles: None,
        density,
        steps: 1_000_000,
        arena: false,
        rays: None,
        noise: false,
    }
    .scenario()
    .expect("the bench scenario is valid")
}

fn step(c: &mut Criterion) {
    init_thread_pool(None);
    let mut group = c.benchmark_group("step");
    group.sample_size(10);
    for robots in [1_000, 10_000, 100_000] {
        let scenario = bench_scenario(robots, BenchDensity::Sparse);
        group.throughput(Throughput::Elements(robots as u64));
        let mut sim = Simulation::new(&scenario, &default_plugins(), SimulationOptions::default())
            .expect("the bench scenario builds");
        group.bench_function(BenchmarkId::new("full_pipeline", robots), |b| {
            b.iter(|| sim.step().expect("a bench step succeeds"))
        });
        drop(sim);
        let mut reference = ReferenceIntegrator::new(&scenario);
        group.bench_function(BenchmarkId::new("reference", robots), |b| {
            b.iter(|| reference.step())
        });
    }
    group.finish();
}

fn crowd(c: &mut Criterion) {
    init_thread_pool(None);
    let mut group = c.benchmark_group("crowd");
    group.sample_size(10);
    for robots in [1_000, 10_000, 100_000] {
        let scenario = bench_scenario(robots, BenchDensity::Crowd);
        group.throughput(Throughput::Elements(robots as u64));
        let mut sim = Simulation::new(&scenario, &default_plugins(), SimulationOptions::default())
            .expect("the crowd builds");
        group.bench_function(BenchmarkId::new("full_pipeline", robots), |b| {
            b.iter(|| sim.step().expect("a crowd step succeeds"))
        });
        drop(sim);
        let mut engine = EngineAlone::for_scenario(&scenario);
        group.bench_function(BenchmarkId::new("engine_alone", robots), |b| {
            b.iter(|| engine.step())
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    // Plots need fonts the bench machines may not have; the numbers are what matter.
    config = Criterion::default().without_plots();
    targets = step, crowd
}
criterion_main!(benches);
