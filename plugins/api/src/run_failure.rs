//! A run-stopping failure raised inside a system, checked by the run loop after each step.

use bevy_ecs::prelude::Resource;

/// The first failure of the run, if any. Any system (core or plugin) may record one; the
/// run loop stops after the step that recorded it and reports the message, and the run
/// directory is not committed.
#[derive(Resource, Debug, Default, Clone, PartialEq)]
pub struct RunFailure(pub Option<String>);

impl RunFailure {
    /// Records `message` unless an earlier failure is already recorded.
    pub fn fail(&mut self, message: impl Into<String>) {
        if self.0.is_none() {
            self.0 = Some(message.into());
        }
    }

    /// Whether a failure is recorded.
    pub fn failed(&self) -> bool {
        self.0.is_some()
    }
}
