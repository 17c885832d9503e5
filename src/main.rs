//! The `swarmsim` command: the core stages and every shipped plugin.

fn main() -> std::process::ExitCode {
    swarmsim::cli::main_with(swarmsim::default_plugins())
}
