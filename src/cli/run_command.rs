//! `swarmsim run`: one scenario, start to finish, into a run directory.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};
use swarmsim_api::Plugin;

use super::RunArgs;
use super::interrupt_signal::InterruptSignal;
use crate::expect::evaluate_summary;
use crate::record::{RunDirectory, RunStatus, RunSummary};
use crate::scenario::{Scenario, ScenarioOverrides, check_scenario_expectations, load_scenario};
use crate::sim::{SimError, Simulation, SimulationOptions, capped_threads, init_thread_pool};
use crate::theory::run_warnings;

/// What a run produced.
#[derive(Debug)]
pub struct RunOutcome {
    /// The summary, as written to `summary.json`.
    pub summary: RunSummary,
    /// Where the run directory ended up: the target, or `<target>.interrupted`.
    pub out: PathBuf,
    /// The signal that interrupted the run, if one did.
    pub interrupted: Option<i32>,
}

/// Runs the scenario with `plugins`; errors are returned as text for `main` to print.
///
/// Warnings (those of `swarmsim check` that need no pair search, a capped thread count,
/// stale staging directories) go to stderr as they are found.
pub fn run_command(args: &RunArgs, plugins: &[Box<dyn Plugin>]) -> Result<RunOutcome, String> {
    let signal = InterruptSignal::install()
        .map_err(|e| format!("cannot install the SIGINT/SIGTERM handlers: {e}"))?;
    let overrides = ScenarioOverrides {
        duration: args.duration,
        seed: args.seed,
    };
    let mut scenario = load_scenario(&args.scenario, overrides).map_err(|e| e.to_string())?;
    if let Some(format) = args.format {
        scenario.record_format = format;
    }
    // Before the run directory exists, so a mistyped key leaves nothing behind.
    check_scenario_expectations(&scenario, plugins).map_err(|e| e.to_string())?;
    let target = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("runs").join(&scenario.name));
    let (threads, capped) = capped_threads(args.threads);
    if let Some(warning) = capped {
        eprintln!("warning: {warning}");
    }
    let progress = !args.quiet && std::io::stderr().is_terminal();
    run_into_directory(
        &scenario,
        plugins,
        &target,
        args.force,
        threads,
        progress,
        || signal.received(),
    )
    .map_err(|e| e.to_string())
}

/// Why a run into a directory failed.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The simulation could not be built or run.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The run directory could not be prepared, written or moved into place.
    #[error("{0}")]
    Directory(String),
    /// The run stopped during its steps; what it recorded was closed and kept (`kept` says
    /// where, or why it could not be).
    #[error("{source}\n{kept}")]
    Stopped {
        /// Why the run stopped.
        source: SimError,
        /// Where the rows recorded before the failure are, as a sentence.
        kept: String,
    },
}

/// Runs a loaded scenario with `plugins` into the run directory `target` (refused when
/// non-empty unless `force`), with a progress bar on stderr when `progress`. `interrupted` returns the
/// signal that asks the run to stop, if one came; the partial run then goes to
/// `<target>.interrupted`.
pub fn run_into_directory(
    scenario: &Scenario,
    plugins: &[Box<dyn Plugin>],
    target: &Path,
    force: bool,
    threads: Option<usize>,
    progress: bool,
    interrupted: impl Fn() -> Option<i32>,
) -> Result<RunOutcome, RunError> {
    let directory =
        RunDirectory::create(target, force).map_err(|e| RunError::Directory(e.to_string()))?;
    for note in directory.notes() {
        eprintln!("note: {note}");
    }
    init_thread_pool(threads);
    let warnings = run_warnings(scenario);
    for w in &warnings {
        eprintln!("warning: {}", w.message);
    }
    let mut sim = Simulation::new(
        scenario,
        plugins,
        SimulationOptions {
            output_dir: Some(directory.path().to_path_buf()),
        },
    )?;
    let bar = progress.then(|| {
        let bar = ProgressBar::new(sim.steps());
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} steps  {per_sec}  eta {eta}")
                .expect("valid template"),
        );
        bar
    });
    let result = sim.run_until(
        |step| {
            if let Some(bar) = &bar
                && step % 64 == 0
            {
                bar.set_position(step);
            }
        },
        || interrupted().is_some(),
    );
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    let mut summary = match result {
        Ok(summary) => summary,
        Err(source) => {
            let kept = keep_incomplete(sim, directory, &source);
            return Err(RunError::Stopped { source, kept });
        }
    };
    summary.warnings = warnings;
    let interrupted = (summary.status == RunStatus::Interrupted)
        .then(&interrupted)
        .flatten();
    summary.interrupted_by = interrupted.map(|s| InterruptSignal::name(s).to_string());
    summary.expectations = evaluate_summary(&scenario.expectations, &summary);
    let json =
        serde_json::to_string_pretty(&summary).map_err(|e| RunError::Directory(e.to_string()))?;
    std::fs::write(directory.path().join("summary.json"), json + "\n")
        .map_err(|e| RunError::Directory(format!("cannot write summary.json: {e}")))?;
    let out = if interrupted.is_some() {
        directory.commit_interrupted()
    } else {
        directory.commit()
    }
    .map_err(|e| RunError::Directory(e.to_string()))?;
    if let Some(s) = interrupted {
        eprintln!(
            "interrupted by {} at t = {} s of {} s; the partial run is in {}",
            InterruptSignal::name(s),
            summary.sim_time,
            crate::record::step_time(sim.steps(), summary.dt),
            out.display()
        );
    }
    Ok(RunOutcome {
        summary,
        out,
        interrupted,
    })
}

