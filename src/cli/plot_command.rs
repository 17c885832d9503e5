//! `swarmsim plot`: the paper's figures from a run directory.

use std::path::PathBuf;

use crate::plot::{FigureFormat, PlotRequest, RunRecord, parse_robot_list, write_figures};

/// Arguments of `swarmsim plot`.
#[derive(clap::Args, Debug, Clone)]
pub struct PlotArgs {
    /// The run directory.
    pub run_dir: PathBuf,
    /// Directory for the figures [default: RUN_DIR/plots].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Image format.
    #[arg(long, value_enum, default_value_t = FigureFormat::Png)]
    pub format: FigureFormat,
    /// Robots to draw, e.g. `0,3,5-9` [default: every path, and up to 8 robots
    /// (trapped and colliding first) in colour and in the time plots].
    #[arg(long)]
    pub robots: Option<String>,
}

/// Runs `swarmsim plot`: prints each file written and each figure skipped.
pub fn plot_command(args: &PlotArgs) -> Result<(), String> {
    let record = RunRecord::load(&args.run_dir).map_err(|e| e.to_string())?;
    let robots = args
        .robots
        .as_deref()
        .map(|list| parse_robot_list(list, record.robots()))
        .transpose()
        .map_err(|e| e.to_string())?;
    let request = PlotRequest {
        out_dir: args
            .out
            .clone()
            .unwrap_or_else(|| args.run_dir.join("plots")),
        format: args.format,
        robots,
    };
    let outcome = write_figures(&record, &request).map_err(|e| e.to_string())?;
    let mut text = String::new();
    if let Some(label) = record.summary.interrupted_label() {
        text += &format!("note: {} is {label}\n", args.run_dir.display());
    }
    for file in &outcome.files {
        text += &format!("wrote {}\n", file.display());
    }
    for note in &outcome.notes {
        text += &format!("note: {note}\n");
    }
    super::write_stdout(&text)
}
