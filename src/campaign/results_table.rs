//! `sweep merge`: every run of a campaign directory as one row of `results.csv`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use swarmsim_api::flatten_summary;

use super::atomic_file::write_atomically;
use super::campaign_error::CampaignError;
use super::campaign_manifest::CampaignManifest;
use super::run_outcome::{COMPLETED, FAILED, OUTCOME_FILE, RunOutcome, read_run_summary};
use super::sweep_runner::runs_dir;

/// The merged table's file name inside the campaign directory.
pub const RESULTS_FILE: &str = "results.csv";

/// Status of a run with no complete directory.
pub const MISSING: &str = "missing";

/// Status of a run whose directory was made from another spec than the design's (the
/// campaign or its base scenario was edited between shards or sweeps).
pub const STALE: &str = "stale";

/// What a merge found.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct MergeReport {
    /// The table written.
    pub path: PathBuf,
    /// Rows (runs in the design).
    pub rows: usize,
    /// Runs that failed.
    pub failed: usize,
    /// Runs of the design with no complete directory, by id.
    pub missing: Vec<String>,
    /// Runs whose directory was made from another spec than the design's, by id.
    pub stale: Vec<String>,
    /// Directories that claim a run another directory also holds, or that the design
    /// does not have.
    pub duplicates: Vec<String>,
}

impl MergeReport {
    /// Whether the table holds every run exactly once, each made from the design's spec.
    pub fn is_whole(&self) -> bool {
        self.missing.is_empty() && self.duplicates.is_empty() && self.stale.is_empty()
    }
}

/// Fixed leading columns.
const LEADING: [&str; 3] = ["run", "status", "seed"];

/// Merges `dir/runs/*` into `dir/results.csv`.
pub fn merge_results(dir: &Path) -> Result<MergeReport, CampaignError> {
    let manifest = CampaignManifest::read(dir)?;
    let runs = runs_dir(dir);
    let entries = std::fs::read_dir(&runs)
        .map_err(|e| CampaignError::Io(format!("cannot read {}: {e}", runs.display())))?;
    let mut claims: BTreeMap<u64, Vec<(String, RunOutcome)>> = BTreeMap::new();
    let mut report = MergeReport {
        path: dir.join(RESULTS_FILE),
        rows: manifest.runs.len(),
        ..MergeReport::default()
    };
    let mut names: Vec<String> = entries
        .flatten()
        .filter(|e| e.path().is_dir())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with('.'))
        .collect();
    names.sort();
    for name in names {
        let Some(outcome) = read_outcome(&runs.join(&name)) else {
            continue;
        };
        let expected = manifest.runs.get(outcome.index as usize);
        if expected.is_none_or(|r| r.run != name || r.seed != outcome.seed) {
            report.duplicates.push(format!(
                "{name} (run.json says run {} with seed {}, which the design does not have there)",
                outcome.run, outcome.seed
            ));
            continue;
        }
        claims
            .entry(outcome.index)
            .or_default()
            .push((name, outcome));
    }
    for (index, dirs) in &claims {
        if dirs.len() > 1 {
            report.duplicates.push(format!(
                "run {index} is in {}",
                dirs.iter()
                    .map(|(n, _)| n.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
    }
    let mut rows: Vec<(Vec<String>, BTreeMap<String, String>)> = Vec::new();
    let mut metric_keys = BTreeSet::new();
    for run in &manifest.runs {
        let outcome = claims
            .get(&run.index)
            .and_then(|d| d.first())
            .map(|(_, o)| o);
        // A completed run's summary; one that does not parse leaves the run unfinished.
        let summary = outcome
            .filter(|o| o.status != FAILED)
            .and_then(|_| read_run_summary(&runs.join(&run.run)));
        let (status, metrics) = match outcome {
            None => {
                report.missing.push(run.run.clone());
                (MISSING.to_string(), BTreeMap::new())
            }
            Some(o) if run.spec_hash.as_ref().is_some_and(|h| *h != o.spec_hash) => {
                report.stale.push(run.run.clone());
                let mut m = BTreeMap::new();
                m.insert(
                    "error".to_string(),
                    format!(
                        "made from another spec (hash {}, the design's is {}): the campaign or its scenario changed since; rerun the sweep to redo it",
                        o.spec_hash,
                        run.spec_hash.as_deref().unwrap_or_default()
                    ),
                );
                (STALE.to_string(), m)
            }
            Some(o) if o.status == FAILED => {
                report.failed += 1;
                let mut m = BTreeMap::new();
                m.insert("error".to_string(), o.error.clone().unwrap_or_default());
                (FAILED.to_string(), m)
            }
            Some(o) if o.status != FAILED && summary.is_none() => {
                report.missing.push(format!(
                    "{} (its summary.json is missing or does not parse; the next sweep redoes it)",
                    run.run
                ));
                (MISSING.to_string(), BTreeMap::new())
            }
            Some(_) => {
                let summary = summary.expect("a completed run with a summary");
                let status = summary
                    .get("status")
                    .and_then(|s| s.as_str())
                    .unwrap_or(COMPLETED)
                    .to_string();
                (status, summary_cells(&summary))
            }
        };
        metric_keys.extend(metrics.keys().filter(|k| *k != "error").cloned());
        let mut leading = vec![run.run.clone(), status, run.seed.to_string()];
        leading.extend(run.values.iter().cloned());
        rows.push((leading, metrics));
    }
    let mut writer = csv::Writer::from_writer(Vec::new());
    let mut header: Vec<String> = LEADING.iter().map(|s| s.to_string()).collect();
    header.extend(manifest.axes.iter().map(|a| a.key.clone()));
    // An axis key that is also a summary key would give two columns of one name.
    let metric_keys: Vec<String> = metric_keys
        .into_iter()
        .filter(|k| !header.contains(k))
        .collect();
    header.extend(metric_keys.iter().cloned());
    header.push("error".into());
    let csv_error = |e: csv::Error| CampaignError::Io(format!("cannot write the table: {e}"));
    writer.write_record(&header).map_err(csv_error)?;
    for (leading, metrics) in rows {
        let mut record = leading;
        record.extend(
            metric_keys
                .iter()
                .map(|k| metrics.get(k).cloned().unwrap_or_default()),
        );
        record.push(metrics.get("error").cloned().unwrap_or_default());
        writer.write_record(&record).map_err(csv_error)?;
    }
    let bytes = writer
        .into_inner()
        .map_err(|e| CampaignError::Io(format!("cannot write the table: {e}")))?;
    write_atomically(&report.path, &bytes)?;
    Ok(report)
}

fn read_outcome(dir: &Path) -> Option<RunOutcome> {
    let text = std::fs::read_to_string(dir.join(OUTCOME_FILE)).ok()?;
    serde_json::from_str(&text).ok()
}

/// The summary's cells under the dotted keys `[expect]` uses
/// ([`swarmsim_api::flatten_summary`]): numbers as JSON writes them, booleans as 0/1,
/// `null` as an empty cell; strings, lists and empty sections are left out. `run`,
/// `status` and `seed` are leading columns already.
fn summary_cells(summary: &serde_json::Value) -> BTreeMap<String, String> {
    flatten_summary(summary)
        .into_iter()
        .filter(|(key, _)| !LEADING.contains(&key.as_str()))
        .filter_map(|(key, leaf)| {
            let cell = match leaf {
                serde_json::Value::Number(n) => n.to_string(),
                serde_json::Value::Bool(b) => u8::from(b).to_string(),
                serde_json::Value::Null => String::new(),
                _ => return None,
            };
            Some((key, cell))
        })
        .collect()
}
