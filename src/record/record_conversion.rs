//! `swarmsim convert`: a run directory's records rewritten in the other format, row for
//! row and bit for bit.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::create_sink::create_sink;
use super::event_row::EventRow;
use super::record_reader::{RecordReadError, RecordReader};
use super::record_sink::{RecordMetadata, RecordRow};
use super::trajectory_row::TrajectoryRow;
use crate::model::RecordFormat;

/// Rows handed to the new file at once.
const CHUNK_ROWS: usize = 1 << 16;

/// One record file rewritten.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConvertedRecord {
    /// The file read (now removed).
    pub from: PathBuf,
    /// The file written.
    pub to: PathBuf,
    /// Rows copied.
    pub rows: u64,
}

/// The provenance keys of `summary.json`.
#[derive(Deserialize)]
struct SummaryProvenance {
    scenario: String,
    seed: u64,
    swarmsim_version: String,
}

/// Rewrites the trajectory and event records of `dir` in `to`, replacing the old files.
///
/// Nothing is removed until every record is copied: each new file is written under a
/// hidden name first, so a refusal (a value the simulator never writes, such as NaN) or an
/// interruption leaves the old records intact. A record present in both formats is
/// refused, naming both files, since one would replace a different other. Records
/// already in `to` are left alone and not listed.
pub fn convert_run(dir: &Path, to: RecordFormat) -> Result<Vec<ConvertedRecord>, String> {
    if RecordFormat::find(dir, EventRow::STEM).is_none() {
        return Err(format!(
            "{} is not a run directory: it has no events.csv or events.parquet",
            dir.display()
        ));
    }
    for stem in [TrajectoryRow::STEM, EventRow::STEM] {
        let [csv, parquet] = RecordFormat::ALL.map(|format| format.path(dir, stem));
        if csv.is_file() && parquet.is_file() {
            return Err(format!(
                "{} and {} are both present, and converting one would replace the other, which may hold a different record: remove the one that is not the run's, then convert again",
                csv.display(),
                parquet.display()
            ));
        }
    }
    let summary_path = dir.join("summary.json");
    let text = std::fs::read_to_string(&summary_path)
        .map_err(|e| format!("cannot read {}: {e}", summary_path.display()))?;
    let provenance: SummaryProvenance =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", summary_path.display()))?;
    let metadata = RecordMetadata {
        scenario: provenance.scenario,
        seed: provenance.seed,
        swarmsim_version: provenance.swarmsim_version,
    };
    let mut staged = Vec::new();
    let copied = stage_record::<TrajectoryRow>(dir, to, &metadata).and_then(|trajectory| {
        staged.extend(trajectory);
        stage_record::<EventRow>(dir, to, &metadata)
    });
    match copied {
        Ok(events) => staged.extend(events),
        Err(e) => {
            for record in &staged {
                let _ = std::fs::remove_file(&record.staging);
            }
            return Err(e);
        }
    }
    staged.into_iter().map(StagedRecord::replace).collect()
}

/// A record copied into a hidden file beside the one it replaces.
struct StagedRecord {
    staging: PathBuf,
    record: ConvertedRecord,
}

impl StagedRecord {
    /// Moves the new file into place, then removes the old one.
    fn replace(self) -> Result<ConvertedRecord, String> {
        let ConvertedRecord { from, to, .. } = &self.record;
        std::fs::rename(&self.staging, to)
            .map_err(|e| format!("cannot move {} into place: {e}", to.display()))?;
        std::fs::remove_file(from).map_err(|e| format!("cannot remove {}: {e}", from.display()))?;
        Ok(self.record)
    }
}

/// Copies the record `R` of `dir` into a hidden file in `to`; `None` when there is no
/// such record or it is already in `to`.
fn stage_record<R: RecordRow>(
    dir: &Path,
    to: RecordFormat,
    metadata: &RecordMetadata,
) -> Result<Option<StagedRecord>, String> {
    let Some((from_path, from)) = RecordFormat::find(dir, R::STEM) else {
        return Ok(None);
    };
    if from == to {
        return Ok(None);
    }
    let staging = dir.join(format!(".{}.{}.partial", R::STEM, to.extension()));
    match copy_rows::<R>(&from_path, from, &staging, to, metadata) {
        Ok(rows) => Ok(Some(StagedRecord {
            staging,
            record: ConvertedRecord {
                from: from_path,
                to: to.path(dir, R::STEM),
                rows,
            },
        })),
        Err(e) => {
            let _ = std::fs::remove_file(&staging);
            Err(e)
        }
    }
}

fn copy_rows<R: RecordRow>(
    from_path: &Path,
    from: RecordFormat,
    to_path: &Path,
    to: RecordFormat,
    metadata: &RecordMetadata,
) -> Result<u64, String> {
    let reader = RecordReader::<R>::open(from_path, from).map_err(|e| e.to_string())?;
    let mut sink = create_sink::<R>(to_path, to, metadata).map_err(|e| e.to_string())?;
    let mut chunk = Vec::with_capacity(CHUNK_ROWS);
    let mut rows = 0u64;
    for row in reader {
        let (location, row) = row.map_err(|e| e.to_string())?;
        if let Some((column, value)) = row.first_non_finite() {
            return Err(RecordReadError::new(
                from_path,
                Some(location),
                format!(
                    "{column} is `{value}`, not a finite number: swarmsim never writes one, so the file was changed after the run; nothing was converted"
                ),
            )
            .to_string());
        }
        chunk.push(row);
        rows += 1;
        if chunk.len() == CHUNK_ROWS {
            sink.write(&chunk).map_err(|e| e.to_string())?;
            chunk.clear();
        }
    }
    sink.write(&chunk).map_err(|e| e.to_string())?;
    sink.finish().map_err(|e| e.to_string())?;
    Ok(rows)
}
