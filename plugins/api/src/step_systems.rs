//! The stages of one simulation step, in the order they run.

use bevy_ecs::prelude::SystemSet;

/// The system sets of the step schedule, chained in the order listed.
///
/// Timing contract: `Sense` at step `n` reads the state after step `n - 1` (the state at
/// time `n dt`). Everything up to `Actuate` describes time `n dt`; `Physics` advances
/// to `(n + 1) dt`; `Writeback`, `Events` and `Record` see the new state.
#[derive(SystemSet, Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StepSystems {
    /// Read-only queries against the current state: fills every robot's `Percept`.
    Sense,
    /// Controller terms add forces to each robot's `ForceAccumulator`.
    Control,
    /// Saturation, then the accumulated force goes to the engine.
    Actuate,
    /// The physics engine steps.
    Physics,
    /// Engine state is copied back into `Kinematics`.
    Writeback,
    /// Engine contacts become `CollisionStarted` messages.
    Events,
    /// Output rows, metrics and stop conditions.
    Record,
}

impl StepSystems {
    /// Every stage, in run order.
    pub const IN_ORDER: [StepSystems; 7] = [
        StepSystems::Sense,
        StepSystems::Control,
        StepSystems::Actuate,
        StepSystems::Physics,
        StepSystems::Writeback,
        StepSystems::Events,
        StepSystems::Record,
    ];
}
