//! Running one job per environment of a batch on the worker pool.

use std::panic::{AssertUnwindSafe, catch_unwind};

use bevy_tasks::ComputeTaskPool;

/// Calls `f(i, &mut items[i])` for every item and returns the results in item order: on
/// the worker pool (one run of consecutive items per thread) when it has more than one
/// thread and there is more than one item,
/// else on the calling thread. Each call only touches its own item, so the results do
/// not depend on the thread count. A panic becomes an `Err` with its message.
pub fn map_envs<T, R, E, F>(items: &mut [T], f: F) -> Vec<Result<R, E>>
where
    T: Send,
    R: Send + 'static,
    E: From<String> + Send + 'static,
    F: Fn(usize, &mut T) -> Result<R, E> + Sync,
{
    let guarded = |i: usize, item: &mut T| {
        catch_unwind(AssertUnwindSafe(|| f(i, item))).unwrap_or_else(|payload| {
            let what = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "unknown cause".to_string());
            Err(E::from(format!("internal error in swarmsim: {what}")))
        })
    };
    match ComputeTaskPool::try_get() {
        Some(pool) if pool.thread_num() > 1 && items.len() > 1 => {
            // One task per thread, each on a run of consecutive worlds: a task per world
            // costs more in waking and switching than a small world's step.
            let chunk = items.len().div_ceil(pool.thread_num());
            let guarded = &guarded;
            pool.scope(|scope| {
                for (c, part) in items.chunks_mut(chunk).enumerate() {
                    scope.spawn(async move {
                        part.iter_mut()
                            .enumerate()
                            .map(|(k, item)| guarded(c * chunk + k, item))
                            .collect::<Vec<_>>()
                    });
                }
            })
            .into_iter()
            .flatten()
            .collect()
        }
        _ => items
            .iter_mut()
            .enumerate()
            .map(|(i, item)| guarded(i, item))
            .collect(),
    }
}
