//! `checkpoint.bin`: the whole state of a run at a step boundary, and how the run it
//! came from was started, so that `swarmsim run --resume` can continue it.
//!
//! The file is `SWSMCKPT`, the format version (u32, little-endian), the XxHash64 of the
//! rest of the file (u64, little-endian), then the [`Checkpoint`] in postcard: a file
//! damaged anywhere after its header is refused instead of resuming a different run. It
//! is written to a temporary file, synced and renamed over the previous one, so a run
//! killed while writing leaves the previous checkpoint whole.

use std::io::Write;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::scenario::ScenarioOverrides;

/// The file name inside the run directory; the run directory owns the name.
pub use crate::record::CHECKPOINT_FILE;

/// The temporary file a checkpoint is written to before the rename.
pub const CHECKPOINT_TEMPORARY: &str = ".checkpoint.bin.tmp";

/// The first bytes of every checkpoint.
const MAGIC: &[u8; 8] = b"SWSMCKPT";

/// The layout of [`Checkpoint`]; a file of another version is refused.
pub const CHECKPOINT_FORMAT: u32 = 2;

/// Signature, format version and checksum.
const HEADER_BYTES: usize = MAGIC.len() + 4 + 8;

/// The checksum of a checkpoint's contents.
fn checksum(contents: &[u8]) -> u64 {
    twox_hash::XxHash64::oneshot(0, contents)
}

/// How the run was started: what `--resume` needs to start it again the same way.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunOrigin {
    /// The scenario file as given on the command line.
    pub scenario_path: PathBuf,
    /// Its text.
    pub source: String,
    /// `--duration` and `--seed`.
    pub overrides: ScenarioOverrides,
    /// `--threads` (`None`: every core).
    pub threads: Option<usize>,
    /// `--force`.
    pub force: bool,
}

/// A saved run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// The version of swarmsim that wrote it; only the same version resumes it, since
    /// another could compute different numbers.
    pub swarmsim_version: String,
    /// [`Scenario::resolved_hash`](crate::scenario::Scenario::resolved_hash) of the
    /// scenario run.
    pub scenario_hash: u64,
    /// How the run was started.
    pub origin: RunOrigin,
    /// Steps completed.
    pub step: u64,
    /// Simulated time reached (s).
    pub sim_time: f64,
    /// Wall-clock time spent stepping so far (s).
    pub wall_time_s: f64,
    /// Each registered state, by name, in registration order.
    pub entries: Vec<(String, Vec<u8>)>,
}

/// Why a checkpoint cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    /// The file is missing or unreadable.
    #[error("cannot read {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The file is not a checkpoint, or is damaged.
    #[error("{path} is not a swarmsim checkpoint: {reason}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
}

impl Checkpoint {
    /// The file's bytes.
    pub fn to_bytes(&self) -> Result<Vec<u8>, String> {
        let mut bytes = MAGIC.to_vec();
        bytes.extend_from_slice(&CHECKPOINT_FORMAT.to_le_bytes());
        let contents = swarmsim_api::snapshot::encode(self)?;
        bytes.extend_from_slice(&checksum(&contents).to_le_bytes());
        bytes.extend(contents);
        Ok(bytes)
    }

    /// Writes `dir/checkpoint.bin` atomically: a temporary file beside it, synced, then
    /// renamed over it. Returns the file's size in bytes.
    pub fn write(&self, dir: &Path) -> Result<u64, String> {
        let bytes = self.to_bytes()?;
        let path = dir.join(CHECKPOINT_FILE);
        let temporary = dir.join(CHECKPOINT_TEMPORARY);
        let fail = |e: std::io::Error| format!("cannot write {}: {e}", path.display());
        let mut file = std::fs::File::create(&temporary).map_err(fail)?;
        file.write_all(&bytes).map_err(fail)?;
        file.sync_all().map_err(fail)?;
        drop(file);
        std::fs::rename(&temporary, &path).map_err(fail)?;
        Ok(bytes.len() as u64)
    }

    /// Reads `dir/checkpoint.bin`.
    pub fn read(dir: &Path) -> Result<Self, CheckpointError> {
        let path = dir.join(CHECKPOINT_FILE);
        let bytes = std::fs::read(&path).map_err(|source| CheckpointError::Read {
            path: path.clone(),
            source,
        })?;
        let invalid = |reason: String| CheckpointError::Invalid {
            path: path.clone(),
            reason,
        };
        let version_end = MAGIC.len() + 4;
        if bytes.len() < version_end || &bytes[..MAGIC.len()] != MAGIC {
            return Err(invalid(
                "it does not start with the checkpoint signature".into(),
            ));
        }
        let format =
            u32::from_le_bytes(bytes[MAGIC.len()..version_end].try_into().expect("4 bytes"));
        if format != CHECKPOINT_FORMAT {
            return Err(invalid(format!(
                "it has format version {format}; this swarmsim reads version {CHECKPOINT_FORMAT}"
            )));
        }
        if bytes.len() < HEADER_BYTES {
            return Err(invalid("it ends inside its header".into()));
        }
        let stored = u64::from_le_bytes(
            bytes[version_end..HEADER_BYTES]
                .try_into()
                .expect("8 bytes"),
        );
        let contents = &bytes[HEADER_BYTES..];
        if checksum(contents) != stored {
            return Err(invalid(
                "its contents do not match their checksum: the file is damaged (cut short or changed after it was written); start the run again".into(),
            ));
        }
        swarmsim_api::snapshot::decode(contents).map_err(invalid)
    }
}
