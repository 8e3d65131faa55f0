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

use super::model::{Contact, ContactError, ContactModel, Vector};
use crate::exact::text::{quote, quote_inner};
use crate::exact::{format_rational, parse_rational};
use num_rational::BigRational;
use num_traits::{One, ToPrimitive};
use serde_json::{Map, Value, json};

use crate::io::json::json_kind as kind;

fn number(v: &Value) -> Result<BigRational, String> {
    let r = match v {
        Value::Number(n) => parse_rational(&n.to_string()),
        Value::String(s) => parse_rational(s),
        other => return Err(format!("expected a number, found {}", kind(other))),
    };
    r.map_err(|e| e.to_string())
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

fn vector(v: &Value, what: &str) -> Result<Vector, String> {
    let a = v
        .as_array()
        .ok_or_else(|| format!("{what} must be an array of numbers, found {}", kind(v)))?;
    a.iter()
        .enumerate()
        .map(|(i, x)| number(x).map_err(|e| format!("{what}[{i}]: {e}")))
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
) -> Result<Contact, ContactError> {
    let at = |m: String| ContactError::at(k, m);
    let obj = v
        .as_object()
        .ok_or_else(|| at(format!("must be an object, found {}", kind(v))))?;
    if let Some(alts) = obj.get("any_of") {
        if depth > 32 {
            return Err(at("any_of nested too deeply".into()));
        }
        let a = alts
            .as_array()
            .ok_or_else(|| at(format!("\"any_of\" must be an array, found {}", kind(alts))))?;
        return Ok(Contact::AnyOf(
            a.iter()
                .map(|x| parse_contact(x, k, names, depth + 1))
                .collect::<Result<_, _>>()?,
        ));
    }
    let parts = obj
        .get("parts")
        .ok_or_else(|| at("missing \"parts\" (or \"any_of\")".into()))?;
    let pa = parts.as_array().filter(|a| a.len() == 2).ok_or_else(|| {
        at(format!(
            "\"parts\" must be an array of two part names, found {}",
            kind(parts)
        ))
    })?;
    let mut idx = [0usize; 2];
    for (s, p) in pa.iter().enumerate() {
        let name = p
            .as_str()
            .ok_or_else(|| at(format!("\"parts\"[{s}] must be a name, found {}", kind(p))))?;
        idx[s] = names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| at(format!("unknown part {}", quote(name))))?;
    }
    if idx[0] == idx[1] {
        return Err(at(format!("both parts are {}", quote(&names[idx[0]]))));
    }
    let pair = || {
        ContactError::at(k, String::new()).with_parts(
            quote_inner(&names[idx[0]], '"'),
            quote_inner(&names[idx[1]], '"'),
        )
    };
    let fail = |m: String| {
        let mut e = pair();
        e.message = m;
        e
    };
    let field = |key: &str| -> Result<&Value, ContactError> {
        obj.get(key)
            .ok_or_else(|| fail(format!("missing \"{key}\"")))
    };
    if let Some(p) = obj.get("point") {
        return Ok(Contact::Point {
            parts: idx,
            point: vector(p, "\"point\"").map_err(fail)?,
            normal: vector(field("normal")?, "\"normal\"").map_err(fail)?,
        });
    }
    if let Some(p) = obj.get("polygon") {
        let arr = p.as_array().ok_or_else(|| {
            fail(format!(
                "\"polygon\" must be an array of points, found {}",
                kind(p)
            ))
        })?;
        return Ok(Contact::Polygon {
            parts: idx,
            points: arr
                .iter()
                .enumerate()
                .map(|(i, x)| vector(x, &format!("\"polygon\"[{i}]")))
                .collect::<Result<_, _>>()
                .map_err(fail)?,
            normal: vector(field("normal")?, "\"normal\"").map_err(fail)?,
        });
    }
    let sub = |key: &str| -> Result<Option<&Map<String, Value>>, ContactError> {
        match obj.get(key) {
            None => Ok(None),
            Some(Value::Object(o)) => Ok(Some(o)),
            Some(other) => Err(fail(format!(
                "\"{key}\" must be an object, found {}",
                kind(other)
            ))),
        }
    };
    let get = |o: &Map<String, Value>, outer: &str, key: &str| -> Result<Vector, ContactError> {
        let v = o
            .get(key)
            .ok_or_else(|| fail(format!("\"{outer}\" needs \"{key}\"")))?;
        vector(v, &format!("\"{outer}\".\"{key}\"")).map_err(fail)
    };
    if let Some(c) = sub("cylinder")? {
        let axis = match c.get("axis") {
            None => None,
            Some(a) => Some(vector(a, "\"cylinder\".\"axis\"").map_err(fail)?),
        };
        return Ok(Contact::Cylinder {
            parts: idx,
            point: get(c, "cylinder", "point")?,
            axis,
        });
    }
    if let Some(t) = sub("thread")? {
        let pitch = t
            .get("pitch")
            .ok_or_else(|| fail("\"thread\" needs \"pitch\"".into()))?;
        return Ok(Contact::Thread {
            parts: idx,
            point: get(t, "thread", "point")?,
            axis: get(t, "thread", "axis")?,
            pitch: number(pitch).map_err(|e| fail(format!("\"thread\".\"pitch\": {e}")))?,
        });
    }
    Err(fail(
        "needs \"point\", \"polygon\", \"cylinder\" or \"thread\"".into(),
    ))
}

