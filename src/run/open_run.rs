//! A run between its start and its end, for a caller that drives the steps itself.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use swarmsim_api::Plugin;

use super::output_target::{FinishFiles, OpenDirectory, OutputTarget};
use super::{FinishedRun, InterruptSignal, RunError, RunOptions, program_name};
use crate::expect::evaluate_summary;
use crate::model::{CheckWarning, Expectation};
use crate::parallel::panic_message;
use crate::record::{RunDirectory, RunStatus, RunSummary};
use crate::scenario::Scenario;
use crate::sim::{
    CHECKPOINT_FILE, CHECKPOINT_TEMPORARY, SimError, Simulation, SimulationOptions,
    init_thread_pool,
};
use crate::theory::run_warnings;

/// A started run: its directory staged and locked (when it writes one), its warnings
/// found, its simulation built. The caller steps the simulation
/// ([`Simulation::advance`], as [`run_scenario`](super::run_scenario) does, or one
/// step at a time from Python), ends it with [`Simulation::finish_run`] and hands the
/// result to [`Self::end`], which writes the summary and moves the directory into place.
///
/// Dropped without [`Self::end`] or [`Self::abandon`], the staging directory is deleted:
/// nothing unfinished poses as a result.
pub struct OpenRun<'a> {
    directory: Option<RunDirectory>,
    finish: Option<Box<FinishFiles<'a>>>,
    warnings: Vec<CheckWarning>,
    expectations: Vec<Expectation>,
    announce: bool,
}

impl<'a> OpenRun<'a> {
    /// Opens `target` (taking its lock and making the staging directory), sizes the
    /// thread pool, finds the run's warnings (on stderr when `options.announce`), and
    /// builds the simulation of `scenario` from `plugins` writing into the staging
    /// directory (or resumed from `options.resume_from`). A build that fails or panics is
    /// an error; with a `finish` target it is recorded in the directory first.
    pub fn start(
        scenario: &Scenario,
        plugins: &[Box<dyn Plugin>],
        options: &RunOptions<'_>,
        target: OutputTarget<'a>,
    ) -> Result<(Self, Simulation), RunError> {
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
        match built {
            Ok(sim) => Ok((
                Self {
                    directory,
                    finish,
                    warnings,
                    expectations: scenario.expectations.clone(),
                    announce: options.announce,
                },
                sim,
            )),
            Err(e) => {
                if let (Some(directory), Some(finish)) = (directory, finish) {
                    commit_failure(directory, &*finish, &e.to_string())?;
                }
                Err(RunError::Sim(e))
            }
        }
    }

    /// The directory the run moves to when it ends; `None` for a run into memory.
    pub fn target(&self) -> Option<&Path> {
        self.directory.as_ref().map(RunDirectory::target)
    }

    /// Ends the run with `stepped`, what [`Simulation::finish_run`] (or
    /// [`Simulation::run_until`]) returned for `sim`, as every run ends: the summary gets
    /// the warnings, the signal that interrupted it (`signal`, for an interrupted
    /// summary) and the outcome of the `[expect]` conditions; a run directory gets
    /// `summary.json`, loses its checkpoint if the run completed, and moves to the target
    /// (`<target>.interrupted` when interrupted). A failed `stepped` closes the records
    /// and keeps them as `<target>.incomplete` without a summary (or, with a `finish`
    /// target, records the failure and moves the directory into place), and is an error.
    pub fn end(
        self,
        sim: &mut Simulation,
        stepped: Result<RunSummary, SimError>,
        signal: Option<i32>,
    ) -> Result<FinishedRun, RunError> {
        let (mut summary, directory) = match (stepped, self.directory) {
            (Ok(summary), directory) => (summary, directory),
            (Err(source), None) => return Err(RunError::Sim(source)),
            (Err(source), Some(directory)) => {
                let closed = closed_text(sim.finish_records());
                let kept = match self.finish.as_deref() {
                    Some(finish) => {
                        let out = commit_failure(directory, finish, &source.to_string())?;
                        format!("the run's files are in {}{closed}", out.display())
                    }
                    None => keep_incomplete(directory, &source.to_string(), &closed),
                };
                return Err(RunError::Stopped { source, kept });
            }
        };
        let stats = sim.checkpoint_stats();
        if self.announce && stats.written > 0 {
            eprintln!(
                "checkpoints: {} written, the last {} bytes; {:.3} s writing them",
                stats.written, stats.last_bytes, stats.total_time_s
            );
        }
        summary.warnings = self.warnings;
        let interrupted = signal.filter(|_| summary.status == RunStatus::Interrupted);
        summary.interrupted_by = interrupted.map(|s| InterruptSignal::name(s).to_string());
        summary.expectations = evaluate_summary(&self.expectations, &summary);
        let Some(directory) = directory else {
            return Ok(FinishedRun {
                summary,
                out: None,
                interrupted,
            });
        };
        let is_interrupted = summary.status == RunStatus::Interrupted;
        let out = commit_run(directory, &summary, is_interrupted, self.finish.as_deref())?;
        if self.announce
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

    /// Gives up a run before its end (`reason` says why): its records are closed (a
    /// Parquet file gets its footer) and kept as `<target>.incomplete` with
    /// `incomplete.txt` holding `reason`, without `summary.json`, as for a run that
    /// failed; with a `finish` target, `finish` records the failure and the directory
    /// moves into place, as a failed campaign run does. Returns the sentence saying where
    /// they are; `None` for a run into memory.
    pub fn abandon(self, sim: &mut Simulation, reason: &str) -> Option<String> {
        let directory = self.directory?;
        let closed = closed_text(sim.finish_records());
        Some(match self.finish.as_deref() {
            Some(finish) => match commit_failure(directory, finish, reason) {
                Ok(out) => format!("the run's files are in {}{closed}", out.display()),
                Err(e) => format!("(the run's failure could not be recorded: {e})"),
            },
            None => keep_incomplete(directory, reason, &closed),
        })
    }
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
    failure: &str,
) -> Result<PathBuf, RunError> {
    finish(directory.path(), Err(failure)).map_err(RunError::Directory)?;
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

/// Keeps the directory of a run that stopped early, its records closed already, as
/// `<target>.incomplete` without `summary.json`, so the rows recorded before `failure`
/// can be read but nothing poses as a finished result. Returns the sentence saying where
/// they are.
fn keep_incomplete(directory: RunDirectory, failure: &str, closed: &str) -> String {
    match directory.keep_incomplete(failure) {
        Ok(kept) => format!(
            "the rows recorded before the failure are in {}{closed}",
            kept.display()
        ),
        Err(e) => format!("(the rows recorded could not be kept: {e})"),
    }
}
