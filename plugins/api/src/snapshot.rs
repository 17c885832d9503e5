//! Checkpoints: every stage, core or plugin, registers the state it carries from one step
//! to the next, so that a run can be saved at a step boundary and continued from there.
//!
//! A plugin registers in [`Plugin::build`](crate::Plugin::build), through
//! [`PluginContext::snapshot`](crate::PluginContext::snapshot):
//!
//! ```ignore
//! ctx.snapshot().resource::<MyTally>("my_plugin.tally");
//! ctx.snapshot().component::<MyRobotState>("my_plugin.robot_state");
//! ```
//!
//! What need not be registered: values fixed at build time from the scenario (gains,
//! geometry, configuration), which the resumed run builds again from the same scenario;
//! and scratch state that every step recomputes before reading it. Messages do not cross
//! a step boundary: read them in the step that writes them.

use std::collections::BTreeMap;
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Read, Seek, SeekFrom};
use std::path::Path;

use bevy_ecs::component::Mutable;
use bevy_ecs::prelude::{Component, Entity, Resource, World};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::{Payload, Robot};

/// Why state could not be saved or restored: the entry, and what went wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{entry}: {message}")]
pub struct SnapshotError {
    /// The registered name of the state.
    pub entry: String,
    /// What went wrong.
    pub message: String,
}

/// What a restore may need besides the saved bytes.
#[derive(Clone, Copy, Debug)]
pub struct RestoreContext<'a> {
    /// The run directory being continued, holding the output files the checkpoint
    /// describes; `None` when the run writes no files.
    pub output_dir: Option<&'a Path>,
}

type SaveFn = Box<dyn Fn(&mut World) -> Result<Vec<u8>, String> + Send + Sync>;
type RestoreFn =
    Box<dyn Fn(&mut World, &[u8], RestoreContext<'_>) -> Result<(), String> + Send + Sync>;

struct Entry {
    name: String,
    save: SaveFn,
    restore: RestoreFn,
}

/// The state every stage registered, in registration order (which follows the plugin
/// list, so it is the same on every build of the same scenario).
#[derive(Resource, Default)]
pub struct SnapshotRegistry {
    entries: Vec<Entry>,
}

/// Which entity a saved component belongs to: entities are found again by what they are,
/// not by their ECS ids.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum EntityKey {
    /// The robot with this id.
    Robot(u32),
    /// The payload with this id.
    Payload(u32),
}

impl SnapshotRegistry {
    /// Saves and restores the resource `R` whole (its absence too).
    pub fn resource<R: Resource + Serialize + DeserializeOwned>(&mut self, name: &str) {
        self.custom(
            name,
            |world| encode(&world.get_resource::<R>()),
            |world, bytes, _| {
                match decode::<Option<R>>(bytes)? {
                    Some(r) => world.insert_resource(r),
                    None => {
                        world.remove_resource::<R>();
                    }
                }
                Ok(())
            },
        );
    }

    /// Saves and restores the component `C` of every robot and payload that has it; on
    /// restore, entities that had none at the checkpoint lose theirs.
    pub fn component<C>(&mut self, name: &str)
    where
        C: Component<Mutability = Mutable> + Serialize + DeserializeOwned + Clone,
    {
        self.custom(
            name,
            |world| {
                let mut query = world.query::<(Entity, &C)>();
                let mut saved: Vec<(EntityKey, C)> = Vec::new();
                for (entity, value) in query.iter(world) {
                    let key = entity_key(world, entity)?;
                    saved.push((key, value.clone()));
                }
                saved.sort_by_key(|(key, _)| *key);
                encode(&saved)
            },
            |world, bytes, _| {
                let saved: BTreeMap<EntityKey, C> =
                    decode::<Vec<(EntityKey, C)>>(bytes)?.into_iter().collect();
                let keys = entity_keys(world);
                // Values are overwritten in place: removing and inserting would move
                // entities between tables and change the order queries visit them in.
                let holders: Vec<Entity> = world
                    .query_filtered::<Entity, bevy_ecs::prelude::With<C>>()
                    .iter(world)
                    .collect();
                for entity in holders {
                    let key = entity_key(world, entity)?;
                    if !saved.contains_key(&key) {
                        world.entity_mut(entity).remove::<C>();
                    }
                }
                for (key, value) in saved {
                    let entity = *keys.get(&key).ok_or_else(|| {
                        format!("the checkpoint names {key:?}, which this run lacks")
                    })?;
                    match world.get_mut::<C>(entity) {
                        Some(mut slot) => *slot = value,
                        None => {
                            world.entity_mut(entity).insert(value);
                        }
                    }
                }
                Ok(())
            },
        );
    }

