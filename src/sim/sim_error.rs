//! Why a simulation could not be built or run.

use crate::scenario::ScenarioError;

/// A failure to build or run a simulation.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// The scenario is invalid (including plugin configuration).
    #[error("{0}")]
    Scenario(Box<ScenarioError>),
    /// Output files could not be written.
    #[error("cannot write output: {0}")]
    Output(String),
    /// The run stopped (for example on a non-finite state).
    #[error("{0}")]
    Run(String),
    /// A checkpoint could not be written or restored.
    #[error("{0}")]
    Checkpoint(String),
}

impl From<ScenarioError> for SimError {
    fn from(e: ScenarioError) -> Self {
        SimError::Scenario(Box::new(e))
    }
}
