//! Errors in scenario files, naming the file, the key, the value and where it is.

use std::fmt;
use std::path::{Path, PathBuf};

/// A scenario that cannot be run, with enough context to fix it.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    /// The scenario file.
    pub file: PathBuf,
    /// Dotted key path, e.g. `obstacles[2].radius`; empty for the whole file.
    pub key: String,
    /// The offending value as written, when there is one.
    pub value: Option<String>,
    /// `(line, column)`, both from 1, when the key is found in the file.
    pub location: Option<(usize, usize)>,
    /// What is wrong.
    pub message: String,
}

impl ScenarioError {
    /// An error about `key` in `file`.
    pub fn new(file: &Path, key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            file: file.to_path_buf(),
            key: key.into(),
            value: None,
            location: None,
            message: message.into(),
        }
    }

    /// Adds the offending value.
    pub fn with_value(mut self, value: impl fmt::Display) -> Self {
        self.value = Some(value.to_string());
        self
    }

    /// Adds the position in the file.
    pub fn at(mut self, location: Option<(usize, usize)>) -> Self {
        self.location = location;
        self
    }
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some((line, column)) = self.location {
            write!(f, ":{line}:{column}")?;
        }
        write!(f, ": ")?;
        if !self.key.is_empty() {
            write!(f, "`{}`", self.key)?;
            if let Some(value) = &self.value {
                write!(f, " = {value}")?;
            }
            write!(f, ": ")?;
        }
        write!(f, "{}", self.message)
    }
}

impl std::error::Error for ScenarioError {}
