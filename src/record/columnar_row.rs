//! How a row type maps to typed Arrow columns, both ways, and which Parquet encoding
//! suits each column.
//!
//! Rows go into column buffers as they are written, while the simulation still has them
//! in cache, so the writer thread receives columns it can encode as they are and no copy
//! of the rows is kept; after encoding, the buffers go back to be filled again.

use std::sync::Arc;

use arrow_array::cast::AsArray;
use arrow_array::types::{Float64Type, Int32Type, UInt32Type};
use arrow_array::{Array, ArrayRef, RecordBatch};
use arrow_schema::{ArrowError, DataType, Field, Schema, SchemaRef};
use parquet::basic::Encoding;
use parquet::file::properties::{EnabledStatistics, WriterPropertiesBuilder};
use parquet::schema::types::ColumnPath;

/// A row type with a typed columnar form.
pub trait ColumnarRow: Sized {
    /// The buffers rows are appended to before they become one batch.
    type Columns: ColumnBuffers<Self>;

    /// The Arrow schema: names, types and nullability, in file order, of rows without
    /// optional columns.
    fn schema() -> SchemaRef;

    /// The schema with every column a file may hold, the optional ones (the trajectory's
    /// `theta`) included: what a reader of any such file should expect.
    fn full_schema() -> SchemaRef {
        Self::schema()
    }

    /// Rows back from a batch read from a file; the error names the column at fault.
    fn from_batch(batch: &RecordBatch) -> Result<Vec<Self>, String>;

    /// Sets the encodings that fit this row type's columns; `first` is the file's first
    /// batch (empty for a file without rows), for choices made by measurement.
    fn column_encodings(
        builder: WriterPropertiesBuilder,
        first: &RecordBatch,
    ) -> WriterPropertiesBuilder;
}

/// Column buffers of a row type `R`, filled a slice of rows at a time.
pub trait ColumnBuffers<R>: Sized + Send + Sync + 'static {
    /// Empty buffers with room for `rows` rows.
    fn with_capacity(rows: usize) -> Self;

    /// Appends `rows`, in order.
    fn append(&mut self, rows: &[R]);

    /// These buffers for a file that has the optional columns (the trajectory's
    /// `theta`): every batch then carries them, null where a row has no value, so the
    /// batches of one file share one schema whatever their rows hold.
    fn with_optional_columns(self) -> Self {
        self
    }

    /// Rows appended so far.
    fn len(&self) -> usize;

    /// No row appended yet.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The buffers as one batch of `R::schema()`; values move into it without a copy.
    fn into_batch(self) -> Result<RecordBatch, ArrowError>;

    /// The value buffers of a written `batch` back, empty, for the next rows; `None` when
    /// they are still shared and cannot be.
    fn reclaim(batch: RecordBatch) -> Option<Self>;
}

/// A table of few rows (events, goals) as it gets them: kept as rows and turned into
/// columns only when written, by the row type's [`RowsBatch::batch`]. Its buffers are
/// not reclaimed: there are too few rows to be worth keeping them.
pub struct RowList<R>(Vec<R>);

/// How the rows of a [`RowList`] become one batch of their schema.
pub trait RowsBatch: Sized {
    /// `rows` as one batch of the row type's schema.
    fn batch(rows: &[Self]) -> Result<RecordBatch, ArrowError>;
}

impl<R: RowsBatch + Clone + Send + Sync + 'static> ColumnBuffers<R> for RowList<R> {
    fn with_capacity(rows: usize) -> Self {
        Self(Vec::with_capacity(rows))
    }

    fn append(&mut self, rows: &[R]) {
        self.0.extend_from_slice(rows);
    }

    fn len(&self) -> usize {
        self.0.len()
    }

    fn into_batch(self) -> Result<RecordBatch, ArrowError> {
        R::batch(&self.0)
    }

    fn reclaim(_: RecordBatch) -> Option<Self> {
        None
    }
}

/// The values of a primitive column that nothing else holds, back as an empty vector that
/// keeps its allocation (its pages stay mapped: filling it again costs no page faults).
pub(super) fn reclaim_values<T: arrow_array::ArrowPrimitiveType>(
    column: ArrayRef,
) -> Option<Vec<T::Native>> {
    let values = column.as_primitive_opt::<T>()?.values().clone();
    // The batch's handle goes first, so that `values` is the buffer's only owner.
    drop(column);
    let mut values = values.into_inner().into_vec::<T::Native>().ok()?;
    values.clear();
    Some(values)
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

/// Float columns get `floats`' encodings (plain or byte-stream split, see
/// [`smaller_float_encoding`](super::float_encoding::smaller_float_encoding)), not a
/// dictionary, and no min/max statistics: a query filters a trajectory by `t` and
/// `robot`, which keep theirs, and computing them for every state value cost about 5% of
/// the writer thread's time. Integer ids that count up are nearly free as deltas.
pub(super) fn set_encodings(
    mut builder: WriterPropertiesBuilder,
    floats: &[(&str, Encoding)],
    delta: &[&str],
) -> WriterPropertiesBuilder {
    for &(name, encoding) in floats {
        let path = ColumnPath::from(name);
        builder = builder
            .set_column_dictionary_enabled(path.clone(), false)
            .set_column_encoding(path.clone(), encoding)
            .set_column_statistics_enabled(path, EnabledStatistics::None);
    }
    for name in delta {
        let path = ColumnPath::from(*name);
        builder = builder
            .set_column_dictionary_enabled(path.clone(), false)
            .set_column_encoding(path, Encoding::DELTA_BINARY_PACKED);
    }
    builder
}

/// The valid values of the float column `name` of `batch` (none when it has no such
/// column).
pub(super) fn valid_f64_values(batch: &RecordBatch, name: &str) -> Vec<f64> {
    BatchColumns::new(batch)
        .f64(name, false)
        .map(|values| values.iter().flatten().collect())
        .unwrap_or_default()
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
        self.primitive::<Float64Type>(name, required, "double")
    }

    /// A `u32` column; `required` rejects nulls.
    pub(super) fn u32(
        &self,
        name: &str,
        required: bool,
    ) -> Result<&'a arrow_array::UInt32Array, String> {
        self.primitive::<UInt32Type>(name, required, "uint32")
    }

    /// The required `u8` column `name` (flags).
    pub(super) fn u8(&self, name: &str) -> Result<&'a arrow_array::UInt8Array, String> {
        self.primitive::<arrow_array::types::UInt8Type>(name, true, "uint8")
    }

    fn primitive<T: arrow_array::ArrowPrimitiveType>(
        &self,
        name: &str,
        required: bool,
        expected: &str,
    ) -> Result<&'a arrow_array::PrimitiveArray<T>, String> {
        let array = self.column(name)?;
        let values = array
            .as_primitive_opt::<T>()
            .ok_or_else(|| Self::wrong_type(name, array, expected))?;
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
