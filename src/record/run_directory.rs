//! The output directory of a run, written in a staging directory and moved into place
//! only when the run succeeds, so a failed run never leaves files posing as a result.

use std::path::{Path, PathBuf};

/// Why a run directory cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum RunDirectoryError {
    /// The directory holds files and `--force` was not given.
    #[error("output directory {0} is not empty; pass --force to overwrite it")]
    NotEmpty(PathBuf),
    /// The directory or its staging sibling cannot be created or written.
    #[error("output directory {path} is not writable: {source}")]
    Unwritable {
        /// The directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
}

/// A staging directory beside the requested one; dropped without [`Self::commit`], it
/// is deleted.
#[derive(Debug)]
pub struct RunDirectory {
    target: PathBuf,
    staging: PathBuf,
    committed: bool,
}

impl RunDirectory {
    /// Prepares to write into `target`.
    pub fn create(target: &Path, force: bool) -> Result<Self, RunDirectoryError> {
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
            let non_empty = std::fs::read_dir(target)
                .map_err(unwritable)?
                .next()
                .is_some();
            if non_empty && !force {
                return Err(RunDirectoryError::NotEmpty(target.to_path_buf()));
            }
        }
        let staging = sibling(target, "partial");
        if let Some(parent) = staging.parent() {
            std::fs::create_dir_all(parent).map_err(unwritable)?;
        }
        if staging.exists() {
            std::fs::remove_dir_all(&staging).map_err(unwritable)?;
        }
        std::fs::create_dir(&staging).map_err(unwritable)?;
        // Probe writability now rather than after a long run.
        std::fs::write(staging.join(".probe"), b"").map_err(unwritable)?;
        std::fs::remove_file(staging.join(".probe")).map_err(unwritable)?;
        Ok(Self {
            target: target.to_path_buf(),
            staging,
            committed: false,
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

    /// Moves the finished run into place, replacing what `--force` allowed to replace.
    ///
    /// The old directory is moved aside first and deleted only once the new one is in
    /// place, so a failed move leaves the old result untouched.
    pub fn commit(mut self) -> std::io::Result<PathBuf> {
        let replaced = self
            .target
            .exists()
            .then(|| sibling(&self.target, "replaced"));
        if let Some(aside) = &replaced {
            std::fs::rename(&self.target, aside)?;
        }
        if let Err(e) = std::fs::rename(&self.staging, &self.target) {
            if let Some(aside) = &replaced {
                let _ = std::fs::rename(aside, &self.target);
            }
            return Err(e);
        }
        self.committed = true;
        if let Some(aside) = &replaced {
            std::fs::remove_dir_all(aside)?;
        }
        Ok(self.target.clone())
    }
}

/// A hidden directory beside `target`, `.<name>.<purpose>-<pid>`, on the same file
/// system so that renaming it into place is atomic.
fn sibling(target: &Path, purpose: &str) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".to_string());
    let parent = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    parent.join(format!(".{name}.{purpose}-{}", std::process::id()))
}

impl Drop for RunDirectory {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}
