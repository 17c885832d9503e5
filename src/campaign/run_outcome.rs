//! `runs/<id>/run.json`: how a run ended, and the spec it ran, for resuming.

use serde::{Deserialize, Serialize};

/// A run's `run.json`.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
pub struct RunOutcome {
    /// Run id.
    pub run: String,
    /// Index in the design.
    pub index: u64,
    /// Scenario seed.
    pub seed: u64,
    /// xxHash64 of the resolved scenario text (which holds the seed), in hex.
    pub spec_hash: String,
    /// `completed` or `failed`.
    pub status: String,
    /// Why it failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

pub use crate::record::OUTCOME_FILE;

/// Status of a run that finished.
pub const COMPLETED: &str = "completed";
/// Status of a run that failed.
pub const FAILED: &str = "failed";

/// The spec hash of a run's resolved scenario text.
pub fn spec_hash(scenario_text: &str) -> String {
    format!(
        "{:016x}",
        twox_hash::XxHash64::oneshot(0, scenario_text.as_bytes())
    )
}

/// The `summary.json` of run directory `dir`, if it parses as a JSON object: a run
/// without one (cut short by a full disk, edited by hand) is unfinished, redone by the
/// next sweep and missing from a merge.
pub(crate) fn read_run_summary(dir: &std::path::Path) -> Option<serde_json::Value> {
    let text = std::fs::read_to_string(dir.join("summary.json")).ok()?;
    serde_json::from_str::<serde_json::Value>(&text)
        .ok()
        .filter(serde_json::Value::is_object)
}
