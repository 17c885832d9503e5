//! How failures cross into Python: scenario errors, run errors, and panics caught at the
//! boundary.

use std::panic::{AssertUnwindSafe, catch_unwind};

use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use swarmsim_core::run::RunError;
use swarmsim_core::scenario::ScenarioError as CoreScenarioError;
use swarmsim_core::sim::SimError;

pyo3::create_exception!(
    swarmsim,
    ScenarioError,
    PyValueError,
    "A scenario that cannot be run; the message is the command line's `file:line:column: `key` = value: reason` text."
);

/// A scenario error as Python's `swarmsim.ScenarioError`, with the CLI's message.
pub fn scenario_error(error: &CoreScenarioError) -> PyErr {
    ScenarioError::new_err(error.to_string())
}

/// A simulation error as the matching Python exception.
pub fn sim_error(error: SimError) -> PyErr {
    match &error {
        SimError::Scenario(e) => scenario_error(e),
        SimError::Output(_) => PyOSError::new_err(error.to_string()),
        SimError::Run(_) | SimError::Checkpoint(_) => PyRuntimeError::new_err(error.to_string()),
    }
}

/// A run that stopped during its steps as the exception of its cause, whose message also
/// says where the rows recorded before the failure were kept (`kept`).
pub fn stopped_error(error: SimError, kept: &str) -> PyErr {
    let message = format!("{error}\n{kept}");
    match &error {
        SimError::Scenario(e) => scenario_error(e),
        SimError::Output(_) => PyOSError::new_err(message),
        SimError::Run(_) | SimError::Checkpoint(_) => PyRuntimeError::new_err(message),
    }
}

/// Runs `f`, turning a panic into a `RuntimeError`, so that no panic reaches Python.
pub fn without_panic<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|payload| {
        let what = payload
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| payload.downcast_ref::<&str>().copied())
            .unwrap_or("unknown cause");
        Err(PyRuntimeError::new_err(format!(
            "internal error in swarmsim: {what}"
        )))
    })
}

/// A run-directory message of the command line in the words of `swarmsim.run`: its
/// options are the arguments `force=True` and `out=`, not `--force` and `--out`.
pub fn directory_error(message: &str) -> PyErr {
    PyOSError::new_err(
        message
            .replace("--force", "force=True")
            .replace("another --out", "another out="),
    )
}

/// An error of the library's run path as the Python exception of its cause.
pub fn run_error(error: RunError) -> PyErr {
    match error {
        RunError::Sim(e) => sim_error(e),
        RunError::Stopped { source, kept } => stopped_error(source, &kept),
        e @ RunError::Directory(_) => directory_error(&e.to_string()),
    }
}
