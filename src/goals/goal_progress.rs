//! Each goal-seeking robot's progress: the point it heads for, its path, its arrival.

use bevy_ecs::prelude::Component;
use glam::DVec2;

/// Progress of a robot with a task, updated in `Record` from the state after each step.
#[derive(Component, Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GoalProgress {
    /// Index of the point it heads for in its task's list.
    pub next: usize,
    /// Where it started (m).
    pub start: DVec2,
    /// Its position at the last update (m).
    pub last: DVec2,
    /// Distance travelled until it arrived, or until now (m).
    pub path_length: f64,
    /// When it reached its last goal (s); `None` before (and always for a patrol).
    pub arrived_at: Option<f64>,
    /// Where it was when it arrived (m).
    pub arrival_point: Option<DVec2>,
}

impl GoalProgress {
    /// A robot at `start` heading for the first point of its task.
    pub fn new(start: DVec2) -> Self {
        Self {
            next: 0,
            start,
            last: start,
            path_length: 0.0,
            arrived_at: None,
            arrival_point: None,
        }
    }
}
