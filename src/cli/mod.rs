//! The command line: `run`, `plugins`.

mod plugins_command;
mod run_command;
mod thread_pool;

use std::path::PathBuf;

use clap::{Parser, Subcommand};

pub use plugins_command::plugins_command;
pub use run_command::{human_summary, run_command};
pub use thread_pool::init_thread_pool;

/// swarmsim: potential-field navigation of disk robots among strictly convex obstacles.
#[derive(Parser, Debug)]
#[command(name = "swarmsim", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Run a scenario and write trajectory.csv, events.csv, summary.json, scenario.toml.
    Run(RunArgs),
    /// List the available plugins with an example configuration each.
    Plugins,
}

/// Arguments of `swarmsim run`.
#[derive(clap::Args, Debug, Clone)]
pub struct RunArgs {
    /// The scenario file (TOML).
    pub scenario: PathBuf,
    /// Output directory [default: runs/<scenario name>].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Replace the scenario's duration (s).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Replace the scenario's seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Worker threads [default: all cores].
    #[arg(long)]
    pub threads: Option<usize>,
    /// No progress bar and no summary on stdout.
    #[arg(long)]
    pub quiet: bool,
    /// Overwrite a non-empty output directory.
    #[arg(long)]
    pub force: bool,
}
