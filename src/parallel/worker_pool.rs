//! A fixed number of worker threads taking jobs from one queue: scenario loading, the
//! runs of a sweep and the scenarios of `swarmsim test` all share it.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;
use std::sync::mpsc;

/// A job that panicked; the other jobs still ran.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("job {index} panicked: {message}")]
pub struct JobPanic {
    /// The job's position in the input.
    pub index: usize,
    /// The panic's message (`unknown panic` when it carried no text).
    pub message: String,
}

/// A worker count of zero was asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "--jobs must be at least 1; leave --jobs out to use one worker per core (0 jobs would run nothing)"
)]
pub struct ZeroJobs;

/// Runs jobs on up to `jobs` threads; one job runs inline, on the calling thread.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WorkerPool {
    jobs: usize,
}

impl WorkerPool {
    /// A pool of `jobs` workers; zero is refused.
    pub fn new(jobs: usize) -> Result<Self, ZeroJobs> {
        if jobs == 0 {
            return Err(ZeroJobs);
        }
        Ok(Self { jobs })
    }

    /// A pool with one worker per core.
    pub fn per_core() -> Self {
        Self {
            jobs: std::thread::available_parallelism().map_or(1, |n| n.get()),
        }
    }

    /// The number of workers.
    pub fn jobs(&self) -> usize {
        self.jobs
    }

    /// Applies `job` to every item; the results come back in input order, a panicking
    /// job's as [`JobPanic`]. `on_result` sees each result on the calling thread as it
    /// arrives (in completion order), for progress reports.
    pub fn map<T, R>(
        &self,
        items: Vec<T>,
        job: impl Fn(T) -> R + Sync,
        mut on_result: impl FnMut(&Result<R, JobPanic>),
    ) -> Vec<Result<R, JobPanic>>
    where
        T: Send,
        R: Send,
    {
        let count = items.len();
        let run = |index: usize, item: T| {
            catch_unwind(AssertUnwindSafe(|| job(item))).map_err(|panic| JobPanic {
                index,
                message: panic_message(panic.as_ref()),
            })
        };
        let workers = self.jobs.min(count);
        if workers <= 1 {
            return items
                .into_iter()
                .enumerate()
                .map(|(index, item)| {
                    let result = run(index, item);
                    on_result(&result);
                    result
                })
                .collect();
        }
        let queue = Mutex::new(items.into_iter().enumerate());
        let mut slots: Vec<Option<Result<R, JobPanic>>> = (0..count).map(|_| None).collect();
        let (sender, receiver) = mpsc::channel();
        std::thread::scope(|scope| {
            for _ in 0..workers {
                let sender = sender.clone();
                let (queue, run) = (&queue, &run);
                scope.spawn(move || {
                    loop {
                        // The guard is dropped before the job runs: no lock is held, so
                        // no panic can poison it.
                        let next = queue.lock().expect("the queue lock").next();
                        let Some((index, item)) = next else { break };
                        if sender.send((index, run(index, item))).is_err() {
                            break;
                        }
                    }
                });
            }
            drop(sender);
            for (index, result) in receiver {
                on_result(&result);
                slots[index] = Some(result);
            }
        });
        slots
            .into_iter()
            .map(|slot| slot.expect("every job sends its result"))
            .collect()
    }
}

/// The text a panic carried.
pub(crate) fn panic_message(panic: &(dyn std::any::Any + Send)) -> String {
    panic
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "unknown panic".into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::thread::ThreadId;

    #[test]
    fn results_keep_input_order() {
        let pool = WorkerPool::new(4).unwrap();
        // Early items take longest, so they finish last.
        let items: Vec<u64> = (0..40).collect();
        let results = pool.map(
            items,
            |i| {
                std::thread::sleep(std::time::Duration::from_millis(40 - i));
                i * i
            },
            |_| {},
        );
        let values: Vec<u64> = results.into_iter().map(Result::unwrap).collect();
        assert_eq!(values, (0..40).map(|i| i * i).collect::<Vec<_>>());
    }

    #[test]
    fn a_panic_is_an_error_and_the_other_jobs_run() {
        let pool = WorkerPool::new(3).unwrap();
        let mut seen = 0;
        let results = pool.map(
            (0..10).collect(),
            |i: usize| {
                if i == 6 {
                    panic!("job six failed");
                }
                i + 1
            },
            |_| seen += 1,
        );
        assert_eq!(seen, 10);
        for (i, result) in results.iter().enumerate() {
            if i == 6 {
                let panic = result.as_ref().unwrap_err();
                assert_eq!(panic.index, 6);
                assert_eq!(panic.message, "job six failed");
            } else {
                assert_eq!(result.as_ref().unwrap(), &(i + 1));
            }
        }
    }

    /// The thread each of five jobs ran on, with `jobs` workers.
    fn threads_used(jobs: usize) -> Vec<ThreadId> {
        WorkerPool::new(jobs)
            .unwrap()
            .map(
                (0..5).collect(),
                |_: i32| std::thread::current().id(),
                |_| {},
            )
            .into_iter()
            .map(Result::unwrap)
            .collect()
    }

    #[test]
    fn one_job_runs_on_the_calling_thread() {
        let caller = std::thread::current().id();
        assert!(threads_used(1).iter().all(|&t| t == caller));
    }

    #[test]
    fn several_jobs_run_on_worker_threads() {
        let caller = std::thread::current().id();
        assert!(threads_used(2).iter().all(|&t| t != caller));
    }

    #[test]
    fn zero_jobs_are_refused() {
        assert_eq!(WorkerPool::new(0), Err(ZeroJobs));
    }

    #[test]
    fn no_items_give_no_results() {
        let results = WorkerPool::new(4)
            .unwrap()
            .map(Vec::<u8>::new(), |i| i, |_| {});
        assert!(results.is_empty());
    }
}
