//! The rows format of `arrangement`: `{"dimension": d, "rows": [[a_11, …, a_1d], …]}` with
//! exact numbers (JSON numbers, read through their text, or strings such as `"3/4"`,
//! `"1.5e-3"`); other fields are ignored. Errors name the file and the row.

use crate::exact::{NumberError, RowError, RowSet};
use crate::io::json::{json_kind, number_from_json};
use serde_json::Value;
use std::fmt;
use std::path::{Path, PathBuf};

/// Default of `--max-dimension` (the f-vector and the lineality basis have `d + 1` and up to
/// `d²` entries, the flat search keeps `O(m·d)` numbers per level of a chain of `d` flats).
pub const MAX_DIMENSION: u64 = 64;

/// Default of `--max-row-bits`: the flat search computes with numbers of up to this many
/// bits (gcds on 16,384-bit numbers cost tens of microseconds).
pub const MAX_ROW_BITS: u64 = 16_384;

/// What is wrong with a rows file.
#[derive(Debug)]
pub enum RowsErrorKind {
    /// The text is not JSON.
    NotJson(serde_json::Error),
    /// The document is not an object.
    NotObject {
        /// The kind of value found.
        found: &'static str,
    },
    /// A required field is missing.
    Missing {
        /// The field.
        field: &'static str,
    },
    /// `"dimension"` is not a positive integer.
    Dimension {
        /// What was found (a number's text quoted, or a kind of value).
        found: String,
    },
    /// `"dimension"` is beyond `--max-dimension`.
    DimensionTooLarge {
        /// The dimension.
        dimension: u64,
        /// The limit.
        max: u64,
    },
    /// `"rows"` is not an array.
    RowsNotArray {
        /// The kind of value found.
        found: &'static str,
    },
    /// A row is not an array.
    RowNotArray {
        /// The row (0-based).
        row: usize,
        /// The kind of value found.
        found: &'static str,
    },
    /// An entry is not an exact number.
    Number {
        /// The row (0-based).
        row: usize,
        /// The entry in the row (0-based).
        column: usize,
        /// Why.
        error: NumberError,
    },
    /// The rows are not a valid row set ([`RowSet::new_bounded`]).
    Rows(RowError),
    /// The exact computation needs more bits than `--max-row-bits`.
    TooManyBits {
        /// Hadamard's bound on the minors.
        bits: u64,
        /// The limit.
        max: u64,
    },
}

impl fmt::Display for RowsErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RowsErrorKind::NotJson(e) => write!(f, "not JSON: {e}"),
            RowsErrorKind::NotObject { found } => write!(
                f,
                "expected an object {{\"dimension\": d, \"rows\": [..]}}, found {found}"
            ),
            RowsErrorKind::Missing { field } => write!(f, "missing field \"{field}\""),
            RowsErrorKind::Dimension { found } => {
                write!(f, "\"dimension\" must be a positive integer, found {found}")
            }
            RowsErrorKind::DimensionTooLarge { dimension, max } => write!(
                f,
                "\"dimension\" {dimension} is beyond the supported maximum of {max} (raise it with --max-dimension)"
            ),
            RowsErrorKind::RowsNotArray { found } => {
                write!(f, "\"rows\" must be an array, found {found}")
            }
            RowsErrorKind::RowNotArray { row, found } => {
                write!(f, "rows[{row}] must be an array, found {found}")
            }
            RowsErrorKind::Number { row, column, error } => {
                write!(f, "rows[{row}][{column}]: {error}")
            }
            RowsErrorKind::Rows(e) => e.fmt(f),
            RowsErrorKind::TooManyBits { bits, max } => write!(
                f,
                "the exact computation on these rows needs numbers of up to {bits} bits (Hadamard's bound on their minors), more than the limit of {max} (raise it with --max-row-bits)"
            ),
        }
    }
}

/// A rows file that cannot be read: the file, and why (`Display`: `FILE: why`).
#[derive(Debug)]
pub struct RowsError {
    /// The file.
    pub path: PathBuf,
    /// Why.
    pub kind: RowsErrorKind,
}

impl fmt::Display for RowsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.kind)
    }
}

impl std::error::Error for RowsError {}

/// Reads a rows file's text into exact rows with the default limits.
pub fn parse_rows(path: &Path, text: &str) -> Result<RowSet, RowsError> {
    parse_rows_bounded(path, text, MAX_DIMENSION, MAX_ROW_BITS)
}

/// Reads a rows file's text into exact rows (a leading byte-order mark skipped), refusing a
/// dimension beyond `max_dimension` and rows whose exact computation needs more than
/// `max_row_bits` bits ([`RowSet::new_bounded`], then [`RowSet::arithmetic_bits`]).
pub fn parse_rows_bounded(
    path: &Path,
    text: &str,
    max_dimension: u64,
    max_row_bits: u64,
) -> Result<RowSet, RowsError> {
    let fail = |kind| RowsError {
        path: path.to_path_buf(),
        kind,
    };
    let text = crate::exact::text::strip_bom(text);
    let v: Value = serde_json::from_str(text).map_err(|e| fail(RowsErrorKind::NotJson(e)))?;
    let Value::Object(obj) = &v else {
        return Err(fail(RowsErrorKind::NotObject {
            found: json_kind(&v),
        }));
    };
    let dim = obj
        .get("dimension")
        .ok_or_else(|| fail(RowsErrorKind::Missing { field: "dimension" }))?;
    let d = dim.as_u64().filter(|&d| d >= 1).ok_or_else(|| {
        let found = match dim {
            Value::Number(n) => crate::exact::text::quote(&n.to_string()),
            other => json_kind(other).to_string(),
        };
        fail(RowsErrorKind::Dimension { found })
    })?;
    if d > max_dimension {
        return Err(fail(RowsErrorKind::DimensionTooLarge {
            dimension: d,
            max: max_dimension,
        }));
    }
    let d = d as usize;
    let rows = obj
        .get("rows")
        .ok_or_else(|| fail(RowsErrorKind::Missing { field: "rows" }))?;
    let Value::Array(rows) = rows else {
        return Err(fail(RowsErrorKind::RowsNotArray {
            found: json_kind(rows),
        }));
    };
    let mut exact = Vec::with_capacity(rows.len().min(1 << 16));
    for (i, row) in rows.iter().enumerate() {
        let Value::Array(entries) = row else {
            return Err(fail(RowsErrorKind::RowNotArray {
                row: i,
                found: json_kind(row),
            }));
        };
        let mut r = Vec::with_capacity(entries.len());
        for (j, x) in entries.iter().enumerate() {
            r.push(number_from_json(x).map_err(|error| {
                fail(RowsErrorKind::Number {
                    row: i,
                    column: j,
                    error,
                })
            })?);
        }
        exact.push(r);
    }
    let rows =
        RowSet::new_bounded(d, exact, max_row_bits).map_err(|e| fail(RowsErrorKind::Rows(e)))?;
    let bits = rows.arithmetic_bits();
    if bits > max_row_bits {
        return Err(fail(RowsErrorKind::TooManyBits {
            bits,
            max: max_row_bits,
        }));
    }
    Ok(rows)
}
