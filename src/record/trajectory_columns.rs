//! The trajectory record as typed columns: `t` f64, `robot` u32, state and force f64,
//! `gap` nullable f64, `obstacle` nullable u32.

use std::sync::Arc;

use arrow_array::builder::NullBufferBuilder;
use arrow_array::{Array, ArrayRef, Float64Array, RecordBatch, UInt32Array};
use arrow_schema::{ArrowError, DataType, SchemaRef};
use parquet::file::properties::WriterPropertiesBuilder;

use super::columnar_row::{BatchColumns, ColumnarRow, schema_of, set_encodings};
use super::trajectory_row::TrajectoryRow;

impl ColumnarRow for TrajectoryRow {
    fn schema() -> SchemaRef {
        let f64_column = |name| (name, DataType::Float64, false);
        schema_of(&[
            f64_column("t"),
            ("robot", DataType::UInt32, false),
            f64_column("x"),
            f64_column("y"),
            f64_column("vx"),
            f64_column("vy"),
            f64_column("ux"),
            f64_column("uy"),
            ("gap", DataType::Float64, true),
            ("obstacle", DataType::UInt32, true),
        ])
    }

    fn to_batch(rows: &[Self]) -> Result<RecordBatch, ArrowError> {
        // One pass over the rows, appending to plain vectors that become the arrays'
        // buffers without a copy: a pass per column would read every row ten times.
        let n = rows.len();
        let mut floats: [Vec<f64>; 7] = std::array::from_fn(|_| Vec::with_capacity(n));
        let mut robot = Vec::with_capacity(n);
        let mut gap = Vec::with_capacity(n);
        let mut gap_valid = NullBufferBuilder::new(n);
        let mut obstacle = Vec::with_capacity(n);
        let mut obstacle_valid = NullBufferBuilder::new(n);
        for row in rows {
            for (column, value) in floats
                .iter_mut()
                .zip([row.t, row.x, row.y, row.vx, row.vy, row.ux, row.uy])
            {
                column.push(value);
            }
            robot.push(row.robot);
            gap.push(row.gap.unwrap_or_default());
            gap_valid.append(row.gap.is_some());
            obstacle.push(row.obstacle.unwrap_or_default());
            obstacle_valid.append(row.obstacle.is_some());
        }
        let [t, x, y, vx, vy, ux, uy] = floats.map(|v| Arc::new(Float64Array::from(v)) as ArrayRef);
        let gap = Float64Array::new(gap.into(), gap_valid.finish());
        let obstacle = UInt32Array::new(obstacle.into(), obstacle_valid.finish());
        let columns: Vec<ArrayRef> = vec![
            t,
            Arc::new(UInt32Array::from(robot)),
            x,
            y,
            vx,
            vy,
            ux,
            uy,
            Arc::new(gap),
            Arc::new(obstacle),
        ];
        RecordBatch::try_new(Self::schema(), columns)
    }

    fn from_batch(batch: &RecordBatch) -> Result<Vec<Self>, String> {
        let columns = BatchColumns::new(batch);
        let t = columns.f64("t", true)?;
        let robot = columns.u32("robot", true)?;
        let x = columns.f64("x", true)?;
        let y = columns.f64("y", true)?;
        let vx = columns.f64("vx", true)?;
        let vy = columns.f64("vy", true)?;
        let ux = columns.f64("ux", true)?;
        let uy = columns.f64("uy", true)?;
        let gap = columns.f64("gap", false)?;
        let obstacle = columns.u32("obstacle", false)?;
        Ok((0..batch.num_rows())
            .map(|i| TrajectoryRow {
                t: t.value(i),
                robot: robot.value(i),
                x: x.value(i),
                y: y.value(i),
                vx: vx.value(i),
                vy: vy.value(i),
                ux: ux.value(i),
                uy: uy.value(i),
                gap: gap.is_valid(i).then(|| gap.value(i)),
                obstacle: obstacle.is_valid(i).then(|| obstacle.value(i)),
            })
            .collect())
    }

    fn column_encodings(builder: WriterPropertiesBuilder) -> WriterPropertiesBuilder {
        // `t` repeats for every robot of a frame and `obstacle` takes few values: both
        // keep the default dictionary.
        set_encodings(
            builder,
            &["x", "y", "vx", "vy", "ux", "uy", "gap"],
            &["robot"],
        )
    }
}
