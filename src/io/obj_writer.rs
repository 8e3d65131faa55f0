//! Writing a polyhedral assembly as Wavefront OBJ, in the form [`read_obj`](super::read_obj)
//! reads: `o NAME` per part, `g NAME` per convex piece, its `v` lines, then its `f` lines
//! (1-based, global indices), each piece listing only its own vertices.
//!
//! Coordinates are written exactly: an integer as itself, a rational whose denominator has
//! no prime factor but 2 and 5 as its exact decimal (`6.51213203435596`, `0.375`, no
//! trailing zeros, never an exponent), any other rational as `p/q` — which apart's reader
//! takes (it parses coordinates with [`parse_rational`](crate::exact::parse_rational)) but
//! other OBJ readers do not. Reading the text back gives the same parts
//! ([`parts3_from_obj`](super::parts3_from_obj)), which the writer guarantees by refusing
//! what would not read back: names the reader would change, faces that do not index the
//! piece's vertices, vertices no face of their piece uses.

use crate::geom3::PartInput3;
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::fmt::{self, Write};

/// Why a set of parts cannot be written as OBJ that reads back to the same parts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ObjWriteError {
    /// A part or piece name that is empty, contains `#` or a line break, or has leading,
    /// trailing or repeated white space (the reader would read another name).
    Name {
        /// The name.
        name: String,
    },
    /// A face with fewer than three vertices or a vertex index beyond the piece's vertices.
    Face {
        /// The part.
        part: String,
        /// The piece.
        piece: String,
        /// The face (its index among the piece's faces).
        face: usize,
    },
    /// A vertex that none of its piece's faces uses (the reader would drop it).
    UnusedVertex {
        /// The part.
        part: String,
        /// The piece.
        piece: String,
        /// The vertex (its index among the piece's vertices).
        vertex: usize,
    },
}

impl fmt::Display for ObjWriteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use crate::exact::text::quote as q;
        match self {
            ObjWriteError::Name { name } => write!(
                f,
                "cannot write the name {} in OBJ (empty, '#', a line break, or irregular white space)",
                q(name)
            ),
            ObjWriteError::Face { part, piece, face } => write!(
                f,
                "part {}: piece {}: face {face} has fewer than 3 vertices or an index beyond the piece's vertices",
                q(part),
                q(piece)
            ),
            ObjWriteError::UnusedVertex {
                part,
                piece,
                vertex,
            } => write!(
                f,
                "part {}: piece {}: vertex {vertex} is on none of its faces (OBJ would drop it)",
                q(part),
                q(piece)
            ),
        }
    }
}

impl std::error::Error for ObjWriteError {}

/// Whether the reader reads `name` back as `name` from `o name` or `g name`.
fn writable(name: &str) -> bool {
    !name.is_empty()
        && !name.contains('#')
        && name.split_whitespace().collect::<Vec<_>>().join(" ") == name
}

/// An exact number as OBJ text: an integer, an exact decimal, or `p/q` (see the module docs).
///
/// ```
/// use apart::io::obj_number;
/// use apart::exact::parse_rational;
/// for s in ["6", "-2", "0.5", "6.51213203435596", "-0.000125", "1/3", "-7/30"] {
///     assert_eq!(obj_number(&parse_rational(s).unwrap()), s);
/// }
/// ```
pub fn obj_number(x: &BigRational) -> String {
    if x.is_integer() {
        return x.numer().to_string();
    }
    let d = x.denom();
    let (mut rest, mut twos, mut fives) = (d.clone(), 0u32, 0u32);
    let (two, five) = (BigInt::from(2), BigInt::from(5));
    while rest.is_even() {
        rest /= &two;
        twos += 1;
    }
    while (&rest % &five).is_zero() {
        rest /= &five;
        fives += 1;
    }
    if !rest.is_one() {
        return format!("{}/{}", x.numer(), d);
    }
    // x = n / 10^k with the least k: n ends in a nonzero digit
    let k = twos.max(fives) as usize;
    let n = x.numer() * (BigInt::from(10).pow(k as u32) / d);
    let digits = n.abs().to_string();
    let digits = format!("{digits:0>width$}", width = k + 1);
    let (int, frac) = digits.split_at(digits.len() - k);
    let sign = if n.is_negative() { "-" } else { "" };
    format!("{sign}{int}.{frac}")
}

