//! `events.csv` read back: when and where collisions started.

use std::path::Path;

use serde::Deserialize;

use super::plot_error::PlotError;

/// Which two bodies touched.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CollisionEventKind {
    /// A robot and an obstacle.
    RobotObstacle,
    /// Two robots.
    RobotRobot,
}

/// One row of `events.csv`.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
pub struct CollisionEvent {
    /// Time (s).
    pub t: f64,
    /// What collided.
    pub kind: CollisionEventKind,
    /// The robot.
    pub robot: u32,
    /// The obstacle index or the other robot's id.
    pub other: u32,
    /// Contact point x (m).
    pub x: f64,
    /// Contact point y (m).
    pub y: f64,
    /// Penetration depth (m).
    pub depth: f64,
}

/// Reads every event of `path`, in file (time) order.
///
/// A line that repeats the header is skipped: the simulator's event log has written
/// its header twice, and such files should still plot.
pub fn read_collision_events(path: &Path) -> Result<Vec<CollisionEvent>, PlotError> {
    let read_error = |e: csv::Error| PlotError::Read {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let mut reader = csv::Reader::from_path(path).map_err(read_error)?;
    let header = reader.headers().map_err(read_error)?.clone();
    let mut events = Vec::new();
    for (row, record) in reader.records().enumerate() {
        let record = record.map_err(read_error)?;
        if record == header {
            continue;
        }
        let event = record
            .deserialize(Some(&header))
            .map_err(|e| PlotError::Format {
                path: path.to_path_buf(),
                line: row as u64 + 2,
                message: e.to_string(),
            })?;
        events.push(event);
    }
    Ok(events)
}
