//! `swarmsim convert`: a run directory's records rewritten in another format.

use std::path::PathBuf;

use crate::record::{RecordFormat, convert_run};

/// Arguments of `swarmsim convert`.
#[derive(clap::Args, Debug, Clone)]
pub struct ConvertArgs {
    /// The run directory.
    pub run_dir: PathBuf,
    /// The format to write.
    #[arg(long, value_enum)]
    pub to: RecordFormat,
}

/// Runs `swarmsim convert`: prints each file written.
pub fn convert_command(args: &ConvertArgs) -> Result<(), String> {
    let converted = convert_run(&args.run_dir, args.to)?;
    if converted.is_empty() {
        println!(
            "{}: records are already {}",
            args.run_dir.display(),
            args.to
        );
    }
    for c in &converted {
        println!(
            "wrote {} ({} rows), removed {}",
            c.to.display(),
            c.rows,
            c.from.display()
        );
    }
    Ok(())
}
