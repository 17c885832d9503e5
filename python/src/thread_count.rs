//! The `threads` argument: the worker pool is sized once per process.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use swarmsim_core::sim::init_thread_pool;

/// Sizes the pool on first use; afterwards a different explicit count is an error, since
/// the pool cannot be resized.
pub fn pool_with(threads: Option<usize>) -> PyResult<usize> {
    if threads == Some(0) {
        return Err(PyValueError::new_err("threads must be at least 1"));
    }
    let size = init_thread_pool(threads);
    match threads {
        Some(wanted) if wanted != size => Err(PyValueError::new_err(format!(
            "threads={wanted}, but this process's worker pool already has {size} threads; it is sized once, by the first simulation"
        ))),
        _ => Ok(size),
    }
}
