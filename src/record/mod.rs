//! Output: trajectory and event records (CSV or Parquet), exact-gap monitoring, traps,
//! and the summary.

#[cfg(feature = "parquet")]
mod columnar_row;
mod csv_sink;
#[cfg(feature = "parquet")]
mod event_columns;
mod event_log;
mod event_row;
#[cfg(feature = "parquet")]
mod float_encoding;
mod gap_monitor;
#[cfg(feature = "parquet")]
mod parquet_sink;
mod record_conversion;
mod record_format;
mod record_reader;
mod record_sink;
mod recording_plugin;
mod run_directory;
mod run_summary;
#[cfg(feature = "parquet")]
mod trajectory_columns;
mod trajectory_row;
mod trajectory_writer;
mod trap_detector;

#[cfg(feature = "parquet")]
pub use columnar_row::ColumnarRow;
pub use csv_sink::CsvSink;
pub use event_log::{EventLog, record_events};
pub use event_row::EventRow;
pub use gap_monitor::GapMonitor;
#[cfg(feature = "parquet")]
pub use parquet_sink::{ParquetSink, ROW_GROUP_ROWS};
pub use record_conversion::{ConvertedRecord, convert_run};
pub use record_format::RecordFormat;
pub use record_reader::{LocatedRow, RecordLocation, RecordReadError, RecordReader};
pub use record_sink::{RecordMetadata, RecordRow, RecordSink, RecordWriteError, create_sink};
pub use recording_plugin::{RecordingPlugin, finish_records};
pub use run_directory::{
    Resumable, RunDirectory, RunDirectoryError, find_resumable, incomplete_path,
};
pub use run_summary::{
    ArenaRecord, CollisionCounts, RunStatus, RunSummary, TrappedReport, TrappedRobot,
};
pub use trajectory_row::TrajectoryRow;
pub use trajectory_writer::{TrajectoryWriter, record_trajectory, step_time};
pub use trap_detector::{TrapDetector, snapshot_for_traps};
