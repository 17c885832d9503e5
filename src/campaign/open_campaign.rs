//! A campaign directory opened for its runs, as every sweep opens it: `runs/` made, the
//! campaign locked, another campaign's directory refused, the manifest written, and the
//! staging left by a killed sweep removed. `swarmsim sweep` runs the pending runs with
//! its worker pool; a caller that steps runs itself (Python) runs them one by one.

use std::path::{Path, PathBuf};

use super::campaign_error::CampaignError;
use super::campaign_lock::{CampaignLock, lock_campaign};
use super::campaign_manifest::{CampaignManifest, MANIFEST_FILE};
use super::campaign_plan::{CampaignPlan, RunSpec};
use super::campaign_run::CampaignRun;
use super::shard::Shard;
use super::sweep_runner::runs_dir;

/// A campaign directory locked for a sweep, until dropped.
#[derive(Debug)]
pub struct OpenCampaign {
    _lock: CampaignLock,
    /// The `runs/` directory.
    pub runs: PathBuf,
    /// The runs of the shard (every run without one), in index order.
    pub selected: Vec<RunSpec>,
    /// Those of them not complete with the same spec (all of them with `force`).
    pub pending: Vec<RunSpec>,
}

/// Opens `out` for `plan`'s runs of `shard` (every run without one). Refuses a directory
/// holding another campaign unless `force`, which also makes every run pending.
pub fn open_campaign(
    plan: &CampaignPlan,
    out: &Path,
    shard: Option<Shard>,
    force: bool,
) -> Result<OpenCampaign, CampaignError> {
    let runs = runs_dir(out);
    std::fs::create_dir_all(&runs)
        .map_err(|e| CampaignError::Io(format!("cannot create {}: {e}", runs.display())))?;
    let lock = lock_campaign(out, shard)?;
    let mut manifest = CampaignManifest::of(plan);
    if !force {
        refuse_another_campaign(out, &manifest)?;
    }
    manifest.shards = shard.map(|s| s.count);
    manifest.write(out)?;
    let selected: Vec<RunSpec> = plan
        .runs
        .iter()
        .filter(|r| shard.is_none_or(|s| s.contains(r.index)))
        .copied()
        .collect();
    remove_stale_staging(plan, &runs, &selected);
    let pending = selected
        .iter()
        .filter(|r| force || !CampaignRun::of(plan, r, &runs).is_complete())
        .copied()
        .collect();
    Ok(OpenCampaign {
        _lock: lock,
        runs,
        selected,
        pending,
    })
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
