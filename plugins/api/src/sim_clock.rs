//! The simulation clock.

use bevy_ecs::prelude::Resource;

/// Step counter and time step. `step` counts completed steps.
#[derive(Resource, Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SimClock {
    /// Completed steps.
    pub step: u64,
    /// Time step (s).
    pub dt: f64,
    /// Steps between recorded trajectory rows.
    pub record_every: u64,
    /// `true` during the last pass, which only observes the final state: sensing,
    /// control and recording run, the engine does not step.
    pub final_observation: bool,
}

impl SimClock {
    /// Time of the state the current step starts from (s).
    pub fn time(&self) -> f64 {
        self.step as f64 * self.dt
    }

    /// [`SimClock::time`] rounded for output (see [`step_time`]).
    pub fn output_time(&self) -> f64 {
        step_time(self.step, self.dt)
    }

    /// `true` when the state at the start of this step is a recorded one; the final state
    /// is always recorded.
    pub fn is_record_step(&self) -> bool {
        self.final_observation
            || (self.record_every > 0 && self.step.is_multiple_of(self.record_every))
    }
}

/// The time of step `step`, rounded to 1 ns so that output reads `0.3`, not
/// `0.30000000000000004`.
pub fn step_time(step: u64, dt: f64) -> f64 {
    (step as f64 * dt * 1e9).round() / 1e9
}

/// Run condition: `true` except on the final observation pass, so a system (or set)
/// that advances the state is skipped there.
pub fn not_final_observation(clock: bevy_ecs::prelude::Res<SimClock>) -> bool {
    !clock.final_observation
}
