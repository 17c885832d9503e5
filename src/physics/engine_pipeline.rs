//! The rapier pipeline every engine in the crate steps with.

use rapier2d_f64::prelude::PhysicsPipeline;

/// A rapier pipeline. Built with the `parallel-engine` feature, its parallel parts (the
/// staged solver, the narrow phase) run on a pool as large as the simulation's worker
/// pool, so `--threads` sizes the engine too; without it, rapier steps on the calling
/// thread.
pub fn engine_pipeline() -> PhysicsPipeline {
    #[cfg_attr(not(feature = "parallel-engine"), expect(unused_mut))]
    let mut pipeline = PhysicsPipeline::new();
    #[cfg(feature = "parallel-engine")]
    {
        let threads = bevy_tasks::ComputeTaskPool::try_get()
            .map_or(1, |pool| pool.thread_num())
            .max(1);
        pipeline
            .configure_thread_pool(threads)
            .expect("rapier's worker pool starts");
    }
    pipeline
}
