//! The record sinks alone: one second (100 steps, 1.01 M rows) of the 10k-robot
//! `swarmsim bench` swarm's trajectory, recorded once by a real run and read back into
//! memory, written frame by frame to a CSV and to a Parquet file. What a recorded run pays
//! on top of an unrecorded one, without the simulation's noise around it.

#![expect(
    missing_docs,
    reason = "criterion_group! generates an undocumented entry point"
)]

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use swarmsim::default_plugins;
use swarmsim::record::{RecordFormat, RecordMetadata, RecordReader, TrajectoryRow, create_sink};
use swarmsim::scenario::{BenchDensity, BenchScenarioParams};
use swarmsim::sim::{Simulation, SimulationOptions, init_thread_pool};

const ROBOTS: usize = 10_000;

/// The trajectory of 100 recorded steps of the bench swarm, in file order.
fn recorded_rows() -> Vec<TrajectoryRow> {
    let mut scenario = BenchScenarioParams {
        robots: ROBOTS,
        obstacles: None,
        density: BenchDensity::Sparse,
        steps: 100,
        arena: false,
        rays: None,
        noise: false,
    }
    .scenario()
    .expect("the bench scenario is valid");
    scenario.simulation.record_every = 1;
    scenario.write_trajectory = true;
    scenario.record_format = RecordFormat::Csv;
    let dir = tempfile::tempdir().expect("a temporary directory");
    let options = SimulationOptions {
        output_dir: Some(dir.path().to_path_buf()),
        checkpoints: None,
    };
    let mut sim =
        Simulation::new(&scenario, &default_plugins(), options).expect("the bench scenario builds");
    sim.run(|_| {}).expect("the bench run succeeds");
    sim.finish_records().expect("the records close");
    RecordReader::<TrajectoryRow>::find(dir.path())
        .expect("the trajectory opens")
        .expect("the run wrote a trajectory")
        .map(|row| row.expect("the trajectory reads back").1)
        .collect()
}

fn record(c: &mut Criterion) {
    init_thread_pool(None);
    let rows = recorded_rows();
    let metadata = RecordMetadata {
        scenario: "bench".to_string(),
        seed: 1,
        swarmsim_version: env!("CARGO_PKG_VERSION").to_string(),
    };
    let mut group = c.benchmark_group("record");
    group.sample_size(10);
    group.throughput(Throughput::Elements(rows.len() as u64));
    let formats = [
        RecordFormat::Csv,
        #[cfg(feature = "parquet")]
        RecordFormat::Parquet,
    ];
    for format in formats {
        group.bench_function(BenchmarkId::new("trajectory", format), |b| {
            b.iter(|| {
                let dir = tempfile::tempdir().expect("a temporary directory");
                let mut sink =
                    create_sink::<TrajectoryRow>(&dir.path().join("trajectory"), format, &metadata)
                        .expect("the sink opens");
                for frame in rows.chunks(ROBOTS) {
                    sink.write(frame).expect("the rows are written");
                }
                sink.finish().expect("the file closes");
            })
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = record
}
criterion_main!(benches);
