//! The command line: `run`, `check`, `bench`, `plot`, `replay`, `convert`, `sweep`, `test`,
//! `plugins`.

mod bench_command;
mod check_command;
mod convert_command;
mod entry_point;
mod input_overwrite;
mod plot_command;
mod plugins_command;
mod printable_text;
mod replay_command;
mod run_command;
mod stdout_text;
mod sweep_command;
mod sweep_plot_command;
mod test_command;

use std::path::PathBuf;

use clap::{Parser, Subcommand};

pub use crate::run::{InterruptSignal, RunError};
pub use bench_command::{BenchArgs, bench_command};
pub use check_command::{CheckArgs, check_command};
pub use convert_command::{ConvertArgs, convert_command};
pub use entry_point::{main_named, main_with};
pub use plot_command::{PlotArgs, plot_command};
pub use plugins_command::plugins_command;
pub use printable_text::printable;
pub use replay_command::{ReplayArgs, replay_command};
pub use run_command::{human_summary, run_command};
pub use stdout_text::write_stdout;
pub use sweep_command::{
    SweepAction, SweepArgs, SweepMergeArgs, SweepPlanArgs, SweepRunArgs, sweep_command,
};
pub use sweep_plot_command::SweepPlotArgs;
pub use test_command::{TestReport, result_lines, test_command};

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
    /// Run a scenario and write trajectory and events (CSV or Parquet), summary.json and
    /// scenario.toml.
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
    /// Rewrite a run directory's trajectory and events in another format (CSV, Parquet).
    Convert(ConvertArgs),
    /// Run a campaign (parameter sweep with replicates); plan, merge and plot it.
    Sweep(SweepArgs),
    /// List the available plugins with an example configuration each.
    Plugins,
    /// Run every scenario with an `[expect]` table under PATH... and check its conditions;
    /// exits 0 only if all pass.
    Test(TestArgs),
}

/// Arguments of `swarmsim run`.
#[derive(clap::Args, Debug, Clone)]
pub struct RunArgs {
    /// The scenario file (TOML); with `--resume RUN_DIR` it may be left out (the
    /// checkpoint holds the scenario's text).
    #[arg(required_unless_present = "resume")]
    pub scenario: Option<PathBuf>,
    /// Output directory [default: runs/<scenario name>].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Replace the scenario's duration (s).
    #[arg(long)]
    pub duration: Option<f64>,
    /// Replace the scenario's seed (0 to 2^64 - 1).
    #[arg(long, allow_negative_numbers = true, value_parser = seed_arg)]
    pub seed: Option<u64>,
    /// Set a scenario value by dotted key before it is validated, e.g.
    /// `--set controller.p=0.05` or `--set obstacles[1].center=[2.0,0.5]`; VALUE is TOML
    /// (a bare word is a string); repeatable, applied in order. The same keys as campaign
    /// axes and `[set]`.
    #[arg(long = "set", value_name = "KEY=VALUE", value_parser = crate::scenario::parse_set_argument)]
    pub set: Vec<(String, toml::Value)>,
    /// Worker threads, at least 1; more than the core count is capped at it, with a
    /// warning [default: all cores].
    #[arg(long, value_parser = threads_arg)]
    pub threads: Option<usize>,
    /// No progress bar and no summary on stdout.
    #[arg(long)]
    pub quiet: bool,
    /// Overwrite a non-empty output directory.
    #[arg(long)]
    pub force: bool,
    /// Continue a run from its last checkpoint: RUN_DIR is the run's output directory
    /// (or its `.NAME.partial-PID` or `NAME.interrupted` directly); without RUN_DIR, the
    /// output directory of SCENARIO (`--out` or runs/<scenario name>).
    #[arg(long, value_name = "RUN_DIR", num_args = 0..=1)]
    pub resume: Option<Option<PathBuf>>,
    /// Format of trajectory and events [default: the scenario's `output.format`, csv].
    #[arg(long, value_enum)]
    pub format: Option<crate::record::RecordFormat>,
}

/// Parses `--seed`: a non-negative integer, with a message that says so for `-1`.
pub fn seed_arg(text: &str) -> Result<u64, String> {
    text.trim().parse().map_err(|_| {
        format!(
            "seeds are non-negative integers from 0 to {}; got `{text}`",
            u64::MAX
        )
    })
}

/// Parses `--threads`: at least 1 (leaving the flag out means every core).
pub fn threads_arg(text: &str) -> Result<usize, String> {
    at_least_one(text, "--threads", "a thread count")
}

/// A whole number from 1 for `flag`, which left out means one per core.
fn at_least_one(text: &str, flag: &str, what: &str) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(0) => Err(format!(
            "must be at least 1; leave {flag} out to use every core ({} here)",
            crate::sim::core_count()
        )),
        Ok(n) => Ok(n),
        Err(_) => Err(format!(
            "`{text}` is not {what} (a whole number, at least 1)"
        )),
    }
}

/// Arguments of `swarmsim test`.
#[derive(clap::Args, Debug, Clone)]
pub struct TestArgs {
    /// Scenario files, or directories searched recursively for `*.toml`.
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// Also write a JUnit XML report to FILE.
    #[arg(long, value_name = "FILE")]
    pub junit: Option<PathBuf>,
    /// Scenarios run side by side, each on one thread, at least 1 [default: all cores].
    // Zero is refused by the worker pool, with the same message as `sweep --jobs 0`.
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Rewrite each `[expect]` table to the measured values (in place; prints a diff).
    #[arg(long)]
    pub bless: bool,
    /// Only scenarios whose path or name contains TEXT.
    #[arg(long, value_name = "TEXT")]
    pub filter: Option<String>,
    /// Also write each scenario's summary, as `swarmsim run` writes it, to
    /// DIR/<file stem>.summary.json.
    #[arg(long, value_name = "DIR")]
    pub summaries: Option<PathBuf>,
}
