//! The run layer: one scenario, start to finish, into a run directory or into memory.
//!
//! Above the simulation and its outputs (record, expect, theory), below campaign and the
//! command line: `swarmsim run`, `swarmsim sweep`, `swarmsim test` and Python's `run()`
//! all finish a run through [`run_scenario`], so staging, locking, signals, checkpoints,
//! status, warnings, expectations and the summary are handled in one place. A caller that
//! drives the steps itself (Python's `Simulation` writing a run directory) goes through
//! the same [`OpenRun`] that [`run_scenario`] uses.

mod finished_run;
mod interrupt_signal;
mod open_run;
mod output_target;
mod program_name;
mod run_error;
mod run_options;
mod run_scenario;
mod scenario_test_run;

pub use finished_run::FinishedRun;
pub use interrupt_signal::InterruptSignal;
pub use open_run::OpenRun;
pub use output_target::{FinishFiles, OpenDirectory, OutputTarget};
pub use program_name::{program_name, set_program_name};
pub use run_error::RunError;
pub use run_options::RunOptions;
pub use run_scenario::run_scenario;
pub use scenario_test_run::{run_loaded, run_scenario_test};
