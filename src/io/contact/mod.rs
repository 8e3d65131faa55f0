//! The JSON format of contact models.
//!
//! ```json
//! {"name": "block on a table", "dimension": 3, "parts": ["table", "block"],
//!  "contacts": [
//!    {"parts": ["block", "table"], "polygon": [[0,0,1],[1,0,1],[1,1,1],[0,1,1]], "normal": [0,0,1]},
//!    {"parts": ["block", "table"], "point": [0, 0, 1], "normal": [0, 0, 1]},
//!    {"any_of": [{"parts": ["A", "B"], "point": [1, 1], "normal": [1, 0]},
//!                {"parts": ["B", "A"], "point": [1, 1], "normal": [0, 1]}]},
//!    {"parts": ["shaft", "bearing"], "cylinder": {"point": [0, 0, 0], "axis": [0, 0, 1]}},
//!    {"parts": ["bolt", "nut"], "thread": {"point": [0, 0, 0], "axis": [0, 0, 1], "pitch": "1/8"}}]}
//! ```
//!
//! `"parts": ["A", "B"]` with `"point"` and `"normal"`: a point of `A` on a face of `B` whose
//! outward normal is `n`. `"polygon"`: a contact region, the rows at its vertices. `"any_of"`:
//! a contact that blocks only when every alternative is violated (nested `any_of` are
//! flattened). `"cylinder"`: a full cylindrical contact (in the plane a pin, `{"point": p}`
//! only). `"thread"`: the screw motion, `pitch` = advance per radian. Numbers are exact: JSON
//! numbers are read through their text (`0.1` is 1/10), strings may be `"3/4"`, `"-0.125"`,
//! `"1.5e-3"`. Unknown keys are ignored. Errors name the contact (by index), its parts
//! (quoted, escaped and truncated: [`crate::exact::text`]) and the problem. Limits: digits
//! per number ([`crate::exact::max_digits`]), and the common grid of all the model's numbers
//! ([`crate::exact::max_grid_bits`]), which bounds the bit size of every contact row.

mod error;

pub use error::{
    ContactField, ContactJsonError, ContactJsonProblem, ContactPairProblem, DimensionFound,
};

use crate::contact::model::Vector;
use crate::contact::{Contact, ContactModel};
use crate::exact::NumberError;
use crate::exact::text::{NameProblem, check_names};
use num_rational::BigRational;
use serde_json::{Map, Value, json};

use crate::io::json::{json_kind as kind, number_from_json, rational_json, rationals_json};

fn number(
    v: &Value,
    field: ContactField,
    index: Option<usize>,
) -> Result<BigRational, ContactPairProblem> {
    number_from_json(v).map_err(|source| match source {
        NumberError::WrongType(found) => ContactPairProblem::NotANumber {
            field,
            index,
            found,
        },
        source => ContactPairProblem::Number {
            field,
            index,
            source,
        },
    })
}

/// Every number of a contact (for the grid check).
fn numbers(c: &Contact) -> Vec<&BigRational> {
    match c {
        Contact::Point { point, normal, .. } => point.iter().chain(normal).collect(),
        Contact::Polygon { points, normal, .. } => points.iter().flatten().chain(normal).collect(),
        Contact::AnyOf(alts) => alts.iter().flat_map(numbers).collect(),
        Contact::Cylinder { point, axis, .. } => {
            point.iter().chain(axis.iter().flatten()).collect()
        }
        Contact::Thread {
            point, axis, pitch, ..
        } => point.iter().chain(axis).chain([pitch]).collect(),
    }
}

fn vector(v: &Value, field: ContactField) -> Result<Vector, ContactPairProblem> {
    let a = v.as_array().ok_or(ContactPairProblem::NotAVector {
        field,
        found: kind(v),
    })?;
    a.iter()
        .enumerate()
        .map(|(i, x)| number(x, field, Some(i)))
        .collect()
}

/// Whether a JSON document is a contact model (an object with `"contacts"`).
pub fn is_contact_model_json(doc: &Value) -> bool {
    doc.as_object().is_some_and(|o| o.contains_key("contacts"))
}

