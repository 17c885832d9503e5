//! `swarmsim sweep plot`: a metric of a merged campaign over its axes.

use std::path::PathBuf;

/// Arguments of `swarmsim sweep plot`.
#[derive(clap::Args, Debug, Clone)]
pub struct SweepPlotArgs {
    /// The campaign directory (with results.csv).
    pub dir: PathBuf,
}

/// Runs `swarmsim sweep plot`.
pub fn sweep_plot_command(_args: &SweepPlotArgs) -> Result<(), String> {
    Err("not yet".into())
}
