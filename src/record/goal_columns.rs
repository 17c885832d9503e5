//! The goals table as typed columns: the id u32, the flags u8, the rest f64 (nullable
//! where a value may not exist).

use std::sync::Arc;

use arrow_array::{Array, ArrayRef, Float64Array, RecordBatch, UInt8Array, UInt32Array};
use arrow_schema::{ArrowError, DataType, SchemaRef};
use parquet::file::properties::WriterPropertiesBuilder;

use super::columnar_row::{BatchColumns, ColumnarRow, RowList, RowsBatch, schema_of};
use crate::goals::GoalResultRow;

impl RowsBatch for GoalResultRow {
    fn batch(rows: &[Self]) -> Result<RecordBatch, ArrowError> {
        let f64_column = |value: fn(&GoalResultRow) -> f64| -> ArrayRef {
            Arc::new(Float64Array::from_iter_values(rows.iter().map(value)))
        };
        let optional = |value: fn(&GoalResultRow) -> Option<f64>| -> ArrayRef {
            Arc::new(rows.iter().map(value).collect::<Float64Array>())
        };
        let flag = |value: fn(&GoalResultRow) -> u8| -> ArrayRef {
            Arc::new(UInt8Array::from_iter_values(rows.iter().map(value)))
        };
        let columns: Vec<ArrayRef> = vec![
            Arc::new(UInt32Array::from_iter_values(rows.iter().map(|r| r.robot))),
            f64_column(|r| r.start_x),
            f64_column(|r| r.start_y),
            f64_column(|r| r.goal_x),
            f64_column(|r| r.goal_y),
            flag(|r| r.looping),
            f64_column(|r| r.straight_m),
            f64_column(|r| r.path_length_m),
            optional(|r| r.path_ratio),
            flag(|r| r.arrived),
            optional(|r| r.time_to_goal_s),
            optional(|r| r.extra_time_s),
            optional(|r| r.arrival_x),
            optional(|r| r.arrival_y),
            f64_column(|r| r.final_x),
            f64_column(|r| r.final_y),
            flag(|r| r.stuck),
        ];
        RecordBatch::try_new(GoalResultRow::schema(), columns)
    }
}

impl ColumnarRow for GoalResultRow {
    type Columns = RowList<GoalResultRow>;

    fn schema() -> SchemaRef {
        let f = |name| (name, DataType::Float64, false);
        let nullable = |name| (name, DataType::Float64, true);
        let flag = |name| (name, DataType::UInt8, false);
        schema_of(&[
            ("robot", DataType::UInt32, false),
            f("start_x"),
            f("start_y"),
            f("goal_x"),
            f("goal_y"),
            flag("looping"),
            f("straight_m"),
            f("path_length_m"),
            nullable("path_ratio"),
            flag("arrived"),
            nullable("time_to_goal_s"),
            nullable("extra_time_s"),
            nullable("arrival_x"),
            nullable("arrival_y"),
            f("final_x"),
            f("final_y"),
            flag("stuck"),
        ])
    }

    fn from_batch(batch: &RecordBatch) -> Result<Vec<Self>, String> {
        let c = BatchColumns::new(batch);
        let robot = c.u32("robot", true)?;
        let [
            start_x,
            start_y,
            goal_x,
            goal_y,
            straight,
            path,
            final_x,
            final_y,
        ] = [
            "start_x",
            "start_y",
            "goal_x",
            "goal_y",
            "straight_m",
            "path_length_m",
            "final_x",
            "final_y",
        ]
        .map(|name| c.f64(name, true));
        let [ratio, time, extra, arrival_x, arrival_y] = [
            "path_ratio",
            "time_to_goal_s",
            "extra_time_s",
            "arrival_x",
            "arrival_y",
        ]
        .map(|name| c.f64(name, false));
        let [looping, arrived, stuck] = ["looping", "arrived", "stuck"].map(|name| c.u8(name));
        let (start_x, start_y, goal_x, goal_y) = (start_x?, start_y?, goal_x?, goal_y?);
        let (straight, path, final_x, final_y) = (straight?, path?, final_x?, final_y?);
        let (ratio, time, extra) = (ratio?, time?, extra?);
        let (arrival_x, arrival_y) = (arrival_x?, arrival_y?);
        let (looping, arrived, stuck) = (looping?, arrived?, stuck?);
        let maybe = |a: &Float64Array, i: usize| a.is_valid(i).then(|| a.value(i));
        Ok((0..batch.num_rows())
            .map(|i| GoalResultRow {
                robot: robot.value(i),
                start_x: start_x.value(i),
                start_y: start_y.value(i),
                goal_x: goal_x.value(i),
                goal_y: goal_y.value(i),
                looping: looping.value(i),
                straight_m: straight.value(i),
                path_length_m: path.value(i),
                path_ratio: maybe(ratio, i),
                arrived: arrived.value(i),
                time_to_goal_s: maybe(time, i),
                extra_time_s: maybe(extra, i),
                arrival_x: maybe(arrival_x, i),
                arrival_y: maybe(arrival_y, i),
                final_x: final_x.value(i),
                final_y: final_y.value(i),
                stuck: stuck.value(i),
            })
            .collect())
    }

    fn column_encodings(
        builder: WriterPropertiesBuilder,
        _first: &RecordBatch,
    ) -> WriterPropertiesBuilder {
        // One row per robot: the defaults are as good as any.
        builder
    }
}
