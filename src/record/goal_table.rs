//! The per-robot goals table (`goals.csv` or `goals.parquet`, in the run's record
//! format): written when the run finishes through the record sinks, read back by
//! `plot`, `replay` and `convert`.

use std::path::Path;

use bevy_ecs::prelude::{Res, ResMut};
use swarmsim_api::{OutputDirectory, RunFailure};

use super::create_sink::create_sink;
use super::record_reader::{RecordReadError, RecordReader};
use super::record_sink::{RecordMetadata, RecordRow};
use crate::goals::{GoalResultRow, GoalResults};
use crate::model::RecordFormat;
use crate::scenario::Scenario;

impl RecordRow for GoalResultRow {
    const STEM: &'static str = "goals";
    const COLUMNS: &'static [&'static str] = &[
        "robot",
        "start_x",
        "start_y",
        "goal_x",
        "goal_y",
        "looping",
        "straight_m",
        "path_length_m",
        "path_ratio",
        "arrived",
        "time_to_goal_s",
        "extra_time_s",
        "arrival_x",
        "arrival_y",
        "final_x",
        "final_y",
        "stuck",
    ];

    fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        let optional = [
            ("path_ratio", self.path_ratio),
            ("time_to_goal_s", self.time_to_goal_s),
            ("extra_time_s", self.extra_time_s),
            ("arrival_x", self.arrival_x),
            ("arrival_y", self.arrival_y),
        ];
        [
            ("start_x", self.start_x),
            ("start_y", self.start_y),
            ("goal_x", self.goal_x),
            ("goal_y", self.goal_y),
            ("straight_m", self.straight_m),
            ("path_length_m", self.path_length_m),
            ("final_x", self.final_x),
            ("final_y", self.final_y),
        ]
        .into_iter()
        .chain(optional.into_iter().filter_map(|(n, v)| v.map(|v| (n, v))))
        .find(|(_, v)| !v.is_finite())
    }
}

/// Writes `rows` to `dir/goals.<format>`; the error names the file.
pub fn write_goal_table(
    dir: &Path,
    format: RecordFormat,
    metadata: &RecordMetadata,
    rows: &[GoalResultRow],
) -> Result<(), String> {
    let path = format.path(dir, GoalResultRow::STEM);
    let mut sink =
        create_sink::<GoalResultRow>(&path, format, metadata).map_err(|e| e.to_string())?;
    sink.write(rows).map_err(|e| e.to_string())?;
    sink.finish().map_err(|e| e.to_string())
}

/// Reads the goals table of `dir` in whichever format it was written, or `None` when the
/// run had no goals (no such file).
pub fn read_goal_table(dir: &Path) -> Result<Option<Vec<GoalResultRow>>, RecordReadError> {
    let Some(reader) = RecordReader::<GoalResultRow>::find(dir)? else {
        return Ok(None);
    };
    reader
        .map(|row| row.map(|(_, row)| row))
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// Finish: writes the rows the goal stage left in [`GoalResults`] in the run's record
/// format; a failure stops the run.
pub fn finish_goal_table(
    results: Option<Res<GoalResults>>,
    output: Res<OutputDirectory>,
    scenario: Res<Scenario>,
    mut failure: ResMut<RunFailure>,
) {
    let (Some(results), Some(dir)) = (results, &output.0) else {
        return;
    };
    let metadata = RecordMetadata {
        scenario: scenario.name.clone(),
        seed: scenario.seed,
        swarmsim_version: env!("CARGO_PKG_VERSION").to_string(),
    };
    if let Err(message) = write_goal_table(dir, scenario.record_format, &metadata, &results.0) {
        failure.fail(message);
    }
}
