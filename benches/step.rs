//! One step of the full pipeline and of the reference integrator, at N = 1k, 10k and 100k
//! robots in the generated `swarmsim bench` scenario (sparse field, robots sensing and
//! colliding with each other).

#![expect(
    missing_docs,
    reason = "criterion_group! generates an undocumented entry point"
)]

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use swarmsim::default_plugins;
use swarmsim::reference::ReferenceIntegrator;
use swarmsim::scenario::{BenchDensity, BenchScenarioParams};
use swarmsim::sim::{Simulation, SimulationOptions, init_thread_pool};

fn step(c: &mut Criterion) {
    init_thread_pool(None);
    let mut group = c.benchmark_group("step");
    group.sample_size(10);
    for robots in [1_000, 10_000, 100_000] {
        let scenario = BenchScenarioParams {
            robots,
            obstacles: None,
            density: BenchDensity::Sparse,
            steps: 1_000_000,
            arena: false,
        }
        .scenario()
        .expect("the bench scenario is valid");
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

criterion_group! {
    name = benches;
    // Plots need fonts the bench machines may not have; the numbers are what matter.
    config = Criterion::default().without_plots();
    targets = step
}
criterion_main!(benches);
