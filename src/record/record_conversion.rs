//! `swarmsim convert`: a run directory's records rewritten in the other format, row for
//! row and bit for bit.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::create_sink::create_sink_with_columns;
use super::event_row::EventRow;
use super::record_reader::{RecordReadError, RecordReader};
use super::record_sink::{RecordMetadata, RecordRow};
use super::trajectory_row::TrajectoryRow;
use crate::goals::GoalResultRow;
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

/// Rewrites the trajectory and event records and the goals table of `dir` in `to`; with `replace`, removes
/// the old files once the new ones are in place, otherwise keeps both.
///
/// Nothing is moved or removed until every record is copied: each new file is written
/// under a hidden name first, so a refusal (a value the simulator never writes, such as
/// NaN) or an interruption leaves the old records intact. A record present in both
/// formats (a kept earlier conversion) is converted again only when the two files hold
/// the same rows; otherwise it is refused, naming both files, since one would replace a
/// different other. A record found only in `to` is left alone and not listed.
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
    check_both_formats_agree::<TrajectoryRow>(dir)?;
    check_both_formats_agree::<EventRow>(dir)?;
    check_both_formats_agree::<GoalResultRow>(dir)?;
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
    let copied = stage_record::<TrajectoryRow>(dir, to, &metadata)
        .and_then(|trajectory| {
            staged.extend(trajectory);
            stage_record::<EventRow>(dir, to, &metadata)
        })
        .and_then(|events| {
            staged.extend(events);
            stage_record::<GoalResultRow>(dir, to, &metadata)
        });
    match copied {
        Ok(goals) => staged.extend(goals),
        Err(e) => {
            for record in &staged {
                let _ = std::fs::remove_file(&record.staging);
            }
            return Err(e);
        }
    }
    staged
        .into_iter()
        .map(|record| record.move_into_place(replace))
        .collect()
}

/// When the record `R` of `dir` is present in both formats, checks that the two files
/// hold the same rows: a conversion would otherwise replace one record with another.
fn check_both_formats_agree<R: RecordRow>(dir: &Path) -> Result<(), String> {
    let [csv, parquet] = RecordFormat::ALL.map(|format| format.path(dir, R::STEM));
    if !(csv.is_file() && parquet.is_file()) {
        return Ok(());
    }
    let differ = |why: String| {
        format!(
            "{} and {} are both present and hold different records ({why}), so converting one would replace the other: remove the one that is not the run's, then convert again",
            csv.display(),
            parquet.display()
        )
    };
    let open =
        |path: &Path, format| RecordReader::<R>::open(path, format).map_err(|e| e.to_string());
    let mut a = open(&csv, RecordFormat::Csv)?;
    let mut b = open(&parquet, RecordFormat::Parquet)?;
    let mut row = 0u64;
    loop {
        match (a.next(), b.next()) {
            (None, None) => return Ok(()),
            (Some(Err(e)), _) | (_, Some(Err(e))) => return Err(differ(e.to_string())),
            (Some(Ok((_, x))), Some(Ok((_, y)))) if x == y => row += 1,
            (Some(_), Some(_)) => return Err(differ(format!("data row {} differs", row + 1))),
            (Some(_), None) | (None, Some(_)) => {
                return Err(differ(format!("one ends after {row} data rows")));
            }
        }
    }
}

/// A record copied into a hidden file beside the one it is converted from.
struct StagedRecord {
    staging: PathBuf,
    record: ConvertedRecord,
}

impl StagedRecord {
    /// Moves the new file into place, then, with `replace`, removes the old one.
    fn move_into_place(mut self, replace: bool) -> Result<ConvertedRecord, String> {
        let ConvertedRecord { from, to, .. } = &self.record;
        std::fs::rename(&self.staging, to)
            .map_err(|e| format!("cannot move {} into place: {e}", to.display()))?;
        if replace {
            std::fs::remove_file(from)
                .map_err(|e| format!("cannot remove {}: {e}", from.display()))?;
        }
        self.record.removed = replace;
        Ok(self.record)
    }
}

/// Copies the record `R` of `dir` into a hidden file in `to`; `None` when there is no
/// such record in another format.
fn stage_record<R: RecordRow>(
    dir: &Path,
    to: RecordFormat,
    metadata: &RecordMetadata,
) -> Result<Option<StagedRecord>, String> {
    // Read from the other format even when a kept earlier conversion left both (they
    // were checked to agree).
    let Some((from_path, from)) = RecordFormat::ALL
        .into_iter()
        .filter(|&f| f != to)
        .map(|f| (f.path(dir, R::STEM), f))
        .find(|(path, _)| path.is_file())
    else {
        return Ok(None);
    };
    let staging = dir.join(format!(".{}.{}.partial", R::STEM, to.extension()));
    match copy_rows::<R>(&from_path, from, &staging, to, metadata) {
        Ok(rows) => Ok(Some(StagedRecord {
            staging,
            record: ConvertedRecord {
                from: from_path,
                removed: false,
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
    // The copy has the optional columns (a trajectory's `theta`) when the file has them,
    // whatever its first rows hold.
    let optional = reader.has_optional_columns();
    let mut sink = create_sink_with_columns::<R>(to_path, to, metadata, optional)
        .map_err(|e| e.to_string())?;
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
