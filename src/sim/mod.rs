//! The world, the step schedule and the run loop.

mod plugin_list;
mod sim_error;
mod simulation;
mod stage_timer;
mod step_schedule;
mod thread_pool;

pub use sim_error::SimError;
pub use simulation::{Simulation, SimulationOptions};
pub use stage_timer::{StageTimer, StageTimingPlugin};
pub use step_schedule::{FinishSchedule, StepSchedule};
pub use thread_pool::{capped_threads, core_count, init_thread_pool};
