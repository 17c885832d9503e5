//! The trajectory record as typed columns: `t` f64, `robot` u32, state and force f64,
//! `gap` nullable f64, `obstacle` nullable u32, and `theta` nullable f64 in a file of a run
//! where some robot has a heading (null in the rows of robots without one; a file of
//! robots none of which has a heading has no `theta` column).

use std::sync::Arc;

use arrow_array::types::{Float64Type, UInt32Type};
use arrow_array::{Array, ArrayRef, Float64Array, RecordBatch, UInt32Array};
use arrow_schema::{ArrowError, DataType, SchemaRef};
use parquet::file::properties::WriterPropertiesBuilder;

use super::columnar_row::{
    BatchColumns, ColumnBuffers, ColumnarRow, reclaim_values, schema_of, set_encodings,
    valid_f64_values,
};
use super::float_encoding::smaller_float_encoding;
use super::trajectory_row::TrajectoryRow;

/// Rows appended a pass per column at a time: 20 kB of rows.
const APPEND_BLOCK_ROWS: usize = 256;

/// Trajectory rows as the buffers of their columns: the float columns in file order
/// (`t`, `x`, `y`, `vx`, `vy`, `ux`, `uy`), ids, and the nullable pair with validity bits.
pub struct TrajectoryColumns {
    floats: [Vec<f64>; 7],
    robot: Vec<u32>,
    gap: Vec<f64>,
    gap_valid: Vec<bool>,
    obstacle: Vec<u32>,
    obstacle_valid: Vec<bool>,
    /// Headings, filled only once a row with one arrives (rows before it get nulls), so
    /// a run without headings spends nothing on them.
    theta: Vec<f64>,
    theta_valid: Vec<bool>,
    /// Whether every batch has the `theta` column, even one whose rows have no heading:
    /// the file has it.
    with_theta: bool,
}

impl ColumnBuffers<TrajectoryRow> for TrajectoryColumns {
    fn with_capacity(rows: usize) -> Self {
        Self {
            floats: std::array::from_fn(|_| Vec::with_capacity(rows)),
            robot: Vec::with_capacity(rows),
            gap: Vec::with_capacity(rows),
            gap_valid: Vec::with_capacity(rows),
            obstacle: Vec::with_capacity(rows),
            obstacle_valid: Vec::with_capacity(rows),
            theta: Vec::new(),
            theta_valid: Vec::new(),
            with_theta: false,
        }
    }

    fn with_optional_columns(self) -> Self {
        Self {
            with_theta: true,
            ..self
        }
    }

    fn append(&mut self, rows: &[TrajectoryRow]) {
        // A pass per column over blocks of rows small enough to stay in the first-level
        // cache across the twelve passes: tight loops that read cached rows, where one
        // pass feeding every column, or passes over the whole step, were slower.
        let [t, x, y, vx, vy, ux, uy] = &mut self.floats;
        for block in rows.chunks(APPEND_BLOCK_ROWS) {
            t.extend(block.iter().map(|r| r.t));
            x.extend(block.iter().map(|r| r.x));
            y.extend(block.iter().map(|r| r.y));
            vx.extend(block.iter().map(|r| r.vx));
            vy.extend(block.iter().map(|r| r.vy));
            ux.extend(block.iter().map(|r| r.ux));
            uy.extend(block.iter().map(|r| r.uy));
            self.robot.extend(block.iter().map(|r| r.robot));
            self.gap
                .extend(block.iter().map(|r| r.gap.unwrap_or_default()));
            self.gap_valid.extend(block.iter().map(|r| r.gap.is_some()));
            self.obstacle
                .extend(block.iter().map(|r| r.obstacle.unwrap_or_default()));
            self.obstacle_valid
                .extend(block.iter().map(|r| r.obstacle.is_some()));
            if !self.theta_valid.is_empty() || block.iter().any(|r| r.theta.is_some()) {
                let before = self.robot.len() - block.len();
                fill_missing_theta(&mut self.theta, &mut self.theta_valid, before);
                self.theta
                    .extend(block.iter().map(|r| r.theta.unwrap_or_default()));
                self.theta_valid
                    .extend(block.iter().map(|r| r.theta.is_some()));
            }
        }
    }

    fn len(&self) -> usize {
        self.robot.len()
    }

    fn into_batch(mut self) -> Result<RecordBatch, ArrowError> {
        let with_theta = self.with_theta || !self.theta_valid.is_empty();
        if with_theta {
            fill_missing_theta(&mut self.theta, &mut self.theta_valid, self.robot.len());
        }
        let [t, x, y, vx, vy, ux, uy] = self
            .floats
            .map(|v| Arc::new(Float64Array::from(v)) as ArrayRef);
        let gap = Float64Array::new(self.gap.into(), Some(self.gap_valid.as_slice().into()));
        let obstacle = UInt32Array::new(
            self.obstacle.into(),
            Some(self.obstacle_valid.as_slice().into()),
        );
        let mut columns: Vec<ArrayRef> = vec![
            t,
            Arc::new(UInt32Array::from(self.robot)),
            x,
            y,
            vx,
            vy,
            ux,
            uy,
            Arc::new(gap),
            Arc::new(obstacle),
        ];
        let schema = if with_theta {
            columns.push(Arc::new(Float64Array::new(
                self.theta.into(),
                Some(self.theta_valid.as_slice().into()),
            )));
            TrajectoryRow::full_schema()
        } else {
            TrajectoryRow::schema()
        };
        RecordBatch::try_new(schema, columns)
    }

