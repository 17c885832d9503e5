//! Output: trajectory and event records (CSV or Parquet), exact-gap monitoring, traps,
//! and the summary.

#[cfg(feature = "parquet")]
mod columnar_row;
mod create_sink;
mod csv_sink;
#[cfg(feature = "parquet")]
mod event_columns;
mod event_log;
mod event_row;
#[cfg(feature = "parquet")]
mod float_encoding;
#[cfg(feature = "parquet")]
mod goal_columns;
mod goal_table;
mod lock_file;
#[cfg(feature = "parquet")]
mod pandas_dtypes;
#[cfg(feature = "parquet")]
mod parquet_sink;
mod record_conversion;
mod record_reader;
mod record_sink;
mod recording_plugin;
mod robot_table;
mod run_directory;
#[cfg(feature = "parquet")]
mod trajectory_columns;
mod trajectory_row;
mod trajectory_writer;
mod trap_detector;

pub use crate::model::RecordFormat;
pub use crate::model::{
    ArenaRecord, CollisionCounts, RunStatus, RunSummary, TrappedReport, TrappedRobot,
};
pub use crate::sensing::GapMonitor;
#[cfg(feature = "parquet")]
pub use columnar_row::ColumnarRow;
pub use create_sink::{create_sink, create_sink_with_columns};
pub use csv_sink::CsvSink;
pub use event_log::{EventLog, GroupCollisions, record_events};
pub use event_row::EventRow;
pub use goal_table::{finish_goal_table, read_goal_table, write_goal_table};
pub use lock_file::{LockError, LockFile, LockMode};
#[cfg(feature = "parquet")]
pub use pandas_dtypes::pandas_dtypes;
#[cfg(feature = "parquet")]
pub use parquet_sink::{ParquetSink, ROW_GROUP_ROWS};
pub use record_conversion::{ConvertedRecord, convert_run};
pub use record_reader::{LocatedRow, RecordLocation, RecordReadError, RecordReader};
pub use record_sink::{RecordMetadata, RecordRow, RecordSink, RecordWriteError};
pub use recording_plugin::{RecordingPlugin, finish_records};
pub use robot_table::{ROBOT_TABLE_FILE, RobotTableRow, robot_table, write_robot_table};
pub use run_directory::{
    CHECKPOINT_FILE, OUTCOME_FILE, Resumable, RunDirectory, RunDirectoryError, find_resumable,
    incomplete_path,
};
pub use trajectory_row::TrajectoryRow;
pub use trajectory_writer::{TrajectoryWriter, record_trajectory, step_time};
pub use trap_detector::{TrapDetector, snapshot_for_traps};
