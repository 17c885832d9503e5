//! Reading a text input (scenario, campaign) with the documented size limit: devices and
//! directories are refused before anything is read, and a file or pipe is never read
//! past [`MAX_SCENARIO_BYTES`].

use std::io::Read;
use std::os::unix::fs::FileTypeExt;
use std::path::Path;

use super::ScenarioError;
use super::numeric_limits::{MAX_SCENARIO_BYTES, human_bytes};

/// The UTF-8 text of the regular file at `path`; `what` ("scenario file", "campaign
/// file") names it in messages.
pub fn read_bounded_text(path: &Path, what: &str) -> Result<String, ScenarioError> {
    let fail = |message: String| ScenarioError::new(path, "", message);
    let cannot_read = |e: std::io::Error| fail(format!("cannot read the {what}: {e}"));
    let metadata = std::fs::metadata(path).map_err(cannot_read)?;
    let kind = metadata.file_type();
    // A pipe (`<(generate)`) is read like a file, up to the limit; a device never is.
    let refused = if kind.is_dir() {
        Some("a directory")
    } else if kind.is_char_device() || kind.is_block_device() {
        Some("a device")
    } else {
        None
    };
    if let Some(kind) = refused {
        return Err(fail(format!(
            "the {what} is {kind}, not a regular file; name a TOML file"
        )));
    }
    let too_large = || {
        fail(format!(
            "the {what} is larger than {}; {what}s are limited to that size",
            human_bytes(MAX_SCENARIO_BYTES)
        ))
    };
    if metadata.len() > MAX_SCENARIO_BYTES {
        return Err(too_large());
    }
    let file = std::fs::File::open(path).map_err(cannot_read)?;
    let mut bytes = Vec::new();
    // The file may grow between the check and the read.
    file.take(MAX_SCENARIO_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot_read)?;
    if bytes.len() as u64 > MAX_SCENARIO_BYTES {
        return Err(too_large());
    }
    String::from_utf8(bytes).map_err(|e| {
        fail(format!(
            "the {what} is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })
}
