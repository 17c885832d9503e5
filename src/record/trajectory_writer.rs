//! The trajectory record: one row per robot every `record_every` steps, handed to the
//! sink of the run's [`RecordFormat`](super::RecordFormat).

use std::path::Path;

use bevy_ecs::prelude::{Query, Res, ResMut, Resource};
use swarmsim_api::snapshot::OutputPosition;
pub use swarmsim_api::step_time;
use swarmsim_api::{
    ContactSource, DriveState, ForceAccumulator, Kinematics, Percept, Robot, RobotDisk, RunFailure,
    SimClock,
};

use super::create_sink::create_sink_with_columns;
use super::record_sink::{RecordMetadata, RecordSink, RecordWriteError};
use super::trajectory_row::TrajectoryRow;
use crate::model::RecordFormat;

/// The open trajectory file, and the buffer a record step's rows are gathered in, in
/// robot-id order.
#[derive(Resource)]
pub struct TrajectoryWriter {
    sink: Box<dyn RecordSink<TrajectoryRow>>,
    rows: Vec<TrajectoryRow>,
    /// Whether the file has the `theta` column.
    headings: bool,
}

impl TrajectoryWriter {
    /// Creates `dir/trajectory.<format>`, with a `theta` column when some robot has a
    /// heading (`headings`); it is empty for the others.
    pub fn create(
        dir: &Path,
        format: RecordFormat,
        metadata: &RecordMetadata,
        headings: bool,
    ) -> Result<Self, RecordWriteError> {
        Ok(Self {
            sink: create_sink_with_columns(
                &format.path(dir, TrajectoryRow::STEM),
                format,
                metadata,
                headings,
            )?,
            rows: Vec::new(),
            headings,
        })
    }

    /// Writes buffered rows and closes the file.
    pub fn finish(&mut self) -> Result<(), RecordWriteError> {
        self.sink.finish()
    }

    /// Flushes, and returns how far the file has been written (for a checkpoint); `None`
    /// for a format that cannot be continued.
    pub fn position(&mut self) -> Result<Option<OutputPosition>, RecordWriteError> {
        self.sink.position()
    }

    /// Continues `dir`'s trajectory record, in `format`, from a checkpoint's `position`.
    pub fn resume(
        &mut self,
        dir: &Path,
        format: RecordFormat,
        position: &OutputPosition,
    ) -> Result<(), String> {
        self.sink
            .resume(&format.path(dir, TrajectoryRow::STEM), position)
    }
}

/// What a trajectory row is made of: the state, the percept, the force, the body, and the
/// heading of a robot that has one.
type RecordedRobot = (
    &'static Robot,
    &'static Kinematics,
    &'static Percept,
    &'static ForceAccumulator,
    &'static RobotDisk,
    Option<&'static DriveState>,
);

/// Writes the rows of a record step. Runs at the end of `Actuate`, when the state, the
/// percept and the saturated force all describe the same instant. A step with a
/// non-finite value is not written, so the record of a run that stops on it ends at the
/// last finite step; the run stops.
pub fn record_trajectory(
    clock: Res<SimClock>,
    writer: Option<ResMut<TrajectoryWriter>>,
    mut failure: ResMut<RunFailure>,
    robots: Query<RecordedRobot>,
) {
    let Some(mut writer) = writer else { return };
    if !clock.is_record_step() {
        return;
    }
    let t = step_time(clock.step, clock.dt);
    let writer = &mut *writer;
    let headings = writer.headings;
    writer.rows.clear();
    writer.rows.extend(
        robots
            .iter()
            .map(|(robot, k, percept, force, disk, drive)| {
                let closest = percept.closest_obstacle();
                let u = force.force / disk.mass;
                TrajectoryRow {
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
                    theta: drive.filter(|_| headings).map(|d| d.heading),
                }
            }),
    );
    // Robots are usually visited in id order; the record is always in it.
    if !writer.rows.is_sorted_by_key(|row| row.robot) {
        writer.rows.sort_unstable_by_key(|row| row.robot);
    }
    if let Some((row, what)) = writer
        .rows
        .iter()
        .find_map(|row| row.non_finite().map(|what| (row, what)))
    {
        failure.fail(format!(
            "robot {} has a non-finite {what} at t = {t} s; the run is stopped",
            row.robot
        ));
        return;
    }
    if let Err(e) = writer.sink.write_owned(&mut writer.rows) {
        failure.fail(e.to_string());
    }
}
