//! Why a run did not end with a summary.

use crate::sim::SimError;

/// Why a run failed.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The simulation could not be built.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The run directory could not be prepared, written or moved into place.
    #[error("{0}")]
    Directory(String),
    /// The run stopped during its steps (a failure or a panic); what it recorded was
    /// closed and kept (`kept` says where, or why it could not be).
    #[error("{source}\n{kept}")]
    Stopped {
        /// Why the run stopped.
        source: SimError,
        /// Where the rows recorded before the failure are, as a sentence.
        kept: String,
    },
}