/// The OBJ text of `parts` (see the module docs), after `comment` as `#` lines (one per
/// line of `comment`; none when it is empty).
///
/// Pieces with declared faces are written with them; a piece without faces as its vertices
/// alone (the reader then takes all the vertices listed after its `g`).
///
/// Complexity: linear in the numbers written.
///
/// ```
/// use apart::io::{parts3_from_obj, write_obj};
/// let text = "o A\ng A_0\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1/3\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
/// let (_, parts) = parts3_from_obj(text).unwrap();
/// assert_eq!(write_obj("", &parts).unwrap(), text);
/// let with_comment = write_obj("a tetrahedron", &parts).unwrap();
/// assert!(with_comment.starts_with("# a tetrahedron\no A\n"));
/// ```
pub fn write_obj(comment: &str, parts: &[PartInput3]) -> Result<String, ObjWriteError> {
    let mut out = String::new();
    for line in comment.lines() {
        writeln!(out, "# {line}").expect("writing to a String");
    }
    let mut offset = 0usize;
    for part in parts {
        if !writable(&part.name) {
            return Err(ObjWriteError::Name {
                name: part.name.clone(),
            });
        }
        writeln!(out, "o {}", part.name).expect("writing to a String");
        for piece in &part.pieces {
            if !writable(&piece.name) {
                return Err(ObjWriteError::Name {
                    name: piece.name.clone(),
                });
            }
            let n = piece.vertices.len();
            let mut used = vec![piece.faces.is_empty(); n];
            for (fi, face) in piece.faces.iter().enumerate() {
                if face.len() < 3 || face.iter().any(|&i| i >= n) {
                    return Err(ObjWriteError::Face {
                        part: part.name.clone(),
                        piece: piece.name.clone(),
                        face: fi,
                    });
                }
                for &i in face {
                    used[i] = true;
                }
            }
            if let Some(vertex) = used.iter().position(|u| !u) {
                return Err(ObjWriteError::UnusedVertex {
                    part: part.name.clone(),
                    piece: piece.name.clone(),
                    vertex,
                });
            }
            writeln!(out, "g {}", piece.name).expect("writing to a String");
            for v in &piece.vertices {
                let [x, y, z] = v.each_ref().map(obj_number);
                writeln!(out, "v {x} {y} {z}").expect("writing to a String");
            }
            for face in &piece.faces {
                out.push('f');
                for &i in face {
                    write!(out, " {}", offset + i + 1).expect("writing to a String");
                }
                out.push('\n');
            }
            offset += n;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom3::PieceInput;
    use crate::io::parts3_from_obj;

    fn tet(name: &str, faces: Vec<Vec<usize>>) -> PartInput3 {
        let v = |x: i64, y: i64, z: i64| [x, y, z].map(|c| BigRational::from_integer(c.into()));
        PartInput3 {
            name: name.into(),
            pieces: vec![PieceInput {
                name: format!("{name}_0"),
                vertices: vec![v(0, 0, 0), v(1, 0, 0), v(0, 1, 0), v(0, 0, 1)],
                faces,
            }],
        }
    }

    #[test]
    fn what_would_not_read_back_is_refused() {
        let faces = vec![vec![0, 2, 1], vec![0, 1, 3], vec![0, 3, 2], vec![1, 2, 3]];
        for bad in ["", "a#b", "a  b", " a", "a\nb"] {
            assert_eq!(
                write_obj("", &[tet(bad, faces.clone())]),
                Err(ObjWriteError::Name { name: bad.into() })
            );
        }
        assert_eq!(
            write_obj("", &[tet("A", vec![vec![0, 1, 4]])]),
            Err(ObjWriteError::Face {
                part: "A".into(),
                piece: "A_0".into(),
                face: 0
            })
        );
        assert_eq!(
            write_obj("", &[tet("A", vec![vec![0, 1, 2]])]),
            Err(ObjWriteError::UnusedVertex {
                part: "A".into(),
                piece: "A_0".into(),
                vertex: 3
            })
        );
        // pieces without faces, names with single spaces: read back the same
        let parts = vec![tet("A b", faces), tet("B", Vec::new())];
        let text = write_obj("two\nlines", &parts).unwrap();
        assert!(text.starts_with("# two\n# lines\n"));
        assert_eq!(parts3_from_obj(&text).unwrap().1, parts);
    }
}
