//! `events.csv` and the collision counts of the summary.

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

use bevy_ecs::prelude::{MessageReader, ResMut, Resource};
use serde::Serialize;
use swarmsim_api::snapshot::{OutputPosition, csv_position, reopen_csv};
use swarmsim_api::{CollisionKind, CollisionStarted};

use swarmsim_api::RunFailure;

#[derive(Serialize)]
struct EventRow<'a> {
    t: f64,
    kind: &'a str,
    robot: u32,
    other: u32,
    x: f64,
    y: f64,
    depth: f64,
}

/// Collision counts, and the open `events.csv` when the run writes files.
#[derive(Resource, Default)]
pub struct EventLog {
    writer: Option<csv::Writer<BufWriter<File>>>,
    rows: u64,
    /// Robot-obstacle collisions so far.
    pub robot_obstacle: u64,
    /// Robot-robot collisions so far.
    pub robot_robot: u64,
    /// Payload-obstacle collisions so far.
    pub payload_obstacle: u64,
    /// Robot-payload collisions so far.
    pub robot_payload: u64,
}

/// What a checkpoint keeps of the log: the counts, and how far `events.csv` was written.
#[derive(Serialize, serde::Deserialize)]
struct SavedEventLog {
    counts: [u64; 4],
    file: Option<OutputPosition>,
}

impl EventLog {
    /// The file name inside the run directory.
    pub const FILE_NAME: &'static str = "events.csv";
    /// Write buffer (bytes).
    const BUFFER_BYTES: usize = 8 << 10;

    /// Creates `dir/events.csv` with its header.
    pub fn create(dir: &Path) -> std::io::Result<Self> {
        let file = File::create(dir.join(Self::FILE_NAME))?;
        // The header is written explicitly so it is there even when no collision happens;
        // serialize must then not write it again.
        let mut writer = csv::WriterBuilder::new()
            .has_headers(false)
            .from_writer(BufWriter::with_capacity(Self::BUFFER_BYTES, file));
        writer.write_record(["t", "kind", "robot", "other", "x", "y", "depth"])?;
        Ok(Self {
            writer: Some(writer),
            ..Self::default()
        })
    }

    /// Flushes buffered rows to disk.
    pub fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.writer {
            Some(w) => w.flush(),
            None => Ok(()),
        }
    }

    /// The counts and the file's position, flushed, encoded for a checkpoint.
    pub fn save_state(&mut self) -> Result<Vec<u8>, String> {
        let file = match &mut self.writer {
            Some(w) => Some(
                csv_position(w, self.rows)
                    .map_err(|e| format!("cannot flush {}: {e}", Self::FILE_NAME))?,
            ),
            None => None,
        };
        swarmsim_api::snapshot::encode(&SavedEventLog {
            counts: [
                self.robot_obstacle,
                self.robot_robot,
                self.payload_obstacle,
                self.robot_payload,
            ],
            file,
        })
    }

    /// Restores what [`Self::save_state`] saved, continuing `dir/events.csv` from the
    /// recorded position.
    pub fn restore_state(&mut self, bytes: &[u8], dir: Option<&Path>) -> Result<(), String> {
        let saved: SavedEventLog = swarmsim_api::snapshot::decode(bytes)?;
        [
            self.robot_obstacle,
            self.robot_robot,
            self.payload_obstacle,
            self.robot_payload,
        ] = saved.counts;
        if let (Some(position), Some(dir), Some(_)) = (&saved.file, dir, &self.writer) {
            self.writer = Some(reopen_csv(
                &dir.join(Self::FILE_NAME),
                position,
                Self::BUFFER_BYTES,
            )?);
            self.rows = position.rows;
        }
        Ok(())
    }
}

/// Counts this step's collisions and appends them to `events.csv`.
pub fn record_events(
    mut messages: MessageReader<CollisionStarted>,
    mut log: ResMut<EventLog>,
    mut failure: ResMut<RunFailure>,
) {
    for m in messages.read() {
        match m.kind {
            CollisionKind::RobotObstacle => log.robot_obstacle += 1,
            CollisionKind::RobotRobot => log.robot_robot += 1,
            CollisionKind::PayloadObstacle => log.payload_obstacle += 1,
            CollisionKind::RobotPayload => log.robot_payload += 1,
        }
        if let Some(writer) = &mut log.writer {
            let row = EventRow {
                t: m.time,
                kind: m.kind.name(),
                robot: m.robot,
                other: m.other,
                x: m.point.x,
                y: m.point.y,
                depth: m.depth,
            };
            match writer.serialize(row) {
                Ok(()) => log.rows += 1,
                Err(e) => failure.fail(format!("cannot write events.csv: {e}")),
            }
        }
    }
}
