//! Text for standard output, written so that a closed pipe ends output quietly and any
//! other failure (a full disk, say) becomes an error message instead of a panic.

use std::io::{ErrorKind, Write};

/// Writes `text` to standard output and flushes it. A reader that went away
/// (`swarmsim ... | head`) is not an error: the rest is dropped silently.
pub fn write_stdout(text: &str) -> Result<(), String> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(format!("cannot write to standard output: {e}")),
    }
}
