//! Polyhedral assembly formats: JSON and Wavefront OBJ.
//!
//! JSON: `{"name": "...", "parts": [{"name": "A", "pieces": [{"vertices": [[x, y, z], ...]}, ...]}]}`;
//! each piece is the convex hull of its vertices; coordinates are exact numbers (JSON
//! numbers or strings `"3/4"`, `"0.1"`, `"1e-3"`).
//!
//! OBJ: `o NAME` starts a part, `g NAME` a convex piece of it; `v x y z` vertices (decimals
//! read exactly: `6.6` is 66/10; an optional fourth number, the weight, must be 1; six
//! numbers are a position and a colour, the colour ignored); `f i j k …` faces (at least
//! three vertices; 1-based, `i/t/n` forms and negative indices accepted), each piece made
//! of the vertices its faces use (or, without faces, of the vertices listed after its
//! `g`). The declared faces are checked: planar, and supporting planes of the piece.
//! Without any `o` line, each `g` is a part of one piece. `#` starts a comment; a leading
//! UTF-8 byte-order mark is skipped.
//!
//! Every other statement is decided explicitly, never skipped silently:
//! - ignored, because they do not change the solids read here ([`OBJ_IGNORED`]): texture
//!   and normal vertices `vt`, `vn`, parameter-space vertices `vp`; smoothing and merging
//!   groups `s`, `mg`; materials and display `usemtl`, `mtllib`, `usemap`, `maplib`, `lod`,
//!   `bevel`, `c_interp`, `d_interp`, `shadow_obj`, `trace_obj`, `ctech`, `stech`; and the
//!   elements that are not faces, `l` (polylines) and `p` (points): a piece is the convex
//!   hull of the vertices its faces use (or of all vertices listed after its `g`), so they
//!   add nothing to it;
//! - refused, because they define geometry this reader cannot build ([`OBJ_FREE_FORM`]):
//!   free-form curves and surfaces (`cstype`, `deg`, `bmat`, `step`, `curv`, `curv2`,
//!   `surf`, `parm`, `trim`, `hole`, `scrv`, `sp`, `end`, `con`);
//! - any other statement is an error naming the line and the statement (quoted and
//!   truncated): a misspelt `o` or a stray byte would otherwise change the assembly
//!   without a word.

use super::error::{Assembly3JsonError, InputError, ObjError, VertexAt};
use super::json::{check_grid, json_kind, vertex_from_json};
use crate::exact::parse_rational;
use crate::exact::text::strip_bom;
use crate::geom3::{Assembly3, PartInput3, PieceInput, RatPoint3};
use serde_json::Value;

/// Reads the parts of a polyhedral assembly from a parsed JSON document.
pub fn parts3_from_json(doc: &Value) -> Result<(Option<String>, Vec<PartInput3>), InputError> {
    Ok(parts3(doc)?)
}

fn parts3(doc: &Value) -> Result<(Option<String>, Vec<PartInput3>), Assembly3JsonError> {
    use Assembly3JsonError as E;
    let obj = doc.as_object().ok_or(E::NotAnObject {
        found: json_kind(doc),
    })?;
    let name = obj
        .get("name")
        .and_then(|v| v.as_str())
        .map(|s| s.to_string());
    let parts = obj
        .get("parts")
        .and_then(|p| p.as_array())
        .ok_or(E::MissingParts)?;
    let mut out = Vec::new();
    for (i, p) in parts.iter().enumerate() {
        let pname = p
            .get("name")
            .and_then(|n| n.as_str())
            .ok_or(E::PartWithoutName { part: i })?
            .to_string();
        let pieces =
            p.get("pieces")
                .and_then(|x| x.as_array())
                .ok_or_else(|| E::PiecesNotArray {
                    part: pname.clone(),
                })?;
        let mut pp = Vec::new();
        for (k, piece) in pieces.iter().enumerate() {
            let verts = piece
                .get("vertices")
                .and_then(|x| x.as_array())
                .ok_or_else(|| E::PieceWithoutVertices {
                    part: pname.clone(),
                    piece: k,
                })?;
            let mut vs = Vec::new();
            for (vi, v) in verts.iter().enumerate() {
                let at = || VertexAt {
                    part: pname.clone(),
                    ring: k,
                    vertex: vi,
                };
                vs.push(vertex_from_json(v, at).map_err(E::Vertex)?);
            }
            let pname_k = piece
                .get("name")
                .and_then(|n| n.as_str())
                .map(|s| s.to_string())
                .unwrap_or_else(|| k.to_string());
            pp.push(PieceInput {
                name: pname_k,
                vertices: vs,
                faces: Vec::new(),
            });
        }
        out.push(PartInput3 {
            name: pname,
            pieces: pp,
        });
    }
    Ok((name, out))
}

