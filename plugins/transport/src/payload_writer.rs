//! `payload.csv`: the payload's pose and velocity, one row per recorded step.

use std::path::Path;

use bevy_ecs::prelude::Resource;
use serde::Serialize;
use swarmsim_api::{CsvOutput, PluginError, RunFailure};

/// One row of `payload.csv`.
#[derive(Serialize, Clone, Copy, Debug, PartialEq)]
pub struct PayloadRow {
    /// Time (s).
    pub t: f64,
    /// Centre x (m).
    pub x: f64,
    /// Centre y (m).
    pub y: f64,
    /// Rotation (rad), unwrapped.
    pub theta: f64,
    /// Velocity x (m/s).
    pub vx: f64,
    /// Velocity y (m/s).
    pub vy: f64,
    /// Angular velocity (rad/s).
    pub omega: f64,
    /// `||v - v_des||` (m/s).
    pub speed_error: f64,
}

/// The open `payload.csv`; a failed write stops the run.
#[derive(Resource)]
pub struct PayloadWriter(CsvOutput);

impl PayloadWriter {
    /// The file name inside the run directory.
    pub const FILE_NAME: &'static str = "payload.csv";

    /// Creates `dir/payload.csv`.
    pub fn create(dir: &Path) -> Result<Self, PluginError> {
        CsvOutput::create(dir, Self::FILE_NAME).map(Self)
    }

    /// Appends a row.
    pub fn write(&mut self, row: PayloadRow, failure: &mut RunFailure) {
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
