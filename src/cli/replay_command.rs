//! `swarmsim replay`: a self-contained HTML animation of a run directory.

use std::path::PathBuf;

use crate::plot::RunRecord;
use crate::replay::{ReplayData, replay_page};

/// Arguments of `swarmsim replay`.
#[derive(clap::Args, Debug, Clone)]
pub struct ReplayArgs {
    /// The run directory.
    pub run_dir: PathBuf,
    /// The HTML file to write [default: RUN_DIR/replay.html].
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Runs `swarmsim replay`: writes the page and prints where it is.
pub fn replay_command(args: &ReplayArgs) -> Result<(), String> {
    let record = RunRecord::load(&args.run_dir).map_err(|e| e.to_string())?;
    let table = record.trajectory.as_ref().filter(|t| t.frames() > 0).ok_or_else(|| {
        format!(
            "{} has no trajectory rows to replay (was the run made with output.trajectory = false?)",
            args.run_dir.display()
        )
    })?;
    let data = ReplayData::pack(&record, table);
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| args.run_dir.join("replay.html"));
    // The run's records and summary are the page's inputs; an earlier page is not.
    let run_files: Vec<PathBuf> = std::fs::read_dir(&args.run_dir)
        .map(|entries| {
            entries
                .flatten()
                .map(|e| e.path())
                .filter(|p| p.extension().is_none_or(|e| e != "html"))
                .collect()
        })
        .unwrap_or_default();
    super::input_overwrite::refuse_input_as_output(
        "--out",
        &out,
        run_files.iter().map(PathBuf::as_path),
    )?;
    if let Some(parent) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)
            .map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
    }
    std::fs::write(&out, replay_page(&data))
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    let every = if data.meta.stride > 1 {
        format!(
            " (every {}th recorded frame, to keep the page small)",
            data.meta.stride
        )
    } else {
        String::new()
    };
    let robots = match data.meta.robots {
        1 => "1 robot".to_string(),
        n => format!("{n} robots"),
    };
    let interrupted = record
        .summary
        .interrupted_label()
        .map_or(String::new(), |label| format!(" ({label})"));
    super::write_stdout(&format!(
        "wrote {}: {robots}, {} frames{every}{interrupted}\n",
        out.display(),
        data.meta.frames
    ))
}
