//! Rows as CSV: a header line, then one line per row, floats in shortest round-trip form
//! (the `csv` crate formats them with `ryu`), empty fields for absent values.

use std::fs::File;
use std::io::BufWriter;
use std::marker::PhantomData;
use std::path::{Path, PathBuf};

use swarmsim_api::snapshot::{OutputPosition, csv_position, reopen_csv};

use super::record_sink::{RecordRow, RecordSink, RecordWriteError};

/// Write buffer (bytes): rows of every robot go out in large writes.
const BUFFER_BYTES: usize = 1 << 20;

/// A CSV file of `R` rows.
pub struct CsvSink<R> {
    path: PathBuf,
    writer: Option<csv::Writer<BufWriter<File>>>,
    /// Rows written so far, header not counted (a checkpoint records it).
    written: u64,
    /// Whether the header has [`RecordRow::OPTIONAL_COLUMNS`].
    optional: bool,
    rows: PhantomData<fn(R)>,
}

impl<R: RecordRow> CsvSink<R> {
    /// Creates `path` with the header of rows without optional columns.
    pub fn create(path: &Path) -> Result<Self, RecordWriteError> {
        Self::create_with_columns(path, &R::columns(false))
    }

    /// Creates `path` with the header `columns`. The header is written explicitly so it
    /// is there even when no row is ever written.
    pub fn create_with_columns(path: &Path, columns: &[&str]) -> Result<Self, RecordWriteError> {
        let error = |e: &dyn std::fmt::Display| RecordWriteError::new(path, e);
        let file = File::create(path).map_err(|e| error(&e))?;
        let mut writer = csv::WriterBuilder::new()
            .has_headers(false)
            .from_writer(BufWriter::with_capacity(BUFFER_BYTES, file));
        writer.write_record(columns).map_err(|e| error(&e))?;
        Ok(Self {
            path: path.to_path_buf(),
            writer: Some(writer),
            written: 0,
            optional: columns.len() > R::COLUMNS.len(),
            rows: PhantomData,
        })
    }
}

impl<R: RecordRow> RecordSink<R> for CsvSink<R> {
    fn write(&mut self, rows: &[R]) -> Result<(), RecordWriteError> {
        let Some(writer) = &mut self.writer else {
            return Err(RecordWriteError::new(&self.path, "already finished"));
        };
        for row in rows {
            row.write_csv(writer, self.optional)
                .map_err(|e| RecordWriteError::new(&self.path, e))?;
        }
        self.written += rows.len() as u64;
        Ok(())
    }

    fn finish(&mut self) -> Result<(), RecordWriteError> {
        match self.writer.take() {
            Some(mut writer) => writer
                .flush()
                .map_err(|e| RecordWriteError::new(&self.path, e)),
            None => Ok(()),
        }
    }

    fn position(&mut self) -> Result<Option<OutputPosition>, RecordWriteError> {
        let Some(writer) = &mut self.writer else {
            return Err(RecordWriteError::new(&self.path, "already finished"));
        };
        csv_position(writer, self.written)
            .map(Some)
            .map_err(|e| RecordWriteError::new(&self.path, e))
    }

    fn resume(&mut self, path: &Path, position: &OutputPosition) -> Result<(), String> {
        self.writer = Some(reopen_csv(path, position, BUFFER_BYTES)?);
        self.path = path.to_path_buf();
        self.written = position.rows;
        Ok(())
    }
}
