//! The scenario model: plain types that several layers share, so that each sits below
//! every user. The record format, the noise parameters and per-robot noise draws, the
//! sensed gaps, the expectation conditions and outcomes, the check warnings and the run
//! summary (with its per-group entries) live here, with the helpers every core stage plugin shares; the modules that
//! once held the types re-export them at their old paths.

mod check_warning;
mod condition;
mod core_stage;
mod expectation;
mod group_summary;
mod measured_value;
mod nearest_gaps;
mod noise_params;
mod noise_streams;
mod range_error;
mod record_format;
mod robot_noise;
mod run_summary;
mod summary_keys;

pub use check_warning::{CheckWarning, WarningKind};
pub use condition::{Condition, ExactValue};
pub(crate) use core_stage::core_stage_identity;
pub use core_stage::refuse_stage_keys;
pub use expectation::{Expectation, ExpectationOutcome};
pub use group_summary::{
    GROUPS_SECTION, GroupCollisionCounts, GroupSummary, expectation_leaves, group_entry_keys,
    group_leaves,
};
pub use measured_value::{MeasuredValue, number_text};
pub use nearest_gaps::NearestGaps;
pub use noise_params::{NoiseParams, NoiseTable, SensorModel};
pub use noise_streams::NoiseStreams;
pub use range_error::{MIN_MEASURED_RANGE, RangeError, contact_key};
pub use record_format::{PARQUET_UNAVAILABLE, RecordFormat};
pub use robot_noise::{RobotNoise, normal_vector};
pub use run_summary::{
    ArenaRecord, CollisionCounts, RunStatus, RunSummary, TrappedReport, TrappedRobot,
};
pub use summary_keys::{SummaryKeys, core_summary_keys, is_testable};
