//! The `swarmsim` command.

use std::process::ExitCode;

use clap::Parser;
use swarmsim::cli::{
    Cli, Command, InterruptSignal, bench_command, check_command, human_summary, plot_command,
    plugins_command, replay_command, run_command, write_stdout,
};

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Run(args) => match run_command(&args) {
            Ok(outcome) => {
                if !args.quiet
                    && let Err(message) =
                        write_stdout(&human_summary(&outcome.summary, &outcome.out))
                {
                    eprintln!("error: {message}");
                    return ExitCode::FAILURE;
                }
                match outcome.interrupted {
                    Some(signal) => ExitCode::from(InterruptSignal::exit_code(signal)),
                    None => ExitCode::SUCCESS,
                }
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
        Command::Plugins => finish(plugins_command()),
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
