//! Cones of translations ([`crate::cone`]) as JSON, and `apart cone`'s normals and answers
//! (procedure SOLVE, Appendix I).

use crate::cone::{Cone, Solution, V3, primitive_rational};
use crate::exact::{NumberError, parse_rational};
use crate::io::json::int_json;
use num_bigint::BigInt;
use serde_json::{Value, json};
use std::fmt::{self, Write};

/// A vector as a JSON array of exact integers.
pub fn vector_json(v: &V3<BigInt>) -> Value {
    Value::Array(v.iter().map(int_json).collect())
}

/// A cone as JSON: shape, minimal tangent and point representations, the paper's form.
pub fn cone_json(c: &Cone<BigInt>) -> Value {
    let r = c.representations();
    let (dim, lin) = r.shape.dimensions();
    json!({
        "shape": r.shape.name(),
        "tangent": r.tangent.iter().map(vector_json).collect::<Vec<_>>(),
        "point": r.point.iter().map(vector_json).collect::<Vec<_>>(),
        "paper": c.paper_form(),
        "dimension": dim,
        "lineality_dimension": lin,
    })
}

/// Why a normal `"x y z"` was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum NormalErrorKind {
    /// Not three numbers.
    Count,
    /// A number is not exact.
    Number(NumberError),
    /// The zero vector.
    Zero,
}

/// A normal that was refused: what it is (`normal #2`), its text and why.
#[derive(Clone, Debug, PartialEq)]
pub struct NormalError {
    /// What the normal is, as printed (`normal #2`).
    pub what: String,
    /// The text as given.
    pub text: String,
    /// Why.
    pub kind: NormalErrorKind,
}

impl fmt::Display for NormalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let q = crate::exact::text::quote_with(&self.text, '\'');
        write!(f, "{} {q}: ", self.what)?;
        match &self.kind {
            NormalErrorKind::Count => f.write_str("expected three numbers \"x y z\""),
            NormalErrorKind::Number(e) => e.fmt(f),
            NormalErrorKind::Zero => f.write_str("a normal must not be the zero vector"),
        }
    }
}

impl std::error::Error for NormalError {}

/// Parses the normals of `apart cone`, each named `normal #k` (from 1) in errors
/// ([`parse_normal`]).
pub fn parse_normals(texts: &[String]) -> Result<Vec<V3<BigInt>>, NormalError> {
    let what = |i: usize| format!("normal #{}", i + 1);
    texts
        .iter()
        .enumerate()
        .map(|(i, s)| parse_normal(s, &what(i)))
        .collect()
}

/// Parses "x y z" (exact: integers, p/q, decimals; commas allowed) into an exact vector,
/// scaled to a primitive integer vector; `what` names it in errors.
pub fn parse_normal(text: &str, what: &str) -> Result<V3<BigInt>, NormalError> {
    let err = |kind| NormalError {
        what: what.to_string(),
        text: text.to_string(),
        kind,
    };
    let parts: Vec<&str> = text
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|s| !s.is_empty())
        .collect();
    if parts.len() != 3 {
        return Err(err(NormalErrorKind::Count));
    }
    let mut v: [num_rational::BigRational; 3] = Default::default();
    for (i, p) in parts.iter().enumerate() {
        v[i] = parse_rational(p).map_err(|e| err(NormalErrorKind::Number(e)))?;
    }
    let v = primitive_rational(&v);
    if v.iter().all(|x| x.sign() == num_bigint::Sign::NoSign) {
        return Err(err(NormalErrorKind::Zero));
    }
    Ok(v)
}

fn vecs(vs: &[V3<BigInt>]) -> String {
    if vs.is_empty() {
        return "(none)".into();
    }
    vs.iter()
        .map(|v| format!("({} {} {})", v[0], v[1], v[2]))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The answer of SOLVE (`apart cone`) as JSON: the cone ([`cone_json`]), the normals, the
/// iterations, whether machine integers sufficed, and with `steps` the cone after each
/// iteration in the paper's form.
pub fn solution_json(sol: &Solution, steps: bool) -> Value {
    let mut v = cone_json(&sol.cone);
    v["normals"] = Value::Array(sol.normals.iter().map(vector_json).collect());
    v["iterations"] = json!(sol.steps.len());
    v["machine_integers"] = json!(sol.machine_integers);
    if steps {
        v["steps"] = Value::Array(sol.steps.iter().map(|c| json!(c.paper_form())).collect());
    }
    v
}

/// The answer of SOLVE as text: with `steps` one line per iteration, then the shape, the
/// minimal representations and the paper's form.
pub fn solution_text(sol: &Solution, steps: bool) -> String {
    let mut t = String::new();
    if steps {
        for (i, c) in sol.steps.iter().enumerate() {
            let n = vecs(&sol.normals[i..=i]);
            let _ = writeln!(t, "iteration {}: n = {n} -> {}", i + 1, c.paper_form());
        }
    }
    let r = sol.cone.representations();
    let _ = writeln!(t, "shape: {}", r.shape);
    let _ = writeln!(t, "tangent (minimal): {}", vecs(&r.tangent));
    let _ = writeln!(t, "point (minimal): {}", vecs(&r.point));
    let _ = writeln!(t, "paper form: {}", sol.cone.paper_form());
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normals() {
        let b = |x: i64| BigInt::from(x);
        assert_eq!(parse_normal("0, 2 4", "n").unwrap(), [b(0), b(1), b(2)]);
        assert_eq!(
            parse_normal("1/2 -0.5 0", "n").unwrap(),
            [b(1), b(-1), b(0)]
        );
        let e = parse_normal("1 2", "normal #1").unwrap_err();
        assert_eq!(
            e.to_string(),
            "normal #1 '1 2': expected three numbers \"x y z\""
        );
        let e = parse_normal("0 0 0", "normal #2").unwrap_err();
        assert_eq!(e.kind, NormalErrorKind::Zero);
        assert!(matches!(
            parse_normal("1 x 0", "n").unwrap_err().kind,
            NormalErrorKind::Number(_)
        ));
    }
}