    /// Registers state with its own save and restore: for state that is not a plain
    /// serialisable resource or component (open files, engine sets). The writer of an
    /// output file registers under [`output_entry`] of its file name.
    pub fn custom(
        &mut self,
        name: &str,
        save: impl Fn(&mut World) -> Result<Vec<u8>, String> + Send + Sync + 'static,
        restore: impl Fn(&mut World, &[u8], RestoreContext<'_>) -> Result<(), String>
        + Send
        + Sync
        + 'static,
    ) {
        assert!(
            self.entries.iter().all(|e| e.name != name),
            "snapshot entry `{name}` registered twice"
        );
        self.entries.push(Entry {
            name: name.to_string(),
            save: Box::new(save),
            restore: Box::new(restore),
        });
    }

    /// Saves the [`CsvOutput`](crate::CsvOutput) `file_name` that `access` finds in
    /// resource `R`: it is flushed, and its length and row count are recorded; a restore
    /// cuts the file back to that length and appends from there.
    pub fn csv_output<R: Resource + Component<Mutability = Mutable>>(
        &mut self,
        file_name: &str,
        access: fn(&mut R) -> &mut crate::CsvOutput,
    ) {
        self.custom(
            &output_entry(file_name),
            move |world| match world.get_resource_mut::<R>() {
                Some(mut r) => encode(&Some(access(&mut r).position()?)),
                None => encode(&None::<OutputPosition>),
            },
            move |world, bytes, ctx| {
                let position: Option<OutputPosition> = decode(bytes)?;
                match (world.get_resource_mut::<R>(), position, ctx.output_dir) {
                    (Some(mut r), Some(position), Some(dir)) => {
                        access(&mut r).resume(dir, &position)
                    }
                    (None, None, _) | (_, _, None) => Ok(()),
                    _ => Err(
                        "the checkpoint and this run disagree on whether the file is written"
                            .into(),
                    ),
                }
            },
        );
    }

    /// The registered names, in order.
    pub fn names(&self) -> Vec<String> {
        self.entries.iter().map(|e| e.name.clone()).collect()
    }

    /// Saves every entry, in registration order. Entries see every entity, disabled ones
    /// ([`Removed`](crate::Removed) robots) included: their state is part of the run.
    pub fn save_all(&self, world: &mut World) -> Result<Vec<(String, Vec<u8>)>, SnapshotError> {
        with_every_entity(world, |world| {
            self.entries
                .iter()
                .map(|e| {
                    (e.save)(world)
                        .map(|bytes| (e.name.clone(), bytes))
                        .map_err(|message| SnapshotError {
                            entry: e.name.clone(),
                            message,
                        })
                })
                .collect()
        })
    }

    /// Restores every entry from `saved`, which must hold exactly the registered names;
    /// entries see every entity, as when saved.
    pub fn restore_all(
        &self,
        world: &mut World,
        saved: &[(String, Vec<u8>)],
        ctx: RestoreContext<'_>,
    ) -> Result<(), SnapshotError> {
        with_every_entity(world, |world| self.restore_entries(world, saved, ctx))
    }

    fn restore_entries(
        &self,
        world: &mut World,
        saved: &[(String, Vec<u8>)],
        ctx: RestoreContext<'_>,
    ) -> Result<(), SnapshotError> {
        let by_name: BTreeMap<&str, &[u8]> = saved
            .iter()
            .map(|(name, bytes)| (name.as_str(), bytes.as_slice()))
            .collect();
        if let Some((name, _)) = saved
            .iter()
            .find(|(name, _)| self.entries.iter().all(|e| &e.name != name))
        {
            return Err(SnapshotError {
                entry: name.clone(),
                message: "the checkpoint holds this state, but no stage of this run registers it (was it written with other plugins?)".into(),
            });
        }
        for e in &self.entries {
            let error = |message: String| SnapshotError {
                entry: e.name.clone(),
                message,
            };
            let bytes = by_name.get(e.name.as_str()).ok_or_else(|| {
                error("this run registers the state, but the checkpoint lacks it".into())
            })?;
            (e.restore)(world, bytes, ctx).map_err(error)?;
        }
        Ok(())
    }
}

/// Runs `f` with the world's default query filters lifted, so that the queries it makes
/// see disabled entities too; the filters are put back afterwards. Systems' queries are
/// unaffected: each took the filters when it was first built.
fn with_every_entity<T>(world: &mut World, f: impl FnOnce(&mut World) -> T) -> T {
    match world.remove_resource::<bevy_ecs::entity_disabling::DefaultQueryFilters>() {
        Some(filters) => {
            let out = f(world);
            world.insert_resource(filters);
            out
        }
        None => f(world),
    }
}

/// The entry name under which the writer of the output file `file_name` registers:
/// `output:<file name>`. A resumed run refuses a run directory with an output file
/// that no entry of this name covers, since it could not continue it.
pub fn output_entry(file_name: &str) -> String {
    format!("output:{file_name}")
}

/// What a robot or payload entity is, for [`EntityKey`].
fn entity_key(world: &World, entity: Entity) -> Result<EntityKey, String> {
    if let Some(robot) = world.get::<Robot>(entity) {
        Ok(EntityKey::Robot(robot.id))
    } else if let Some(payload) = world.get::<Payload>(entity) {
        Ok(EntityKey::Payload(payload.id))
    } else {
        Err(format!(
            "entity {entity} is neither a robot nor a payload; only their components can be saved"
        ))
    }
}

/// Every robot and payload entity, by key.
fn entity_keys(world: &mut World) -> BTreeMap<EntityKey, Entity> {
    let mut keys = BTreeMap::new();
    for (entity, robot) in world.query::<(Entity, &Robot)>().iter(world) {
        keys.insert(EntityKey::Robot(robot.id), entity);
    }
    for (entity, payload) in world.query::<(Entity, &Payload)>().iter(world) {
        keys.insert(EntityKey::Payload(payload.id), entity);
    }
    keys
}

/// The binary encoding of checkpoints (postcard: compact, and exact for `f64`).
pub fn encode<T: Serialize + ?Sized>(value: &T) -> Result<Vec<u8>, String> {
    postcard::to_stdvec(value).map_err(|e| format!("cannot encode: {e}"))
}

/// Decodes what [`encode`] wrote.
pub fn decode<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, String> {
    postcard::from_bytes(bytes).map_err(|e| format!("cannot decode: {e}"))
}

/// How far an output file had been written at a checkpoint.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct OutputPosition {
    /// Bytes written (all flushed at the checkpoint).
    pub bytes: u64,
    /// Rows written, header not counted.
    pub rows: u64,
}