struct ObjPiece {
    name: String,
    listed: Vec<usize>,
    faces: Vec<Vec<usize>>,
}

/// Reads a polyhedral assembly from OBJ text.
///
/// ```
/// use apart::io::read_obj;
/// let obj = "o A\ng A_0\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n\
///            o B\ng B_0\nv 1 1 1\nv 2 1 1\nv 1 2 1\nv 1 1 2.5\n";
/// let a = read_obj(obj).unwrap();
/// assert_eq!(a.names(), vec!["A", "B"]);
/// ```
pub fn read_obj(text: &str) -> Result<Assembly3, InputError> {
    let (name, parts) = parts3_from_obj(text)?;
    validate3(name, parts)
}

/// The grid check, then the validation of [`Assembly3::new`].
fn validate3(name: Option<String>, parts: Vec<PartInput3>) -> Result<Assembly3, InputError> {
    check_grid(
        parts
            .iter()
            .flat_map(|p| p.pieces.iter().flat_map(|k| k.vertices.iter().flatten())),
    )?;
    Ok(Assembly3::new(name, parts)?)
}

/// OBJ statements that are read and ignored: they do not change the solids (see the module
/// docs).
pub const OBJ_IGNORED: &[&str] = &[
    "vt",
    "vn",
    "vp",
    "s",
    "mg",
    "usemtl",
    "mtllib",
    "usemap",
    "maplib",
    "lod",
    "bevel",
    "c_interp",
    "d_interp",
    "shadow_obj",
    "trace_obj",
    "ctech",
    "stech",
    "l",
    "p",
];

/// OBJ statements of free-form geometry, refused (see the module docs).
pub const OBJ_FREE_FORM: &[&str] = &[
    "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp",
    "end", "con",
];

/// Reads the parts of an OBJ file (see the module docs).
pub fn parts3_from_obj(text: &str) -> Result<(Option<String>, Vec<PartInput3>), InputError> {
    Ok(obj_parts(text)?)
}

