//! The output directory of a run, written in a staging directory and moved into place
//! only when the run succeeds, so a failed run never leaves files posing as a result.
//!
//! A run holds an exclusive lock on its target (`.<name>.lock` beside it, `flock`ed) from
//! start to move, so two runs can never write the same result; the target is checked
//! again at the move. Staging directories left by killed runs are cleaned up by the next
//! run into the same target.

use std::fs::{File, OpenOptions, TryLockError};
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

/// Why a run directory cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum RunDirectoryError {
    /// The directory holds files and `--force` was not given.
    #[error("output directory {0} is not empty; pass --force to overwrite it")]
    NotEmpty(PathBuf),
    /// The path names no directory a run could be moved to (`/`, `.`, `..`).
    #[error(
        "output directory {0} cannot be replaced by a run: name a directory to create (or to replace with --force), such as {1}"
    )]
    NoName(PathBuf, PathBuf),
    /// An ancestor of the directory is a regular file.
    #[error("cannot create output directory {path}: {ancestor} is a file, not a directory")]
    UnderAFile {
        /// The directory.
        path: PathBuf,
        /// The ancestor that is a file.
        ancestor: PathBuf,
    },
    /// The directory's parent cannot be created or written.
    #[error(
        "cannot create output directory {path}: its parent directory {parent} is not writable ({source})"
    )]
    ParentUnwritable {
        /// The directory.
        path: PathBuf,
        /// Its parent.
        parent: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// Another run holds the lock on the directory.
    #[error(
        "output directory {path} is in use by another swarmsim run (PID {pid}); wait for it to finish or choose another --out"
    )]
    InUse {
        /// The directory.
        path: PathBuf,
        /// The process holding the lock, as written in the lock file.
        pid: String,
    },
    /// The directory exists and cannot be read or replaced.
    #[error("output directory {path} is not usable: {source}")]
    Unwritable {
        /// The directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// Something other than a swarmsim run filled the directory while the run was going.
    #[error(
        "output directory {path} was filled by another program during the run and is left as it is; this run's files are in {kept}"
    )]
    FilledDuringRun {
        /// The directory.
        path: PathBuf,
        /// Where this run's files were moved instead.
        kept: PathBuf,
    },
    /// The final move failed.
    #[error("cannot move the run into {path}: {source}")]
    Move {
        /// The directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
}

/// A staging directory beside the requested one; dropped without [`Self::commit`] or
/// [`Self::commit_interrupted`], it is deleted.
#[derive(Debug)]
pub struct RunDirectory {
    target: PathBuf,
    staging: PathBuf,
    force: bool,
    committed: bool,
    /// Held, and so locked, until the directory is dropped.
    _lock: File,
    notes: Vec<String>,
}

impl RunDirectory {
    /// Prepares to write into `target`: checks that the target can be created or replaced,
    /// takes the lock on it, and removes staging directories of dead earlier runs.
    pub fn create(target: &Path, force: bool) -> Result<Self, RunDirectoryError> {
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .ok_or_else(|| RunDirectoryError::NoName(target.to_path_buf(), target.join("run")))?;
        let parent = parent_of(target);
        if let Some(ancestor) = parent.ancestors().find(|a| a.exists())
            && !ancestor.is_dir()
        {
            return Err(RunDirectoryError::UnderAFile {
                path: target.to_path_buf(),
                ancestor: ancestor.to_path_buf(),
            });
        }
        let parent_unwritable = |source| RunDirectoryError::ParentUnwritable {
            path: target.to_path_buf(),
            parent: parent.clone(),
            source,
        };
        std::fs::create_dir_all(&parent).map_err(parent_unwritable)?;
        let lock = take_lock(target, &parent.join(format!(".{name}.lock")))
            .map_err(|e| e.unwrap_or_else(&parent_unwritable))?;
        let unwritable = |source| RunDirectoryError::Unwritable {
            path: target.to_path_buf(),
            source,
        };
        if target.exists() {
            if !target.is_dir() {
                return Err(unwritable(std::io::Error::other(
                    "it exists and is not a directory",
                )));
            }
            if !is_empty(target).map_err(unwritable)? && !force {
                return Err(RunDirectoryError::NotEmpty(target.to_path_buf()));
            }
        }
        let notes = remove_stale_staging(&parent, &name);
        let staging = sibling(target, "partial");
        if staging.exists() {
            std::fs::remove_dir_all(&staging).map_err(parent_unwritable)?;
        }
        std::fs::create_dir(&staging).map_err(parent_unwritable)?;
        // Probe writability now rather than after a long run.
        std::fs::write(staging.join(".probe"), b"").map_err(parent_unwritable)?;
        std::fs::remove_file(staging.join(".probe")).map_err(parent_unwritable)?;
        Ok(Self {
            target: target.to_path_buf(),
            staging,
            force,
            committed: false,
            _lock: lock,
            notes,
        })
    }

