//! The planar assembly JSON format.
//!
//! ```json
//! {"name": "peg in a slot",
//!  "parts": [{"name": "A", "polygon": [[0, 0], [4, 0], [4, 1], [0, 1]]},
//!            {"name": "B", "polygons": [[[0, 1], ["1/2", 1], ["0.5", "1.5e0"]]]}]}
//! ```
//!
//! A coordinate is a JSON number or a string (`"3/4"`, `"-0.125"`, `"1.5e-3"`), read
//! exactly. A part has `"polygon"` (one vertex ring) or `"polygons"` (several). Unknown
//! keys are ignored. Errors name the part (quoted and truncated,
//! [`crate::exact::text::quote`]), the polygon and the vertex. A leading UTF-8 byte-order
//! mark is skipped. Limits: digits per number ([`crate::exact::max_digits`]) and the size
//! of the common grid ([`crate::exact::max_grid_bits`]).

use super::error::{Assembly2JsonError, InputError, VertexAt};
use super::json::{check_grid, json_kind, vertex_from_json};
use crate::exact::text::strip_bom;
use crate::geom2::{Assembly2, PartInput, RatPoint};
use serde_json::Value;

/// Parses JSON text (a leading byte-order mark skipped), with the line and column of a
/// syntax error.
pub fn parse_json(text: &str) -> Result<Value, InputError> {
    Ok(serde_json::from_str(strip_bom(text))?)
}

fn point(v: &Value, at: &dyn Fn() -> VertexAt) -> Result<RatPoint, Assembly2JsonError> {
    vertex_from_json(v, at).map_err(Assembly2JsonError::Vertex)
}

fn ring(v: &Value, part: &str, k: usize) -> Result<Vec<RatPoint>, Assembly2JsonError> {
    let a = v
        .as_array()
        .ok_or_else(|| Assembly2JsonError::PolygonNotArray {
            part: part.to_string(),
            polygon: k,
            found: json_kind(v),
        })?;
    a.iter()
        .enumerate()
        .map(|(i, p)| {
            point(p, &|| VertexAt {
                part: part.to_string(),
                ring: k,
                vertex: i,
            })
        })
        .collect()
}

/// Reads the parts of a planar assembly from a parsed JSON document.
pub fn parts_from_json(doc: &Value) -> Result<(Option<String>, Vec<PartInput>), InputError> {
    Ok(parts2(doc)?)
}

fn parts2(doc: &Value) -> Result<(Option<String>, Vec<PartInput>), Assembly2JsonError> {
    use Assembly2JsonError as E;
    let obj = doc.as_object().ok_or(E::NotAnObject {
        found: json_kind(doc),
    })?;
    let name = match obj.get("name") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) => Some(s.clone()),
        Some(other) => {
            return Err(E::NameNotString {
                found: json_kind(other),
            });
        }
    };
    let parts = obj.get("parts").ok_or(E::MissingParts)?;
    let parts = parts.as_array().ok_or(E::PartsNotArray {
        found: json_kind(parts),
    })?;
    let mut out = Vec::with_capacity(parts.len());
    for (i, p) in parts.iter().enumerate() {
        let po = p.as_object().ok_or(E::PartNotObject {
            part: i,
            found: json_kind(p),
        })?;
        let pname = match po.get("name") {
            Some(Value::String(s)) => s.clone(),
            Some(other) => {
                return Err(E::PartNameNotString {
                    part: i,
                    found: json_kind(other),
                });
            }
            None => return Err(E::PartWithoutName { part: i }),
        };
        let polygons = match (po.get("polygon"), po.get("polygons")) {
            (Some(r), None) => vec![ring(r, &pname, 0)?],
            (None, Some(rs)) => {
                let rs = rs.as_array().ok_or_else(|| E::PolygonsNotArray {
                    part: pname.clone(),
                    found: json_kind(rs),
                })?;
                rs.iter()
                    .enumerate()
                    .map(|(k, r)| ring(r, &pname, k))
                    .collect::<Result<_, _>>()?
            }
            (Some(_), Some(_)) => return Err(E::BothPolygonKeys { part: pname }),
            (None, None) => return Err(E::NoPolygonKey { part: pname }),
        };
        out.push(PartInput {
            name: pname,
            polygons,
        });
    }
    Ok((name, out))
}

/// Reads and validates a planar assembly from JSON text.
///
/// ```
/// use apart::io::{Assembly2JsonError, InputError, VertexAt, VertexError, VertexProblem, read_assembly2};
/// let a = read_assembly2(r#"{"parts": [{"name": "A", "polygon": [[0,0],[1,0],[1,1],[0,1]]},
///                                      {"name": "B", "polygon": [[1,0],["2",0],[2,"1"],[1,1]]}]}"#).unwrap();
/// assert_eq!(a.names(), vec!["A", "B"]);
/// let e = read_assembly2(r#"{"parts": [{"name": "A", "polygon": [[0,0],[1,"x"],[1,1]]}]}"#).unwrap_err();
/// assert!(matches!(
///     e,
///     InputError::Assembly2Json(Assembly2JsonError::Vertex(VertexError {
///         at: VertexAt { ring: 0, vertex: 1, .. },
///         problem: VertexProblem::Coordinate(_),
///         ..
///     }))
/// ));
/// ```
pub fn read_assembly2(text: &str) -> Result<Assembly2, InputError> {
    let doc = parse_json(text)?;
    assembly2_from_json(&doc)
}

/// Validates a planar assembly from a parsed JSON document (refusing a common grid beyond
/// [`crate::exact::max_grid_bits`] before any geometry is computed).
pub fn assembly2_from_json(doc: &Value) -> Result<Assembly2, InputError> {
    let (name, parts) = parts_from_json(doc)?;
    check_grid(
        parts
            .iter()
            .flat_map(|p| p.polygons.iter().flatten().flatten()),
    )?;
    Ok(Assembly2::new(name, parts)?)
}

/// An assembly as a file of the planar format: one line of JSON ([`assembly2_to_json`]) and
/// a newline, as `apart generate` and `apart compare --save-failures` write it.
pub fn assembly2_text(asm: &Assembly2) -> String {
    serde_json::to_string(&assembly2_to_json(asm)).expect("a JSON value serialises") + "\n"
}

/// The planar assembly format of an assembly (exact coordinates), for writing generated assemblies.
pub fn assembly2_to_json(asm: &Assembly2) -> Value {
    use super::json::rational_json;
    let parts: Vec<Value> = asm
        .parts
        .iter()
        .map(|p| {
            let rings: Vec<Value> = p
                .polygons
                .iter()
                .map(|r| {
                    Value::Array(
                        r.iter()
                            .map(|q| {
                                let [x, y] = asm.rational(q);
                                Value::Array(vec![rational_json(&x), rational_json(&y)])
                            })
                            .collect(),
                    )
                })
                .collect();
            let mut o = serde_json::Map::new();
            o.insert("name".into(), Value::String(p.name.clone()));
            if rings.len() == 1 {
                o.insert(
                    "polygon".into(),
                    rings.into_iter().next().expect("one ring"),
                );
            } else {
                o.insert("polygons".into(), Value::Array(rings));
            }
            Value::Object(o)
        })
        .collect();
    let mut o = serde_json::Map::new();
    if let Some(n) = &asm.name {
        o.insert("name".into(), Value::String(n.clone()));
    }
    o.insert("parts".into(), Value::Array(parts));
    Value::Object(o)
}
