//! Rows as Parquet, streamed: rows are gathered on the simulation thread and turned into
//! Arrow batches, encoded and compressed on a writer thread, which flushes a row group to
//! disk every [`ROW_GROUP_ROWS`] rows, so memory stays bounded by one row group (and two
//! queued batches) whatever the length of the run. The footer is written by
//! [`RecordSink::finish`], or on drop when a run stops early.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{SyncSender, sync_channel};
use std::thread::JoinHandle;

use arrow_array::RecordBatch;
use parquet::arrow::ArrowWriter;
use parquet::basic::{Compression, ZstdLevel};
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;

use super::record_sink::{RecordMetadata, RecordRow, RecordSink, RecordWriteError};

/// Rows per row group: large enough for good compression and fast scans, small enough
/// that the group being encoded stays a few tens of megabytes.
pub const ROW_GROUP_ROWS: usize = 1 << 20;

/// Rows gathered before they are converted to one Arrow batch.
const BATCH_ROWS: usize = 1 << 16;

/// Batches that may wait for the writer thread before the simulation waits for it.
const QUEUED_BATCHES: usize = 2;

/// A Parquet file of `R` rows.
pub struct ParquetSink<R: RecordRow> {
    path: PathBuf,
    batches: Option<SyncSender<Vec<R>>>,
    writer: Option<JoinHandle<Result<(), String>>>,
    pending: Vec<R>,
}

impl<R: RecordRow> ParquetSink<R> {
    /// Creates `path`; `metadata` goes into the file's key-value metadata.
    pub fn create(path: &Path, metadata: &RecordMetadata) -> Result<Self, RecordWriteError> {
        let error = |e: &dyn std::fmt::Display| RecordWriteError::new(path, e);
        let file = File::create(path).map_err(|e| error(&e))?;
        let key_values = metadata
            .pairs()
            .into_iter()
            .map(|(key, value)| KeyValue::new(key.to_string(), value))
            .collect();
        let properties = R::column_encodings(
            WriterProperties::builder()
                // zstd at its default level (1): the files are several times smaller than
                // the CSV at a compression cost the README's measurements show.
                .set_compression(Compression::ZSTD(ZstdLevel::default()))
                .set_max_row_group_row_count(Some(ROW_GROUP_ROWS))
                .set_key_value_metadata(Some(key_values)),
        )
        .build();
        let mut writer =
            ArrowWriter::try_new(file, R::schema(), Some(properties)).map_err(|e| error(&e))?;
        let (batches, received) = sync_channel::<Vec<R>>(QUEUED_BATCHES);
        // One thread per file, batches in order: the bytes do not depend on timing.
        let writer = std::thread::Builder::new()
            .name(format!("{}-parquet", R::STEM))
            .spawn(move || {
                for rows in received {
                    let batch: RecordBatch = R::to_batch(&rows).map_err(|e| e.to_string())?;
                    writer.write(&batch).map_err(|e| e.to_string())?;
                }
                writer.close().map(drop).map_err(|e| e.to_string())
            })
            .map_err(|e| error(&e))?;
        Ok(Self {
            path: path.to_path_buf(),
            batches: Some(batches),
            writer: Some(writer),
            pending: Vec::new(),
        })
    }

    /// Hands `rows` to the writer thread.
    fn send(&mut self, rows: Vec<R>) -> Result<(), RecordWriteError> {
        let Some(batches) = &self.batches else {
            return Err(RecordWriteError::new(&self.path, "already finished"));
        };
        if batches.send(rows).is_err() {
            // The writer thread stopped on an error; it says which.
            return Err(self.join_writer().err().unwrap_or_else(|| {
                RecordWriteError::new(&self.path, "the writer thread stopped")
            }));
        }
        Ok(())
    }

    fn send_pending(&mut self) -> Result<(), RecordWriteError> {
        if self.pending.is_empty() {
            return Ok(());
        }
        let pending = std::mem::replace(&mut self.pending, Vec::with_capacity(BATCH_ROWS));
        self.send(pending)
    }

    /// Lets the writer thread write what is queued and the footer, and waits for it.
    fn join_writer(&mut self) -> Result<(), RecordWriteError> {
        self.batches = None;
        match self.writer.take().map(JoinHandle::join) {
            None | Some(Ok(Ok(()))) => Ok(()),
            Some(Ok(Err(message))) => Err(RecordWriteError::new(&self.path, message)),
            Some(Err(_)) => Err(RecordWriteError::new(
                &self.path,
                "the writer thread panicked",
            )),
        }
    }
}

impl<R: RecordRow> RecordSink<R> for ParquetSink<R> {
    fn write(&mut self, rows: &[R]) -> Result<(), RecordWriteError> {
        self.pending.extend_from_slice(rows);
        if self.pending.len() >= BATCH_ROWS {
            self.send_pending()?;
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<(), RecordWriteError> {
        let written = if self.batches.is_some() {
            self.send_pending()
        } else {
            Ok(())
        };
        let closed = self.join_writer();
        written.and(closed)
    }
}

impl<R: RecordRow> Drop for ParquetSink<R> {
    fn drop(&mut self) {
        // A run that stops early still leaves a readable file of what it recorded,
        // closed with its footer; there is no one left to report an error to.
        let _ = self.finish();
    }
}
