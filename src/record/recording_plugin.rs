//! The recording set-up: the run directory's `scenario.toml`, the trajectory and event
//! records (CSV or Parquet), and the trap detector.

use bevy_ecs::prelude::{IntoScheduleConfigs, World};
use swarmsim_api::{
    ActuateSystems, OutputPosition, Plugin, PluginContext, PluginError, RunFailure, SenseSystems,
    StepSystems,
};

use swarmsim_api::snapshot::{decode, encode, output_entry};

use super::event_log::{EventLog, GroupCollisions, record_events};
use super::event_row::EventRow;
use super::goal_table::finish_goal_table;
use super::record_sink::{RecordMetadata, RecordWriteError};
use super::robot_table::{ROBOT_TABLE_FILE, write_robot_table};
use super::trajectory_row::TrajectoryRow;
use super::trajectory_writer::{TrajectoryWriter, record_trajectory};
use super::trap_detector::{TrapDetector, snapshot_for_traps};
use crate::model::{RecordFormat, core_stage_identity, refuse_stage_keys};
use crate::scenario::Scenario;

/// The core's output: trajectory rows in [`ActuateSystems::Sample`], event rows in
/// [`StepSystems::Record`] (both as `.csv` or `.parquet`, after the scenario's record
/// format), trap snapshots in [`SenseSystems::Measure`]; both records are closed when the
/// run finishes, and a failed write stops the run.
#[derive(Debug, Default, Clone, Copy)]
pub struct RecordingPlugin;

impl Plugin for RecordingPlugin {
    core_stage_identity!(
        "recording",
        "trajectory and events (.csv or .parquet), scenario.toml, collision counts and trap detection (core stage, always built)",
    );

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        refuse_stage_keys(&config)?;
        let scenario = ctx.world.resource::<Scenario>();
        let traps = TrapDetector::new(
            scenario.steps,
            scenario.dt,
            scenario.trap_time(),
            scenario.trap_speed(),
        );
        // Robots of several groups: their table, and collisions counted by group.
        let group_counts = scenario.heterogeneous().then(|| {
            GroupCollisions::new(
                scenario.robots.iter().map(|r| r.group).collect(),
                scenario.groups.len(),
            )
        });
        if let (Some(dir), true) = (ctx.output_dir, group_counts.is_some()) {
            write_robot_table(dir, scenario).map_err(PluginError::Output)?;
        }
        let write_trajectory = scenario.write_trajectory;
        // The column is there when any robot has a heading; robots without one leave it
        // empty (never NaN).
        let headings = scenario.any_robot_has_heading();
        let format = scenario.record_format;
        let source = scenario.source.clone();
        let metadata = RecordMetadata {
            scenario: scenario.name.clone(),
            seed: scenario.seed,
            swarmsim_version: env!("CARGO_PKG_VERSION").to_string(),
        };
        match ctx.output_dir {
            Some(dir) => {
                let io = |e: std::io::Error| PluginError::Output(format!("{}: {e}", dir.display()));
                let record = |e: RecordWriteError| PluginError::Output(e.to_string());
                std::fs::write(dir.join("scenario.toml"), source).map_err(io)?;
                if write_trajectory {
                    let writer = TrajectoryWriter::create(dir, format, &metadata, headings)
                        .map_err(record)?;
                    ctx.world.insert_resource(writer);
                }
                ctx.world
                    .insert_resource(EventLog::create(dir, format, &metadata).map_err(record)?);
            }
            None => {
                ctx.world.init_resource::<EventLog>();
            }
        }
        ctx.world.insert_resource(traps);
        let grouped = group_counts.is_some();
        ctx.world.resource_mut::<EventLog>().groups = group_counts;
        let mut snapshot = ctx.snapshot();
        snapshot.resource::<TrapDetector>("recording.trap_detector");
        if grouped {
            // `robots.csv` is written whole at every build, a resumed one too; its entry
            // carries the per-group collision counts.
            snapshot.custom(
                &output_entry(ROBOT_TABLE_FILE),
                |world| encode(&world.resource::<EventLog>().groups),
                |world, bytes, _| {
                    world.resource_mut::<EventLog>().groups = decode(bytes)?;
                    Ok(())
                },
            );
        }
        // Only CSV records can be continued after a resume; a Parquet run registers none,
        // so a resume refuses its files instead of losing them.
        if format == RecordFormat::Csv {
            snapshot.custom(
                &output_entry(&format.file_name(EventRow::STEM)),
                |world| world.resource_mut::<EventLog>().save_state(),
                move |world, bytes, ctx| {
                    world
                        .resource_mut::<EventLog>()
                        .restore_state(bytes, ctx.output_dir, format)
                },
            );
            snapshot.custom(
                &output_entry(&format.file_name(TrajectoryRow::STEM)),
                |world| {
                    let position = match world.get_resource_mut::<TrajectoryWriter>() {
                        Some(mut w) => w.position().map_err(|e| e.to_string())?,
                        None => None,
                    };
                    encode(&position)
                },
                move |world, bytes, ctx| {
                    let position: Option<OutputPosition> = decode(bytes)?;
                    match (
                        world.get_resource_mut::<TrajectoryWriter>(),
                        position,
                        ctx.output_dir,
                    ) {
                        (Some(mut w), Some(position), Some(dir)) => {
                            w.resume(dir, format, &position)
                        }
                        _ => Ok(()),
                    }
                },
            );
        }
        ctx.step
            .add_systems(snapshot_for_traps.in_set(SenseSystems::Measure));
        ctx.step
            .add_systems(record_trajectory.in_set(ActuateSystems::Sample));
        ctx.step
            .add_systems(record_events.in_set(StepSystems::Record));
        // The goal stage fills the goals table in its own finishing system.
        ctx.finish
            .add_systems(finish_goal_table.after(crate::goals::finish_navigation));
        ctx.finish.add_systems(close_records);
        Ok(())
    }
}

/// Closes the trajectory and event records (a Parquet file gets its footer); a failure
/// stops the run.
fn close_records(world: &mut World) {
    if let Err(e) = finish_records(world) {
        world
            .resource_mut::<RunFailure>()
            .fail(format!("cannot write output: {e}"));
    }
}

/// Writes what the trajectory and event records still buffer and closes them (a Parquet
/// file gets its footer); closing twice is harmless.
pub fn finish_records(world: &mut World) -> Result<(), RecordWriteError> {
    if let Some(mut trajectory) = world.get_resource_mut::<TrajectoryWriter>() {
        trajectory.finish()?;
    }
    match world.get_resource_mut::<EventLog>() {
        Some(mut events) => events.finish(),
        None => Ok(()),
    }
}
