//! `swarmsim plot`: the paper's figures from a run directory.

/// Arguments of `swarmsim plot`.
#[derive(clap::Args, Debug, Clone)]
pub struct PlotArgs {
    /// The run directory.
    pub run_dir: std::path::PathBuf,
}

/// Runs `swarmsim plot`.
pub fn plot_command(_args: &PlotArgs) -> Result<(), String> {
    Err("`swarmsim plot` is not available in this build yet".to_string())
}
