//! The empty step and finish schedules: the stages and sub-stages, in order, before any
//! plugin adds its systems.

use bevy_ecs::message::message_update_system;
use bevy_ecs::prelude::*;
use bevy_ecs::schedule::{ScheduleLabel, SingleThreadedExecutor};
use swarmsim_api::{ActuateSystems, SenseSystems, StepSystems, not_final_observation};

/// The step schedule.
#[derive(ScheduleLabel, Debug, Clone, PartialEq, Eq, Hash)]
pub struct StepSchedule;

/// Which part of a step the step schedule runs. A caller between two steps (a Python
/// controller, a learning environment) senses the next step ahead of it, so that its
/// observation is the percept that step's controllers read, noise and delay included;
/// the step then runs without its `Sense` stage. Every system runs once per step, in the
/// same order, with the same clock, so the output is the same bytes as a whole step's.
#[derive(Resource, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) enum StepPart {
    /// Every stage.
    #[default]
    Whole,
    /// `Sense` alone.
    Sense,
    /// Every stage after `Sense`.
    AfterSense,
}

fn runs_sense(part: Res<StepPart>) -> bool {
    *part != StepPart::AfterSense
}

fn runs_after_sense(part: Res<StepPart>) -> bool {
    *part != StepPart::Sense
}

/// The schedule run once after the last step.
#[derive(ScheduleLabel, Debug, Clone, PartialEq, Eq, Hash)]
pub struct FinishSchedule;

/// The step schedule's chained [`StepSystems`] with their sub-stages, and the finish
/// schedule. Both run on one thread, so system order, and with it floating-point order,
/// is fixed. Messages are updated first in `Sense`; the engine stages skip the final
/// observation pass
/// (Events still runs there).
pub(super) fn step_schedules() -> (Schedule, Schedule) {
    let mut step = Schedule::new(StepSchedule);
    step.set_executor(SingleThreadedExecutor::new());
    chain(&mut step, &StepSystems::IN_ORDER);
    for set in SenseSystems::IN_ORDER {
        step.configure_sets(set.in_set(StepSystems::Sense));
    }
    chain(&mut step, &SenseSystems::IN_ORDER);
    for set in ActuateSystems::IN_ORDER {
        step.configure_sets(set.in_set(StepSystems::Actuate));
    }
    chain(&mut step, &ActuateSystems::IN_ORDER);
    step.configure_sets(StepSystems::Sense.run_if(runs_sense));
    for set in &StepSystems::IN_ORDER[1..] {
        step.configure_sets(set.run_if(runs_after_sense));
    }
    // Events also run in the final observation: it sees the contacts the last step made.
    step.configure_sets(
        (StepSystems::Physics, StepSystems::Writeback).run_if(not_final_observation),
    );
    step.add_systems(
        message_update_system
            .in_set(StepSystems::Sense)
            .before(SenseSystems::Index),
    );
    let mut finish = Schedule::new(FinishSchedule);
    finish.set_executor(SingleThreadedExecutor::new());
    (step, finish)
}

/// Orders `sets` one after another.
fn chain<S: SystemSet + Copy>(schedule: &mut Schedule, sets: &[S]) {
    for pair in sets.windows(2) {
        schedule.configure_sets(pair[0].before(pair[1]));
    }
}
