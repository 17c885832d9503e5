//! An early end of a run that a stop condition asked for, checked by the run loop after
//! each step.

use bevy_ecs::prelude::Resource;

/// Why the run should end before its duration, if a stop condition was met. Any system
/// may set it (normally in [`StepSystems::Record`](crate::StepSystems::Record)); the run
/// loop ends after the step that set it, observes the final state and finishes output as
/// for a run that reached its duration. The first reason recorded is kept.
#[derive(Resource, Debug, Default, Clone, PartialEq)]
pub struct RunStop(pub Option<String>);

impl RunStop {
    /// Asks for the run to end after this step, for `reason` (a short snake_case word
    /// that the summary reports), unless an earlier reason is recorded.
    pub fn request(&mut self, reason: impl Into<String>) {
        if self.0.is_none() {
            self.0 = Some(reason.into());
        }
    }

    /// Whether an early end was asked for.
    pub fn requested(&self) -> bool {
        self.0.is_some()
    }
}