/// A run that stopped early: its records are closed (a Parquet file gets its footer) and
/// the directory is kept as `<target>.incomplete`, without `summary.json`, so the rows
/// recorded before the failure can be read but nothing poses as a finished result.
/// Returns the sentence saying where they are.
fn keep_incomplete(mut sim: Simulation, directory: RunDirectory, failure: &SimError) -> String {
    let closed = sim.finish_records();
    drop(sim);
    let closed = match closed {
        Ok(()) => String::new(),
        Err(e) => format!(" ({e})"),
    };
    match directory.keep_incomplete(&failure.to_string()) {
        Ok(kept) => format!(
            "the rows recorded before the failure are in {}{closed}",
            kept.display()
        ),
        Err(e) => format!("(the rows recorded could not be kept: {e})"),
    }
}

/// The short human summary printed on stdout.
pub fn human_summary(summary: &RunSummary, out: &std::path::Path) -> String {
    let gap = summary
        .min_gap
        .map_or("none sensed".to_string(), |g| format!("{g:.4} m"));
    let mut text = format!(
        "{}: {} robots, {} obstacles, {} steps ({} s) in {:.2} s wall, {:.3e} robot-steps/s on {} threads\n\
         collisions: robot-obstacle {}, robot-robot {} (analytic: {}, {})\n\
         min gap {gap}, converged {}/{}, trapped {}, final |v - v_des| max {:.2e} m/s, switches {}\n",
        summary.scenario,
        summary.robots,
        summary.obstacles,
        summary.steps,
        summary.sim_time,
        summary.wall_time_s,
        summary.robot_steps_per_s,
        summary.threads,
        summary.collisions.robot_obstacle,
        summary.collisions.robot_robot,
        summary.analytic_collisions.robot_obstacle,
        summary.analytic_collisions.robot_robot,
        summary.converged,
        summary.robots,
        summary.trapped.count,
        summary.final_velocity_error_max,
        summary.switches,
    );
    for t in summary.trapped.robots.iter().take(10) {
        text += &format!(
            "  trapped: robot {} at ({:.3}, {:.3}), moved {:.4} m in the last {} s\n",
            t.robot, t.x, t.y, t.displacement, summary.trapped.window_s
        );
    }
    if summary.trapped.robots.len() > 10 {
        text += &format!(
            "  ... {} more in summary.json\n",
            summary.trapped.robots.len() - 10
        );
    }
    if summary.status == RunStatus::Interrupted {
        text += &format!(
            "status: interrupted by {} at t = {} s\n",
            summary.interrupted_by.as_deref().unwrap_or("a signal"),
            summary.sim_time
        );
    }
    if !summary.expectations.is_empty() {
        let failed: Vec<&str> = summary
            .expectations
            .iter()
            .filter(|e| !e.pass)
            .map(|e| e.key.as_str())
            .collect();
        text += &format!(
            "expectations: {} of {} hold{}\n",
            summary.expectations.len() - failed.len(),
            summary.expectations.len(),
            if failed.is_empty() {
                String::new()
            } else {
                format!(" (failed: {})", failed.join(", "))
            }
        );
    }
    text + &format!("output: {}\n", out.display())
}
