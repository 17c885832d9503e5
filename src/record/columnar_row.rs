//! How a row type maps to typed Arrow columns, both ways, and which Parquet encoding
//! suits each column.

use std::sync::Arc;

use arrow_array::cast::AsArray;
use arrow_array::types::{Float64Type, Int32Type, UInt32Type};
use arrow_array::{Array, ArrayRef, RecordBatch};
use arrow_schema::{ArrowError, DataType, Field, Schema, SchemaRef};
use parquet::basic::Encoding;
use parquet::file::properties::WriterPropertiesBuilder;
use parquet::schema::types::ColumnPath;

/// A row type with a typed columnar form.
pub trait ColumnarRow: Sized {
    /// The Arrow schema: names, types and nullability, in file order.
    fn schema() -> SchemaRef;

    /// `rows` as one batch of `schema()`.
    fn to_batch(rows: &[Self]) -> Result<RecordBatch, ArrowError>;

    /// Rows back from a batch read from a file; the error names the column at fault.
    fn from_batch(batch: &RecordBatch) -> Result<Vec<Self>, String>;

    /// Sets the encodings that fit this row type's columns.
    fn column_encodings(builder: WriterPropertiesBuilder) -> WriterPropertiesBuilder;
}

/// A schema from `(name, type, nullable)` triples.
pub(super) fn schema_of(fields: &[(&str, DataType, bool)]) -> SchemaRef {
    Arc::new(Schema::new(
        fields
            .iter()
            .map(|(name, data_type, nullable)| Field::new(*name, data_type.clone(), *nullable))
            .collect::<Vec<_>>(),
    ))
}

/// The `string` dictionary type of `kind`-like columns.
pub(super) fn string_dictionary() -> DataType {
    DataType::Dictionary(Box::new(DataType::Int32), Box::new(DataType::Utf8))
}

/// Floats that change smoothly from row to row compress far better when their bytes are
/// split into streams (exponents together, mantissas together) than as a dictionary;
/// integer ids that count up are nearly free as deltas.
pub(super) fn set_encodings(
    mut builder: WriterPropertiesBuilder,
    byte_stream_split: &[&str],
    delta: &[&str],
) -> WriterPropertiesBuilder {
    for (names, encoding) in [
        (byte_stream_split, Encoding::BYTE_STREAM_SPLIT),
        (delta, Encoding::DELTA_BINARY_PACKED),
    ] {
        for name in names {
            let path = ColumnPath::from(*name);
            builder = builder
                .set_column_dictionary_enabled(path.clone(), false)
                .set_column_encoding(path, encoding);
        }
    }
    builder
}

/// Typed access to a batch's columns by name, with errors naming the column.
pub(super) struct BatchColumns<'a> {
    batch: &'a RecordBatch,
}

impl<'a> BatchColumns<'a> {
    /// The columns of `batch`.
    pub(super) fn new(batch: &'a RecordBatch) -> Self {
        Self { batch }
    }

    fn column(&self, name: &str) -> Result<&'a ArrayRef, String> {
        self.batch
            .column_by_name(name)
            .ok_or_else(|| format!("no `{name}` column"))
    }

    fn wrong_type(name: &str, array: &ArrayRef, expected: &str) -> String {
        format!(
            "column `{name}` is {}, expected {expected}",
            array.data_type()
        )
    }

    /// An `f64` column; `required` rejects nulls.
    pub(super) fn f64(
        &self,
        name: &str,
        required: bool,
    ) -> Result<&'a arrow_array::Float64Array, String> {
        let array = self.column(name)?;
        let values = array
            .as_primitive_opt::<Float64Type>()
            .ok_or_else(|| Self::wrong_type(name, array, "double"))?;
        Self::check_nulls(name, values, required)?;
        Ok(values)
    }

    /// A `u32` column; `required` rejects nulls.
    pub(super) fn u32(
        &self,
        name: &str,
        required: bool,
    ) -> Result<&'a arrow_array::UInt32Array, String> {
        let array = self.column(name)?;
        let values = array
            .as_primitive_opt::<UInt32Type>()
            .ok_or_else(|| Self::wrong_type(name, array, "uint32"))?;
        Self::check_nulls(name, values, required)?;
        Ok(values)
    }

    /// A string column, dictionary-encoded or plain, as one `String` per row.
    pub(super) fn strings(&self, name: &str) -> Result<Vec<String>, String> {
        let array = self.column(name)?;
        Self::check_nulls(name, array.as_ref(), true)?;
        if let Some(dictionary) = array.as_dictionary_opt::<Int32Type>() {
            let values = dictionary
                .values()
                .as_string_opt::<i32>()
                .ok_or_else(|| Self::wrong_type(name, array, "dictionary of strings"))?;
            return Ok(dictionary
                .keys()
                .values()
                .iter()
                .map(|&k| values.value(k as usize).to_string())
                .collect());
        }
        let values = array
            .as_string_opt::<i32>()
            .ok_or_else(|| Self::wrong_type(name, array, "string"))?;
        Ok(values.iter().map(|v| v.unwrap_or("").to_string()).collect())
    }

    fn check_nulls(name: &str, array: &dyn Array, required: bool) -> Result<(), String> {
        if required && array.null_count() > 0 {
            Err(format!("column `{name}` has empty values"))
        } else {
            Ok(())
        }
    }
}
