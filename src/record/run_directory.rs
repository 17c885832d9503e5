//! The output directory of a run, written in a staging directory and moved into place
//! only when the run succeeds, so a failed run never leaves files posing as a result.
//!
//! A run holds an exclusive lock on its target (`.<name>.lock` beside it, `flock`ed) from
//! start to move, so two runs can never write the same result; the target is checked
//! again at the move. The lock file is removed when the run ends, so a directory of runs
//! holds only runs. Staging directories left by killed runs are cleaned up by the next
//! run into the same target.

use super::lock_file::{LockError, LockFile, LockMode, process_is_alive};
use std::path::{Path, PathBuf};

/// The checkpoint file inside a run directory (`run --resume` continues from it).
pub const CHECKPOINT_FILE: &str = "checkpoint.bin";

/// Why a run directory cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum RunDirectoryError {
    /// The directory holds files and `--force` was not given.
    #[error("output directory {0} is not empty; pass --force to overwrite it")]
    NotEmpty(PathBuf),
    /// `--force` was given, but the directory holds files no swarmsim run wrote.
    #[error(
        "output directory {0} holds files but is not a swarmsim run directory (it has no summary.json or {outcome} written by swarmsim); --force replaces only an earlier run's directory: move its files away or choose another --out",
        outcome = OUTCOME_FILE
    )]
    NotARun(PathBuf),
    /// The directory is the current directory or holds it.
    #[error(
        "output directory {path} is the current directory or one of its ancestors ({cwd}); a run never replaces it: choose another --out"
    )]
    HoldsCurrentDirectory {
        /// The directory.
        path: PathBuf,
        /// The current directory, resolved.
        cwd: PathBuf,
    },
    /// The directory holds a file the run reads.
    #[error(
        "output directory {path} holds {input}, which this run reads; a run never replaces its own input: choose another --out"
    )]
    HoldsInput {
        /// The directory.
        path: PathBuf,
        /// The input file inside it.
        input: PathBuf,
    },
    /// The directory's name leaves no room for the files kept beside it.
    #[error(
        "output directory {path}: its name is {bytes} bytes, and a run keeps files beside it with longer names (.NAME.partial-PID, NAME.interrupted), so names are limited to {limit} bytes; choose a shorter --out or scenario `name`",
        limit = MAX_TARGET_NAME_BYTES
    )]
    NameTooLong {
        /// The directory.
        path: PathBuf,
        /// Length of its name in bytes.
        bytes: usize,
    },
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
    /// `--resume` found no run to continue.
    #[error("nothing to resume at {path}: {reason}")]
    NothingToResume {
        /// The directory named.
        path: PathBuf,
        /// What was looked for and not found.
        reason: String,
    },
    /// `--resume` named a run that finished.
    #[error(
        "{0} is a completed run (summary.json says \"status\": \"completed\"); there is nothing to resume"
    )]
    Completed(PathBuf),
    /// A run directory to resume holds no checkpoint.
    #[error(
        "{0} holds no checkpoint.bin: the run did not set [output] checkpoint_every and was not interrupted by SIGINT or SIGTERM, or it was killed before its first checkpoint"
    )]
    NoCheckpoint(PathBuf),
    /// A run directory to resume writes Parquet records, which checkpoints cannot continue.
    #[error(
        "{0} holds Parquet records, and Parquet runs cannot be resumed: a Parquet file is written once, footer last, so such a run writes no checkpoint; start it again (with CSV records, `output.format = \"csv\"`, it can be resumed)"
    )]
    Parquet(PathBuf),
    /// More than one run could be resumed.
    #[error("more than one run to resume for {path}: {}; name the one to continue", .candidates.iter().map(|c| c.display().to_string()).collect::<Vec<_>>().join(", "))]
    SeveralToResume {
        /// The target.
        path: PathBuf,
        /// The directories holding a checkpoint.
        candidates: Vec<PathBuf>,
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

/// File name of a campaign run's outcome inside its run directory; its presence, like a
/// summary's, marks a directory a run wrote.
pub const OUTCOME_FILE: &str = "run.json";

/// Longest name of a run directory (bytes): file systems allow 255, and the longest
/// name kept beside it, `.NAME.replaced-PID`, adds 20.
pub const MAX_TARGET_NAME_BYTES: usize = 235;

/// A staging directory beside the requested one; dropped without [`Self::commit`] or
/// [`Self::commit_interrupted`], it is deleted (or, adopted from a run to resume, given
/// back).
#[derive(Debug)]
pub struct RunDirectory {
    target: PathBuf,
    staging: PathBuf,
    force: bool,
    committed: bool,
    /// Where an adopted directory goes back to if the run does not commit.
    give_back_to: Option<PathBuf>,
    /// Held, and so locked, until the directory is dropped.
    _lock: LockFile,
    notes: Vec<String>,
}

impl RunDirectory {
    /// Prepares to write into `target`: checks that the target can be created or replaced,
    /// takes the lock on it, and removes staging directories of dead earlier runs.
    pub fn create(target: &Path, force: bool) -> Result<Self, RunDirectoryError> {
        Self::create_reading(target, force, &[])
    }

    /// [`Self::create`] for a run that reads `inputs` (its scenario file): a target
    /// holding one of them is refused, even with `force`.
    pub fn create_reading(
        target: &Path,
        force: bool,
        inputs: &[&Path],
    ) -> Result<Self, RunDirectoryError> {
        Self::create_cleaning(target, force, inputs, true)
    }

    /// [`Self::create`] for a target whose stale staging siblings the caller removed
    /// already: a sweep does so once for all its runs, under its campaign lock, rather
    /// than list the directory holding every run of the campaign again for each run.
    pub fn create_swept(target: &Path, force: bool) -> Result<Self, RunDirectoryError> {
        Self::create_cleaning(target, force, &[], false)
    }

    fn create_cleaning(
        target: &Path,
        force: bool,
        inputs: &[&Path],
        clean: bool,
    ) -> Result<Self, RunDirectoryError> {
        let prepared = Prepared::new(target, force, inputs)?;
        let notes = if clean {
            remove_stale_staging(&prepared.parent, &prepared.name, None)
        } else {
            Vec::new()
        };
        let staging = sibling(target, "partial");
        let parent_unwritable = |source| prepared.parent_unwritable(source);
        if staging.exists() {
            std::fs::remove_dir_all(&staging).map_err(parent_unwritable)?;
        }
        std::fs::create_dir(&staging).map_err(parent_unwritable)?;
        // Probe writability now rather than after a long run.
        std::fs::write(staging.join(".probe"), b"").map_err(parent_unwritable)?;
        std::fs::remove_file(staging.join(".probe")).map_err(parent_unwritable)?;
        Ok(prepared.into_directory(staging, notes))
    }

    /// Prepares to continue the run in `source` (found by [`find_resumable`]) into its
    /// target: the same checks and lock as [`Self::create`], then `source` itself
    /// becomes the staging directory, its files kept. Dropped without a commit (the
    /// resumed run failed), it goes back to where it was, still resumable. A target
    /// holding one of `inputs` is refused.
    pub fn adopt(
        resumable: &Resumable,
        force: bool,
        inputs: &[&Path],
    ) -> Result<Self, RunDirectoryError> {
        let target = &resumable.target;
        let prepared = Prepared::new(target, force, inputs)?;
        let notes = remove_stale_staging(&prepared.parent, &prepared.name, Some(&resumable.dir));
        let staging = sibling(target, "partial");
        let parent_unwritable = |source| prepared.parent_unwritable(source);
        if staging != resumable.dir {
            if staging.exists() {
                std::fs::remove_dir_all(&staging).map_err(parent_unwritable)?;
            }
            std::fs::rename(&resumable.dir, &staging).map_err(parent_unwritable)?;
        }
        let mut directory = prepared.into_directory(staging, notes);
        directory.give_back_to = Some(resumable.dir.clone());
        Ok(directory)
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
        if self.target.exists() && !replaceable(&self.target, self.force) {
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

/// A target checked and locked, before its staging directory exists.
struct Prepared {
    target: PathBuf,
    name: String,
    parent: PathBuf,
    force: bool,
    lock: LockFile,
}

impl Prepared {
    /// Checks that `target` can be created or replaced (with `force`, only if it is a
    /// run's directory holding neither the current directory nor one of `inputs`) and
    /// takes the lock on it.
    fn new(target: &Path, force: bool, inputs: &[&Path]) -> Result<Self, RunDirectoryError> {
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .ok_or_else(|| RunDirectoryError::NoName(target.to_path_buf(), target.join("run")))?;
        // Before the lock file, which has a longer name, is made.
        if name.len() > MAX_TARGET_NAME_BYTES {
            return Err(RunDirectoryError::NameTooLong {
                path: target.to_path_buf(),
                bytes: name.len(),
            });
        }
        // Before anything (the lock file) is made beside the target.
        refuse_to_replace(target, inputs)?;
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
        let lock_path = parent.join(format!(".{name}.lock"));
        let lock = LockFile::take(&lock_path, LockMode::Exclusive).map_err(|e| match e {
            LockError::Held { pid } => RunDirectoryError::InUse {
                path: target.to_path_buf(),
                pid,
            },
            LockError::Io(e) => parent_unwritable(e),
        })?;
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
            if !is_empty(target).map_err(unwritable)? {
                if !force {
                    return Err(RunDirectoryError::NotEmpty(target.to_path_buf()));
                }
                if !is_run_directory(target) {
                    return Err(RunDirectoryError::NotARun(target.to_path_buf()));
                }
            }
        }
        Ok(Self {
            target: target.to_path_buf(),
            name,
            parent,
            force,
            lock,
        })
    }

    fn parent_unwritable(&self, source: std::io::Error) -> RunDirectoryError {
        RunDirectoryError::ParentUnwritable {
            path: self.target.clone(),
            parent: self.parent.clone(),
            source,
        }
    }

    fn into_directory(self, staging: PathBuf, notes: Vec<String>) -> RunDirectory {
        RunDirectory {
            target: self.target,
            staging,
            force: self.force,
            committed: false,
            give_back_to: None,
            _lock: self.lock,
            notes,
        }
    }
}

/// A run that `--resume` can continue: the directory holding its checkpoint (the staging
/// directory a killed run left, or `<name>.interrupted`) and the target it belongs to.
#[derive(Clone, Debug, PartialEq)]
pub struct Resumable {
    /// Where the run goes when it finishes.
    pub target: PathBuf,
    /// The directory holding `checkpoint.bin` and the output files.
    pub dir: PathBuf,
}

/// Finds the run to continue from `run_dir`: a staging directory `.<name>.partial-<pid>`
/// or an interrupted run `<name>.interrupted` named directly, or a target, beside which
/// exactly one of those must hold a checkpoint.
pub fn find_resumable(run_dir: &Path) -> Result<Resumable, RunDirectoryError> {
    let name = run_dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| RunDirectoryError::NothingToResume {
            path: run_dir.to_path_buf(),
            reason: "name a run directory".into(),
        })?;
    let parent = parent_of(run_dir);
    let has_checkpoint = |dir: &Path| dir.join(CHECKPOINT_FILE).is_file();
    let named = |target_name: &str| {
        let found = Resumable {
            target: run_dir.with_file_name(target_name),
            dir: run_dir.to_path_buf(),
        };
        if has_checkpoint(run_dir) {
            Ok(found)
        } else if run_dir.is_dir() {
            Err(no_checkpoint(run_dir))
        } else {
            Err(RunDirectoryError::NothingToResume {
                path: run_dir.to_path_buf(),
                reason: "no such directory".into(),
            })
        }
    };
    if let Some((target_name, pid)) = name
        .strip_prefix('.')
        .and_then(|rest| rest.rsplit_once(".partial-"))
        && pid.parse::<u32>().is_ok()
    {
        return named(target_name);
    }
    if let Some(target_name) = name.strip_suffix(".interrupted") {
        return named(target_name);
    }
    let interrupted = run_dir.with_file_name(format!("{name}.interrupted"));
    let prefix = format!(".{name}.partial-");
    let mut staging: Vec<PathBuf> = std::fs::read_dir(&parent)
        .map(|entries| {
            entries
                .filter_map(Result::ok)
                .filter(|e| {
                    e.file_name()
                        .to_string_lossy()
                        .strip_prefix(prefix.as_str())
                        .is_some_and(|pid| pid.parse::<u32>().is_ok())
                })
                .map(|e| run_dir.with_file_name(e.file_name()))
                .collect()
        })
        .unwrap_or_default();
    staging.sort();
    let found: Vec<PathBuf> = staging
        .iter()
        .chain(std::iter::once(&interrupted))
        .filter(|d| has_checkpoint(d))
        .cloned()
        .collect();
    match found.as_slice() {
        [dir] => Ok(Resumable {
            target: run_dir.to_path_buf(),
            dir: dir.clone(),
        }),
        [] => {
            let without = staging
                .into_iter()
                .chain(std::iter::once(interrupted).filter(|d| d.is_dir()))
                .next();
            if let Some(dir) = without {
                Err(no_checkpoint(&dir))
            } else if is_completed(run_dir) {
                Err(RunDirectoryError::Completed(run_dir.to_path_buf()))
            } else {
                Err(RunDirectoryError::NothingToResume {
                    path: run_dir.to_path_buf(),
                    reason: format!(
                        "no staging directory of a killed run (.{name}.partial-<pid>) and no {name}.interrupted beside it"
                    ),
                })
            }
        }
        _ => Err(RunDirectoryError::SeveralToResume {
            path: run_dir.to_path_buf(),
            candidates: found,
        }),
    }
}

/// Why `dir`, a run to resume, cannot be: it has no checkpoint, or writes Parquet.
fn no_checkpoint(dir: &Path) -> RunDirectoryError {
    let parquet = super::RecordFormat::Parquet;
    if parquet.path(dir, super::EventRow::STEM).is_file()
        || parquet.path(dir, super::TrajectoryRow::STEM).is_file()
    {
        RunDirectoryError::Parquet(dir.to_path_buf())
    } else {
        RunDirectoryError::NoCheckpoint(dir.to_path_buf())
    }
}

/// Whether `dir` holds a finished run.
fn is_completed(dir: &Path) -> bool {
    std::fs::read_to_string(dir.join("summary.json"))
        .ok()
        .and_then(|text| serde_json::from_str::<serde_json::Value>(&text).ok())
        .is_some_and(|summary| summary["status"] == "completed")
}

/// Whether `dir` was written by a swarmsim run: its `summary.json` names the swarmsim
/// version that wrote it, or it holds the outcome file of a campaign run.
fn is_run_directory(dir: &Path) -> bool {
    let json_with = |name: &str, key: &str| {
        let path = dir.join(name);
        // A summary is a few KiB; anything far larger is not one.
        std::fs::metadata(&path)
            .is_ok_and(|m| {
                m.is_file() && m.len() <= crate::scenario::numeric_limits::MAX_SCENARIO_BYTES
            })
            .then(|| std::fs::read_to_string(&path).ok())
            .flatten()
            .and_then(|text| serde_json::from_str::<serde_json::Value>(&text).ok())
            .is_some_and(|value| value.get(key).is_some())
    };
    json_with("summary.json", "swarmsim_version") || json_with(OUTCOME_FILE, "spec_hash")
}

/// Whether an existing `target` may be replaced at the move: empty, or, with `force`, a
/// run's directory.
fn replaceable(target: &Path, force: bool) -> bool {
    is_empty(target).unwrap_or(false) || (force && is_run_directory(target))
}

/// Refuses an existing `target` that is (or holds) the current directory or holds one of
/// `inputs`, however the paths are written: both sides are resolved (`..`, symlinks).
fn refuse_to_replace(target: &Path, inputs: &[&Path]) -> Result<(), RunDirectoryError> {
    let Ok(resolved) = target.canonicalize() else {
        return Ok(());
    };
    if let Ok(cwd) = std::env::current_dir().and_then(|d| d.canonicalize())
        && cwd.starts_with(&resolved)
    {
        return Err(RunDirectoryError::HoldsCurrentDirectory {
            path: target.to_path_buf(),
            cwd,
        });
    }
    for input in inputs {
        if let Ok(file) = input.canonicalize()
            && file.starts_with(&resolved)
        {
            return Err(RunDirectoryError::HoldsInput {
                path: target.to_path_buf(),
                input: input.to_path_buf(),
            });
        }
    }
    Ok(())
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

/// Removes `.<name>.partial-<pid>` and `.<name>.replaced-<pid>` directories whose process
/// is gone (a run killed by SIGKILL leaves one); reports those whose process still runs.
fn remove_stale_staging(parent: &Path, name: &str, keep: Option<&Path>) -> Vec<String> {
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
    // By name: both are beside the target, but one path may be spelt `./.x`, the other `.x`.
    stale.retain(|(path, _)| keep.is_none_or(|k| path.file_name() != k.file_name()));
    stale.sort();
    for (path, pid) in stale {
        if pid != std::process::id() as i32 && process_is_alive(pid) {
            notes.push(format!(
                "{} belongs to process {pid}, which is still running; left in place",
                path.display()
            ));
        } else {
            let lost = if path.join(CHECKPOINT_FILE).is_file() {
                "; its checkpoint is gone with it (`swarmsim run --resume` continues such a run instead)"
            } else {
                ""
            };
            match std::fs::remove_dir_all(&path) {
                Ok(()) => notes.push(format!(
                    "removed {}, left by run {pid}, which is no longer running{lost}",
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
            match &self.give_back_to {
                Some(source) => {
                    let _ = std::fs::rename(&self.staging, source);
                }
                None => {
                    let _ = std::fs::remove_dir_all(&self.staging);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entries(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .expect("readable")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn the_lock_file_is_held_during_the_run_and_gone_after_it() {
        let parent = tempfile::tempdir().expect("temporary folder");
        let target = parent.path().join("r00000");
        let directory = RunDirectory::create(&target, false).expect("a new run");
        assert!(parent.path().join(".r00000.lock").is_file());
        // A second run into the same target is refused while the first holds the lock.
        assert!(matches!(
            RunDirectory::create(&target, true),
            Err(RunDirectoryError::InUse { .. })
        ));
        std::fs::write(directory.path().join("summary.json"), "{}").expect("write");
        directory.commit().expect("moved into place");
        assert_eq!(entries(parent.path()), ["r00000"]);
    }

    #[test]
    fn a_run_that_does_not_commit_leaves_nothing_either() {
        let parent = tempfile::tempdir().expect("temporary folder");
        let target = parent.path().join("run");
        drop(RunDirectory::create(&target, false).expect("a new run"));
        assert!(entries(parent.path()).is_empty());
        // The next run takes the lock anew.
        let again = RunDirectory::create(&target, false).expect("the lock is free");
        assert!(parent.path().join(".run.lock").is_file());
        drop(again);
        assert!(entries(parent.path()).is_empty());
    }

    #[test]
    fn a_lock_file_left_by_a_killed_run_is_taken_and_removed() {
        let parent = tempfile::tempdir().expect("temporary folder");
        std::fs::write(parent.path().join(".run.lock"), "999999\n").expect("write");
        let target = parent.path().join("run");
        let directory = RunDirectory::create(&target, false).expect("an unlocked file");
        directory.commit().expect("moved into place");
        assert_eq!(entries(parent.path()), ["run"]);
    }
}
