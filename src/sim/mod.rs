//! The world, the step schedule and the run loop.

mod parallel;
mod sim_error;
mod simulation;
mod stage_timer;
mod thread_pool;

pub(crate) use parallel::for_each_robot;
pub use parallel::{MIN_PARALLEL_ROBOTS, map_chunks};
pub use sim_error::SimError;
pub use simulation::{FinishSchedule, Simulation, SimulationOptions, StepSchedule};
pub use stage_timer::StageTimer;
pub use thread_pool::{capped_threads, core_count, init_thread_pool};
