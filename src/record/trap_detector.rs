//! Trapped robots: no net progress over the last `trap_time` seconds, and not converged.

use bevy_ecs::prelude::{Has, Query, Res, ResMut, Resource};
use glam::DVec2;
use swarmsim_api::{Kinematics, Removed, Robot, SimClock};

/// Positions snapshotted `trap_time` before the end of the run.
///
/// Displacement, not speed, decides: a robot chattering on a switching surface has speed
/// spikes while it goes nowhere. Because the run length is known in advance, one snapshot
/// at step `steps - trap_steps` is enough, whatever the number of robots.
#[derive(Resource, Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct TrapDetector {
    snapshot_step: u64,
    /// Length of the window actually used (s): `min(trap_time, duration)`.
    pub window: f64,
    /// Displacement threshold over the window (m): `trap_speed * window`.
    pub threshold: f64,
    snapshot: Vec<DVec2>,
}

impl TrapDetector {
    /// A detector for a run of `steps` steps of `dt`.
    pub fn new(steps: u64, dt: f64, trap_time: f64, trap_speed: f64) -> Self {
        let window_steps = ((trap_time / dt).round() as u64).min(steps);
        Self {
            snapshot_step: steps - window_steps,
            window: window_steps as f64 * dt,
            threshold: trap_speed * window_steps as f64 * dt,
            snapshot: Vec::new(),
        }
    }

    /// Net displacement of robot `id` over the window, given its final position.
    pub fn displacement(&self, id: u32, final_position: DVec2) -> Option<f64> {
        self.snapshot
            .get(id as usize)
            .map(|p| (final_position - *p).length())
    }
}

/// Takes the snapshot when the clock reaches the start of the window.
pub fn snapshot_for_traps(
    clock: Res<SimClock>,
    mut detector: ResMut<TrapDetector>,
    robots: Query<(&Robot, &Kinematics, Has<Removed>)>,
) {
    // Runs in `Sense`, so `clock.step` is the state at the start of this step. Removed
    // robots keep their slots (ids index the snapshot).
    if clock.step != detector.snapshot_step {
        return;
    }
    let n = robots.iter().len();
    detector.snapshot = vec![DVec2::ZERO; n];
    for (robot, k, _) in &robots {
        detector.snapshot[robot.id as usize] = k.position;
    }
}
