//! Running independent jobs side by side on plain threads (std only): below every module
//! that hands work to several threads outside the simulation's own compute pool.

mod worker_pool;

pub(crate) use worker_pool::panic_message;
pub use worker_pool::{JobPanic, WorkerPool, ZeroJobs};