fn parse_contact(
    v: &Value,
    k: usize,
    names: &[String],
    depth: usize,
) -> Result<Contact, ContactJsonError> {
    use ContactJsonProblem as P;
    let at = |problem: ContactJsonProblem| ContactJsonError::Contact {
        contact: k,
        problem,
    };
    let obj = v
        .as_object()
        .ok_or_else(|| at(P::NotAnObject { found: kind(v) }))?;
    if let Some(alts) = obj.get("any_of") {
        if depth > 32 {
            return Err(at(P::AnyOfTooDeep));
        }
        let a = alts
            .as_array()
            .ok_or_else(|| at(P::AnyOfNotArray { found: kind(alts) }))?;
        return Ok(Contact::AnyOf(
            a.iter()
                .map(|x| parse_contact(x, k, names, depth + 1))
                .collect::<Result<_, _>>()?,
        ));
    }
    let parts = obj.get("parts").ok_or_else(|| at(P::MissingParts))?;
    let pa = parts
        .as_array()
        .filter(|a| a.len() == 2)
        .ok_or_else(|| at(P::PartsNotPair { found: kind(parts) }))?;
    let mut idx = [0usize; 2];
    for (s, p) in pa.iter().enumerate() {
        let name = p.as_str().ok_or_else(|| {
            at(P::PartNotName {
                index: s,
                found: kind(p),
            })
        })?;
        idx[s] = names.iter().position(|n| n == name).ok_or_else(|| {
            at(P::UnknownPart {
                name: name.to_string(),
            })
        })?;
    }
    if idx[0] == idx[1] {
        return Err(at(P::SameParts {
            name: names[idx[0]].clone(),
        }));
    }
    let fail = |problem: ContactPairProblem| ContactJsonError::Pair {
        contact: k,
        parts: [names[idx[0]].clone(), names[idx[1]].clone()],
        problem,
    };
    let field = |key: &'static str| -> Result<&Value, ContactJsonError> {
        obj.get(key)
            .ok_or_else(|| fail(ContactPairProblem::Missing { key }))
    };
    let normal = || vector(field("normal")?, ContactField::Key("normal")).map_err(fail);
    if let Some(p) = obj.get("point") {
        return Ok(Contact::Point {
            parts: idx,
            point: vector(p, ContactField::Key("point")).map_err(fail)?,
            normal: normal()?,
        });
    }
    if let Some(p) = obj.get("polygon") {
        let arr = p
            .as_array()
            .ok_or_else(|| fail(ContactPairProblem::PolygonNotArray { found: kind(p) }))?;
        return Ok(Contact::Polygon {
            parts: idx,
            points: arr
                .iter()
                .enumerate()
                .map(|(i, x)| vector(x, ContactField::PolygonVertex(i)))
                .collect::<Result<_, _>>()
                .map_err(fail)?,
            normal: normal()?,
        });
    }
    let sub = |key: &'static str| -> Result<Option<&Map<String, Value>>, ContactJsonError> {
        match obj.get(key) {
            None => Ok(None),
            Some(Value::Object(o)) => Ok(Some(o)),
            Some(other) => Err(fail(ContactPairProblem::NotAnObject {
                key,
                found: kind(other),
            })),
        }
    };
    let get = |o: &Map<String, Value>,
               outer: &'static str,
               key: &'static str|
     -> Result<Vector, ContactJsonError> {
        let v = o
            .get(key)
            .ok_or_else(|| fail(ContactPairProblem::MissingNested { outer, key }))?;
        vector(v, ContactField::Nested(outer, key)).map_err(fail)
    };
    if let Some(c) = sub("cylinder")? {
        let axis = match c.get("axis") {
            None => None,
            Some(a) => Some(vector(a, ContactField::Nested("cylinder", "axis")).map_err(fail)?),
        };
        return Ok(Contact::Cylinder {
            parts: idx,
            point: get(c, "cylinder", "point")?,
            axis,
        });
    }
    if let Some(t) = sub("thread")? {
        let pitch = t.get("pitch").ok_or_else(|| {
            fail(ContactPairProblem::MissingNested {
                outer: "thread",
                key: "pitch",
            })
        })?;
        return Ok(Contact::Thread {
            parts: idx,
            point: get(t, "thread", "point")?,
            axis: get(t, "thread", "axis")?,
            pitch: number(pitch, ContactField::Nested("thread", "pitch"), None).map_err(fail)?,
        });
    }
    Err(fail(ContactPairProblem::NoGeometry))
}

