//! Wall time per stage of the step, for `swarmsim bench`.

use std::time::{Duration, Instant};

use bevy_ecs::prelude::{IntoScheduleConfigs, Resource, World};
use swarmsim_api::{Plugin, PluginContext, PluginError, StepSystems};

/// Accumulated wall time of each stage, measured between stage boundaries.
#[derive(Resource, Debug, Default, Clone)]
pub struct StageTimer {
    last: Option<Instant>,
    /// Total time per stage, in [`StepSystems::IN_ORDER`] order.
    pub totals: [Duration; StepSystems::IN_ORDER.len()],
}

impl StageTimer {
    /// The lower-case stage names, in [`StepSystems::IN_ORDER`] order.
    pub const NAMES: [&'static str; 8] = [
        "sense",
        "plan",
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

/// Times every stage into [`StageTimer`] (two clock reads per stage per step); `swarmsim
/// bench` appends it to the plugin list.
#[derive(Debug, Default, Clone, Copy)]
pub struct StageTimingPlugin;

impl Plugin for StageTimingPlugin {
    fn name(&self) -> &'static str {
        "stage_timing"
    }

    fn summary(&self) -> &'static str {
        "wall time of every stage, for swarmsim bench"
    }

    fn example_config(&self) -> &'static str {
        ""
    }

    fn always_built(&self) -> bool {
        true
    }

    fn build(&self, _config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        ctx.world.init_resource::<StageTimer>();
        let stages = StepSystems::IN_ORDER;
        ctx.step
            .add_systems((|w: &mut World| mark_stage_boundary(w, 0)).before(stages[0]));
        for i in 1..stages.len() {
            ctx.step.add_systems(
                (move |w: &mut World| mark_stage_boundary(w, i))
                    .after(stages[i - 1])
                    .before(stages[i]),
            );
        }
        let last = stages.len();
        ctx.step.add_systems(
            (move |w: &mut World| mark_stage_boundary(w, last)).after(stages[last - 1]),
        );
        Ok(())
    }
}
