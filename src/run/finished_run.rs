//! What [`run_scenario`](super::run_scenario) returns for a run that ended.

use std::path::PathBuf;

use crate::record::RunSummary;

/// A run that ended: completed, or interrupted by a signal with its output kept.
#[derive(Debug)]
pub struct FinishedRun {
    /// The summary, as written to `summary.json` (warnings and expectations included).
    pub summary: RunSummary,
    /// Where the run directory ended up (the target, or `<target>.interrupted`); `None`
    /// for a run into memory.
    pub out: Option<PathBuf>,
    /// The signal that interrupted the run, if one did.
    pub interrupted: Option<i32>,
}
