//! Output: trajectory and event files, exact-gap monitoring, traps, and the summary.

mod event_log;
mod gap_monitor;
mod recording_plugin;
mod run_directory;
mod run_summary;
mod trajectory_writer;
mod trap_detector;

pub use event_log::{EventLog, record_events};
pub use gap_monitor::GapMonitor;
pub use recording_plugin::RecordingPlugin;
pub use run_directory::{Resumable, RunDirectory, RunDirectoryError, find_resumable};
pub use run_summary::{
    ArenaRecord, CollisionCounts, RunStatus, RunSummary, TrappedReport, TrappedRobot,
};
pub use trajectory_writer::{TrajectoryRow, TrajectoryWriter, record_trajectory, step_time};
pub use trap_detector::{TrapDetector, snapshot_for_traps};
