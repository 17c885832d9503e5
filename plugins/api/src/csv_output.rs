//! A CSV file a plugin writes into the run directory, with write errors stopping the run.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use serde::Serialize;

use crate::snapshot::{OutputPosition, csv_position, reopen_csv};
use crate::{PluginError, RunFailure};

/// Write buffer of a plugin's CSV file (bytes).
const BUFFER_BYTES: usize = 8 << 10;

/// An open CSV file in the run directory. The header comes from the first row's field
/// names. A failed write is recorded in [`RunFailure`] (naming the file), which stops the
/// run; later writes are skipped.
pub struct CsvOutput {
    file_name: &'static str,
    writer: csv::Writer<BufWriter<File>>,
    rows: u64,
    failed: bool,
}

impl CsvOutput {
    /// Creates `dir/file_name`; the error names the path.
    pub fn create(dir: &Path, file_name: &'static str) -> Result<Self, PluginError> {
        let path = dir.join(file_name);
        let file = File::create(&path)
            .map_err(|e| PluginError::Output(format!("cannot create {}: {e}", path.display())))?;
        Ok(Self {
            file_name,
            writer: csv::Writer::from_writer(BufWriter::with_capacity(BUFFER_BYTES, file)),
            rows: 0,
            failed: false,
        })
    }

    /// The file name inside the run directory.
    pub fn file_name(&self) -> &'static str {
        self.file_name
    }

    /// Appends `row`; a failure goes to `failure`.
    pub fn write(&mut self, row: impl Serialize, failure: &mut RunFailure) {
        if self.failed {
            return;
        }
        match self.writer.serialize(row) {
            Ok(()) => self.rows += 1,
            Err(e) => self.fail(e.to_string(), failure),
        }
    }

    /// Flushes, and returns how far the file has been written: what a checkpoint
    /// records.
    pub fn position(&mut self) -> Result<OutputPosition, String> {
        csv_position(&mut self.writer, self.rows)
            .map_err(|e| format!("cannot flush {}: {e}", self.file_name))
    }

    /// Continues `dir/<file name>` from `position` (see [`reopen_csv`]): what a resumed
    /// run does instead of starting the file anew.
    pub fn resume(&mut self, dir: &Path, position: &OutputPosition) -> Result<(), String> {
        self.writer = reopen_csv(&dir.join(self.file_name), position, BUFFER_BYTES)?;
        self.rows = position.rows;
        self.failed = false;
        Ok(())
    }

    /// Flushes to disk; a failure goes to `failure`.
    pub fn flush(&mut self, failure: &mut RunFailure) {
        if self.failed {
            return;
        }
        if let Err(e) = self.writer.flush() {
            self.fail(e.to_string(), failure);
        }
    }

    fn fail(&mut self, error: String, failure: &mut RunFailure) {
        self.failed = true;
        failure.fail(format!("cannot write {}: {error}", self.file_name));
    }
}