fn obj_parts(text: &str) -> Result<(Option<String>, Vec<PartInput3>), ObjError> {
    let mut verts: Vec<RatPoint3> = Vec::new();
    let mut parts: Vec<(String, Vec<ObjPiece>)> = Vec::new();
    let mut saw_o = false;
    for (ln, raw) in strip_bom(text).lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        let line_no = ln + 1;
        let mut it = line.split_whitespace();
        let Some(kw) = it.next() else { continue };
        match kw {
            "o" => {
                saw_o = true;
                let n: Vec<&str> = it.collect();
                if n.is_empty() {
                    return Err(ObjError::PartWithoutName { line: line_no });
                }
                parts.push((n.join(" "), Vec::new()));
            }
            "g" => {
                let n: Vec<&str> = it.collect();
                let gname = if n.is_empty() {
                    String::new()
                } else {
                    n.join(" ")
                };
                if !saw_o {
                    let pname = if gname.is_empty() {
                        format!("part{}", parts.len())
                    } else {
                        gname.clone()
                    };
                    parts.push((pname, Vec::new()));
                }
                let Some(part) = parts.last_mut() else {
                    return Err(ObjError::GroupBeforePart { line: line_no });
                };
                let k = part.1.len();
                part.1.push(ObjPiece {
                    name: if gname.is_empty() {
                        k.to_string()
                    } else {
                        gname
                    },
                    listed: Vec::new(),
                    faces: Vec::new(),
                });
            }
            "v" => {
                let c: Vec<&str> = it.collect();
                if !matches!(c.len(), 3 | 4 | 6) {
                    return Err(ObjError::VertexArity {
                        line: line_no,
                        found: c.len(),
                    });
                }
                let num = |s: &str| {
                    parse_rational(s).map_err(|source| ObjError::Number {
                        line: line_no,
                        source,
                    })
                };
                let p = [num(c[0])?, num(c[1])?, num(c[2])?];
                // `v x y z w` (a weight) or `v x y z r g b` (a colour, ignored)
                if c.len() == 4 {
                    let w = num(c[3])?;
                    if w != num_rational::BigRational::from_integer(1.into()) {
                        return Err(ObjError::Weight { line: line_no });
                    }
                }
                verts.push(p);
                if let Some(part) = parts.last_mut() {
                    if part.1.is_empty() {
                        // vertices listed after `o` without a `g`: the part's one piece
                        part.1.push(ObjPiece {
                            name: "0".into(),
                            listed: Vec::new(),
                            faces: Vec::new(),
                        });
                    }
                    part.1
                        .last_mut()
                        .expect("a piece")
                        .listed
                        .push(verts.len() - 1);
                }
            }
            "f" => {
                let mut face = Vec::new();
                for tok in it {
                    let first = tok.split('/').next().unwrap_or("");
                    let i: i64 = first.parse().map_err(|_| ObjError::BadFaceIndex {
                        line: line_no,
                        token: tok.to_string(),
                    })?;
                    let idx = if i > 0 { i - 1 } else { verts.len() as i64 + i };
                    if idx < 0 || idx as usize >= verts.len() {
                        return Err(ObjError::FaceIndexOutOfRange {
                            line: line_no,
                            index: i,
                        });
                    }
                    face.push(idx as usize);
                }
                if face.len() < 3 {
                    return Err(ObjError::ShortFace {
                        line: line_no,
                        found: face.len(),
                    });
                }
                if parts.is_empty() {
                    parts.push(("part0".to_string(), Vec::new()));
                }
                let part = parts.last_mut().expect("a part");
                if part.1.is_empty() {
                    part.1.push(ObjPiece {
                        name: "0".into(),
                        listed: Vec::new(),
                        faces: Vec::new(),
                    });
                }
                part.1.last_mut().expect("a piece").faces.push(face);
            }
            kw if OBJ_IGNORED.contains(&kw) => {}
            kw if OBJ_FREE_FORM.contains(&kw) => {
                return Err(ObjError::FreeForm {
                    line: line_no,
                    keyword: kw.to_string(),
                });
            }
            _ => {
                return Err(ObjError::UnknownStatement {
                    line: line_no,
                    statement: line.to_string(),
                });
            }
        }
    }
    let mut out = Vec::new();
    for (pname, pieces) in parts {
        let mut pp = Vec::new();
        for piece in pieces {
            let mut used: Vec<usize> = piece.faces.iter().flatten().copied().collect();
            used.sort_unstable();
            used.dedup();
            let ids = if used.is_empty() {
                piece.listed.clone()
            } else {
                used
            };
            // `ids` is increasing (the used indices sorted, or the listed ones in file order)
            let local = |g: usize| ids.binary_search(&g).expect("vertex of the piece");
            let faces = piece
                .faces
                .iter()
                .map(|f| f.iter().map(|&g| local(g)).collect())
                .collect();
            pp.push(PieceInput {
                name: piece.name,
                vertices: ids.iter().map(|&i| verts[i].clone()).collect(),
                faces,
            });
        }
        if pp.is_empty() {
            return Err(ObjError::PartWithoutVertices { part: pname });
        }
        out.push(PartInput3 {
            name: pname,
            pieces: pp,
        });
    }
    Ok((None, out))
}

/// Validates a polyhedral assembly from a parsed JSON document.
pub fn assembly3_from_json(doc: &Value) -> Result<Assembly3, InputError> {
    let (name, parts) = parts3_from_json(doc)?;
    validate3(name, parts)
}