/// Reads and validates a contact model from a parsed JSON document.
///
/// ```
/// use apart::io::contact::{ContactJsonError, ContactJsonProblem, contact_model_from_json};
/// let doc = serde_json::from_str(r#"{"dimension": 2, "parts": ["A", "B"],
///     "contacts": [{"parts": ["A", "B"], "point": [0, "1/2"], "normal": [0, 1]}]}"#).unwrap();
/// let m = contact_model_from_json(&doc).unwrap();
/// assert_eq!(m.contacts.len(), 1);
/// let bad = serde_json::from_str(r#"{"dimension": 2, "parts": ["A", "B"],
///     "contacts": [{"parts": ["A", "C"], "point": [0, 0], "normal": [0, 1]}]}"#).unwrap();
/// assert_eq!(
///     contact_model_from_json(&bad).unwrap_err(),
///     ContactJsonError::Contact {
///         contact: 0,
///         problem: ContactJsonProblem::UnknownPart { name: "C".into() }
///     }
/// );
/// ```
pub fn contact_model_from_json(doc: &Value) -> Result<ContactModel, ContactJsonError> {
    use ContactJsonError as E;
    let obj = doc
        .as_object()
        .ok_or_else(|| E::NotAnObject { found: kind(doc) })?;
    let name = match obj.get("name") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) => Some(s.clone()),
        Some(other) => {
            return Err(E::NameNotString { found: kind(other) });
        }
    };
    let dim = obj.get("dimension").ok_or(E::MissingDimension)?;
    let dimension = dim.as_u64().filter(|d| *d == 2 || *d == 3).ok_or_else(|| {
        // a number as written (cut when shown), anything else by its kind: the value
        // may be a whole document
        let found = match dim {
            Value::Number(n) => DimensionFound::Number(n.to_string()),
            other => DimensionFound::Kind(kind(other)),
        };
        E::Dimension { found }
    })? as usize;
    let parts = obj.get("parts").ok_or(E::MissingParts)?;
    let parts = parts
        .as_array()
        .ok_or_else(|| E::PartsNotArray { found: kind(parts) })?;
    let names: Vec<String> = parts
        .iter()
        .enumerate()
        .map(|(i, p)| match p {
            Value::String(s) => Ok(s.clone()),
            Value::Object(o) => match o.get("name") {
                Some(Value::String(s)) => Ok(s.clone()),
                _ => Err(E::PartWithoutName { part: i }),
            },
            other => Err(E::PartNotName {
                part: i,
                found: kind(other),
            }),
        })
        .collect::<Result<_, _>>()?;
    // names checked here, before the model's own validation
    check_names(&names).map_err(|e| match e {
        NameProblem::EmptyName(part) => E::EmptyPartName { part },
        NameProblem::DuplicateName(name) => E::DuplicatePartName {
            name: name.to_string(),
        },
    })?;
    let contacts = obj.get("contacts").ok_or(E::MissingContacts)?;
    let contacts = contacts.as_array().ok_or_else(|| E::ContactsNotArray {
        found: kind(contacts),
    })?;
    let parsed = contacts
        .iter()
        .enumerate()
        .map(|(k, c)| parse_contact(c, k, &names, 0))
        .collect::<Result<Vec<_>, _>>()?;
    crate::io::json::check_grid(parsed.iter().flat_map(numbers))?;
    Ok(ContactModel::new(name, dimension, names, parsed)?)
}

fn contact_json(m: &ContactModel, c: &Contact) -> Value {
    let names = |p: &[usize; 2]| json!([m.parts[p[0]], m.parts[p[1]]]);
    match c {
        Contact::Point {
            parts,
            point,
            normal,
        } => {
            json!({"parts": names(parts), "point": rationals_json(point), "normal": rationals_json(normal)})
        }
        Contact::Polygon {
            parts,
            points,
            normal,
        } => json!({
            "parts": names(parts),
            "polygon": points.iter().map(|p| rationals_json(p)).collect::<Vec<_>>(),
            "normal": rationals_json(normal)
        }),
        Contact::AnyOf(alts) => {
            json!({"any_of": alts.iter().map(|a| contact_json(m, a)).collect::<Vec<_>>()})
        }
        Contact::Cylinder { parts, point, axis } => {
            let mut c = json!({"point": rationals_json(point)});
            if let Some(a) = axis {
                c["axis"] = rationals_json(a);
            }
            json!({"parts": names(parts), "cylinder": c})
        }
        Contact::Thread {
            parts,
            point,
            axis,
            pitch,
        } => json!({
            "parts": names(parts),
            "thread": {"point": rationals_json(point), "axis": rationals_json(axis), "pitch": rational_json(pitch)}
        }),
    }
}

/// A contact model as JSON (read back by [`contact_model_from_json`] to the same model).
pub fn contact_model_to_json(m: &ContactModel) -> Value {
    let mut out = json!({
        "dimension": m.dimension,
        "parts": m.parts,
        "contacts": m.contacts.iter().map(|c| contact_json(m, c)).collect::<Vec<_>>(),
    });
    if let Some(n) = &m.name {
        out["name"] = json!(n);
    }
    out
}
