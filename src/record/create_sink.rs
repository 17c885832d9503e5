//! Opens the sink of a record file in the scenario's format. It sits above both sinks,
//! which implement the trait of `record_sink.rs` without knowing each other.

use std::path::Path;

use crate::model::RecordFormat;

use super::csv_sink::CsvSink;
use super::record_sink::{RecordMetadata, RecordRow, RecordSink, RecordWriteError};

/// Creates `path`, a file of `format` for rows without optional columns, and returns its
/// sink.
pub fn create_sink<R: RecordRow>(
    path: &Path,
    format: RecordFormat,
    metadata: &RecordMetadata,
) -> Result<Box<dyn RecordSink<R>>, RecordWriteError> {
    create_sink_with_columns(path, format, metadata, false)
}

/// Creates `path`, a file of `format` for rows that do (`optional`) or do not carry
/// [`RecordRow::OPTIONAL_COLUMNS`], and returns its sink. A CSV header is written at
/// once; a Parquet file takes its columns from its first batch, which has the optional
/// ones when `optional` (null where a row has no value).
pub fn create_sink_with_columns<R: RecordRow>(
    path: &Path,
    format: RecordFormat,
    metadata: &RecordMetadata,
    optional: bool,
) -> Result<Box<dyn RecordSink<R>>, RecordWriteError> {
    match format {
        RecordFormat::Csv => Ok(Box::new(CsvSink::<R>::create_with_columns(
            path,
            &R::columns(optional),
        )?)),
        #[cfg(feature = "parquet")]
        RecordFormat::Parquet => Ok(Box::new(
            super::parquet_sink::ParquetSink::<R>::create_with_columns(path, metadata, optional)?,
        )),
        #[cfg(not(feature = "parquet"))]
        RecordFormat::Parquet => {
            let _ = metadata;
            Err(RecordWriteError::new(
                path,
                crate::model::PARQUET_UNAVAILABLE,
            ))
        }
    }
}