/// Flushes `writer` and returns its position: the file's length, which is what has been
/// written since the file is only ever appended to.
pub fn csv_position(
    writer: &mut csv::Writer<BufWriter<File>>,
    rows: u64,
) -> std::io::Result<OutputPosition> {
    writer.flush()?;
    let bytes = writer.get_ref().get_ref().metadata()?.len();
    Ok(OutputPosition { bytes, rows })
}

/// Opens `path` to continue writing at `position`: the file is cut back to the recorded
/// length (dropping rows written after the checkpoint) and written from there. A file
/// shorter than that, or not ending a row there, was not left by this run: an error.
/// The header is written again only if the file had none yet.
pub fn reopen_csv(
    path: &Path,
    position: &OutputPosition,
    capacity: usize,
) -> Result<csv::Writer<BufWriter<File>>, String> {
    let fail = |e: std::io::Error| format!("cannot reopen {}: {e}", path.display());
    let mut file = OpenOptions::new()
        .read(true)
        .write(true)
        .open(path)
        .map_err(fail)?;
    let length = file.metadata().map_err(fail)?.len();
    if length < position.bytes {
        return Err(format!(
            "{} holds {length} bytes, fewer than the {} the checkpoint recorded: the run directory was changed after the checkpoint",
            path.display(),
            position.bytes
        ));
    }
    if position.bytes > 0 {
        let mut last = [0u8];
        file.seek(SeekFrom::Start(position.bytes - 1))
            .map_err(fail)?;
        file.read_exact(&mut last).map_err(fail)?;
        if last[0] != b'\n' {
            return Err(format!(
                "{} does not end a row at byte {}, where the checkpoint says it does: the run directory was changed after the checkpoint",
                path.display(),
                position.bytes
            ));
        }
    }
    file.set_len(position.bytes).map_err(fail)?;
    file.seek(SeekFrom::End(0)).map_err(fail)?;
    Ok(csv::WriterBuilder::new()
        .has_headers(position.bytes == 0)
        .from_writer(BufWriter::with_capacity(capacity, file)))
}
