//! `metrics.csv`: the flock metrics, one row per recorded step.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use bevy_ecs::prelude::Resource;
use serde::Serialize;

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

/// The open `metrics.csv`. A failed write stops further writes and is kept for the
/// summary, since a plugin system cannot stop the run.
#[derive(Resource)]
pub struct MetricsWriter {
    writer: csv::Writer<BufWriter<File>>,
    error: Option<String>,
}

impl MetricsWriter {
    /// The file name inside the run directory.
    pub const FILE_NAME: &'static str = "metrics.csv";

    /// Creates `dir/metrics.csv`.
    pub fn create(dir: &Path) -> std::io::Result<Self> {
        let file = File::create(dir.join(Self::FILE_NAME))?;
        Ok(Self {
            writer: csv::Writer::from_writer(BufWriter::new(file)),
            error: None,
        })
    }

    /// Appends the row of time `t` (skipped after a failed write).
    pub fn write(&mut self, t: f64, m: &FlockMetrics) {
        if self.error.is_some() {
            return;
        }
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
        if let Err(e) = self.writer.serialize(row) {
            self.error = Some(format!("cannot write {}: {e}", Self::FILE_NAME));
        }
    }

    /// Flushes to disk; returns the first failure of the run, if any.
    pub fn finish(&mut self) -> Result<(), String> {
        if self.error.is_none()
            && let Err(e) = self.writer.flush()
        {
            self.error = Some(format!("cannot write {}: {e}", Self::FILE_NAME));
        }
        self.error.clone().map_or(Ok(()), Err)
    }
}
