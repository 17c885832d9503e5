//! Campaigns: one scenario varied over parameter axes and replicated over seeds, run
//! on a local worker pool or as shards of a Slurm job array, merged into one table.

mod atomic_file;
mod axis;
mod campaign_error;
mod campaign_file;
mod campaign_loader;
mod campaign_lock;
mod campaign_manifest;
mod campaign_plan;
mod campaign_run;
mod campaign_status;
mod design;
mod key_overlap;
mod open_campaign;
mod results_table;
mod run_outcome;
mod run_seed;
mod shard;
mod slurm_script;
mod sweep_progress;
mod sweep_runner;

pub use axis::{Axis, AxisValues, range_values, value_text};
pub use campaign_error::CampaignError;
pub use campaign_file::{
    AxisEntry, CampaignFile, CampaignOutput, DesignKind, SlurmSection, Spacing,
};
pub use campaign_loader::{Campaign, MAX_CAMPAIGN_RUNS, load_campaign, parse_campaign};
pub use campaign_manifest::{CampaignManifest, MANIFEST_FILE, ManifestAxis, ManifestRun};
pub use campaign_plan::{CampaignPlan, DesignPoint, RunSpec, plan_campaign};
pub use campaign_run::CampaignRun;
pub use campaign_status::{CampaignStatus, StatusCounts, campaign_status, status_line};
pub use design::{design_points, expand_design};
pub use open_campaign::{OpenCampaign, open_campaign};
pub use results_table::{MISSING, MergeReport, RESULTS_FILE, merge_results};
pub use run_outcome::{COMPLETED, FAILED, OUTCOME_FILE, RunOutcome, spec_hash};
pub use run_seed::run_seed;
pub use shard::Shard;
pub use slurm_script::{ShardCommand, commands_file, slurm_script};
pub use sweep_runner::{SweepOptions, SweepReport, run_sweep, runs_dir};