    /// Where files are written until the run succeeds.
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// The final location.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// What the start found worth telling: staging directories of earlier runs removed
    /// or left in place.
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// Where an interrupted run is kept: `<name>.interrupted` beside the target.
    pub fn interrupted_path(&self) -> PathBuf {
        let name = self
            .target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        parent_of(&self.target).join(format!("{name}.interrupted"))
    }

    /// Moves the finished run into place, replacing what `--force` allowed to replace.
    ///
    /// The target is checked again first: the lock keeps other runs out, but not other
    /// programs. The old directory is moved aside and deleted only once the new one is in
    /// place, so a failed move leaves the old result untouched.
    pub fn commit(mut self) -> Result<PathBuf, RunDirectoryError> {
        let moved = |source| RunDirectoryError::Move {
            path: self.target.clone(),
            source,
        };
        if self.target.exists() && !self.force && !is_empty(&self.target).unwrap_or(false) {
            let name = self
                .target
                .file_name()
                .unwrap_or_default()
                .to_string_lossy();
            let kept = parent_of(&self.target).join(format!("{name}.kept-{}", std::process::id()));
            std::fs::rename(&self.staging, &kept).map_err(moved)?;
            self.committed = true;
            return Err(RunDirectoryError::FilledDuringRun {
                path: self.target.clone(),
                kept,
            });
        }
        let replaced = self
            .target
            .exists()
            .then(|| sibling(&self.target, "replaced"));
        if let Some(aside) = &replaced {
            std::fs::rename(&self.target, aside).map_err(moved)?;
        }
        if let Err(e) = std::fs::rename(&self.staging, &self.target) {
            if let Some(aside) = &replaced {
                let _ = std::fs::rename(aside, &self.target);
            }
            return Err(moved(e));
        }
        self.committed = true;
        if let Some(aside) = &replaced {
            std::fs::remove_dir_all(aside).map_err(moved)?;
        }
        // An earlier failed run's leftovers would now contradict the result.
        let stale = incomplete_path(&self.target);
        if stale.is_dir() {
            std::fs::remove_dir_all(&stale).map_err(moved)?;
        }
        Ok(self.target.clone())
    }

    /// Moves an interrupted run to [`Self::interrupted_path`], replacing an earlier
    /// interrupted run of the same target; the target itself is left alone.
    pub fn commit_interrupted(mut self) -> Result<PathBuf, RunDirectoryError> {
        let path = self.interrupted_path();
        let moved = |source| RunDirectoryError::Move {
            path: path.clone(),
            source,
        };
        if path.exists() {
            std::fs::remove_dir_all(&path).map_err(moved)?;
        }
        std::fs::rename(&self.staging, &path).map_err(moved)?;
        self.committed = true;
        Ok(path)
    }

    /// Keeps what a run that stopped early wrote, as `<target>.incomplete` (replacing an
    /// older one), with `incomplete.txt` saying why. The target itself is not touched:
    /// nothing there poses as a finished result.
    pub fn keep_incomplete(mut self, failure: &str) -> std::io::Result<PathBuf> {
        let kept = incomplete_path(&self.target);
        std::fs::write(
            self.staging.join("incomplete.txt"),
            format!("the run stopped early: {failure}\n"),
        )?;
        if kept.exists() {
            std::fs::remove_dir_all(&kept)?;
        }
        std::fs::rename(&self.staging, &kept)?;
        self.committed = true;
        Ok(kept)
    }
}

