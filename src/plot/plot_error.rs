//! Why a run directory could not be read or a figure could not be drawn.

use std::path::PathBuf;

/// An error of `swarmsim plot` or `swarmsim replay`, naming the file involved.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// A file of the run directory is missing or unreadable.
    #[error("cannot read {path}: {message}")]
    Read {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// A file of the run directory has content that does not fit its format.
    #[error("{path}, line {line}: {message}")]
    Format {
        /// The file.
        path: PathBuf,
        /// Line number from 1 (the header is line 1).
        line: u64,
        /// What is wrong.
        message: String,
    },
    /// A table was read, but the rows asked for are not there (a filter matching
    /// nothing, no completed run, a metric no run has).
    #[error("{path}: {message}")]
    NoRows {
        /// The table.
        path: PathBuf,
        /// What matched nothing.
        message: String,
    },
    /// A trajectory or event record is unreadable or has a row that does not fit.
    #[error(transparent)]
    Record(#[from] crate::record::RecordReadError),
    /// The `--robots` list is malformed or names robots the run does not have.
    #[error("--robots: {0}")]
    Selection(String),
    /// The figure could not be drawn or written.
    #[error("cannot draw {path}: {message}")]
    Draw {
        /// The figure file.
        path: PathBuf,
        /// The backend's message.
        message: String,
    },
    /// An output file could not be written.
    #[error("cannot write {path}: {message}")]
    Write {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}
