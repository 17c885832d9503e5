//! The campaign file as written: the TOML schema, with unknown keys rejected.

use serde::Deserialize;

/// A campaign file: one base scenario varied over axes and replicated over seeds.
#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct CampaignFile {
    /// The base scenario, relative to the campaign file.
    pub scenario: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// How axes with `min`/`max`/`samples` are sampled.
    #[serde(default)]
    pub design: DesignKind,
    /// Runs per design point, each with its own seed.
    #[serde(default = "one")]
    pub replicates: i64,
    /// The campaign seed, from which every run's seed is derived.
    #[serde(default)]
    pub seed: u64,
    /// Fixed overrides applied to every run, `[set]`: dotted scenario keys (nested
    /// tables or quoted keys) and their values. Recorded in the manifest, not a column.
    #[serde(default)]
    pub set: toml::Table,
    /// The axes, `[[axis]]`, in file order.
    #[serde(default, rename = "axis")]
    pub axes: Vec<AxisEntry>,
    /// What each run keeps.
    #[serde(default)]
    pub output: CampaignOutput,
    /// Resource lines of `sweep plan --slurm`.
    #[serde(default)]
    pub slurm: SlurmSection,
}

fn one() -> i64 {
    1
}

/// `design`: how sampled axes are drawn.
#[derive(Deserialize, Debug, Clone, Copy, Default, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum DesignKind {
    /// Only listed values and ranges; the axes form a full grid.
    #[default]
    Grid,
    /// Sampled axes drawn independently and uniformly.
    Random,
    /// Sampled axes drawn as one Latin hypercube.
    Lhs,
}

/// `spacing` of a range or a sampled axis.
#[derive(Deserialize, Debug, Clone, Copy, Default, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Spacing {
    /// Evenly spaced values (uniform samples).
    #[default]
    Linear,
    /// Evenly spaced logarithms (log-uniform samples).
    Log,
}

/// One `[[axis]]` table as written.
#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct AxisEntry {
    /// The scenario key by dotted path, e.g. `controller.p` or `obstacles.1.center`.
    pub key: String,
    /// Listed values.
    pub values: Option<Vec<toml::Value>>,
    /// First value of a range.
    pub start: Option<toml::Value>,
    /// Last value of a range.
    pub stop: Option<toml::Value>,
    /// Number of values of a range.
    pub num: Option<i64>,
    /// Spacing of a range or of samples.
    pub spacing: Option<Spacing>,
    /// Lower end of a sampled axis.
    pub min: Option<f64>,
    /// Upper end of a sampled axis.
    pub max: Option<f64>,
    /// Number of samples of a sampled axis.
    pub samples: Option<i64>,
    /// Axes with the same `zip` name advance together.
    pub zip: Option<String>,
    /// Axis title in figures (default: the key).
    pub label: Option<String>,
}

/// `[output]`: what each run keeps beside `summary.json`.
#[derive(Deserialize, Debug, Clone, Copy, Default, PartialEq, Eq)]
#[serde(deny_unknown_fields)]
pub struct CampaignOutput {
    /// Keep the trajectory record (`trajectory.csv` or `.parquet`).
    #[serde(default)]
    pub trajectory: bool,
    /// Keep the event record (`events.csv` or `.parquet`) and plugin metric files.
    #[serde(default)]
    pub events: bool,
    /// Format of the kept records; the base scenario's `[output] format` when absent.
    #[serde(default)]
    pub format: Option<crate::record::RecordFormat>,
    /// Keep the run's resolved `scenario.toml`.
    #[serde(default)]
    pub scenario: bool,
}

/// `[slurm]`: resource lines of the sbatch script.
#[derive(Deserialize, Debug, Clone, PartialEq, Eq)]
#[serde(deny_unknown_fields)]
pub struct SlurmSection {
    /// Array tasks (shards).
    #[serde(default = "default_tasks")]
    pub tasks: i64,
    /// CPUs per task; each runs that many runs at once.
    #[serde(default = "one")]
    pub cpus_per_task: i64,
    /// Memory per task, as sbatch writes it.
    #[serde(default = "default_mem")]
    pub mem: String,
    /// Time limit per task, as sbatch writes it.
    #[serde(default = "default_time")]
    pub time: String,
    /// Partition, when the cluster needs one named.
    pub partition: Option<String>,
    /// Further `#SBATCH` options, one per line as sbatch writes them (e.g.
    /// `"--account=proj42"`, `"--qos=short"`).
    #[serde(default)]
    pub extra: Vec<String>,
}

fn default_tasks() -> i64 {
    4
}

fn default_mem() -> String {
    "1G".to_string()
}

fn default_time() -> String {
    "01:00:00".to_string()
}

impl Default for SlurmSection {
    fn default() -> Self {
        Self {
            tasks: default_tasks(),
            cpus_per_task: 1,
            mem: default_mem(),
            time: default_time(),
            partition: None,
            extra: Vec::new(),
        }
    }
}
