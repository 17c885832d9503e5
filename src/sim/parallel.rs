//! When a per-robot stage is worth spreading over the worker pool.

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
            $query.par_iter_mut().for_each($f);
        }
    }};
}
pub(crate) use for_each_robot;
