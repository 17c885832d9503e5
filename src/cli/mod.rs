//! The command line: `run`, `check`, `bench`, `plot`, `replay`, `plugins`.

mod bench_command;
mod check_command;
mod entry_point;
mod plot_command;
mod plugins_command;
mod replay_command;
mod run_command;

use std::path::PathBuf;

use clap::{Parser, Subcommand};

pub use bench_command::{BenchArgs, bench_command};
pub use check_command::{CheckArgs, check_command};
pub use entry_point::main_with;
pub use plot_command::{PlotArgs, plot_command};
pub use plugins_command::plugins_command;
pub use replay_command::{ReplayArgs, replay_command};
pub use run_command::{human_summary, run_command};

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
    /// Evaluate the paper's guarantees (equilibrium gap, Assumption 2.4, no-trap bound,
    /// head-on clearance, force bound) for a scenario.
    Check(CheckArgs),
    /// Measure throughput of the full pipeline against the reference integrator.
    Bench(BenchArgs),
    /// Draw the paper's figures (trajectory, velocity, gap) from a run directory.
    Plot(PlotArgs),
    /// Write a self-contained HTML replay of a run directory.
    Replay(ReplayArgs),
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
