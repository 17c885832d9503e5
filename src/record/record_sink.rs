//! Where recorded rows go: one trait, implemented for CSV and Parquet and chosen by
//! the record format in `create_sink`. The recording systems produce each row once and
//! hand it to a sink.

use std::path::{Path, PathBuf};

use serde::Serialize;
use swarmsim_api::snapshot::OutputPosition;

/// Provenance written into formats that carry metadata (Parquet key-value metadata).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RecordMetadata {
    /// Scenario name.
    pub scenario: String,
    /// The seed the run used.
    pub seed: u64,
    /// The swarmsim version that produced the rows.
    pub swarmsim_version: String,
}

impl RecordMetadata {
    /// The `(key, value)` pairs, with the keys `summary.json` uses.
    pub fn pairs(&self) -> [(&'static str, String); 3] {
        [
            ("scenario", self.scenario.clone()),
            ("seed", self.seed.to_string()),
            ("swarmsim_version", self.swarmsim_version.clone()),
        ]
    }
}

/// A record file could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {path}: {message}")]
pub struct RecordWriteError {
    /// The file.
    pub path: PathBuf,
    /// What failed.
    pub message: String,
}

impl RecordWriteError {
    /// An error about `path`.
    pub fn new(path: &Path, message: impl std::fmt::Display) -> Self {
        Self {
            path: path.to_path_buf(),
            message: message.to_string(),
        }
    }
}

/// A destination for rows of type `R`, written in the order given.
pub trait RecordSink<R>: Send + Sync {
    /// Appends `rows`.
    fn write(&mut self, rows: &[R]) -> Result<(), RecordWriteError>;

    /// Appends `rows`, which the sink may take instead of copying (a Parquet sink hands
    /// them to its writer thread); `rows` is left empty, possibly another buffer.
    fn write_owned(&mut self, rows: &mut Vec<R>) -> Result<(), RecordWriteError> {
        self.write(rows)?;
        rows.clear();
        Ok(())
    }

    /// Writes everything buffered and closes the file (for Parquet, the footer that
    /// makes it readable). Later calls do nothing.
    fn finish(&mut self) -> Result<(), RecordWriteError>;

    /// Flushes and returns how far the file has been written, for a checkpoint; `None`
    /// for a format that cannot be continued after a resume (Parquet: its footer is
    /// written once, at the end).
    fn position(&mut self) -> Result<Option<OutputPosition>, RecordWriteError> {
        Ok(None)
    }

    /// Continues the file at `path` (the resumed run's copy of this record) from a
    /// checkpoint's `position`, cut back to it.
    fn resume(&mut self, path: &Path, position: &OutputPosition) -> Result<(), String> {
        let _ = (path, position);
        Err("this record format cannot be continued from a checkpoint".to_string())
    }
}

/// The columnar form a row needs when Parquet is built in.
#[cfg(feature = "parquet")]
pub use super::columnar_row::ColumnarRow as ColumnarWhenEnabled;

/// Without the `parquet` feature, rows need no columnar form.
#[cfg(not(feature = "parquet"))]
pub trait ColumnarWhenEnabled {}
#[cfg(not(feature = "parquet"))]
impl<T> ColumnarWhenEnabled for T {}

/// A row type the record files hold: its file stem and columns, and (with Parquet) its
/// typed columnar form.
pub trait RecordRow:
    Serialize
    + serde::de::DeserializeOwned
    + ColumnarWhenEnabled
    + Clone
    + PartialEq
    + Send
    + Sync
    + 'static
{
    /// File stem: `<stem>.csv`, `<stem>.parquet`.
    const STEM: &'static str;
    /// Column names, in file order, of a file whose rows carry no optional column.
    const COLUMNS: &'static [&'static str];
    /// Columns written after [`COLUMNS`](Self::COLUMNS) only in a file that has them
    /// (the trajectory's `theta`, when some robot has a heading), so a file without them
    /// is the one written before they existed. A row of such a file may still have no
    /// value in them: an empty CSV field, a Parquet null.
    const OPTIONAL_COLUMNS: &'static [&'static str] = &[];

    /// Writes this row as one CSV record of a file that does (`optional`) or does not
    /// have the optional columns: in one that does, a row without their values ends in
    /// empty fields, so every line has the header's fields.
    fn write_csv<W: std::io::Write>(
        &self,
        writer: &mut csv::Writer<W>,
        optional: bool,
    ) -> csv::Result<()> {
        let _ = optional;
        writer.serialize(self)
    }

    /// The columns of a file whose rows do (`optional`) or do not carry the optional
    /// columns.
    fn columns(optional: bool) -> Vec<&'static str> {
        let mut columns = Self::COLUMNS.to_vec();
        if optional {
            columns.extend_from_slice(Self::OPTIONAL_COLUMNS);
        }
        columns
    }

    /// The first floating-point value that is not finite, with its column name: the
    /// simulator never writes one.
    fn first_non_finite(&self) -> Option<(&'static str, f64)>;
}

impl RecordRow for super::TrajectoryRow {
    const STEM: &'static str = super::TrajectoryRow::STEM;
    const COLUMNS: &'static [&'static str] = &super::TrajectoryRow::COLUMNS;
    const OPTIONAL_COLUMNS: &'static [&'static str] = &[super::TrajectoryRow::THETA];

    fn write_csv<W: std::io::Write>(
        &self,
        writer: &mut csv::Writer<W>,
        optional: bool,
    ) -> csv::Result<()> {
        // A row without a heading skips its `theta` field; in a file with the column it
        // gets an empty one after its own ten.
        if optional && self.theta.is_none() {
            writer.serialize((self, None::<f64>))
        } else {
            writer.serialize(self)
        }
    }

    fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        self.named_floats()
            .into_iter()
            .find(|(_, v)| !v.is_finite())
    }
}

impl RecordRow for super::EventRow {
    const STEM: &'static str = super::EventRow::STEM;
    const COLUMNS: &'static [&'static str] = &super::EventRow::COLUMNS;

    fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        self.named_floats()
            .into_iter()
            .find(|(_, v)| !v.is_finite())
    }
}
