//! The one way a scenario is run to its end, whoever asks for it.

use std::panic::{AssertUnwindSafe, catch_unwind};

use indicatif::{ProgressBar, ProgressStyle};
use swarmsim_api::Plugin;

use super::open_run::OpenRun;
use super::output_target::OutputTarget;
use super::{FinishedRun, InterruptSignal, RunError, RunOptions};
use crate::parallel::panic_message;
use crate::record::RunSummary;
use crate::scenario::Scenario;
use crate::sim::{SimError, Simulation};

/// Runs a loaded scenario with `plugins` into `target`, as `options` say, and returns
/// the finished run: the summary carries the run's warnings (those of `swarmsim check`
/// that need no pair search) and the outcome of its `[expect]` conditions.
///
/// A run into a directory is written in a staging directory beside the target, under
/// the target's lock, and moved into place when it ends; an interrupted one goes to
/// `<target>.interrupted` with its checkpoint. A failure or a panic during the steps is
/// an error; the rows recorded before it are closed and kept (see [`OutputTarget`]).
pub fn run_scenario(
    scenario: &Scenario,
    plugins: &[Box<dyn Plugin>],
    options: RunOptions<'_>,
    target: OutputTarget<'_>,
) -> Result<FinishedRun, RunError> {
    let (run, mut sim) = OpenRun::start(scenario, plugins, &options, target)?;
    let stepped = step_to_end(&mut sim, options);
    run.end(
        &mut sim,
        stepped,
        options.signals.and_then(InterruptSignal::received),
    )
}

/// Runs the remaining steps, with a progress bar when asked for, stopping at a step
/// boundary when a signal came; a panic in a step is a failure of the run.
fn step_to_end(sim: &mut Simulation, options: RunOptions<'_>) -> Result<RunSummary, SimError> {
    let first_step = options.resume_from.map_or(0, |c| c.step);
    let bar = options.progress.then(|| {
        let bar = ProgressBar::new(sim.steps());
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} steps  {per_sec}  eta {eta}")
                .expect("valid template"),
        );
        bar.set_position(first_step);
        bar
    });
    let stop = || options.signals.is_some_and(|s| s.received().is_some());
    let result = catch_unwind(AssertUnwindSafe(|| {
        sim.run_until(
            |step| {
                if let Some(bar) = &bar
                    && step % 64 == 0
                {
                    bar.set_position(step);
                }
            },
            stop,
        )
    }))
    .unwrap_or_else(|panic| {
        Err(SimError::Run(format!(
            "the simulation panicked: {}",
            panic_message(panic.as_ref())
        )))
    });
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    result
}
