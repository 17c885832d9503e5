//! The `swarmsim` command.

use std::process::ExitCode;

use clap::Parser;
use swarmsim::cli::{Cli, Command, human_summary, plugins_command, run_command};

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
        Command::Plugins => {
            plugins_command();
            ExitCode::SUCCESS
        }
    }
}
