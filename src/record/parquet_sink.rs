//! Rows as Parquet, streamed: rows are appended to column buffers on the simulation
//! thread, and the filled buffers become Arrow batches, encoded and compressed on a writer
//! thread, which flushes a row group to disk every [`ROW_GROUP_ROWS`] rows, so memory
//! stays bounded by one row group (and two queued batches) whatever the length of the
//! run. The footer is written by [`RecordSink::finish`], or on drop when a run stops early.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

use arrow_array::RecordBatch;
use parquet::arrow::ArrowWriter;
use parquet::basic::Compression;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;

use super::columnar_row::{ColumnBuffers, ColumnarRow};
use super::record_sink::{RecordMetadata, RecordRow, RecordSink, RecordWriteError};

/// Rows per row group: large enough for good compression and fast scans, small enough
/// that the group being encoded stays a few tens of megabytes.
pub const ROW_GROUP_ROWS: usize = 1 << 20;

/// Rows gathered before they become one Arrow batch.
const BATCH_ROWS: usize = 1 << 16;

/// Batches that may wait for the writer thread before the simulation waits for it.
const QUEUED_BATCHES: usize = 2;

type Columns<R> = <R as ColumnarRow>::Columns;

/// A Parquet file of `R` rows.
pub struct ParquetSink<R: RecordRow> {
    path: PathBuf,
    batches: Option<SyncSender<Columns<R>>>,
    /// Column buffers the writer thread has emptied, for reuse: a buffer that keeps its
    /// pages costs no page faults and no growth copies when it is filled again.
    /// (In a mutex only because sinks are shared resources, which must be `Sync`.)
    spare: Mutex<Receiver<Columns<R>>>,
    writer: Option<JoinHandle<Result<(), String>>>,
    pending: Columns<R>,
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
                // Snappy, chosen by measurement (README, Parquet output): recording every
                // step of 10k robots, zstd level 1 made files 25% smaller (22.3 against
                // 29.8 bytes a row; CSV 108) but cost a quarter more CPU time to record;
                // zstd level -3 was no faster than level 1 and larger.
                .set_compression(Compression::SNAPPY)
                .set_max_row_group_row_count(Some(ROW_GROUP_ROWS))
                .set_key_value_metadata(Some(key_values)),
        )
        .build();
        let mut writer =
            ArrowWriter::try_new(file, R::schema(), Some(properties)).map_err(|e| error(&e))?;
        let (batches, received) = sync_channel::<Columns<R>>(QUEUED_BATCHES);
        let (emptied, spare) = sync_channel::<Columns<R>>(QUEUED_BATCHES + 1);
        // One thread per file, batches in order: the bytes do not depend on timing.
        let writer = std::thread::Builder::new()
            .name(format!("{}-parquet", R::STEM))
            .spawn(move || {
                for columns in received {
                    let batch: RecordBatch = columns.into_batch().map_err(|e| e.to_string())?;
                    writer.write(&batch).map_err(|e| e.to_string())?;
                    // When the simulation has not taken the earlier ones back, these
                    // are freed instead.
                    if let Some(emptied_columns) = Columns::<R>::reclaim(batch) {
                        let _ = emptied.try_send(emptied_columns);
                    }
                }
                writer.close().map(drop).map_err(|e| e.to_string())
            })
            .map_err(|e| error(&e))?;
        Ok(Self {
            path: path.to_path_buf(),
            batches: Some(batches),
            spare: Mutex::new(spare),
            writer: Some(writer),
            pending: Columns::<R>::with_capacity(BATCH_ROWS),
        })
    }

    /// Hands `columns` to the writer thread.
    fn send(&mut self, columns: Columns<R>) -> Result<(), RecordWriteError> {
        let Some(batches) = &self.batches else {
            return Err(RecordWriteError::new(&self.path, "already finished"));
        };
        if batches.send(columns).is_err() {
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
        let next = self
            .spare
            .get_mut()
            .ok()
            .and_then(|spare| spare.try_recv().ok())
            .unwrap_or_else(|| Columns::<R>::with_capacity(BATCH_ROWS));
        let pending = std::mem::replace(&mut self.pending, next);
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
        // Batches stay within the buffer's capacity (a record step larger than a batch is
        // one batch), so the buffer never grows by copying.
        if !self.pending.is_empty() && self.pending.len() + rows.len() > BATCH_ROWS {
            self.send_pending()?;
        }
        self.pending.append(rows);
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