impl ContactError {
    /// The same error, naming the contact's two parts.
    pub fn with_parts(mut self, a: String, b: String) -> ContactError {
        self.parts = Some([a, b]);
        self
    }
}

/// Reads and validates a contact model from a parsed JSON document.
///
/// ```
/// use apart::contact::contact_model_from_json;
/// let doc = serde_json::from_str(r#"{"dimension": 2, "parts": ["A", "B"],
///     "contacts": [{"parts": ["A", "B"], "point": [0, "1/2"], "normal": [0, 1]}]}"#).unwrap();
/// let m = contact_model_from_json(&doc).unwrap();
/// assert_eq!(m.contacts.len(), 1);
/// let bad = serde_json::from_str(r#"{"dimension": 2, "parts": ["A", "B"],
///     "contacts": [{"parts": ["A", "C"], "point": [0, 0], "normal": [0, 1]}]}"#).unwrap();
/// assert_eq!(contact_model_from_json(&bad).unwrap_err().to_string(), "contact 0: unknown part \"C\"");
/// ```
pub fn contact_model_from_json(doc: &Value) -> Result<ContactModel, ContactError> {
    let obj = doc.as_object().ok_or_else(|| {
        ContactError::model(format!(
            "the document must be an object, found {}",
            kind(doc)
        ))
    })?;
    let name = match obj.get("name") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) => Some(s.clone()),
        Some(other) => {
            return Err(ContactError::model(format!(
                "\"name\" must be a string, found {}",
                kind(other)
            )));
        }
    };
    let dim = obj
        .get("dimension")
        .ok_or_else(|| ContactError::model("missing \"dimension\" (2 or 3)"))?;
    let dimension = dim.as_u64().filter(|d| *d == 2 || *d == 3).ok_or_else(|| {
        // a number as written (cut when long), anything else by its kind: the value
        // may be a whole document
        let found = match dim {
            Value::Number(n) => crate::exact::text::quote(&n.to_string()),
            other => kind(other).to_string(),
        };
        ContactError::model(format!("\"dimension\" must be 2 or 3, found {found}"))
    })? as usize;
    let parts = obj
        .get("parts")
        .ok_or_else(|| ContactError::model("missing \"parts\""))?;
    let parts = parts.as_array().ok_or_else(|| {
        ContactError::model(format!(
            "\"parts\" must be an array of names, found {}",
            kind(parts)
        ))
    })?;
    let names: Vec<String> = parts
        .iter()
        .enumerate()
        .map(|(i, p)| match p {
            Value::String(s) => Ok(s.clone()),
            Value::Object(o) => match o.get("name") {
                Some(Value::String(s)) => Ok(s.clone()),
                _ => Err(ContactError::model(format!("part {i} has no \"name\""))),
            },
            other => Err(ContactError::model(format!(
                "part {i} must be a name, found {}",
                kind(other)
            ))),
        })
        .collect::<Result<_, _>>()?;
    // names checked here, quoted in the messages, before the model's own validation
    let mut seen = std::collections::HashSet::new();
    for (i, n) in names.iter().enumerate() {
        if n.is_empty() {
            return Err(ContactError::model(format!("part {i} has an empty name")));
        }
        if !seen.insert(n.as_str()) {
            return Err(ContactError::model(format!(
                "two parts are named {}",
                quote(n)
            )));
        }
    }
    let contacts = obj
        .get("contacts")
        .ok_or_else(|| ContactError::model("missing \"contacts\""))?;
    let contacts = contacts.as_array().ok_or_else(|| {
        ContactError::model(format!(
            "\"contacts\" must be an array, found {}",
            kind(contacts)
        ))
    })?;
    let parsed = contacts
        .iter()
        .enumerate()
        .map(|(k, c)| parse_contact(c, k, &names, 0))
        .collect::<Result<Vec<_>, _>>()?;
    crate::io::json::check_grid(parsed.iter().flat_map(numbers))
        .map_err(|e| ContactError::model(e.to_string()))?;
    ContactModel::new(name, dimension, names, parsed)
}

fn num_json(x: &BigRational) -> Value {
    if x.denom().is_one()
        && let Some(v) = x.numer().to_i64()
    {
        return Value::from(v);
    }
    Value::String(format_rational(x))
}

fn vec_json(v: &[BigRational]) -> Value {
    Value::Array(v.iter().map(num_json).collect())
}

fn contact_json(m: &ContactModel, c: &Contact) -> Value {
    let names = |p: &[usize; 2]| json!([m.parts[p[0]], m.parts[p[1]]]);
    match c {
        Contact::Point {
            parts,
            point,
            normal,
        } => json!({"parts": names(parts), "point": vec_json(point), "normal": vec_json(normal)}),
        Contact::Polygon {
            parts,
            points,
            normal,
        } => json!({
            "parts": names(parts),
            "polygon": points.iter().map(|p| vec_json(p)).collect::<Vec<_>>(),
            "normal": vec_json(normal)
        }),
        Contact::AnyOf(alts) => {
            json!({"any_of": alts.iter().map(|a| contact_json(m, a)).collect::<Vec<_>>()})
        }
        Contact::Cylinder { parts, point, axis } => {
            let mut c = json!({"point": vec_json(point)});
            if let Some(a) = axis {
                c["axis"] = vec_json(a);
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
            "thread": {"point": vec_json(point), "axis": vec_json(axis), "pitch": num_json(pitch)}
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
