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
    /// Remove the original files once the new ones are written [default: keep them].
    #[arg(long)]
    pub replace: bool,
}

/// Runs `swarmsim convert`: prints each file written, and whether its original was
/// kept or removed.
pub fn convert_command(args: &ConvertArgs) -> Result<(), String> {
    if let Some(why) = args.to.unavailable() {
        return Err(format!("--to {}: {why}", args.to));
    }
    let converted = convert_run(&args.run_dir, args.to, args.replace)?;
    if converted.is_empty() {
        println!(
            "{}: records are already {}",
            args.run_dir.display(),
            args.to
        );
    }
    for c in &converted {
        let original = if c.removed {
            format!("removed {}", c.from.display())
        } else {
            format!(
                "kept {} (--replace removes it; readers use the CSV while both are there)",
                c.from.display()
            )
        };
        println!(
            "wrote {} ({} rows) from {}; {original}",
            c.to.display(),
            c.rows,
            c.from.display()
        );
    }
    Ok(())
}
