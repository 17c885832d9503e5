//! `payload.csv`: the payload's pose and velocity, one row per recorded step.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use bevy_ecs::prelude::Resource;
use serde::Serialize;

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

/// The open `payload.csv`. A failed write stops further writes and is kept for the
/// summary, since a plugin system cannot stop the run.
#[derive(Resource)]
pub struct PayloadWriter {
    writer: csv::Writer<BufWriter<File>>,
    error: Option<String>,
}

impl PayloadWriter {
    /// The file name inside the run directory.
    pub const FILE_NAME: &'static str = "payload.csv";

    /// Creates `dir/payload.csv`.
    pub fn create(dir: &Path) -> std::io::Result<Self> {
        let file = File::create(dir.join(Self::FILE_NAME))?;
        Ok(Self {
            writer: csv::Writer::from_writer(BufWriter::new(file)),
            error: None,
        })
    }

    /// Appends a row (skipped after a failed write).
    pub fn write(&mut self, row: PayloadRow) {
        if self.error.is_some() {
            return;
        }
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
