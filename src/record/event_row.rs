//! One row of the event record: a collision that started.

use serde::{Deserialize, Serialize};

/// A collision start: when, what kind, which bodies, where, and how deep.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct EventRow {
    /// Time (s).
    pub t: f64,
    /// `robot_obstacle`, `robot_robot`, `payload_obstacle` or `robot_payload`.
    pub kind: String,
    /// The robot's id (the lower id for `robot_robot`).
    pub robot: u32,
    /// Obstacle index or second robot id, depending on `kind`.
    pub other: u32,
    /// Contact point x (m).
    pub x: f64,
    /// Contact point y (m).
    pub y: f64,
    /// Penetration depth (m).
    pub depth: f64,
}

impl EventRow {
    /// The file stem: `events.csv`, `events.parquet`.
    pub const STEM: &'static str = "events";
    /// Column names, in file order.
    pub const COLUMNS: [&'static str; 7] = ["t", "kind", "robot", "other", "x", "y", "depth"];

    /// Each floating-point value by column name: the simulator writes only finite ones,
    /// so a reader refuses any other.
    pub fn named_floats(&self) -> [(&'static str, f64); 4] {
        [
            ("t", self.t),
            ("x", self.x),
            ("y", self.y),
            ("depth", self.depth),
        ]
    }
}
