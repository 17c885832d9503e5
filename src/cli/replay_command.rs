//! `swarmsim replay`: a self-contained HTML animation of a run directory.

/// Arguments of `swarmsim replay`.
#[derive(clap::Args, Debug, Clone)]
pub struct ReplayArgs {
    /// The run directory.
    pub run_dir: std::path::PathBuf,
}

/// Runs `swarmsim replay`.
pub fn replay_command(_args: &ReplayArgs) -> Result<(), String> {
    Err("`swarmsim replay` is not available in this build yet".to_string())
}
