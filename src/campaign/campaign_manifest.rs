//! `DIR/campaign.json`: the design a campaign directory belongs to, so that `merge`
//! knows every run that should be there.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::atomic_file::write_atomically;
use super::axis::value_text;
use super::campaign_error::CampaignError;
use super::campaign_plan::CampaignPlan;

/// An axis as the manifest records it.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq)]
pub struct ManifestAxis {
    /// The scenario key.
    pub key: String,
    /// Its title in figures.
    pub label: String,
}

/// A run as the manifest records it.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq)]
pub struct ManifestRun {
    /// Run id (directory name).
    pub run: String,
    /// Index in the design.
    pub index: u64,
    /// Scenario seed.
    pub seed: u64,
    /// Axis values as table cells, in axis order.
    pub values: Vec<String>,
    /// [`spec_hash`](super::spec_hash) of the run's resolved scenario text, so that
    /// `merge` can tell a run made by an edited campaign (absent in manifests written
    /// before it was recorded).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spec_hash: Option<String>,
}

/// The whole manifest.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq, Eq)]
pub struct CampaignManifest {
    /// The campaign file (absolute).
    pub campaign: String,
    /// The base scenario (absolute).
    pub scenario: String,
    /// The campaign's `[set]`: fixed overrides applied to every run, dotted key and
    /// value as TOML text, in key order.
    #[serde(default)]
    pub set: std::collections::BTreeMap<String, String>,
    /// The axes.
    pub axes: Vec<ManifestAxis>,
    /// Replicates per point.
    pub replicates: u64,
    /// Campaign seed.
    pub seed: u64,
    /// The shard count of the last sharded sweep into the directory, for `sweep status`.
    #[serde(default)]
    pub shards: Option<u64>,
    /// Every run.
    pub runs: Vec<ManifestRun>,
}

/// The manifest's file name inside a campaign directory.
pub const MANIFEST_FILE: &str = "campaign.json";

impl CampaignManifest {
    /// The manifest of `plan`.
    pub fn of(plan: &CampaignPlan) -> Self {
        let absolute = |p: &Path| {
            std::path::absolute(p)
                .unwrap_or_else(|_| p.to_path_buf())
                .display()
                .to_string()
        };
        Self {
            campaign: absolute(&plan.campaign.path),
            scenario: absolute(&plan.campaign.scenario_path),
            set: plan
                .campaign
                .set
                .iter()
                .map(|(k, v)| (k.clone(), v.to_string()))
                .collect(),
            axes: plan
                .campaign
                .axes
                .iter()
                .map(|a| ManifestAxis {
                    key: a.key.clone(),
                    label: a.label.clone(),
                })
                .collect(),
            replicates: plan.campaign.file.replicates as u64,
            seed: plan.campaign.file.seed,
            shards: None,
            runs: plan
                .runs
                .iter()
                .map(|r| ManifestRun {
                    run: plan.run_id(r.index),
                    index: r.index,
                    seed: r.seed,
                    values: plan.points[r.point].values.iter().map(value_text).collect(),
                    spec_hash: Some(super::spec_hash(&plan.scenario_text(r))),
                })
                .collect(),
        }
    }

    /// Writes it into `dir`, atomically: shards writing the same manifest at once
    /// leave one whole copy.
    pub fn write(&self, dir: &Path) -> Result<(), CampaignError> {
        let json = serde_json::to_string(self).expect("the manifest serializes");
        write_atomically(&dir.join(MANIFEST_FILE), (json + "\n").as_bytes())
    }

    /// Reads the manifest of campaign directory `dir`.
    pub fn read(dir: &Path) -> Result<Self, CampaignError> {
        let path = dir.join(MANIFEST_FILE);
        let text = std::fs::read_to_string(&path).map_err(|e| {
            CampaignError::Io(format!(
                "cannot read {}: {e} (is {} a campaign directory written by `swarmsim sweep`?)",
                path.display(),
                dir.display()
            ))
        })?;
        let manifest: Self = serde_json::from_str(&text).map_err(|e| {
            CampaignError::Io(format!("{}: not a campaign manifest: {e}", path.display()))
        })?;
        manifest.check().map_err(|why| {
            CampaignError::Io(format!(
                "{}: {why}: the file was changed after the sweep wrote it; sweep the campaign into this directory again to rewrite it",
                path.display()
            ))
        })?;
        Ok(manifest)
    }

    /// The shape a sweep writes: one value per axis in every run, distinct run names.
    fn check(&self) -> Result<(), String> {
        let mut names = std::collections::HashSet::new();
        for (i, run) in self.runs.iter().enumerate() {
            if run.values.len() != self.axes.len() {
                return Err(format!(
                    "runs[{i}] ({}) has {} values for {} axes",
                    run.run,
                    run.values.len(),
                    self.axes.len()
                ));
            }
            // Run names are directory names under runs/, never paths out of it.
            if run.run.is_empty() || run.run.contains(['/', '\\']) || run.run.starts_with('.') {
                return Err(format!("runs[{i}]: {:?} is not a run name", run.run));
            }
            if !names.insert(run.run.as_str()) {
                return Err(format!("runs[{i}]: run {} is listed twice", run.run));
            }
        }
        Ok(())
    }
}
