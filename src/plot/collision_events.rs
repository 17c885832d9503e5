//! The event record read back: when and where collisions started.

use serde::Deserialize;
use serde::de::value::StrDeserializer;

use crate::record::{EventRow, RecordReadError, RecordReader};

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

/// One row of the event record.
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

/// Reads every event of `rows`, in file (time) order.
pub fn read_collision_events(
    rows: RecordReader<EventRow>,
) -> Result<Vec<CollisionEvent>, PlotError> {
    let path = rows.path().to_path_buf();
    rows.map(|row| {
        let (location, row) = row?;
        let kind = CollisionEventKind::deserialize(
            StrDeserializer::<serde::de::value::Error>::new(&row.kind),
        )
        .map_err(|e| RecordReadError::new(&path, Some(location), e))?;
        Ok(CollisionEvent {
            t: row.t,
            kind,
            robot: row.robot,
            other: row.other,
            x: row.x,
            y: row.y,
            depth: row.depth,
        })
    })
    .collect()
}
