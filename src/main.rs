//! The `swarmsim` command.

use std::process::ExitCode;

use clap::Parser;
use swarmsim::cli::{
    Cli, Command, bench_command, check_command, human_summary, plot_command, plugins_command,
    replay_command, run_command,
};

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Run(args) => match run_command(&args) {
            Ok((summary, out)) => {
                if !args.quiet {
                    print!("{}", human_summary(&summary, &out));
                }
                ExitCode::SUCCESS
            }
            Err(message) => {
                eprintln!("error: {message}");
                ExitCode::FAILURE
            }
        },
        Command::Check(args) => finish(check_command(&args)),
        Command::Bench(args) => finish(bench_command(&args)),
        Command::Plot(args) => finish(plot_command(&args)),
        Command::Replay(args) => finish(replay_command(&args)),
        Command::Plugins => {
            plugins_command();
            ExitCode::SUCCESS
        }
    }
}

/// Prints an error and maps the outcome to the exit code.
fn finish(result: Result<(), String>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
