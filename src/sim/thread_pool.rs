//! The worker pool every parallel stage runs on.

use bevy_tasks::{ComputeTaskPool, TaskPoolBuilder};

/// The machine's core count (1 when it cannot be told).
pub fn core_count() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// The thread count to use for `requested` threads: at most the core count, since more
/// threads than cores only add switching (and each OS thread costs memory). Returns the
/// count and, when `requested` was capped, a warning saying so.
pub fn capped_threads(requested: Option<usize>) -> (Option<usize>, Option<String>) {
    let cores = core_count();
    match requested {
        Some(n) if n > cores => (
            Some(cores),
            Some(format!(
                "--threads {n} is more than the {cores} cores of this machine; using {cores}"
            )),
        ),
        other => (other, None),
    }
}

/// Sizes the compute pool once per process; returns the thread count in use.
///
/// The pool is global: later calls keep the first size.
pub fn init_thread_pool(threads: Option<usize>) -> usize {
    let wanted = threads.filter(|&n| n > 0).unwrap_or_else(core_count);
    ComputeTaskPool::get_or_init(|| TaskPoolBuilder::new().num_threads(wanted).build())
        .thread_num()
        .max(1)
}
