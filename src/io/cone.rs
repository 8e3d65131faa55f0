//! Cones of translations ([`crate::cone`]) as JSON.

use crate::cone::{Cone, V3};
use crate::io::json::int_json;
use num_bigint::BigInt;
use serde_json::{Value, json};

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
