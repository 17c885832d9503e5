//! The recording set-up: the run directory's `scenario.toml`, `trajectory.csv` and
//! `events.csv`, and the trap detector.

use bevy_ecs::prelude::{IntoScheduleConfigs, ResMut};
use swarmsim_api::config_checks::{check_keys, table};
use swarmsim_api::{
    ActuateSystems, OutputPosition, Plugin, PluginContext, PluginError, RunFailure, SenseSystems,
    StepSystems,
};

use super::event_log::{EventLog, record_events};
use super::trajectory_writer::{TrajectoryWriter, record_trajectory};
use super::trap_detector::{TrapDetector, snapshot_for_traps};
use crate::scenario::Scenario;

/// The core's output: `trajectory.csv` rows in [`ActuateSystems::Sample`], `events.csv`
/// rows in [`StepSystems::Record`], trap snapshots in [`SenseSystems::Measure`]; both
/// files are flushed when the run finishes, and a failed write stops the run.
#[derive(Debug, Default, Clone, Copy)]
pub struct RecordingPlugin;

impl Plugin for RecordingPlugin {
    fn name(&self) -> &'static str {
        "recording"
    }

    fn summary(&self) -> &'static str {
        "trajectory.csv, events.csv, scenario.toml, collision counts and trap detection (core stage, always built)"
    }

    fn example_config(&self) -> &'static str {
        ""
    }

    fn always_built(&self) -> bool {
        true
    }

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        check_keys("", table("", &config)?, &[])?;
        let scenario = ctx.world.resource::<Scenario>();
        let traps = TrapDetector::new(
            scenario.steps,
            scenario.dt,
            scenario.trap_time(),
            scenario.trap_speed(),
        );
        let write_trajectory = scenario.write_trajectory;
        let source = scenario.source.clone();
        match ctx.output_dir {
            Some(dir) => {
                let io = |e: std::io::Error| PluginError::Output(format!("{}: {e}", dir.display()));
                std::fs::write(dir.join("scenario.toml"), source).map_err(io)?;
                if write_trajectory {
                    let writer = TrajectoryWriter::create(dir).map_err(io)?;
                    ctx.world.insert_resource(writer);
                }
                ctx.world
                    .insert_resource(EventLog::create(dir).map_err(io)?);
            }
            None => {
                ctx.world.init_resource::<EventLog>();
            }
        }
        ctx.world.insert_resource(traps);
        let mut snapshot = ctx.snapshot();
        snapshot.resource::<TrapDetector>("recording.trap_detector");
        snapshot.custom(
            &swarmsim_api::snapshot::output_entry(EventLog::FILE_NAME),
            |world| world.resource_mut::<EventLog>().save_state(),
            |world, bytes, ctx| {
                world
                    .resource_mut::<EventLog>()
                    .restore_state(bytes, ctx.output_dir)
            },
        );
        snapshot.custom(
            &swarmsim_api::snapshot::output_entry(TrajectoryWriter::FILE_NAME),
            |world| match world.get_resource_mut::<TrajectoryWriter>() {
                Some(mut w) => swarmsim_api::snapshot::encode(&Some(
                    w.position()
                        .map_err(|e| format!("cannot flush trajectory.csv: {e}"))?,
                )),
                None => swarmsim_api::snapshot::encode(&None::<OutputPosition>),
            },
            |world, bytes, ctx| {
                let position: Option<OutputPosition> = swarmsim_api::snapshot::decode(bytes)?;
                match (
                    world.get_resource_mut::<TrajectoryWriter>(),
                    position,
                    ctx.output_dir,
                ) {
                    (Some(mut w), Some(position), Some(dir)) => w.resume(dir, &position),
                    _ => Ok(()),
                }
            },
        );
        ctx.step
            .add_systems(snapshot_for_traps.in_set(SenseSystems::Measure));
        ctx.step
            .add_systems(record_trajectory.in_set(ActuateSystems::Sample));
        ctx.step
            .add_systems(record_events.in_set(StepSystems::Record));
        ctx.finish.add_systems(flush_outputs);
        Ok(())
    }
}

/// Flushes `trajectory.csv` and `events.csv`; a failure stops the run.
fn flush_outputs(
    trajectory: Option<ResMut<TrajectoryWriter>>,
    mut events: ResMut<EventLog>,
    mut failure: ResMut<RunFailure>,
) {
    let result = trajectory
        .map_or(Ok(()), |mut w| w.flush())
        .and_then(|()| events.flush());
    if let Err(e) = result {
        failure.fail(format!("cannot write output: {e}"));
    }
}
