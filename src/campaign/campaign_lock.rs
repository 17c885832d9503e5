//! The lock a sweep holds on its campaign directory, so that two sweeps of the same runs
//! never write into one directory at once (each would redo the other's runs and remove
//! its staging directories). Shards of one campaign may run at once: each shard holds
//! `.sweep.lock` shared and its own `.sweep-shard-<i>-of-<n>.lock` exclusively, while
//! a whole (unsharded) sweep holds `.sweep.lock` exclusively.

use std::path::Path;

use super::campaign_error::CampaignError;
use super::shard::Shard;
use crate::record::{LockError, LockFile, LockMode};

/// The locks of one sweep, held until dropped.
#[derive(Debug)]
pub struct CampaignLock {
    _campaign: LockFile,
    _shard: Option<LockFile>,
}

/// Locks the campaign directory `out` (which must exist) for a sweep of `shard`, or of
/// every run; refuses, naming the holder's process id, when another sweep holds it.
pub fn lock_campaign(out: &Path, shard: Option<Shard>) -> Result<CampaignLock, CampaignError> {
    let refused = |what: String, error: LockError| match error {
        LockError::Held { pid } => CampaignError::Io(format!(
            "campaign directory {} is in use by {what} (PID {pid}); wait for it to finish, or sweep into another --out",
            out.display()
        )),
        LockError::Io(e) => CampaignError::Io(format!(
            "cannot lock campaign directory {}: {e}",
            out.display()
        )),
    };
    let path = out.join(".sweep.lock");
    let Some(shard) = shard else {
        let campaign = LockFile::take(&path, LockMode::Exclusive)
            .map_err(|e| refused("another sweep".into(), e))?;
        return Ok(CampaignLock {
            _campaign: campaign,
            _shard: None,
        });
    };
    let campaign = LockFile::take(&path, LockMode::Shared)
        .map_err(|e| refused("a sweep of every run (no --shard)".into(), e))?;
    let name = format!(".sweep-shard-{}-of-{}.lock", shard.index, shard.count);
    let own = LockFile::take(&out.join(name), LockMode::Exclusive).map_err(|e| {
        refused(
            format!("another sweep of shard {}/{}", shard.index, shard.count),
            e,
        )
    })?;
    Ok(CampaignLock {
        _campaign: campaign,
        _shard: Some(own),
    })
}
