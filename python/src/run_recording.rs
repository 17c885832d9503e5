//! A `swarmsim.Simulation` that writes a run directory as it steps, through the library's
//! one run path ([`OpenRun`]): the same staging, lock, records, warnings, expectations,
//! summary and final move as `swarmsim run`.

use std::path::PathBuf;

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use swarmsim_api::Plugin;
use swarmsim_core::campaign::CampaignRun;
use swarmsim_core::record::{RunStatus, RunSummary};
use swarmsim_core::run::{OpenDirectory, OpenRun, OutputTarget, RunOptions};
use swarmsim_core::scenario::{Scenario, check_scenario_expectations};
use swarmsim_core::sim::Simulation;

use crate::errors::{run_error, scenario_error, without_panic};

/// SIGINT's number, for a run a `KeyboardInterrupt` ended.
pub const SIGINT: i32 = 2;

/// Where a recording run stands.
enum Stage {
    /// Stepping; the directory is staged and locked.
    Open(OpenRun<'static>),
    /// Ended (finished, or given up); the directory is where `finish` or the failure put
    /// it.
    Closed(Option<PathBuf>),
}

/// The run directory a [`Simulation`] writes into.
pub struct RunRecording {
    stage: Stage,
    target: PathBuf,
    /// A campaign's run: it is complete only at the scenario's end, so one finished
    /// before is recorded as failed (and redone), never kept as interrupted.
    campaign_run: bool,
}

impl RunRecording {
    /// Opens `out` as `swarmsim run --out OUT` does (refusing a non-empty one unless
    /// `force`, or one holding the scenario file), and builds the simulation of
    /// `scenario` from `plugins` writing into its staging directory. Messages (notes,
    /// warnings) go to stderr as on the command line. No checkpoints: a run whose steps
    /// come from Python cannot be resumed by `swarmsim run --resume`.
    pub fn open(
        scenario: &Scenario,
        plugins: &[Box<dyn Plugin>],
        out: PathBuf,
        force: bool,
        threads: Option<usize>,
    ) -> PyResult<(Self, Simulation)> {
        let scenario_file = scenario.path.is_file().then(|| scenario.path.clone());
        let target = OutputTarget::Directory {
            open: OpenDirectory::Create {
                target: out.clone(),
                force,
                inputs: scenario_file.into_iter().collect(),
            },
            finish: None,
        };
        Self::start(scenario, plugins, target, out, threads, None)
    }

    /// Opens campaign run `run` (its directory under the campaign's `runs/`, replaced)
    /// and builds its simulation, as `swarmsim sweep` does; its end also writes the
    /// run's `run.json`, which `sweep merge` reads.
    pub fn open_campaign_run(
        scenario: &Scenario,
        plugins: &[Box<dyn Plugin>],
        run: &CampaignRun,
        threads: Option<usize>,
    ) -> PyResult<(Self, Simulation)> {
        Self::start(
            scenario,
            plugins,
            run.target(),
            run.dir.clone(),
            threads,
            Some(run.records()),
        )
    }

    /// Starts the run into `target` (which ends up as `out`); `campaign_records` is
    /// `Some` for a campaign's run, saying whether the campaign keeps its records.
    fn start(
        scenario: &Scenario,
        plugins: &[Box<dyn Plugin>],
        target: OutputTarget<'static>,
        out: PathBuf,
        threads: Option<usize>,
        campaign_records: Option<bool>,
    ) -> PyResult<(Self, Simulation)> {
        // As `swarmsim run` does: an [expect] key no summary has fails before the
        // directory exists.
        check_scenario_expectations(scenario, plugins).map_err(|e| scenario_error(&e))?;
        let options = RunOptions {
            threads,
            announce: true,
            records: campaign_records.unwrap_or(true),
            ..RunOptions::default()
        };
        let (run, sim) = OpenRun::start(scenario, plugins, &options, target).map_err(run_error)?;
        Ok((
            Self {
                stage: Stage::Open(run),
                target: out,
                campaign_run: campaign_records.is_some(),
            },
            sim,
        ))
    }

    /// Whether the run is still stepping.
    pub fn is_open(&self) -> bool {
        matches!(self.stage, Stage::Open(_))
    }

    /// Where the directory went once the run finished.
    pub fn finished_in(&self) -> Option<PathBuf> {
        match &self.stage {
            Stage::Closed(out) => out.clone(),
            Stage::Open(_) => None,
        }
    }

    /// The error for a call that needs the run still open.
    pub fn closed_error(&self, call: &str) -> PyErr {
        let place = match &self.stage {
            Stage::Closed(Some(out)) => format!(" (its directory is {})", out.display()),
            _ => String::new(),
        };
        PyRuntimeError::new_err(format!(
            "{call}: the run into {} has ended{place}; build a new swarmsim.Simulation for another",
            self.target.display()
        ))
    }

    /// Ends the run where `sim` is, as `swarmsim run` ends one: completed when every step
    /// ran or a stage stopped it (every goal reached), else interrupted (`signal` names
    /// the signal, if one came), then `summary.json` and the move into place. Returns the
    /// summary and where the directory went.
    pub fn finish(
        &mut self,
        sim: &mut Simulation,
        signal: Option<i32>,
    ) -> PyResult<(RunSummary, PathBuf)> {
        let Stage::Open(_) = self.stage else {
            return Err(self.closed_error("finish()"));
        };
        if self.campaign_run && !sim.ended() {
            let reason = format!(
                "finish() came at step {} of {}: a campaign run is complete only at the scenario's end (or where a stage stops it), so it is recorded as failed and the next pass redoes it",
                sim.world().resource::<swarmsim_api::SimClock>().step,
                sim.steps()
            );
            let kept = self.abandon(sim, &reason).unwrap_or_default();
            return Err(PyRuntimeError::new_err(format!("{reason}; {kept}")));
        }
        let Stage::Open(run) = std::mem::replace(&mut self.stage, Stage::Closed(None)) else {
            unreachable!("checked above");
        };
        let status = if sim.ended() {
            RunStatus::Completed
        } else {
            RunStatus::Interrupted
        };
        let stepped = without_panic(|| Ok(sim.finish_run(status)))?;
        let finished = run.end(sim, stepped, signal).map_err(run_error)?;
        let out = finished.out.expect("a run into a directory ends in one");
        self.stage = Stage::Closed(Some(out.clone()));
        Ok((finished.summary, out))
    }

    /// Gives the run up (`reason` says why): its records are closed and kept as
    /// `<target>.incomplete` without a summary, as for a run that failed. Returns the
    /// sentence saying where they are, or `None` when the run had ended already.
    pub fn abandon(&mut self, sim: &mut Simulation, reason: &str) -> Option<String> {
        let Stage::Open(run) = std::mem::replace(&mut self.stage, Stage::Closed(None)) else {
            return None;
        };
        run.abandon(sim, reason)
    }
}
