//! How [`run_scenario`](super::run_scenario) runs: threads, progress, checkpoints, signals.

use crate::sim::{Checkpoint, CheckpointPlan};

use super::InterruptSignal;

/// How to run one scenario.
#[derive(Clone, Copy, Debug, Default)]
pub struct RunOptions<'a> {
    /// Threads of the compute pool (`None`: every core); the pool is sized once per
    /// process, so later runs keep the first size.
    pub threads: Option<usize>,
    /// Show a progress bar on stderr.
    pub progress: bool,
    /// Say on stderr what the run directory, the checks and the checkpoints found (notes,
    /// warnings, checkpoint statistics, where an interrupted run went).
    pub announce: bool,
    /// Write trajectory and event records (and `scenario.toml`) into the run directory;
    /// without them it holds the summary and what the target's finish adds.
    pub records: bool,
    /// Checkpoints to write (into a run directory only).
    pub checkpoints: Option<&'a CheckpointPlan>,
    /// Continue from this checkpoint instead of starting at step 0.
    pub resume_from: Option<&'a Checkpoint>,
    /// The signals that stop the run at the next step boundary; `None` runs to the end.
    pub signals: Option<&'a InterruptSignal>,
}
