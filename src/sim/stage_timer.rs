//! Wall time per stage of the step, for `swarmsim bench`.

use std::time::{Duration, Instant};

use bevy_ecs::prelude::{Resource, World};
use swarmsim_api::StepSystems;

/// Accumulated wall time of each stage, measured between stage boundaries.
#[derive(Resource, Debug, Default, Clone)]
pub struct StageTimer {
    last: Option<Instant>,
    /// Total time per stage, in [`StepSystems::IN_ORDER`] order.
    pub totals: [Duration; StepSystems::IN_ORDER.len()],
}

impl StageTimer {
    /// The lower-case stage names, in [`StepSystems::IN_ORDER`] order.
    pub const NAMES: [&'static str; 7] = [
        "sense",
        "control",
        "actuate",
        "physics",
        "writeback",
        "events",
        "record",
    ];
}

/// Marks boundary `i`: the end of stage `i - 1` and the start of stage `i`.
pub fn mark_stage_boundary(world: &mut World, boundary: usize) {
    let now = Instant::now();
    let mut timer = world.resource_mut::<StageTimer>();
    if boundary > 0
        && let Some(last) = timer.last
    {
        timer.totals[boundary - 1] += now - last;
    }
    timer.last = Some(now);
}
