//! Running per-robot work serially or on the worker pool, by swarm size.

use bevy_ecs::batching::BatchingStrategy;
use bevy_tasks::ComputeTaskPool;

/// Below this many robots a per-robot system runs on the calling thread: waking the
/// worker pool costs tens of microseconds per stage, more than the work it would share.
pub const MIN_PARALLEL_ROBOTS: usize = 1024;

/// Batches per worker thread of a parallel per-robot pass: a few batches per thread even
/// out robots with more contacts than others.
pub const BATCHES_PER_THREAD: usize = 4;

/// The batching of every parallel per-robot pass ([`for_each_robot!`](crate::for_each_robot)).
pub fn robot_batching() -> BatchingStrategy {
    BatchingStrategy::new().batches_per_thread(BATCHES_PER_THREAD)
}

/// Runs the closure `$f` on every item of the query `$query`, in parallel (in
/// [`robot_batching`] batches) when there are at least [`MIN_PARALLEL_ROBOTS`] items.
/// The closure is expanded twice so that each call infers its own item type; it must be
/// `Fn + Send + Sync` and must not depend on visiting order.
#[macro_export]
macro_rules! for_each_robot {
    ($query:expr, $f:expr) => {{
        if $query.iter().len() < $crate::MIN_PARALLEL_ROBOTS {
            $query.iter_mut().for_each($f);
        } else {
            $query
                .par_iter_mut()
                .batching_strategy($crate::robot_batching())
                .for_each($f);
        }
    }};
}

/// Runs the closure `$f` on the component slices of every table the dense query `$query`
/// matches (its contiguous items, see bevy's `Query::contiguous_iter_mut`), in parallel
/// (each table split into [`robot_batching`] batches) when there are at least
/// [`MIN_PARALLEL_ROBOTS`] robots. For a pass whose per-robot arithmetic is short and
/// latency-bound, slices let it run each stage over many robots at once and spare the
/// per-robot fetch. The closure is expanded twice, as in [`for_each_robot!`]; every
/// component of the query must be stored in tables (the default).
#[macro_export]
macro_rules! for_each_robot_table {
    ($query:expr, $f:expr) => {{
        const DENSE: &str = "the per-robot components are stored in tables";
        if $query.iter().len() < $crate::MIN_PARALLEL_ROBOTS {
            $query.contiguous_iter_mut().expect(DENSE).for_each($f);
        } else {
            $query
                .contiguous_par_iter_mut()
                .expect(DENSE)
                .batching_strategy($crate::robot_batching())
                .for_each($f);
        }
    }};
}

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
            let chunk = n.div_ceil(BATCHES_PER_THREAD * threads);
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
