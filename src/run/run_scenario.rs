//! The one way a scenario is run to its end, whoever asks for it.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};
use swarmsim_api::Plugin;

use super::output_target::{FinishFiles, OpenDirectory, OutputTarget};
use super::{FinishedRun, InterruptSignal, RunError, RunOptions, program_name};
use crate::expect::evaluate_summary;
use crate::parallel::panic_message;
use crate::record::{RunDirectory, RunStatus, RunSummary};
use crate::scenario::Scenario;
use crate::sim::{
    CHECKPOINT_FILE, CHECKPOINT_TEMPORARY, SimError, Simulation, SimulationOptions,
    init_thread_pool,
};
use crate::theory::run_warnings;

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
    let (directory, finish) = match target {
        OutputTarget::Memory => (None, None),
        OutputTarget::Directory { open, finish } => (Some(open_directory(open)?), finish),
    };
    if options.announce {
        for note in directory.iter().flat_map(RunDirectory::notes) {
            eprintln!("note: {note}");
        }
    }
    init_thread_pool(options.threads);
    let warnings = run_warnings(scenario);
    if options.announce {
        for w in &warnings {
            eprintln!("warning: {}", w.message);
        }
    }
    let sim_options = SimulationOptions {
        output_dir: directory
            .as_ref()
            .filter(|_| options.records)
            .map(|d| d.path().to_path_buf()),
        checkpoints: options.checkpoints.cloned(),
    };
    let built = catch_unwind(AssertUnwindSafe(|| match options.resume_from {
        None => Simulation::new(scenario, plugins, sim_options),
        Some(checkpoint) => Simulation::resume(scenario, plugins, sim_options, checkpoint),
    }))
    .unwrap_or_else(|panic| {
        Err(SimError::Run(format!(
            "the simulation panicked while being built: {}",
            panic_message(panic.as_ref())
        )))
    });
    let mut sim = match built {
        Ok(sim) => sim,
        Err(e) => {
            if let (Some(directory), Some(finish)) = (directory, finish) {
                commit_failure(directory, finish, &e)?;
            }
            return Err(RunError::Sim(e));
        }
    };
    let result = step_to_end(&mut sim, options);
    let (mut summary, directory) = match (result, directory) {
        (Ok(summary), directory) => (summary, directory),
        (Err(source), None) => return Err(RunError::Sim(source)),
        (Err(source), Some(directory)) => {
            let kept = match finish {
                Some(finish) => {
                    let closed = sim.finish_records();
                    drop(sim);
                    let out = commit_failure(directory, finish, &source)?;
                    format!(
                        "the run's files are in {}{}",
                        out.display(),
                        closed_text(closed)
                    )
                }
                None => keep_incomplete(sim, directory, &source),
            };
            return Err(RunError::Stopped { source, kept });
        }
    };
    let stats = sim.checkpoint_stats();
    if options.announce && stats.written > 0 {
        eprintln!(
            "checkpoints: {} written, the last {} bytes; {:.3} s writing them",
            stats.written, stats.last_bytes, stats.total_time_s
        );
    }
    summary.warnings = warnings;
    let interrupted = (summary.status == RunStatus::Interrupted)
        .then(|| options.signals.and_then(InterruptSignal::received))
        .flatten();
    summary.interrupted_by = interrupted.map(|s| InterruptSignal::name(s).to_string());
    summary.expectations = evaluate_summary(&scenario.expectations, &summary);
    let Some(directory) = directory else {
        return Ok(FinishedRun {
            summary,
            out: None,
            interrupted,
        });
    };
    let out = commit_run(directory, &summary, interrupted.is_some(), finish)?;
    if options.announce
        && let Some(s) = interrupted
    {
        eprintln!(
            "interrupted by {} at t = {} s of {} s; the partial run is in {}{}",
            InterruptSignal::name(s),
            summary.sim_time,
            crate::record::step_time(sim.steps(), summary.dt),
            out.display(),
            if out.join(CHECKPOINT_FILE).is_file() {
                format!(
                    "; `{} run --resume {}` continues it",
                    program_name(),
                    out.display()
                )
            } else {
                String::new()
            }
        );
    }
    Ok(FinishedRun {
        summary,
        out: Some(out),
        interrupted,
    })
}

/// Takes the lock on the target and makes the staging directory.
fn open_directory(open: OpenDirectory) -> Result<RunDirectory, RunError> {
    match open {
        OpenDirectory::Create {
            target,
            force,
            inputs,
        } => RunDirectory::create_reading(&target, force, &paths(&inputs)),
        OpenDirectory::CampaignRun { target } => RunDirectory::create_swept(&target, true),
        OpenDirectory::Adopt {
            resumable,
            force,
            inputs,
        } => RunDirectory::adopt(&resumable, force, &paths(&inputs)),
    }
    .map_err(|e| RunError::Directory(e.to_string()))
}

/// The borrowed form [`RunDirectory`] checks.
fn paths(inputs: &[PathBuf]) -> Vec<&Path> {
    inputs.iter().map(PathBuf::as_path).collect()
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

/// Writes `summary.json`, drops the checkpoint of a run that finished, lets `finish` add
/// its files, and moves the directory into place.
fn commit_run(
    directory: RunDirectory,
    summary: &RunSummary,
    interrupted: bool,
    finish: Option<&FinishFiles<'_>>,
) -> Result<PathBuf, RunError> {
    let json =
        serde_json::to_string_pretty(summary).map_err(|e| RunError::Directory(e.to_string()))?;
    std::fs::write(directory.path().join("summary.json"), json + "\n")
        .map_err(|e| RunError::Directory(format!("cannot write summary.json: {e}")))?;
    if !interrupted {
        // A finished run is not resumable: its checkpoint goes, and the temporary file a
        // kill in the middle of a write may have left.
        for file in [CHECKPOINT_FILE, CHECKPOINT_TEMPORARY] {
            match std::fs::remove_file(directory.path().join(file)) {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                    return Err(RunError::Directory(format!("cannot remove {file}: {e}")));
                }
                _ => {}
            }
        }
    }
    if let Some(finish) = finish {
        finish(directory.path(), Ok(summary)).map_err(RunError::Directory)?;
    }
    if interrupted {
        directory.commit_interrupted()
    } else {
        directory.commit()
    }
    .map_err(|e| RunError::Directory(e.to_string()))
}

/// Lets `finish` record the failure and moves the directory into place.
fn commit_failure(
    directory: RunDirectory,
    finish: &FinishFiles<'_>,
    failure: &SimError,
) -> Result<PathBuf, RunError> {
    finish(directory.path(), Err(&failure.to_string())).map_err(RunError::Directory)?;
    directory
        .commit()
        .map_err(|e| RunError::Directory(e.to_string()))
}

/// ` (why the records could not be closed)`, or nothing when they were.
fn closed_text(closed: Result<(), SimError>) -> String {
    match closed {
        Ok(()) => String::new(),
        Err(e) => format!(" ({e})"),
    }
}

/// A run that stopped early: its records are closed (a Parquet file gets its footer) and
/// the directory is kept as `<target>.incomplete`, without `summary.json`, so the rows
/// recorded before the failure can be read but nothing poses as a finished result.
/// Returns the sentence saying where they are.
fn keep_incomplete(mut sim: Simulation, directory: RunDirectory, failure: &SimError) -> String {
    let closed = closed_text(sim.finish_records());
    drop(sim);
    match directory.keep_incomplete(&failure.to_string()) {
        Ok(kept) => format!(
            "the rows recorded before the failure are in {}{closed}",
            kept.display()
        ),
        Err(e) => format!("(the rows recorded could not be kept: {e})"),
    }
}
