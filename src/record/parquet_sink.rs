//! Rows as Parquet, streamed: the simulation hands each record step's rows over without
//! copying them, and a writer thread appends them to column buffers, encodes and
//! compresses them, and flushes a row group to disk every [`ROW_GROUP_ROWS`] rows, so
//! memory stays bounded by one row group (and about two batches of queued rows) whatever
//! the length of the run. The footer is written by [`RecordSink::finish`], or on drop
//! when a run stops early.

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

/// Rows that may wait for the writer thread before the simulation waits for it.
const QUEUED_ROWS: usize = 2 * BATCH_ROWS;

/// Writes of fewer rows (events, small swarms) are gathered into one buffer of at least
/// this many before it goes to the writer thread, so that the queue, sized by the first
/// buffer sent, stays within a few [`QUEUED_ROWS`] and few buffers cross threads.
const MIN_SEND_ROWS: usize = 1 << 12;

type Columns<R> = <R as ColumnarRow>::Columns;

/// A Parquet file of `R` rows.
pub struct ParquetSink<R: RecordRow> {
    path: PathBuf,
    /// The file until the first rows arrive: the queue to the writer thread is sized by
    /// how many rows a write brings. (In a mutex only because sinks are shared resources,
    /// which must be `Sync`.)
    unstarted: Mutex<Option<UnopenedWriter>>,
    frames: Option<SyncSender<Vec<R>>>,
    /// Row buffers the writer thread has emptied, for reuse: a buffer that keeps its
    /// pages costs no page faults and no growth copies when it is filled again.
    spare: Mutex<Option<Receiver<Vec<R>>>>,
    writer: Option<JoinHandle<Result<(), String>>>,
    /// Rows of small writes, gathered until there are [`MIN_SEND_ROWS`].
    pending: Vec<R>,
    /// Whether the file has [`RecordRow::OPTIONAL_COLUMNS`] (null where a row has no
    /// value), rather than taking them from the rows.
    optional: bool,
}

/// A created file and its metadata, whose Parquet writer is opened with the first batch:
/// some column encodings are chosen by measuring it.
struct UnopenedWriter {
    file: File,
    key_values: Vec<KeyValue>,
}

impl UnopenedWriter {
    fn open<R: RecordRow>(self, first: &RecordBatch) -> Result<ArrowWriter<File>, String> {
        let properties = R::column_encodings(
            WriterProperties::builder()
                // Snappy, chosen by measurement (README, Parquet output): recording every
                // step of 10k robots, zstd level 1 made files 25% smaller (22.3 against
                // 29.8 bytes a row; CSV 108) but cost a quarter more CPU time to record;
                // zstd level -3 was no faster than level 1 and larger.
                .set_compression(Compression::SNAPPY)
                .set_max_row_group_row_count(Some(ROW_GROUP_ROWS))
                .set_key_value_metadata(Some(self.key_values)),
            first,
        )
        .build();
        ArrowWriter::try_new(self.file, first.schema(), Some(properties)).map_err(|e| e.to_string())
    }
}

impl<R: RecordRow> ParquetSink<R> {
    /// Creates `path`; `metadata` goes into the file's key-value metadata.
    pub fn create(path: &Path, metadata: &RecordMetadata) -> Result<Self, RecordWriteError> {
        Self::create_with_columns(path, metadata, false)
    }

    /// Creates `path` for rows that do (`optional`) or do not carry
    /// [`RecordRow::OPTIONAL_COLUMNS`]: with `optional`, every batch has them, so a file
    /// keeps them whatever its first rows hold.
    pub fn create_with_columns(
        path: &Path,
        metadata: &RecordMetadata,
        optional: bool,
    ) -> Result<Self, RecordWriteError> {
        let file = File::create(path).map_err(|e| RecordWriteError::new(path, e))?;
        let key_values = metadata
            .pairs()
            .into_iter()
            .map(|(key, value)| KeyValue::new(key.to_string(), value))
            .collect();
        Ok(Self {
            path: path.to_path_buf(),
            unstarted: Mutex::new(Some(UnopenedWriter { file, key_values })),
            frames: None,
            spare: Mutex::new(None),
            writer: None,
            pending: Vec::new(),
            optional,
        })
    }

