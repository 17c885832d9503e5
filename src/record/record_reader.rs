//! Rows read back from a record file of either format, streamed, each with where it
//! came from so errors can point at it.

use std::fs::File;
use std::path::{Path, PathBuf};

use super::record_sink::RecordRow;
use crate::model::RecordFormat;

/// Where a row sits in its file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RecordLocation {
    /// A CSV line, from 1 (the header is line 1).
    Line(u64),
    /// A Parquet row, from 1.
    Row(u64),
}

impl std::fmt::Display for RecordLocation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RecordLocation::Line(n) => write!(f, "line {n}"),
            RecordLocation::Row(n) => write!(f, "row {n}"),
        }
    }
}

/// A record file could not be read, or a row of it does not fit.
#[derive(Debug, thiserror::Error)]
pub struct RecordReadError {
    /// The file.
    pub path: PathBuf,
    /// The row at fault, when the problem is in one.
    pub location: Option<RecordLocation>,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for RecordReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.location {
            Some(location) => write!(f, "{}, {location}: {}", self.path.display(), self.message),
            None => write!(f, "cannot read {}: {}", self.path.display(), self.message),
        }
    }
}

impl RecordReadError {
    /// An error about `path`, at `location` if known.
    pub fn new(
        path: &Path,
        location: Option<RecordLocation>,
        message: impl std::fmt::Display,
    ) -> Self {
        Self {
            path: path.to_path_buf(),
            location,
            message: message.to_string(),
        }
    }
}

/// One row and where it is.
pub type LocatedRow<R> = (RecordLocation, R);

/// The rows of one record file, in file order.
pub struct RecordReader<R> {
    path: PathBuf,
    source: Source,
    /// Rows of the Parquet batch being handed out, and the number of the next one.
    #[cfg_attr(
        not(feature = "parquet"),
        expect(dead_code, reason = "only Parquet files are read in batches")
    )]
    decoded: std::vec::IntoIter<R>,
    #[cfg_attr(
        not(feature = "parquet"),
        expect(dead_code, reason = "only Parquet files are read in batches")
    )]
    next_row: u64,
}

enum Source {
    Csv {
        reader: csv::Reader<File>,
        header: csv::StringRecord,
        record: csv::StringRecord,
    },
    #[cfg(feature = "parquet")]
    Parquet {
        batches: parquet::arrow::arrow_reader::ParquetRecordBatchReader,
    },
    Done,
}

impl<R: RecordRow> RecordReader<R> {
    /// The record `R::STEM` of `dir` in whichever format it was written, or `None` when
    /// the directory has none.
    pub fn find(dir: &Path) -> Result<Option<Self>, RecordReadError> {
        RecordFormat::find(dir, R::STEM)
            .map(|(path, format)| Self::open(&path, format))
            .transpose()
    }

    /// Opens `path`, written in `format`.
    pub fn open(path: &Path, format: RecordFormat) -> Result<Self, RecordReadError> {
        let error = |e: &dyn std::fmt::Display| RecordReadError::new(path, None, e);
        let source = match format {
            RecordFormat::Csv => {
                let mut reader = csv::ReaderBuilder::new()
                    .trim(csv::Trim::All)
                    .from_path(path)
                    .map_err(|e| error(&e))?;
                let header = reader.headers().map_err(|e| error(&e))?.clone();
                Source::Csv {
                    reader,
                    header,
                    record: csv::StringRecord::new(),
                }
            }
            #[cfg(feature = "parquet")]
            RecordFormat::Parquet => {
                let file = File::open(path).map_err(|e| error(&e))?;
                let batches =
                    parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(file)
                        .map_err(|e| error(&e))?
                        .with_batch_size(1 << 16)
                        .build()
                        .map_err(|e| error(&e))?;
                Source::Parquet { batches }
            }
            #[cfg(not(feature = "parquet"))]
            RecordFormat::Parquet => {
                return Err(error(&crate::model::PARQUET_UNAVAILABLE));
            }
        };
        Ok(Self {
            path: path.to_path_buf(),
            source,
            decoded: Vec::new().into_iter(),
            next_row: 1,
        })
    }

    /// The file being read.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Whether the file has [`RecordRow::OPTIONAL_COLUMNS`] (a trajectory's `theta`):
    /// its CSV header or Parquet schema names them, whether or not its rows hold values.
    pub fn has_optional_columns(&self) -> bool {
        let named = |has: &dyn Fn(&str) -> bool| {
            !R::OPTIONAL_COLUMNS.is_empty() && R::OPTIONAL_COLUMNS.iter().all(|c| has(c))
        };
        match &self.source {
            Source::Csv { header, .. } => named(&|c| header.iter().any(|h| h == c)),
            #[cfg(feature = "parquet")]
            Source::Parquet { batches } => {
                use arrow_array::RecordBatchReader;
                let schema = batches.schema();
                named(&|c| schema.column_with_name(c).is_some())
            }
            Source::Done => false,
        }
    }

    fn next_row(&mut self) -> Option<Result<LocatedRow<R>, RecordReadError>> {
        let path = &self.path;
        match &mut self.source {
            Source::Csv {
                reader,
                header,
                record,
            } => loop {
                match reader.read_record(record) {
                    Ok(false) => return None,
                    Ok(true) => {}
                    Err(e) => return Some(Err(RecordReadError::new(path, None, e))),
                }
                let line = RecordLocation::Line(record.position().map_or(0, |p| p.line()));
                // A line repeating the header is skipped: event logs of earlier versions
                // wrote it twice, and such files should still read.
                if *record == *header {
                    continue;
                }
                return Some(
                    record
                        .deserialize::<R>(Some(&*header))
                        .map(|row| (line, row))
                        .map_err(|e| RecordReadError::new(path, Some(line), e)),
                );
            },
            #[cfg(feature = "parquet")]
            Source::Parquet { batches } => loop {
                if let Some(row) = self.decoded.next() {
                    let location = RecordLocation::Row(self.next_row);
                    self.next_row += 1;
                    return Some(Ok((location, row)));
                }
                let batch = match batches.next()? {
                    Ok(batch) => batch,
                    Err(e) => return Some(Err(RecordReadError::new(path, None, e))),
                };
                match R::from_batch(&batch) {
                    Ok(rows) => self.decoded = rows.into_iter(),
                    Err(message) => {
                        let location = Some(RecordLocation::Row(self.next_row));
                        return Some(Err(RecordReadError::new(path, location, message)));
                    }
                }
            },
            Source::Done => None,
        }
    }
}

impl<R: RecordRow> Iterator for RecordReader<R> {
    type Item = Result<LocatedRow<R>, RecordReadError>;

    fn next(&mut self) -> Option<Self::Item> {
        let next = self.next_row();
        if matches!(next, Some(Err(_))) {
            // One error ends the file: what follows cannot be trusted to line up.
            self.source = Source::Done;
        }
        next
    }
}
