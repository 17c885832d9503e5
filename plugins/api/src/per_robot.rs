//! Running a per-robot closure serially or on the worker pool, by swarm size.

/// Below this many robots a per-robot system runs on the calling thread: waking the
/// worker pool costs tens of microseconds per stage, more than the work it would share.
pub const MIN_PARALLEL_ROBOTS: usize = 1024;

/// Runs the closure `$f` on every item of the query `$query`, in parallel when there are
/// at least [`MIN_PARALLEL_ROBOTS`] items. The closure is expanded twice so that each call
/// infers its own item type; it must be `Fn + Send + Sync` and must not depend on
/// visiting order.
#[macro_export]
macro_rules! for_each_robot {
    ($query:expr, $f:expr) => {{
        if $query.iter().len() < $crate::MIN_PARALLEL_ROBOTS {
            $query.iter_mut().for_each($f);
        } else {
            $query.par_iter_mut().for_each($f);
        }
    }};
}
