//! The one error type of the gravity crate.

use std::path::PathBuf;

/// Everything that can go wrong when reading a gravity field or setting up a model.
///
/// Every error about a `.gfc` file names the file and a 1-based line number (`file:line:`),
/// and the header keyword or coefficient `(n, m)` concerned where there is one.
#[derive(Debug, thiserror::Error)]
pub enum GravityError {
    /// The .gfc file could not be read.
    #[error("cannot read gravity field file {path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A line of a .gfc file is malformed, or a value on it is impossible.
    #[error("{file}:{line}: {msg}")]
    Parse {
        file: String,
        line: usize,
        msg: String,
    },
    /// The .gfc header lacks a required keyword, repeats one, or disagrees with the data.
    #[error("{file}:{line}: {msg}")]
    Header {
        file: String,
        line: usize,
        msg: String,
    },
    /// A coefficient needed for the degree and order used is absent from the file (absent
    /// coefficients are never taken as zero, except the conventional C00 = 1 and degree 1 = 0).
    #[error(
        "{file}:{line}: gfc coefficient ({n}, {m}) is missing: degree {degree} order {order} \
         is used and needs every (n, m) with 2 <= n <= {degree}, m <= min(n, {order}) \
         ({after}); missing coefficients are not taken as zero"
    )]
    Missing {
        file: String,
        /// The line where the coefficient's line was expected (after `after`).
        line: usize,
        n: usize,
        m: usize,
        degree: usize,
        order: usize,
        /// Where in the file it was expected, e.g. "expected after line 18, `gfc 1 1`".
        after: String,
    },
    /// A requested degree/order is outside what the field provides, or inconsistent.
    #[error("field {field}: {msg}")]
    Degree { field: String, msg: String },
}
