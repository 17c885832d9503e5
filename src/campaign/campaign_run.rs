//! One run of a planned campaign, ready to be stepped: its id, seed, resolved scenario
//! and run directory, and the files that say how it ended (`scenario.toml` and
//! `run.json`). `swarmsim sweep` steps it with the run loop; a caller that steps it
//! itself (a controller in Python) gets the same directory, which `sweep merge` reads.

use std::path::{Path, PathBuf};

use super::campaign_file::CampaignOutput;
use super::campaign_plan::{CampaignPlan, RunSpec};
use super::run_outcome::{COMPLETED, FAILED, OUTCOME_FILE, RunOutcome, spec_hash};
use crate::record::RunSummary;
use crate::run::{FinishFiles, OpenDirectory, OutputTarget};
use crate::scenario::{Scenario, ScenarioError};

/// A run of a campaign and where it goes.
#[derive(Debug, Clone)]
pub struct CampaignRun {
    /// The run id (`r00042`), its directory's name under `runs/`.
    pub id: String,
    /// The run's design entry.
    pub spec: RunSpec,
    /// The resolved scenario text (axis values, `[output]` choices and seed applied).
    pub text: String,
    /// The directory the run ends up in.
    pub dir: PathBuf,
    output: CampaignOutput,
}

impl CampaignRun {
    /// Run `spec` of `plan`, into `runs` (the campaign's `runs/` directory).
    pub fn of(plan: &CampaignPlan, spec: &RunSpec, runs: &Path) -> Self {
        let id = plan.run_id(spec.index);
        Self {
            dir: runs.join(&id),
            id,
            spec: *spec,
            text: plan.scenario_text(spec),
            output: plan.campaign.file.output,
        }
    }

    /// Parses and validates the run's scenario (the plan checked every point already).
    pub fn scenario(&self, plan: &CampaignPlan) -> Result<Scenario, ScenarioError> {
        plan.scenario(&self.spec)
    }

    /// Whether the run writes records (the campaign keeps trajectories or events): without
    /// them its directory holds only the summary and the files that say how it ended.
    pub fn records(&self) -> bool {
        self.output.trajectory || self.output.events
    }

    /// The run's `run.json`: completed, or failed with `error`.
    fn outcome(&self, error: Option<String>) -> RunOutcome {
        RunOutcome {
            run: self.id.clone(),
            index: self.spec.index,
            seed: self.spec.seed,
            spec_hash: spec_hash(&self.text),
            status: (if error.is_none() { COMPLETED } else { FAILED }).into(),
            error,
        }
    }

    /// Writes the run's own files into its staging directory `dir` just before the move
    /// into place: `scenario.toml` (when the campaign keeps it) for a run that ended,
    /// and `run.json` either way.
    fn write_finish_files(
        &self,
        dir: &Path,
        result: Result<&RunSummary, &str>,
    ) -> Result<(), String> {
        let write = |name: &str, bytes: &[u8]| {
            std::fs::write(dir.join(name), bytes).map_err(|e| format!("cannot write {name}: {e}"))
        };
        if result.is_ok() && self.output.scenario {
            write("scenario.toml", self.text.as_bytes())?;
        }
        let json = serde_json::to_string_pretty(&self.outcome(result.err().map(str::to_string)))
            .map_err(|e| e.to_string())?;
        write(OUTCOME_FILE, (json + "\n").as_bytes())
    }

    /// Where the run goes: its directory, replacing what is there (a sweep removed stale
    /// staging beside it already), with its own files written at the end, including a
    /// failure's.
    pub fn target(&self) -> OutputTarget<'static> {
        let run = self.clone();
        let finish: Box<FinishFiles<'static>> =
            Box::new(move |dir, result| run.write_finish_files(dir, result));
        OutputTarget::Directory {
            open: OpenDirectory::CampaignRun {
                target: self.dir.clone(),
            },
            finish: Some(finish),
        }
    }

    /// Records a run that could not even be built (its scenario failed to validate): its
    /// directory holds only `run.json`, saying why.
    pub fn record_failure(&self, message: &str) -> Result<(), String> {
        let directory =
            crate::record::RunDirectory::create(&self.dir, true).map_err(|e| e.to_string())?;
        self.write_finish_files(directory.path(), Err(message))?;
        directory
            .commit()
            .map(|_| ())
            .map_err(|e| format!("cannot move run {} into place: {e}", self.id))
    }

    /// Whether the run finished before with the same resolved scenario: its `run.json`
    /// says completed with this spec hash and its summary parses.
    pub fn is_complete(&self) -> bool {
        let Ok(text) = std::fs::read_to_string(self.dir.join(OUTCOME_FILE)) else {
            return false;
        };
        let Ok(outcome) = serde_json::from_str::<RunOutcome>(&text) else {
            return false;
        };
        outcome.status == COMPLETED
            && outcome.spec_hash == spec_hash(&self.text)
            && super::run_outcome::read_run_summary(&self.dir).is_some()
    }
}
