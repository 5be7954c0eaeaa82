//! The one error type of the gravity crate.

use std::path::PathBuf;

/// Everything that can go wrong when reading a gravity field or setting up a model.
#[derive(Debug, thiserror::Error)]
pub enum GravityError {
    /// The .gfc file could not be read.
    #[error("cannot read gravity field file {path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A line of a .gfc file is malformed.
    #[error("{file}:{line}: {msg}")]
    Parse {
        file: String,
        line: usize,
        msg: String,
    },
    /// The .gfc header lacks a required keyword or has an unusable value.
    #[error("{file}: {msg}")]
    Header { file: String, msg: String },
    /// A requested degree/order is outside what the field provides, or inconsistent.
    #[error("field {field}: {msg}")]
    Degree { field: String, msg: String },
}
