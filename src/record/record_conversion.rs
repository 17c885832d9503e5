//! `swarmsim convert`: a run directory's records rewritten in the other format, row for
//! row and bit for bit.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::create_sink::create_sink;
use super::event_row::EventRow;
use super::record_reader::RecordReader;
use super::record_sink::{RecordMetadata, RecordRow};
use super::trajectory_row::TrajectoryRow;
use crate::model::RecordFormat;

/// Rows handed to the new file at once.
const CHUNK_ROWS: usize = 1 << 16;

/// One record file rewritten.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConvertedRecord {
    /// The file read.
    pub from: PathBuf,
    /// Whether `from` was removed once `to` was in place.
    pub removed: bool,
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

/// Rewrites the trajectory and event records of `dir` in `to`; with `replace`, removes
/// the old files once the new ones are in place, otherwise keeps both.
///
/// Each new file is written under a hidden name and renamed into place before the old
/// one is removed, so an interrupted conversion leaves the old record intact. A record
/// found only in `to` is left alone and not listed.
pub fn convert_run(
    dir: &Path,
    to: RecordFormat,
    replace: bool,
) -> Result<Vec<ConvertedRecord>, String> {
    if RecordFormat::find(dir, EventRow::STEM).is_none() {
        return Err(format!(
            "{} is not a run directory: it has no events.csv or events.parquet",
            dir.display()
        ));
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
    let mut converted = Vec::new();
    converted.extend(convert_record::<TrajectoryRow>(
        dir, to, &metadata, replace,
    )?);
    converted.extend(convert_record::<EventRow>(dir, to, &metadata, replace)?);
    Ok(converted)
}

fn convert_record<R: RecordRow>(
    dir: &Path,
    to: RecordFormat,
    metadata: &RecordMetadata,
    replace: bool,
) -> Result<Option<ConvertedRecord>, String> {
    // Read from the other format even when a kept earlier conversion left both.
    let Some((from_path, from)) = RecordFormat::ALL
        .into_iter()
        .filter(|&f| f != to)
        .map(|f| (f.path(dir, R::STEM), f))
        .find(|(path, _)| path.is_file())
    else {
        return Ok(None);
    };
    let target = to.path(dir, R::STEM);
    let staging = dir.join(format!(".{}.{}.partial", R::STEM, to.extension()));
    let copied = copy_rows::<R>(&from_path, from, &staging, to, metadata);
    let rows = match copied {
        Ok(rows) => rows,
        Err(e) => {
            let _ = std::fs::remove_file(&staging);
            return Err(e);
        }
    };
    std::fs::rename(&staging, &target)
        .map_err(|e| format!("cannot move {} into place: {e}", target.display()))?;
    if replace {
        std::fs::remove_file(&from_path)
            .map_err(|e| format!("cannot remove {}: {e}", from_path.display()))?;
    }
    Ok(Some(ConvertedRecord {
        from: from_path,
        removed: replace,
        to: target,
        rows,
    }))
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
        let (_, row) = row.map_err(|e| e.to_string())?;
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
