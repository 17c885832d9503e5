//! When a per-robot stage is worth spreading over the worker pool.

use bevy_tasks::ComputeTaskPool;

/// Below this many robots a stage runs on the calling thread: waking the pool costs tens
/// of microseconds per stage, more than the work it would share.
pub const MIN_PARALLEL_ROBOTS: usize = 1024;

/// Runs the closure `f` on every item of `query`, in parallel when there are enough
/// robots. The closure is expanded twice so that each call infers its item type.
macro_rules! for_each_robot {
    ($query:expr, $f:expr) => {{
        if $query.iter().len() < $crate::sim::MIN_PARALLEL_ROBOTS {
            $query.iter_mut().for_each($f);
        } else {
            // A few batches per thread even out robots with more contacts than others.
            $query
                .par_iter_mut()
                .batching_strategy(
                    bevy_ecs::batching::BatchingStrategy::new().batches_per_thread(4),
                )
                .for_each($f);
        }
    }};
}
pub(crate) use for_each_robot;

/// Calls `f(first, chunk)` on consecutive chunks of `items` (`first` is the index of the
/// chunk's first item) and returns the results in chunk order.
///
/// Chunks run on the worker pool when there are at least [`MIN_PARALLEL_ROBOTS`] items and
/// more than one thread, else on the calling thread as one chunk. Results must not depend
/// on where the chunks split (per-item work, results concatenated in order), so the output
/// is the same for every thread count.
pub fn map_chunks<T, R, F>(items: &mut [T], f: F) -> Vec<R>
where
    T: Send,
    R: Send + 'static,
    F: Fn(usize, &mut [T]) -> R + Sync,
{
    let n = items.len();
    let pool = ComputeTaskPool::try_get();
    let threads = pool.map_or(1, |p| p.thread_num().max(1));
    match pool {
        Some(pool) if n >= MIN_PARALLEL_ROBOTS && threads > 1 => {
            // A few chunks per thread even out robots with more work than others.
            let chunk = n.div_ceil(4 * threads);
            let f = &f;
            pool.scope(|scope| {
                for (i, part) in items.chunks_mut(chunk).enumerate() {
                    scope.spawn(async move { f(i * chunk, part) });
                }
            })
        }
        _ => vec![f(0, items)],
    }
}
