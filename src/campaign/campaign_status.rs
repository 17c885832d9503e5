//! `swarmsim sweep status DIR`: how far a campaign directory has come, from its
//! manifest and its run directories alone, so it works while shards are still writing.

use std::collections::HashSet;
use std::path::Path;

use super::campaign_error::CampaignError;
use super::campaign_manifest::CampaignManifest;
use super::run_outcome::{COMPLETED, OUTCOME_FILE, RunOutcome};
use super::sweep_runner::runs_dir;

/// Counts of runs in each state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct StatusCounts {
    /// Runs in this group.
    pub runs: usize,
    /// Finished with a summary.
    pub done: usize,
    /// Finished with an error.
    pub failed: usize,
    /// A staging directory is there: running now, or left by a killed shard.
    pub running: usize,
    /// Nothing there yet.
    pub missing: usize,
}

impl StatusCounts {
    fn add(&mut self, state: RunState) {
        self.runs += 1;
        match state {
            RunState::Done => self.done += 1,
            RunState::Failed => self.failed += 1,
            RunState::Running => self.running += 1,
            RunState::Missing => self.missing += 1,
        }
    }
}

/// Where one run stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum RunState {
    Done,
    Failed,
    Running,
    Missing,
}

/// The status of a campaign directory, overall and per shard.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CampaignStatus {
    /// Every run.
    pub total: StatusCounts,
    /// Shard `i` of `shards.len()`: the runs whose index is `i` mod the count.
    pub shards: Vec<StatusCounts>,
}

/// Reads the status of campaign directory `dir`, counting shards of `shards` runs each
/// (the count the last sharded sweep recorded in the manifest when `None`, else 1).
pub fn campaign_status(dir: &Path, shards: Option<u64>) -> Result<CampaignStatus, CampaignError> {
    let manifest = CampaignManifest::read(dir)?;
    let count = shards.or(manifest.shards).unwrap_or(1);
    if count == 0 {
        return Err(CampaignError::Argument(
            "--shards must be at least 1".into(),
        ));
    }
    let runs = runs_dir(dir);
    let staging: HashSet<String> = std::fs::read_dir(&runs)
        .map(|entries| {
            entries
                .flatten()
                .filter_map(|e| {
                    let name = e.file_name().to_string_lossy().into_owned();
                    let id = name.strip_prefix('.')?.split_once(".partial-")?.0;
                    Some(id.to_string())
                })
                .collect()
        })
        .unwrap_or_default();
    let mut status = CampaignStatus {
        total: StatusCounts::default(),
        shards: vec![StatusCounts::default(); count as usize],
    };
    for run in &manifest.runs {
        let outcome = std::fs::read_to_string(runs.join(&run.run).join(OUTCOME_FILE))
            .ok()
            .and_then(|text| serde_json::from_str::<RunOutcome>(&text).ok());
        let state = match outcome {
            Some(o) if o.status == COMPLETED => RunState::Done,
            Some(_) => RunState::Failed,
            None if staging.contains(&run.run) => RunState::Running,
            None => RunState::Missing,
        };
        status.total.add(state);
        status.shards[(run.index % count) as usize].add(state);
    }
    Ok(status)
}

/// One line of counts: `8 runs: 4 done, 0 failed, 1 running, 3 missing`.
pub fn status_line(counts: &StatusCounts) -> String {
    format!(
        "{} runs: {} done, {} failed, {} running, {} missing",
        counts.runs, counts.done, counts.failed, counts.running, counts.missing
    )
}
