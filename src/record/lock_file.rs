//! A `flock`ed lock file holding its holder's process id, so that a process refused the
//! lock can name the one that holds it.
//!
//! A lock file is removed by the last holder while still locked (the file closes
//! after), so a directory holds no lock files once nothing holds them. A lock taken on a
//! file that is no longer at its path protects nothing: it is let go, and the file at
//! the path (made anew if need be) is tried again.

use std::fs::{File, OpenOptions, TryLockError};
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

/// How a lock is held.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LockMode {
    /// No other holder at all.
    Exclusive,
    /// Other shared holders, but no exclusive one.
    Shared,
}

/// Why a lock was not taken.
#[derive(Debug)]
pub enum LockError {
    /// Another process holds it.
    Held {
        /// The live holders' process ids written in the lock file, comma-separated
        /// ("unknown" when none is).
        pid: String,
    },
    /// The lock file cannot be made, opened or locked.
    Io(std::io::Error),
}

/// A lock held until dropped.
#[derive(Debug)]
pub struct LockFile {
    file: File,
    path: PathBuf,
}

impl LockFile {
    /// Opens (making it if need be) and locks the file at `path` without waiting, and
    /// writes this process's id into it.
    pub fn take(path: &Path, mode: LockMode) -> Result<Self, LockError> {
        use std::os::unix::fs::MetadataExt;
        loop {
            let mut file = OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .open(path)
                .map_err(LockError::Io)?;
            let locked = match mode {
                LockMode::Exclusive => file.try_lock(),
                LockMode::Shared => file.try_lock_shared(),
            };
            match locked {
                Ok(()) => {}
                Err(TryLockError::WouldBlock) => {
                    let holders = live_holders(&mut file);
                    return Err(LockError::Held {
                        pid: if holders.is_empty() {
                            "unknown".to_string()
                        } else {
                            holders.join(", ")
                        },
                    });
                }
                Err(TryLockError::Error(e)) => return Err(LockError::Io(e)),
            }
            let held = file.metadata().map_err(LockError::Io)?;
            let still_there = match std::fs::metadata(path) {
                Ok(now) => now.dev() == held.dev() && now.ino() == held.ino(),
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => false,
                Err(e) => return Err(LockError::Io(e)),
            };
            if !still_there {
                continue;
            }
            // A shared holder adds its id to those of the other live holders. Two taking
            // it at the same moment may each drop the other's: the file then names one.
            let mut holders = match mode {
                LockMode::Exclusive => Vec::new(),
                LockMode::Shared => live_holders(&mut file),
            };
            holders.push(std::process::id().to_string());
            file.set_len(0).map_err(LockError::Io)?;
            file.rewind().map_err(LockError::Io)?;
            writeln!(file, "{}", holders.join("\n")).map_err(LockError::Io)?;
            file.flush().map_err(LockError::Io)?;
            return Ok(Self {
                file,
                path: path.to_path_buf(),
            });
        }
    }
}

/// The process ids written in `file` whose process still runs, in file order.
fn live_holders(file: &mut File) -> Vec<String> {
    let mut text = String::new();
    let _ = file.rewind().and_then(|_| file.read_to_string(&mut text));
    text.lines()
        .map(str::trim)
        .filter(|pid| pid.parse().is_ok_and(process_is_alive))
        .map(str::to_string)
        .collect()
}

/// `true` unless the system says there is no process `pid` (a process of another user
/// counts as alive).
pub(super) fn process_is_alive(pid: i32) -> bool {
    use nix::errno::Errno;
    use nix::sys::signal::kill;
    use nix::unistd::Pid;
    pid > 0 && !matches!(kill(Pid::from_raw(pid), None), Err(Errno::ESRCH))
}

impl Drop for LockFile {
    fn drop(&mut self) {
        // Removed only by the last holder: an exclusive lock (taken now for a shared one)
        // means no other process holds it. A process that opened the file but has not
        // locked it yet sees it gone and makes a new one.
        if self.file.try_lock().is_ok() {
            let _ = std::fs::remove_file(&self.path);
        }
    }
}
