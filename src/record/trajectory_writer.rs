//! `trajectory.csv`: one row per robot every `record_every` steps.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use bevy_ecs::prelude::{Query, Res, ResMut, Resource};
use serde::Serialize;
use swarmsim_api::snapshot::{OutputPosition, csv_position, reopen_csv};
pub use swarmsim_api::step_time;
use swarmsim_api::{
    ContactSource, ForceAccumulator, Kinematics, Percept, Robot, RobotModel, SimClock,
};

use swarmsim_api::RunFailure;

/// One row: the state at `t`, the control applied over `[t, t + dt]`, and the closest
/// sensed obstacle at `t` (both empty when nothing is sensed).
#[derive(Serialize, Clone, Copy, Debug, PartialEq)]
pub struct TrajectoryRow {
    /// Time (s).
    pub t: f64,
    /// Robot id.
    pub robot: u32,
    /// Position x (m).
    pub x: f64,
    /// Position y (m).
    pub y: f64,
    /// Velocity x (m/s).
    pub vx: f64,
    /// Velocity y (m/s).
    pub vy: f64,
    /// Applied acceleration x, `F_x / m` (m/s^2).
    pub ux: f64,
    /// Applied acceleration y (m/s^2).
    pub uy: f64,
    /// Gap to the closest sensed obstacle (m).
    pub gap: Option<f64>,
    /// Index of that obstacle.
    pub obstacle: Option<u32>,
}

/// The open trajectory file, and a buffer that puts rows in robot-id order.
#[derive(Resource)]
pub struct TrajectoryWriter {
    writer: csv::Writer<BufWriter<File>>,
    rows: Vec<Option<TrajectoryRow>>,
    written: u64,
}

impl TrajectoryWriter {
    /// The file name inside the run directory.
    pub const FILE_NAME: &'static str = "trajectory.csv";
    /// Write buffer (bytes): rows of every robot go out in large writes.
    const BUFFER_BYTES: usize = 1 << 20;

    /// Creates `dir/trajectory.csv`.
    pub fn create(dir: &Path) -> std::io::Result<Self> {
        let file = File::create(dir.join(Self::FILE_NAME))?;
        Ok(Self {
            writer: csv::Writer::from_writer(BufWriter::with_capacity(Self::BUFFER_BYTES, file)),
            rows: Vec::new(),
            written: 0,
        })
    }

    /// Flushes buffered rows to disk.
    pub fn flush(&mut self) -> std::io::Result<()> {
        self.writer.flush()
    }

    /// Flushes, and returns how far the file has been written (for a checkpoint).
    pub fn position(&mut self) -> std::io::Result<OutputPosition> {
        csv_position(&mut self.writer, self.written)
    }

    /// Continues `dir/trajectory.csv` from a checkpoint's `position`.
    pub fn resume(&mut self, dir: &Path, position: &OutputPosition) -> Result<(), String> {
        self.writer = reopen_csv(&dir.join(Self::FILE_NAME), position, Self::BUFFER_BYTES)?;
        self.written = position.rows;
        Ok(())
    }
}

/// Writes the rows of a record step. Runs at the end of `Actuate`, when the state, the
/// percept and the saturated force all describe the same instant.
pub fn record_trajectory(
    clock: Res<SimClock>,
    writer: Option<ResMut<TrajectoryWriter>>,
    mut failure: ResMut<RunFailure>,
    model: Res<RobotModel>,
    robots: Query<(&Robot, &Kinematics, &Percept, &ForceAccumulator)>,
) {
    let Some(mut writer) = writer else { return };
    if !clock.is_record_step() {
        return;
    }
    let t = step_time(clock.step, clock.dt);
    let writer = &mut *writer;
    writer.rows.clear();
    writer.rows.resize(robots.iter().len(), None);
    for (robot, k, percept, force) in &robots {
        let closest = percept.closest_obstacle();
        let u = force.force / model.mass;
        writer.rows[robot.id as usize] = Some(TrajectoryRow {
            t,
            robot: robot.id,
            x: k.position.x,
            y: k.position.y,
            vx: k.velocity.x,
            vy: k.velocity.y,
            ux: u.x,
            uy: u.y,
            gap: closest.map(|c| c.gap),
            obstacle: closest.and_then(|c| match c.source {
                ContactSource::Obstacle(i) => Some(i),
                ContactSource::Robot(_) => None,
            }),
        });
    }
    for row in writer.rows.iter().flatten() {
        if let Err(e) = writer.writer.serialize(row) {
            failure.fail(format!("cannot write trajectory.csv: {e}"));
            return;
        }
        writer.written += 1;
    }
}