    fn reclaim(batch: RecordBatch) -> Option<Self> {
        let rows = batch.num_rows();
        let (_, columns, _) = batch.into_parts();
        let mut columns = columns.into_iter();
        let [t, robot, x, y, vx, vy, ux, uy, gap, obstacle] =
            std::array::from_fn(|_| columns.next());
        let theta = columns.next();
        let (t, robot, x, y, vx, vy, ux, uy, gap, obstacle) =
            (t?, robot?, x?, y?, vx?, vy?, ux?, uy?, gap?, obstacle?);
        let mut floats = Vec::with_capacity(7);
        for column in [t, x, y, vx, vy, ux, uy] {
            floats.push(reclaim_values::<Float64Type>(column)?);
        }
        Some(Self {
            floats: floats.try_into().ok()?,
            robot: reclaim_values::<UInt32Type>(robot)?,
            gap: reclaim_values::<Float64Type>(gap)?,
            gap_valid: Vec::with_capacity(rows),
            obstacle: reclaim_values::<UInt32Type>(obstacle)?,
            obstacle_valid: Vec::with_capacity(rows),
            with_theta: theta.is_some(),
            theta: match theta {
                Some(theta) => reclaim_values::<Float64Type>(theta)?,
                None => Vec::new(),
            },
            theta_valid: Vec::new(),
        })
    }
}

/// Nulls for the rows up to `rows` that came without a heading.
fn fill_missing_theta(theta: &mut Vec<f64>, valid: &mut Vec<bool>, rows: usize) {
    let missing = rows.saturating_sub(theta.len());
    theta.extend(std::iter::repeat_n(0.0, missing));
    valid.extend(std::iter::repeat_n(false, missing));
}

impl ColumnarRow for TrajectoryRow {
    type Columns = TrajectoryColumns;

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

    fn full_schema() -> SchemaRef {
        let base = Self::schema();
        let mut fields: Vec<_> = base.fields().iter().cloned().collect();
        fields.push(Arc::new(arrow_schema::Field::new(
            TrajectoryRow::THETA,
            DataType::Float64,
            true,
        )));
        Arc::new(arrow_schema::Schema::new(fields))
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
        // A file of robots without a heading has no `theta` column.
        let theta = match batch.column_by_name(TrajectoryRow::THETA) {
            Some(_) => Some(columns.f64(TrajectoryRow::THETA, false)?),
            None => None,
        };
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
                theta: theta.and_then(|theta| theta.is_valid(i).then(|| theta.value(i))),
            })
            .collect())
    }

    fn column_encodings(
        builder: WriterPropertiesBuilder,
        first: &RecordBatch,
    ) -> WriterPropertiesBuilder {
        // `t` repeats for every robot of a frame and `obstacle` takes few values: both
        // keep the default dictionary.
        let floats = ["x", "y", "vx", "vy", "ux", "uy", "gap"]
            .map(|name| (name, smaller_float_encoding(&valid_f64_values(first, name))));
        let builder = set_encodings(builder, &floats, &["robot"]);
        // A per-column setting for a column the file does not have is never looked up:
        // files without headings get the same properties as before.
        let theta = valid_f64_values(first, TrajectoryRow::THETA);
        if theta.is_empty() {
            return builder;
        }
        set_encodings(
            builder,
            &[(TrajectoryRow::THETA, smaller_float_encoding(&theta))],
            &[],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(i: u32) -> TrajectoryRow {
        let f = f64::from(i);
        TrajectoryRow {
            t: 0.01 * f,
            robot: i,
            x: f,
            y: -f,
            vx: 0.1 * f,
            vy: 0.2,
            ux: 1e-3 * f,
            uy: 0.0,
            gap: i.is_multiple_of(3).then_some(0.5 * f),
            obstacle: i.is_multiple_of(2).then_some(i / 2),
            theta: None,
        }
    }

    #[test]
    fn rows_appended_in_slices_come_back_from_their_batch_unchanged() {
        let rows: Vec<TrajectoryRow> = (0..1000).map(row).collect();
        let mut columns = TrajectoryColumns::with_capacity(16);
        for part in rows.chunks(333) {
            columns.append(part);
        }
        assert_eq!(columns.len(), rows.len());
        let batch = columns.into_batch().expect("the columns fit the schema");
        assert_eq!(TrajectoryRow::from_batch(&batch), Ok(rows));
    }

    #[test]
    fn a_written_batch_gives_its_buffers_back_empty_with_their_capacity() {
        let rows: Vec<TrajectoryRow> = (0..500).map(row).collect();
        let mut columns = TrajectoryColumns::with_capacity(rows.len());
        columns.append(&rows);
        let batch = columns.into_batch().expect("the columns fit the schema");
        let reclaimed = TrajectoryColumns::reclaim(batch).expect("nothing else holds the batch");
        assert!(reclaimed.is_empty());
        assert!(reclaimed.floats.iter().all(|c| c.capacity() >= rows.len()));
        assert!(reclaimed.robot.capacity() >= rows.len());
        assert!(reclaimed.gap.capacity() >= rows.len());
        assert!(reclaimed.obstacle.capacity() >= rows.len());
    }

    #[test]
    fn a_batch_still_shared_is_not_reclaimed() {
        let mut columns = TrajectoryColumns::with_capacity(4);
        columns.append(&[row(0), row(1)]);
        let batch = columns.into_batch().expect("the columns fit the schema");
        let kept = batch.column(3).clone();
        assert!(TrajectoryColumns::reclaim(batch).is_none());
        assert_eq!(kept.len(), 2);
    }
}