    /// Starts the writer thread, with a queue of about [`QUEUED_ROWS`] rows in writes of
    /// `rows_per_write`.
    fn start(&mut self, rows_per_write: usize) -> Result<(), RecordWriteError> {
        let Some(unopened) = self.unstarted.get_mut().ok().and_then(Option::take) else {
            return Ok(());
        };
        let queued = (QUEUED_ROWS / rows_per_write.max(1)).max(1);
        let (frames, received) = sync_channel::<Vec<R>>(queued);
        let (emptied, spare) = sync_channel::<Vec<R>>(queued + 1);
        let optional = self.optional;
        let new_columns = move || {
            let columns = Columns::<R>::with_capacity(BATCH_ROWS);
            if optional {
                columns.with_optional_columns()
            } else {
                columns
            }
        };
        // One thread per file, rows in order, batches cut by row count: the bytes do not
        // depend on timing.
        let thread = std::thread::Builder::new()
            .name(format!("{}-parquet", R::STEM))
            .spawn(move || {
                let mut unopened = Some(unopened);
                let mut writer: Option<ArrowWriter<File>> = None;
                let mut columns = new_columns();
                let mut write_batch = |columns: Columns<R>| -> Result<Columns<R>, String> {
                    let batch = columns.into_batch().map_err(|e| e.to_string())?;
                    let writer = match (&mut writer, unopened.take()) {
                        (Some(writer), _) => writer,
                        (None, Some(unopened)) => writer.insert(unopened.open::<R>(&batch)?),
                        (None, None) => return Err("the writer was not opened".to_string()),
                    };
                    writer.write(&batch).map_err(|e| e.to_string())?;
                    Ok(Columns::<R>::reclaim(batch).unwrap_or_else(new_columns))
                };
                for mut rows in received {
                    columns.append(&rows);
                    rows.clear();
                    // When the simulation has not taken the earlier ones back, this one
                    // is freed instead.
                    let _ = emptied.try_send(rows);
                    if columns.len() >= BATCH_ROWS {
                        columns = write_batch(columns)?;
                    }
                }
                if !columns.is_empty() {
                    write_batch(columns)?;
                }
                match writer {
                    Some(writer) => writer.close().map(drop).map_err(|e| e.to_string()),
                    None => Err("no rows reached the writer".to_string()),
                }
            })
            .map_err(|e| RecordWriteError::new(&self.path, e))?;
        self.frames = Some(frames);
        self.spare = Mutex::new(Some(spare));
        self.writer = Some(thread);
        Ok(())
    }

    /// Hands `rows` to the writer thread.
    fn send(&mut self, rows: Vec<R>) -> Result<(), RecordWriteError> {
        self.start(rows.len())?;
        let Some(frames) = &self.frames else {
            return Err(RecordWriteError::new(&self.path, "already finished"));
        };
        if frames.send(rows).is_err() {
            // The writer thread stopped on an error; it says which.
            return Err(self.join_writer().err().unwrap_or_else(|| {
                RecordWriteError::new(&self.path, "the writer thread stopped")
            }));
        }
        Ok(())
    }

    /// Sends the gathered rows of small writes, if any.
    fn send_pending(&mut self) -> Result<(), RecordWriteError> {
        if self.pending.is_empty() {
            return Ok(());
        }
        let next = self.spare_buffer().unwrap_or_default();
        let pending = std::mem::replace(&mut self.pending, next);
        self.send(pending)
    }

    /// An emptied row buffer back from the writer thread, if one is waiting.
    fn spare_buffer(&mut self) -> Option<Vec<R>> {
        let spare = self.spare.get_mut().ok()?.as_ref()?;
        spare.try_recv().ok()
    }

