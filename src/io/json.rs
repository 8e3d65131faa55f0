//! Exact numbers in JSON output, and reading exact numbers from JSON input.
//!
//! Output: an integer that fits `i64` is a JSON number, a larger one a decimal
//! string, a non-integer a `"p/q"` string in lowest terms. Input: a JSON
//! number (read through its source text, so `0.1` is 1/10) or a string in any
//! form [`crate::exact::parse_rational`] accepts.

use super::error::{VertexAt, VertexError, VertexProblem};
use crate::exact::{Grid, NumberError, format_rational, max_grid_bits, parse_rational};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive};
use serde_json::Value;

/// An exact integer as JSON (number if it fits `i64`, else a string).
pub fn int_json(x: &BigInt) -> Value {
    match x.to_i64() {
        Some(v) => Value::from(v),
        None => Value::String(x.to_string()),
    }
}

/// An exact rational as JSON (an integer as [`int_json`], otherwise `"p/q"`).
pub fn rational_json(x: &BigRational) -> Value {
    if x.denom().is_one() {
        int_json(x.numer())
    } else {
        Value::String(format_rational(x))
    }
}

/// A vector of exact integers as a JSON array.
pub fn ints_json(xs: &[BigInt]) -> Value {
    Value::Array(xs.iter().map(int_json).collect())
}

/// A vector of exact rationals as a JSON array.
pub fn rationals_json(xs: &[BigRational]) -> Value {
    Value::Array(xs.iter().map(rational_json).collect())
}

/// Reads an exact number from a JSON number or string.
pub fn number_from_json(v: &Value) -> Result<BigRational, NumberError> {
    match v {
        Value::Number(n) => parse_rational(&n.to_string()),
        Value::String(s) => parse_rational(s),
        other => Err(NumberError::WrongType(json_kind(other))),
    }
}

/// Checks that the common grid of a model's numbers stays within
/// [`crate::exact::max_grid_bits`] ([`Grid::common_bounded`]); the readers call it before
/// A vertex of `D` exact coordinates: an array of `D` numbers as [`number_from_json`] reads
/// them, the planar (`D` = 2) and the polyhedral (`D` = 3) JSON formats alike; `at` names the
/// vertex in the error.
pub fn vertex_from_json<const D: usize>(
    v: &Value,
    at: impl Fn() -> VertexAt,
) -> Result<[BigRational; D], VertexError> {
    let err = |problem| VertexError {
        at: at(),
        dim: D,
        problem,
    };
    let a = v.as_array().ok_or_else(|| {
        err(VertexProblem::NotArray {
            found: json_kind(v),
        })
    })?;
    if a.len() != D {
        return Err(err(VertexProblem::Length { found: a.len() }));
    }
    let coords = a
        .iter()
        .map(|c| number_from_json(c).map_err(|e| err(VertexProblem::Coordinate(e))))
        .collect::<Result<Vec<_>, _>>()?;
    <[BigRational; D]>::try_from(coords).map_err(|c| err(VertexProblem::Length { found: c.len() }))
}

/// validating a model, so no predicate ever runs on an exploding grid.
pub fn check_grid<'a, I>(values: I) -> Result<(), crate::exact::GridTooLarge>
where
    I: IntoIterator<Item = &'a BigRational>,
    I::IntoIter: Clone,
{
    Grid::common_bounded(values, max_grid_bits()).map(|_| ())
}

/// A short description of a JSON value's type, for error messages.
pub fn json_kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vertices_of_either_dimension() {
        let at = || VertexAt {
            part: "A".into(),
            ring: 1,
            vertex: 2,
        };
        let v = |t: &str| serde_json::from_str::<Value>(t).unwrap();
        let r = |x: i64| BigRational::from_integer(x.into());
        assert_eq!(
            vertex_from_json::<3>(&v("[1, \"2\", 3]"), at),
            Ok([r(1), r(2), r(3)])
        );
        let e = vertex_from_json::<2>(&v("[1, 2, 3]"), at).unwrap_err();
        assert_eq!(
            (e.dim, &e.problem),
            (2, &VertexProblem::Length { found: 3 })
        );
        assert_eq!(e.at, at());
        let e = vertex_from_json::<3>(&v("{}"), at).unwrap_err();
        assert_eq!(e.problem, VertexProblem::NotArray { found: "an object" });
        let e = vertex_from_json::<2>(&v("[1, true]"), at).unwrap_err();
        assert!(matches!(e.problem, VertexProblem::Coordinate(_)));
        assert!(std::error::Error::source(&e).is_some());
    }

    #[test]
    fn exact_json_numbers() {
        let v: Value =
            serde_json::from_str("[0.1, 1e-3, \"3/4\", 12345678901234567890123]").unwrap();
        let xs: Vec<BigRational> = v
            .as_array()
            .unwrap()
            .iter()
            .map(|x| number_from_json(x).unwrap())
            .collect();
        assert_eq!(xs[0], BigRational::new(1.into(), 10.into()));
        assert_eq!(xs[1], BigRational::new(1.into(), 1000.into()));
        assert_eq!(rational_json(&xs[2]), Value::String("3/4".into()));
        assert_eq!(
            rational_json(&xs[3]),
            Value::String("12345678901234567890123".into())
        );
        assert_eq!(int_json(&BigInt::from(-5)), Value::from(-5));
        assert!(number_from_json(&Value::Bool(true)).is_err());
    }
}
