//! Running a per-robot closure serially or on the worker pool, by swarm size.

/// Below this many robots a per-robot system runs on the calling thread: waking the
/// worker pool costs tens of microseconds, more than the work it would share. The core
/// uses the same threshold for its own stages.
pub const MIN_PARALLEL_ROBOTS: usize = 1024;

/// Runs `$f` on every item of `$query`, in parallel when there are enough robots. The
/// closure is expanded twice so that each call infers its own item type; it must be
/// `Fn + Send + Sync` and must not depend on visiting order.
macro_rules! for_each_robot {
    ($query:expr, $f:expr) => {{
        if $query.iter().len() < $crate::per_robot::MIN_PARALLEL_ROBOTS {
            $query.iter_mut().for_each($f);
        } else {
            $query.par_iter_mut().for_each($f);
        }
    }};
}
pub(crate) use for_each_robot;