/// Whether a JSON document is a polyhedral assembly (its parts have `"pieces"`).
pub fn is_assembly3_json(doc: &Value) -> bool {
    doc.get("parts")
        .and_then(|p| p.as_array())
        .is_some_and(|a| a.iter().any(|p| p.get("pieces").is_some()))
}

#[cfg(test)]
mod tests {
    use super::parts3_from_obj;
    use crate::io::{InputError, ObjError};

    fn obj_error(text: &str) -> ObjError {
        match parts3_from_obj(text) {
            Err(InputError::Obj(e)) => e,
            other => panic!("expected an OBJ error, got {other:?}"),
        }
    }

    #[test]
    fn obj_vertices_after_a_part_make_its_piece_and_colours_are_ignored() {
        let text = "o A\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n\
                    o B\nv 2 0 0 1 0.5 0\nv 3 0 0 1 0.5 0\nv 2 1 0 1 0.5 0\nv 2 0 1 1 0.5 0\n";
        let (_, parts) = parts3_from_obj(text).unwrap();
        assert_eq!(parts.len(), 2);
        assert!(
            parts
                .iter()
                .all(|p| p.pieces.len() == 1 && p.pieces[0].vertices.len() == 4)
        );
        // a weight other than 1 is refused; a part without vertices is an error, not dropped
        assert_eq!(obj_error("o A\nv 0 0 0 2\n"), ObjError::Weight { line: 2 });
        assert_eq!(
            obj_error("o A\no B\nv 0 0 0\n"),
            ObjError::PartWithoutVertices { part: "A".into() }
        );
    }

    #[test]
    fn obj_statements_are_read_ignored_or_refused_never_skipped() {
        let tet = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
        // a byte-order mark is skipped: the first statement is still `o`
        let (_, parts) = parts3_from_obj(&format!("\u{feff}o A\ng A_0\n{tet}")).unwrap();
        assert_eq!(parts.len(), 1);
        assert_eq!(parts[0].name, "A");
        // the ignored statements change nothing
        let noisy = format!(
            "mtllib m.mtl\no A\ng A_0\nusemtl red\ns off\nvt 0 0\nvn 0 0 1\n{tet}l 1 2\np 3\n"
        );
        assert_eq!(
            parts3_from_obj(&noisy).unwrap(),
            parts3_from_obj(&format!("o A\ng A_0\n{tet}")).unwrap()
        );
        // unknown: the line and the statement, quoted
        assert_eq!(
            obj_error(&format!("o A\n{tet}0 PIECE\n")),
            ObjError::UnknownStatement {
                line: 10,
                statement: "0 PIECE".into()
            }
        );
        // a byte-order mark in the middle (two files concatenated) is not a statement
        let e = obj_error("o A\n\u{feff}o B\n");
        assert_eq!(
            e,
            ObjError::UnknownStatement {
                line: 2,
                statement: "\u{feff}o B".into()
            }
        );
        // the message shows it escaped
        assert!(e.to_string().contains("\\u{feff}o B"), "{e}");
        // free-form geometry is refused, a long statement truncated in the message
        assert_eq!(
            obj_error("cstype bspline\n"),
            ObjError::FreeForm {
                line: 1,
                keyword: "cstype".into()
            }
        );
        let e = obj_error(&"x".repeat(100_000));
        assert!(
            matches!(&e, ObjError::UnknownStatement { line: 1, statement } if statement.len() == 100_000)
        );
        let e = e.to_string();
        assert!(e.len() < 400 && e.contains("(100000 characters)"), "{e}");
        // vertex arity, short faces
        assert_eq!(
            obj_error("o A\nv 0 0 0 1 1\n"),
            ObjError::VertexArity { line: 2, found: 5 }
        );
        assert_eq!(
            obj_error("o A\nv 0 0 0\nv 1 0 0\nf 1 2\n"),
            ObjError::ShortFace { line: 4, found: 2 }
        );
    }
}
