//! The worker pool every parallel stage runs on.

use bevy_tasks::{ComputeTaskPool, TaskPoolBuilder};

/// Sizes the compute pool once per process; returns the thread count in use.
///
/// The pool is global: later calls keep the first size.
pub fn init_thread_pool(threads: Option<usize>) -> usize {
    let wanted = threads
        .filter(|&n| n > 0)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    ComputeTaskPool::get_or_init(|| TaskPoolBuilder::new().num_threads(wanted).build())
        .thread_num()
        .max(1)
}
