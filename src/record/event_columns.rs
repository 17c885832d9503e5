//! The event record as typed columns: `kind` a dictionary-encoded string, ids u32,
//! the rest f64.

use std::sync::Arc;

use arrow_array::types::Int32Type;
use arrow_array::{ArrayRef, DictionaryArray, Float64Array, RecordBatch, UInt32Array};
use arrow_schema::{ArrowError, DataType, SchemaRef};
use parquet::file::properties::WriterPropertiesBuilder;

use super::columnar_row::{
    BatchColumns, ColumnarRow, RowList, RowsBatch, schema_of, string_dictionary,
};
use super::event_row::EventRow;

impl RowsBatch for EventRow {
    fn batch(rows: &[Self]) -> Result<RecordBatch, ArrowError> {
        let f64_column = |value: fn(&EventRow) -> f64| -> ArrayRef {
            Arc::new(Float64Array::from_iter_values(rows.iter().map(value)))
        };
        let u32_column = |value: fn(&EventRow) -> u32| -> ArrayRef {
            Arc::new(UInt32Array::from_iter_values(rows.iter().map(value)))
        };
        let kind: DictionaryArray<Int32Type> = rows.iter().map(|r| r.kind.as_str()).collect();
        let columns: Vec<ArrayRef> = vec![
            f64_column(|r| r.t),
            Arc::new(kind),
            u32_column(|r| r.robot),
            u32_column(|r| r.other),
            f64_column(|r| r.x),
            f64_column(|r| r.y),
            f64_column(|r| r.depth),
        ];
        RecordBatch::try_new(EventRow::schema(), columns)
    }
}

impl ColumnarRow for EventRow {
    type Columns = RowList<EventRow>;

    fn schema() -> SchemaRef {
        schema_of(&[
            ("t", DataType::Float64, false),
            ("kind", string_dictionary(), false),
            ("robot", DataType::UInt32, false),
            ("other", DataType::UInt32, false),
            ("x", DataType::Float64, false),
            ("y", DataType::Float64, false),
            ("depth", DataType::Float64, false),
        ])
    }

    fn from_batch(batch: &RecordBatch) -> Result<Vec<Self>, String> {
        let columns = BatchColumns::new(batch);
        let t = columns.f64("t", true)?;
        let kind = columns.strings("kind")?;
        let robot = columns.u32("robot", true)?;
        let other = columns.u32("other", true)?;
        let x = columns.f64("x", true)?;
        let y = columns.f64("y", true)?;
        let depth = columns.f64("depth", true)?;
        Ok(kind
            .into_iter()
            .enumerate()
            .map(|(i, kind)| EventRow {
                t: t.value(i),
                kind,
                robot: robot.value(i),
                other: other.value(i),
                x: x.value(i),
                y: y.value(i),
                depth: depth.value(i),
            })
            .collect())
    }

    fn column_encodings(
        builder: WriterPropertiesBuilder,
        _first: &RecordBatch,
    ) -> WriterPropertiesBuilder {
        // A few rows per collision: the defaults (dictionary, falling back to plain) are
        // as good as any.
        builder
    }
}