    /// Lets the writer thread write what is queued and the footer, and waits for it.
    fn join_writer(&mut self) -> Result<(), RecordWriteError> {
        self.frames = None;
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
        if self.pending.len() >= MIN_SEND_ROWS {
            self.send_pending()?;
        }
        Ok(())
    }

    fn write_owned(&mut self, rows: &mut Vec<R>) -> Result<(), RecordWriteError> {
        // Rows stay in order: behind gathered ones, or too few, they are gathered too.
        if !self.pending.is_empty() || rows.len() < MIN_SEND_ROWS {
            self.write(rows)?;
            rows.clear();
            return Ok(());
        }
        let next = self
            .spare_buffer()
            .unwrap_or_else(|| Vec::with_capacity(rows.len()));
        let full = std::mem::replace(rows, next);
        self.send(full)
    }

    fn finish(&mut self) -> Result<(), RecordWriteError> {
        let sent = self.send_pending();
        // A file no row reached still gets its footer, from here.
        let unstarted = self.unstarted.get_mut().ok().and_then(Option::take);
        let closed_unstarted = match unstarted {
            Some(unopened) => unopened
                .open::<R>(&RecordBatch::new_empty(if self.optional {
                    R::full_schema()
                } else {
                    R::schema()
                }))
                .and_then(|writer| writer.close().map(drop).map_err(|e| e.to_string()))
                .map_err(|e| RecordWriteError::new(&self.path, e)),
            None => Ok(()),
        };
        let joined = self.join_writer();
        sent.and(closed_unstarted).and(joined)
    }
}

impl<R: RecordRow> Drop for ParquetSink<R> {
    fn drop(&mut self) {
        // A run that stops early still leaves a readable file of what it recorded,
        // closed with its footer; there is no one left to report an error to.
        let _ = self.finish();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::record::{RecordFormat, RecordReader, TrajectoryRow};

    fn rows(from: u32, count: u32) -> Vec<TrajectoryRow> {
        (from..from + count)
            .map(|i| TrajectoryRow {
                t: f64::from(i) * 0.01,
                robot: i,
                x: f64::from(i).sqrt(),
                y: 0.5,
                vx: 0.1,
                vy: 0.0,
                ux: 0.0,
                uy: -f64::from(i),
                gap: i.is_multiple_of(7).then_some(0.25),
                obstacle: i.is_multiple_of(3).then_some(i),
                theta: None,
            })
            .collect()
    }

    fn metadata() -> RecordMetadata {
        RecordMetadata {
            scenario: "sink-test".to_string(),
            seed: 3,
            swarmsim_version: "test".to_string(),
        }
    }

    fn read_back(path: &Path) -> Vec<TrajectoryRow> {
        RecordReader::<TrajectoryRow>::open(path, RecordFormat::Parquet)
            .expect("the file opens")
            .map(|row| row.expect("every row reads").1)
            .collect()
    }

    #[test]
    fn small_gathered_and_large_handed_over_writes_keep_their_order() {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let path = dir.path().join("trajectory.parquet");
        let mut sink = ParquetSink::<TrajectoryRow>::create(&path, &metadata()).expect("created");
        let mut expected = Vec::new();
        let mut next = 0;
        // Small writes gather, a large one behind them is gathered too, a large one on
        // its own is handed over, and a small one after it gathers again.
        for (count, owned) in [(3, false), (5000, true), (10, true), (7000, false)]
            .into_iter()
            .chain([(70_000, true), (9, true), (1, false)])
        {
            let mut part = rows(next, count);
            next += count;
            expected.extend_from_slice(&part);
            if owned {
                sink.write_owned(&mut part).expect("written");
                assert!(part.is_empty());
            } else {
                sink.write(&part).expect("written");
            }
        }
        sink.finish().expect("closed");
        assert_eq!(read_back(&path), expected);
    }

    #[test]
    fn a_sink_without_rows_still_writes_a_readable_file() {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let path = dir.path().join("empty.parquet");
        let sink = ParquetSink::<TrajectoryRow>::create(&path, &metadata()).expect("created");
        drop(sink);
        assert!(read_back(&path).is_empty());
    }
}
