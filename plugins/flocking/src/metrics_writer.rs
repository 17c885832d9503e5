//! `metrics.csv`: the flock metrics, one row per recorded step.

use std::path::Path;

use bevy_ecs::prelude::Resource;
use serde::Serialize;
use swarmsim_api::{CsvOutput, PluginError, RunFailure};

use crate::metrics::FlockMetrics;

/// One row of `metrics.csv`: the state at `t`, with the columns of [`FlockMetrics`].
#[derive(Serialize)]
struct MetricsRow {
    t: f64,
    order: f64,
    components: usize,
    connectivity: f64,
    cohesion_radius: f64,
    min_inter_robot_gap: Option<f64>,
    mean_neighbor_distance: Option<f64>,
    deviation_energy: f64,
    velocity_mismatch: f64,
}

/// The open `metrics.csv`; a failed write stops the run.
#[derive(Resource)]
pub struct MetricsWriter(CsvOutput);

impl MetricsWriter {
    /// The file name inside the run directory.
    pub const FILE_NAME: &'static str = "metrics.csv";

    /// Creates `dir/metrics.csv`.
    pub fn create(dir: &Path) -> Result<Self, PluginError> {
        CsvOutput::create(dir, Self::FILE_NAME).map(Self)
    }

    /// Appends the row of time `t`.
    pub fn write(&mut self, t: f64, m: &FlockMetrics, failure: &mut RunFailure) {
        let row = MetricsRow {
            t,
            order: m.order,
            components: m.components,
            connectivity: m.connectivity,
            cohesion_radius: m.cohesion_radius,
            min_inter_robot_gap: m.min_inter_robot_gap,
            mean_neighbor_distance: m.mean_neighbor_distance,
            deviation_energy: m.deviation_energy,
            velocity_mismatch: m.velocity_mismatch,
        };
        self.0.write(row, failure);
    }

    /// The open file, for checkpoints.
    pub fn output(&mut self) -> &mut CsvOutput {
        &mut self.0
    }

    /// Flushes to disk.
    pub fn flush(&mut self, failure: &mut RunFailure) {
        self.0.flush(failure);
    }
}
