//! Why a campaign cannot run, naming the file, the key, the run and the value.

use crate::scenario::ScenarioError;

/// A campaign that cannot be planned or run.
#[derive(Debug, thiserror::Error)]
pub enum CampaignError {
    /// A problem in the campaign file itself (or its base scenario), with file:line:column.
    #[error("{0}")]
    File(#[from] ScenarioError),
    /// A design point that does not make a valid scenario. Printed on one line, control
    /// characters escaped: an axis key is any TOML string, and a newline in it would
    /// otherwise split the message into lines that read as separate errors.
    #[error(
        "{}: run {run}: axis `{}` = {}: {}",
        one_line(file),
        one_line(axis),
        one_line(value),
        one_line(message)
    )]
    Point {
        /// The campaign file, with `:line:column` of the axis value to blame when it is
        /// written there.
        file: String,
        /// The first run of the point.
        run: String,
        /// The axis to blame (or every axis, when the error names none of them).
        axis: String,
        /// Its value in this point.
        value: String,
        /// The scenario's error.
        message: String,
    },
    /// A bad `--shard`, Slurm variable or other argument.
    #[error("{0}")]
    Argument(String),
    /// A file of the campaign directory cannot be written or read.
    #[error("{0}")]
    Io(String),
}

/// `text` with every control character (newline included) written as its escape, `\n`
/// for a newline, so it prints as one line.
pub(super) fn one_line(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_debug().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}
