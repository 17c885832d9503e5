//! Stuck robots: not arrived, and moved less than `stuck_distance` over the last
//! `stuck_window` seconds.

use bevy_ecs::prelude::Resource;
use glam::DVec2;

/// Positions snapshotted `stuck_window` before the end of the run, as the trap detector
/// does; the run length is known in advance, so one snapshot is enough.
#[derive(Resource, Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StuckDetector {
    /// The step whose end state is snapshotted (0: the initial state).
    pub snapshot_step: u64,
    /// Window actually used (s): `min(stuck_window, duration)`.
    pub window: f64,
    /// Net displacement below which a robot that has not arrived is stuck (m).
    pub threshold: f64,
    /// Each robot's position at the snapshot, by id; empty before it is taken.
    pub snapshot: Vec<DVec2>,
}

impl StuckDetector {
    /// A detector for a run of `steps` steps of `dt`.
    pub fn new(steps: u64, dt: f64, window: f64, threshold: f64) -> Self {
        let window_steps = ((window / dt).round() as u64).min(steps);
        Self {
            snapshot_step: steps - window_steps,
            window: window_steps as f64 * dt,
            threshold,
            snapshot: Vec::new(),
        }
    }

    /// Takes the snapshot: every robot's position, by id.
    pub fn take_snapshot(&mut self, robots: impl ExactSizeIterator<Item = (u32, DVec2)>) {
        let mut snapshot = vec![DVec2::ZERO; robots.len()];
        for (id, position) in robots {
            snapshot[id as usize] = position;
        }
        self.snapshot = snapshot;
    }

    /// Net displacement of robot `id` over the window, given its final position; `None`
    /// when the run ended before the window began.
    pub fn displacement(&self, id: u32, final_position: DVec2) -> Option<f64> {
        self.snapshot
            .get(id as usize)
            .map(|p| (final_position - *p).length())
    }
}