/// The directory holding `target`; `.` for a bare name.
fn parent_of(target: &Path) -> PathBuf {
    match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

fn is_empty(dir: &Path) -> std::io::Result<bool> {
    Ok(std::fs::read_dir(dir)?.next().is_none())
}

/// Opens and `flock`s the lock file, writing this process's id into it. `Err(Some(_))` is
/// a lock held by another run, `Err(None)` an I/O failure.
fn take_lock(
    target: &Path,
    path: &Path,
) -> Result<File, Result<RunDirectoryError, std::io::Error>> {
    let mut file = OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .open(path)
        .map_err(Err)?;
    match file.try_lock() {
        Ok(()) => {}
        Err(TryLockError::WouldBlock) => {
            let mut pid = String::new();
            let _ = file.read_to_string(&mut pid);
            let pid = pid.trim();
            return Err(Ok(RunDirectoryError::InUse {
                path: target.to_path_buf(),
                pid: if pid.is_empty() { "unknown" } else { pid }.to_string(),
            }));
        }
        Err(TryLockError::Error(e)) => return Err(Err(e)),
    }
    file.set_len(0).map_err(Err)?;
    file.rewind().map_err(Err)?;
    writeln!(file, "{}", std::process::id()).map_err(Err)?;
    file.flush().map_err(Err)?;
    Ok(file)
}

/// Removes `.<name>.partial-<pid>` and `.<name>.replaced-<pid>` directories whose process
/// is gone (a run killed by SIGKILL leaves one); reports those whose process still runs.
fn remove_stale_staging(parent: &Path, name: &str) -> Vec<String> {
    let mut notes = Vec::new();
    let Ok(entries) = std::fs::read_dir(parent) else {
        return notes;
    };
    let prefixes = [format!(".{name}.partial-"), format!(".{name}.replaced-")];
    let mut stale: Vec<(PathBuf, i32)> = entries
        .filter_map(Result::ok)
        .filter_map(|entry| {
            let file_name = entry.file_name().to_string_lossy().into_owned();
            let pid = prefixes
                .iter()
                .find_map(|p| file_name.strip_prefix(p.as_str()))?
                .parse::<i32>()
                .ok()?;
            Some((entry.path(), pid))
        })
        .collect();
    stale.sort();
    for (path, pid) in stale {
        if pid != std::process::id() as i32 && process_is_alive(pid) {
            notes.push(format!(
                "{} belongs to process {pid}, which is still running; left in place",
                path.display()
            ));
        } else {
            match std::fs::remove_dir_all(&path) {
                Ok(()) => notes.push(format!(
                    "removed {}, left by run {pid}, which is no longer running",
                    path.display()
                )),
                Err(e) => notes.push(format!(
                    "cannot remove {}, left by run {pid}: {e}",
                    path.display()
                )),
            }
        }
    }
    notes
}

/// `true` unless the system says there is no process `pid` (a process of another user
/// counts as alive).
fn process_is_alive(pid: i32) -> bool {
    use nix::errno::Errno;
    use nix::sys::signal::kill;
    use nix::unistd::Pid;
    pid > 0 && !matches!(kill(Pid::from_raw(pid), None), Err(Errno::ESRCH))
}

/// `<target>.incomplete`: where a run that stopped early leaves its records.
pub fn incomplete_path(target: &Path) -> PathBuf {
    let mut name = target
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_else(|| "run".into());
    name.push(".incomplete");
    target.with_file_name(name)
}

/// A hidden directory beside `target`, `.<name>.<purpose>-<pid>`, on the same file
/// system so that renaming it into place is atomic.
fn sibling(target: &Path, purpose: &str) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".to_string());
    parent_of(target).join(format!(".{name}.{purpose}-{}", std::process::id()))
}

impl Drop for RunDirectory {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}
