//! The file format of a run's trajectory and event records: CSV or Parquet.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

/// How `trajectory` and `events` records are written (`[output] format`, `--format`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum RecordFormat {
    /// Comma-separated text with a header line; floats in shortest round-trip form.
    #[default]
    Csv,
    /// Apache Parquet: typed columns, compressed, with the scenario in the key-value
    /// metadata.
    Parquet,
}

/// What a build without the `parquet` feature says of Parquet records.
pub const PARQUET_UNAVAILABLE: &str = "this swarmsim was built without Parquet support: build it with `--features parquet` (for example `cargo run --release --features parquet -- ...`), or write CSV";

impl RecordFormat {
    /// Both formats, in the order readers look for files.
    pub const ALL: [RecordFormat; 2] = [RecordFormat::Csv, RecordFormat::Parquet];

    /// The file extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            RecordFormat::Csv => "csv",
            RecordFormat::Parquet => "parquet",
        }
    }

    /// `<stem>.<extension>`.
    pub fn file_name(self, stem: &str) -> String {
        format!("{stem}.{}", self.extension())
    }

    /// `dir/<stem>.<extension>`.
    pub fn path(self, dir: &Path, stem: &str) -> PathBuf {
        dir.join(self.file_name(stem))
    }

    /// Why this build cannot write or read the format, when it cannot: Parquet needs the
    /// `parquet` feature.
    pub fn unavailable(self) -> Option<&'static str> {
        match self {
            RecordFormat::Parquet if !cfg!(feature = "parquet") => Some(PARQUET_UNAVAILABLE),
            RecordFormat::Csv | RecordFormat::Parquet => None,
        }
    }

    /// The record `stem` in `dir`, in whichever format it exists, with that format.
    ///
    /// A directory holding both (a conversion that was interrupted between writing the
    /// new file and removing the old) is read from CSV, the format conversion starts
    /// from or ends in, so the answer never depends on the order files are listed.
    pub fn find(dir: &Path, stem: &str) -> Option<(PathBuf, RecordFormat)> {
        Self::ALL
            .into_iter()
            .map(|format| (format.path(dir, stem), format))
            .find(|(path, _)| path.is_file())
    }
}

impl std::fmt::Display for RecordFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.extension())
    }
}
