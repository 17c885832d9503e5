//! Runs a campaign's runs on a pool of worker threads, one single-threaded simulation
//! per worker, each into its own run directory; resumable and failure-isolating.

use std::path::{Path, PathBuf};
use std::time::Instant;
use swarmsim_api::Plugin;

use super::campaign_error::CampaignError;
use super::campaign_lock::lock_campaign;
use super::campaign_manifest::{CampaignManifest, MANIFEST_FILE};
use super::campaign_plan::{CampaignPlan, RunSpec};
use super::run_outcome::{COMPLETED, FAILED, OUTCOME_FILE, RunOutcome, spec_hash};
use super::shard::Shard;
use super::sweep_progress::SweepProgress;
use crate::parallel::WorkerPool;
use crate::record::{RunDirectory, RunSummary};
use crate::run::{
    FinishFiles, InterruptSignal, OpenDirectory, OutputTarget, RunError, RunOptions, run_scenario,
};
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
    let runs = runs_dir(&options.out);
    std::fs::create_dir_all(&runs)
        .map_err(|e| CampaignError::Io(format!("cannot create {}: {e}", runs.display())))?;
    let _lock = lock_campaign(&options.out, options.shard)?;
    let mut manifest = CampaignManifest::of(plan);
    if !options.force {
        refuse_another_campaign(&options.out, &manifest)?;
    }
    manifest.shards = options.shard.map(|s| s.count);
    manifest.write(&options.out)?;
    // Each simulation runs on its worker's thread; the campaign's parallelism is the pool.
    init_thread_pool(Some(1));
    let selected: Vec<RunSpec> = plan
        .runs
        .iter()
        .filter(|r| options.shard.is_none_or(|s| s.contains(r.index)))
        .copied()
        .collect();
    remove_stale_staging(plan, &runs, &selected);
    let pending: Vec<RunSpec> = selected
        .iter()
        .filter(|r| options.force || !is_complete(plan, r, &runs))
        .copied()
        .collect();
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
            let outcome = execute_run(plan, &run, &runs, plugins);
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

/// Refuses a campaign directory that holds another campaign's manifest (or one that
/// cannot be read): the sweep would replace its table and redo its runs.
fn refuse_another_campaign(out: &Path, manifest: &CampaignManifest) -> Result<(), CampaignError> {
    if !out.join(MANIFEST_FILE).exists() {
        return Ok(());
    }
    let earlier = CampaignManifest::read(out)
        .map_err(|e| CampaignError::Io(format!("{e}; --force replaces it")))?;
    if earlier.campaign == manifest.campaign {
        return Ok(());
    }
    Err(CampaignError::Io(format!(
        "{} holds the campaign {}, not {}: sweeping into it would replace that campaign's table and runs; choose another --out, or pass --force to replace them",
        out.display(),
        earlier.campaign,
        manifest.campaign
    )))
}

/// Whether a run finished before with the same resolved scenario.
fn is_complete(plan: &CampaignPlan, run: &RunSpec, runs: &Path) -> bool {
    let dir = runs.join(plan.run_id(run.index));
    let Ok(text) = std::fs::read_to_string(dir.join(OUTCOME_FILE)) else {
        return false;
    };
    let Ok(outcome) = serde_json::from_str::<RunOutcome>(&text) else {
        return false;
    };
    outcome.status == COMPLETED
        && outcome.spec_hash == spec_hash(&plan.scenario_text(run))
        && super::run_outcome::read_run_summary(&dir).is_some()
}

/// Staging directories (`.<run>.partial-<pid>`, `.<run>.replaced-<pid>`) left by a
/// killed sweep, for this shard's runs only: another shard may be writing its own at this
/// moment. Done once for the sweep, so its runs need not list `runs/` each.
fn remove_stale_staging(plan: &CampaignPlan, runs: &Path, selected: &[RunSpec]) {
    let Ok(entries) = std::fs::read_dir(runs) else {
        return;
    };
    let ids: std::collections::HashSet<String> =
        selected.iter().map(|r| plan.run_id(r.index)).collect();
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        let staged = [".partial-", ".replaced-"]
            .into_iter()
            .find_map(|mark| name.strip_prefix('.')?.split_once(mark));
        if let Some((id, _)) = staged
            && ids.contains(id)
        {
            let _ = std::fs::remove_dir_all(entry.path());
        }
    }
}

/// Runs one run into `runs/<id>`; returns its simulation time or its error. The
/// directory appears only complete: summary and outcome, or the failure's outcome.
fn execute_run(
    plan: &CampaignPlan,
    run: &RunSpec,
    runs: &Path,
    plugins: &[Box<dyn Plugin>],
) -> Result<f64, String> {
    let id = plan.run_id(run.index);
    let text = plan.scenario_text(run);
    let output = plan.campaign.file.output;
    let outcome = |error: Option<String>| RunOutcome {
        run: id.clone(),
        index: run.index,
        seed: run.seed,
        spec_hash: spec_hash(&text),
        status: (if error.is_none() { COMPLETED } else { FAILED }).into(),
        error,
    };
    let finish = |dir: &Path, result: Result<&RunSummary, &str>| {
        let write = |name: &str, bytes: &[u8]| {
            std::fs::write(dir.join(name), bytes).map_err(|e| format!("cannot write {name}: {e}"))
        };
        if result.is_ok() && output.scenario {
            write("scenario.toml", text.as_bytes())?;
        }
        let json = serde_json::to_string_pretty(&outcome(result.err().map(str::to_string)))
            .map_err(|e| e.to_string())?;
        write(OUTCOME_FILE, (json + "\n").as_bytes())
    };
    let dir = runs.join(&id);
    let scenario = match plan.scenario(run) {
        Ok(scenario) => scenario,
        // The plan checked every point, so this is rare; the run still says how it ended.
        Err(e) => {
            let message = e.to_string();
            let directory = RunDirectory::create(&dir, true).map_err(|e| e.to_string())?;
            finish(directory.path(), Err(&message))?;
            directory
                .commit()
                .map_err(|e| format!("cannot move run {id} into place: {e}"))?;
            return Err(message);
        }
    };
    let open = OpenDirectory::CampaignRun { target: dir };
    let target = OutputTarget::Directory {
        open,
        finish: Some(&finish as &FinishFiles<'_>),
    };
    let options = RunOptions {
        // Each simulation runs on its worker's thread; the campaign's parallelism is
        // the pool.
        threads: Some(1),
        records: output.trajectory || output.events,
        ..RunOptions::default()
    };
    match run_scenario(&scenario, plugins, options, target) {
        Ok(finished) => Ok(finished.summary.wall_time_s),
        Err(RunError::Stopped { source, .. }) => Err(source.to_string()),
        Err(e) => Err(e.to_string()),
    }
}
