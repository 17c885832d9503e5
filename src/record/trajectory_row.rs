//! One row of the trajectory record.

use serde::{Deserialize, Serialize};

/// One row: the state at `t`, the control applied over `[t, t + dt]`, the closest
/// sensed obstacle at `t` (both empty when nothing is sensed), and the heading of a
/// robot that has one.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct TrajectoryRow {
    /// Time (s).
    pub t: f64,
    /// Robot id.
    #[serde(deserialize_with = "id_from_text")]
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
    #[serde(deserialize_with = "optional_id_from_text")]
    pub obstacle: Option<u32>,
    /// Heading `theta` (rad, in `[-pi, pi)`) of a differential-drive robot. A run whose
    /// robots have none writes no `theta` column at all (the field is skipped, so the
    /// file keeps the ten columns it always had); reading such a file gives `None`. In a
    /// run where only some robots have one, the others' rows hold no value there (an
    /// empty CSV field, a Parquet null; never NaN), and read back as `None`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub theta: Option<f64>,
}

/// A robot id or obstacle index read from text: a whole number from 0, with a message
/// that says so (`-1`, `2.5`).
fn id_from_text<'de, D: serde::Deserializer<'de>>(deserializer: D) -> Result<u32, D::Error> {
    let text = std::borrow::Cow::<str>::deserialize(deserializer)?;
    parse_id(&text).map_err(serde::de::Error::custom)
}

fn optional_id_from_text<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> Result<Option<u32>, D::Error> {
    let text = std::borrow::Cow::<str>::deserialize(deserializer)?;
    let text = text.trim();
    if text.is_empty() {
        Ok(None)
    } else {
        parse_id(text).map(Some).map_err(serde::de::Error::custom)
    }
}

fn parse_id(text: &str) -> Result<u32, String> {
    text.trim()
        .parse()
        .map_err(|_| format!("`{text}`, not an id (a whole number from 0)"))
}

impl TrajectoryRow {
    /// The file stem: `trajectory.csv`, `trajectory.parquet`.
    pub const STEM: &'static str = "trajectory";
    /// Column names, in file order, of a run whose robots have no heading.
    pub const COLUMNS: [&'static str; 10] = [
        "t", "robot", "x", "y", "vx", "vy", "ux", "uy", "gap", "obstacle",
    ];
    /// The column written after [`COLUMNS`](Self::COLUMNS) when the robots have a
    /// heading.
    pub const THETA: &'static str = "theta";

    /// Each floating-point value by column name (an absent gap or heading as 0): the
    /// simulator writes only finite ones, so a reader refuses any other.
    pub fn named_floats(&self) -> [(&'static str, f64); 9] {
        [
            ("t", self.t),
            ("x", self.x),
            ("y", self.y),
            ("vx", self.vx),
            ("vy", self.vy),
            ("ux", self.ux),
            ("uy", self.uy),
            ("gap", self.gap.unwrap_or(0.0)),
            (Self::THETA, self.theta.unwrap_or(0.0)),
        ]
    }

    /// What in the row is not a finite number (`"state"`, `"force"`, `"gap"` or
    /// `"heading"`), if anything is.
    pub fn non_finite(&self) -> Option<&'static str> {
        let finite = |values: &[f64]| values.iter().all(|v| v.is_finite());
        if !finite(&[self.x, self.y, self.vx, self.vy]) {
            Some("state")
        } else if !finite(&[self.ux, self.uy]) {
            Some("force")
        } else if !self.gap.is_none_or(f64::is_finite) {
            Some("gap")
        } else if !self.theta.is_none_or(f64::is_finite) {
            Some("heading")
        } else {
            None
        }
    }
}
