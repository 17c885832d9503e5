//! The stages of one simulation step, in the order they run, and their public sub-stages.

use bevy_ecs::prelude::SystemSet;

/// The system sets of the step schedule, chained in the order listed.
///
/// Timing contract: `Sense` at step `n` reads the state after step `n - 1` (the state at
/// time `n dt`). Everything up to `Actuate` (`Plan` included) describes time `n dt`; `Physics` advances
/// to `(n + 1) dt`; `Writeback`, `Events` and `Record` see the new state.
#[derive(SystemSet, Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StepSystems {
    /// Read-only queries against the current state: fills every robot's `Percept`. Runs
    /// [`SenseSystems::Index`], then [`SenseSystems::Measure`].
    Sense,
    /// Planners write each robot's `DesiredVelocity` from the state just sensed: the
    /// built-in goal seeking (`[goals]`) runs here, and so does a plugin's own planner (a
    /// roadmap, a task allocator). Everything in `Control` reads the velocity written
    /// here; a planner that needs another's output orders itself after that system.
    Plan,
    /// Controller terms add forces to each robot's `ForceAccumulator`.
    Control,
    /// Saturation, then the accumulated force goes to the engine. Runs
    /// [`ActuateSystems::Limit`], [`ActuateSystems::Sample`], then [`ActuateSystems::Apply`].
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
    pub const IN_ORDER: [StepSystems; 8] = [
        StepSystems::Sense,
        StepSystems::Plan,
        StepSystems::Control,
        StepSystems::Actuate,
        StepSystems::Physics,
        StepSystems::Writeback,
        StepSystems::Events,
        StepSystems::Record,
    ];
}

/// The sub-stages of [`StepSystems::Sense`], chained in the order listed.
#[derive(SystemSet, Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SenseSystems {
    /// Spatial indices of the current state are built: the robot
    /// [`NeighborGrid`](crate::NeighborGrid). Nothing is measured yet.
    Index,
    /// Sensors measure, reading the indices: the paper's contact sensor fills `Percept`
    /// (and clears the force accumulators); a plugin's own sensor goes here too.
    Measure,
}

impl SenseSystems {
    /// Every sub-stage, in run order.
    pub const IN_ORDER: [SenseSystems; 2] = [SenseSystems::Index, SenseSystems::Measure];
}

/// The sub-stages of [`StepSystems::Actuate`], chained in the order listed.
#[derive(SystemSet, Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ActuateSystems {
    /// Actuator limits act on the accumulated force.
    Limit,
    /// The applied force is final: samples of it are taken (trajectory rows, plugin
    /// measurements).
    Sample,
    /// The forces go to the physics engine.
    Apply,
}

impl ActuateSystems {
    /// Every sub-stage, in run order.
    pub const IN_ORDER: [ActuateSystems; 3] = [
        ActuateSystems::Limit,
        ActuateSystems::Sample,
        ActuateSystems::Apply,
    ];
}
