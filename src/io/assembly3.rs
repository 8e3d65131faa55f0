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

use super::assembly2::InputError;
use super::json::{check_grid, json_kind, number_from_json};
use crate::exact::parse_rational;
use crate::exact::text::{quote, strip_bom};
use crate::geom3::{Assembly3, PartInput3, PieceInput, RatPoint3};
use serde_json::Value;

fn err(message: impl Into<String>) -> InputError {
    InputError {
        message: message.into(),
    }
}

/// Reads the parts of a polyhedral assembly from a parsed JSON document.
pub fn parts3_from_json(doc: &Value) -> Result<(Option<String>, Vec<PartInput3>), InputError> {
    let obj = doc.as_object().ok_or_else(|| {
        err(format!(
            "the document must be an object, found {}",
            json_kind(doc)
        ))
    })?;
    let name = obj
        .get("name")
        .and_then(|v| v.as_str())
        .map(|s| s.to_string());
    let parts = obj
        .get("parts")
        .and_then(|p| p.as_array())
        .ok_or_else(|| err("missing \"parts\" array"))?;
    let mut out = Vec::new();
    for (i, p) in parts.iter().enumerate() {
        let pname = p
            .get("name")
            .and_then(|n| n.as_str())
            .ok_or_else(|| err(format!("part {i} has no \"name\" string")))?
            .to_string();
        let pieces = p.get("pieces").and_then(|x| x.as_array()).ok_or_else(|| {
            err(format!(
                "part {}: \"pieces\" must be an array of pieces",
                quote(&pname)
            ))
        })?;
        let mut pp = Vec::new();
        for (k, piece) in pieces.iter().enumerate() {
            let verts = piece
                .get("vertices")
                .and_then(|x| x.as_array())
                .ok_or_else(|| {
                    err(format!(
                        "part {}: piece {k} has no \"vertices\" array",
                        quote(&pname)
                    ))
                })?;
            let mut vs = Vec::new();
            for (vi, v) in verts.iter().enumerate() {
                let at = || format!("part {}: piece {k} vertex {vi}", quote(&pname));
                let a = v.as_array().ok_or_else(|| {
                    err(format!(
                        "{}: a vertex must be [x, y, z], found {}",
                        at(),
                        json_kind(v)
                    ))
                })?;
                if a.len() != 3 {
                    return Err(err(format!(
                        "{}: a vertex must have 3 coordinates, found {}",
                        at(),
                        a.len()
                    )));
                }
                let c =
                    |j: usize| number_from_json(&a[j]).map_err(|e| err(format!("{}: {e}", at())));
                vs.push([c(0)?, c(1)?, c(2)?]);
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
    )
    .map_err(|e| err(e.to_string()))?;
    Assembly3::new(name, parts).map_err(|e| err(e.to_string()))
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
    let mut verts: Vec<RatPoint3> = Vec::new();
    let mut parts: Vec<(String, Vec<ObjPiece>)> = Vec::new();
    let mut saw_o = false;
    for (ln, raw) in strip_bom(text).lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        let at = || format!("line {}", ln + 1);
        let mut it = line.split_whitespace();
        let Some(kw) = it.next() else { continue };
        match kw {
            "o" => {
                saw_o = true;
                let n: Vec<&str> = it.collect();
                if n.is_empty() {
                    return Err(err(format!("{}: 'o' needs a name", at())));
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
                    return Err(err(format!("{}: 'g' before any part", at())));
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
                    return Err(err(format!(
                        "{}: a vertex is 'v x y z', 'v x y z w' or 'v x y z r g b', found {} numbers",
                        at(),
                        c.len()
                    )));
                }
                let num = |s: &str| parse_rational(s).map_err(|e| err(format!("{}: {e}", at())));
                let p = [num(c[0])?, num(c[1])?, num(c[2])?];
                // `v x y z w` (a weight) or `v x y z r g b` (a colour, ignored)
                if c.len() == 4 {
                    let w = num(c[3])?;
                    if w != num_rational::BigRational::from_integer(1.into()) {
                        return Err(err(format!(
                            "{}: homogeneous vertex weights other than 1 are not supported",
                            at()
                        )));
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
                    let i: i64 = first
                        .parse()
                        .map_err(|_| err(format!("{}: bad face index {}", at(), quote(tok))))?;
                    let idx = if i > 0 { i - 1 } else { verts.len() as i64 + i };
                    if idx < 0 || idx as usize >= verts.len() {
                        return Err(err(format!("{}: face index {i} refers to no vertex", at())));
                    }
                    face.push(idx as usize);
                }
                if face.len() < 3 {
                    return Err(err(format!(
                        "{}: a face needs at least 3 vertices, found {}",
                        at(),
                        face.len()
                    )));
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
                return Err(err(format!(
                    "{}: free-form geometry ({}) is not supported: give the pieces as vertices and faces",
                    at(),
                    quote(kw)
                )));
            }
            _ => {
                return Err(err(format!(
                    "{}: unknown OBJ statement {} (expected o, g, v, f, or one that is ignored: {})",
                    at(),
                    quote(line),
                    OBJ_IGNORED.join(" ")
                )));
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
            return Err(err(format!("part {} has no vertices", quote(&pname))));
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
        assert!(parts3_from_obj("o A\nv 0 0 0 2\n").is_err());
        let e = parts3_from_obj("o A\no B\nv 0 0 0\n").unwrap_err();
        assert!(e.to_string().contains("part \"A\" has no vertices"), "{e}");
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
        let e = parts3_from_obj(&format!("o A\n{tet}0 PIECE\n"))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("line 10: unknown OBJ statement \"0 PIECE\""),
            "{e}"
        );
        // a byte-order mark in the middle (two files concatenated) is not a statement
        let e = parts3_from_obj("o A\n\u{feff}o B\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 2") && e.contains("\\u{feff}o B"), "{e}");
        // free-form geometry is refused, a long statement truncated
        let e = parts3_from_obj("cstype bspline\n").unwrap_err().to_string();
        assert!(e.contains("line 1") && e.contains("free-form"), "{e}");
        let e = parts3_from_obj(&"x".repeat(100_000))
            .unwrap_err()
            .to_string();
        assert!(e.len() < 400 && e.contains("(100000 characters)"), "{e}");
        // vertex arity, short faces
        assert!(parts3_from_obj("o A\nv 0 0 0 1 1\n").is_err());
        assert!(parts3_from_obj("o A\nv 0 0 0\nv 1 0 0\nf 1 2\n").is_err());
    }
}
