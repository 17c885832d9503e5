//! `swarmsim check`: the paper's guarantees evaluated for a scenario.

/// Arguments of `swarmsim check`.
#[derive(clap::Args, Debug, Clone)]
pub struct CheckArgs {
    /// The scenario file.
    pub scenario: std::path::PathBuf,
}

/// Runs `swarmsim check`.
pub fn check_command(_args: &CheckArgs) -> Result<(), String> {
    Err("`swarmsim check` is not available in this build yet".to_string())
}
