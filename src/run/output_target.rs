//! Where [`run_scenario`](super::run_scenario) puts a run.

use std::path::{Path, PathBuf};

use crate::record::{Resumable, RunSummary};

/// Adds a run's own files to its staging directory just before the move into place: the
/// summary when the run ended, its error when it failed.
pub type FinishFiles<'a> =
    dyn Fn(&Path, Result<&RunSummary, &str>) -> Result<(), String> + Send + Sync + 'a;

/// The run directory to write.
#[derive(Debug)]
pub enum OpenDirectory {
    /// A new run into `target` (refused when non-empty unless `force`).
    Create {
        /// The directory the run ends up in.
        target: PathBuf,
        /// Replace a non-empty target.
        force: bool,
        /// The files the run reads (its scenario): a target holding one is refused,
        /// even with `force`.
        inputs: Vec<PathBuf>,
    },
    /// A campaign run into `target`, replacing what is there: its sweep removed the stale
    /// staging directories beside it already, and it reads no file (the campaign read
    /// its scenario into the plan).
    CampaignRun {
        /// The directory the run ends up in.
        target: PathBuf,
    },
    /// A run being resumed, from the directory holding its checkpoint.
    Adopt {
        /// The checkpoint's directory and the target it belongs to.
        resumable: Resumable,
        /// Replace a non-empty target.
        force: bool,
        /// The files the run reads, refused as for [`OpenDirectory::Create`].
        inputs: Vec<PathBuf>,
    },
}

/// Where a run's output goes.
pub enum OutputTarget<'a> {
    /// Nowhere: the run writes no file and only returns its summary.
    Memory,
    /// A run directory, staged beside the target, locked, and moved into place when the
    /// run ends.
    Directory {
        /// Which directory.
        open: OpenDirectory,
        /// Without it, a run that fails is kept as `<target>.incomplete` without a
        /// summary; with it, `finish` records the failure and the directory is moved into
        /// place like any other (a campaign's run directories say how each run ended).
        finish: Option<Box<FinishFiles<'a>>>,
    },
}
