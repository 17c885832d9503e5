//! Runs a campaign's runs on a pool of worker threads, one single-threaded simulation
//! per worker, each into its own run directory; resumable and failure-isolating.

use std::path::{Path, PathBuf};
use std::time::Instant;
use swarmsim_api::Plugin;

use super::campaign_error::CampaignError;
use super::campaign_plan::{CampaignPlan, RunSpec};
use super::campaign_run::CampaignRun;
use super::open_campaign::open_campaign;
use super::shard::Shard;
use super::sweep_progress::SweepProgress;
use crate::parallel::WorkerPool;
use crate::run::{InterruptSignal, RunError, RunOptions, run_scenario};
use crate::sim::init_thread_pool;

/// How to run a sweep.
#[derive(Debug, Clone)]
pub struct SweepOptions {
    /// The campaign directory.
    pub out: PathBuf,
    /// Runs at once.
    pub jobs: usize,
    /// Only this shard's runs.
    pub shard: Option<Shard>,
    /// Rerun complete runs too.
    pub force: bool,
    /// Report runs as they finish: a progress bar when stderr is a terminal, a line per
    /// run otherwise.
    pub progress: bool,
    /// Once one of these signals came, no further run starts; those in progress finish.
    pub signals: Option<InterruptSignal>,
}

/// What a sweep did.
#[derive(Debug, Clone, Default)]
pub struct SweepReport {
    /// Runs in this shard (all runs without one).
    pub selected: usize,
    /// Runs skipped because they were complete with the same spec.
    pub skipped: usize,
    /// Runs that completed now.
    pub completed: usize,
    /// Runs that failed now, with their errors, by run id.
    pub failed: Vec<(String, String)>,
    /// Time spent inside simulation step loops, summed over runs (s).
    pub simulation_s: f64,
    /// Wall-clock time of the whole sweep (s).
    pub wall_s: f64,
    /// The signal that stopped the sweep before every run was started, if one did.
    pub interrupted_by: Option<i32>,
    /// Runs not started because of that signal.
    pub not_started: usize,
}

/// The `runs/` directory of a campaign directory.
pub fn runs_dir(out: &Path) -> PathBuf {
    out.join("runs")
}

/// Runs the selected, incomplete runs of `plan`.
pub fn run_sweep(
    plan: &CampaignPlan,
    plugins: &[Box<dyn Plugin>],
    options: &SweepOptions,
) -> Result<SweepReport, CampaignError> {
    let start = Instant::now();
    let open = open_campaign(plan, &options.out, options.shard, options.force)?;
    // Each simulation runs on its worker's thread; the campaign's parallelism is the pool.
    init_thread_pool(Some(1));
    let (selected, pending) = (&open.selected, open.pending.clone());
    let runs = &open.runs;
    let mut report = SweepReport {
        selected: selected.len(),
        skipped: selected.len() - pending.len(),
        ..SweepReport::default()
    };
    let mut progress = SweepProgress::new(options.progress, pending.len());
    let pool = WorkerPool::new(options.jobs).map_err(|e| CampaignError::Argument(e.to_string()))?;
    let stopped = || options.signals.as_ref().and_then(InterruptSignal::received);
    let results = pool.map(
        pending.clone(),
        |run| {
            let id = plan.run_id(run.index);
            if stopped().is_some() {
                return (id, None);
            }
            let outcome = execute_run(plan, &run, runs, plugins);
            (id, Some(outcome))
        },
        |result| match result {
            Ok((_, None)) => {}
            Ok((id, Some(outcome))) => progress.finished(id, outcome),
            // A panicking run is reported like a failed one; its id comes from its index.
            Err(panic) => progress.finished(
                &plan.run_id(pending[panic.index].index),
                &Err(format!("the run panicked: {}", panic.message)),
            ),
        },
    );
    for (run, result) in pending.iter().zip(results) {
        match result {
            Ok((_, None)) => report.not_started += 1,
            Ok((_, Some(Ok(simulation_s)))) => {
                report.completed += 1;
                report.simulation_s += simulation_s;
            }
            Ok((id, Some(Err(message)))) => report.failed.push((id, message)),
            Err(panic) => report.failed.push((
                plan.run_id(run.index),
                format!("the run panicked: {}", panic.message),
            )),
        }
    }
    progress.finish();
    report.interrupted_by = stopped();
    report.failed.sort();
    report.wall_s = start.elapsed().as_secs_f64();
    Ok(report)
}

/// Runs one run into `runs/<id>`; returns its simulation time or its error. The
/// directory appears only complete: summary and outcome, or the failure's outcome.
fn execute_run(
    plan: &CampaignPlan,
    run: &RunSpec,
    runs: &Path,
    plugins: &[Box<dyn Plugin>],
) -> Result<f64, String> {
    let run = CampaignRun::of(plan, run, runs);
    let scenario = match run.scenario(plan) {
        Ok(scenario) => scenario,
        // The plan checked every point, so this is rare; the run still says how it ended.
        Err(e) => {
            let message = e.to_string();
            run.record_failure(&message)?;
            return Err(message);
        }
    };
    let options = RunOptions {
        // Each simulation runs on its worker's thread; the campaign's parallelism is
        // the pool.
        threads: Some(1),
        records: run.records(),
        ..RunOptions::default()
    };
    match run_scenario(&scenario, plugins, options, run.target()) {
        Ok(finished) => Ok(finished.summary.wall_time_s),
        Err(RunError::Stopped { source, .. }) => Err(source.to_string()),
        Err(e) => Err(e.to_string()),
    }
}
