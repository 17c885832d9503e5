//! The goals table: one row per robot with a task, handed to the recording stage when
//! the run finishes (it writes `goals.csv` or `goals.parquet`, in the run's record
//! format).

use bevy_ecs::prelude::Resource;
use serde::{Deserialize, Serialize};

use super::navigation_metrics::RobotOutcome;

/// One robot's row; an empty cell is a value that does not exist (no arrival, a start on
/// the goal).
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct GoalResultRow {
    /// Robot id.
    pub robot: u32,
    /// Start x (m).
    pub start_x: f64,
    /// Start y (m).
    pub start_y: f64,
    /// Last goal x (m).
    pub goal_x: f64,
    /// Last goal y (m).
    pub goal_y: f64,
    /// `1` for a patrol (it never arrives).
    pub looping: u8,
    /// Shortest free-space path through its points (m).
    pub straight_m: f64,
    /// Distance travelled until arrival or the end (m).
    pub path_length_m: f64,
    /// `path_length_m / straight_m`.
    pub path_ratio: Option<f64>,
    /// `1` if it reached its last goal.
    pub arrived: u8,
    /// Arrival time (s).
    pub time_to_goal_s: Option<f64>,
    /// Arrival time minus `straight_m / v0` (s).
    pub extra_time_s: Option<f64>,
    /// Arrival position x (m).
    pub arrival_x: Option<f64>,
    /// Arrival position y (m).
    pub arrival_y: Option<f64>,
    /// Final position x (m): for a removed robot, where it arrived.
    pub final_x: f64,
    /// Final position y (m).
    pub final_y: f64,
    /// `1` if it is reported stuck.
    pub stuck: u8,
}

impl GoalResultRow {
    /// The row of `o`, robots seeking at `v0`.
    pub fn of(o: &RobotOutcome, v0: f64, stuck: bool) -> Self {
        Self {
            robot: o.robot,
            start_x: o.start.x,
            start_y: o.start.y,
            goal_x: o.goal.x,
            goal_y: o.goal.y,
            looping: o.looping as u8,
            straight_m: o.straight,
            path_length_m: o.path_length,
            path_ratio: (o.straight > 0.0).then(|| o.path_length / o.straight),
            arrived: o.arrived_at.is_some() as u8,
            time_to_goal_s: o.arrived_at,
            extra_time_s: o.arrived_at.map(|t| t - o.straight / v0),
            arrival_x: o.arrival_point.map(|p| p.x),
            arrival_y: o.arrival_point.map(|p| p.y),
            final_x: o.final_position.x,
            final_y: o.final_position.y,
            stuck: stuck as u8,
        }
    }
}

/// The goals table of a finished run, by robot id, for the recording stage to write;
/// inserted only when the run has goals and an output directory.
#[derive(Resource, Clone, Debug, Default, PartialEq)]
pub struct GoalResults(pub Vec<GoalResultRow>);
