//! Writing polyhedral parts as Wavefront OBJ, the format [`crate::io::read_obj`] reads:
//! `o NAME` per part, `g NAME` per convex piece, its vertices as exact numbers (integers,
//! or `p/q`), then its declared faces (1-based indices), if it declares any.
//!
//! A piece without declared faces is written as its vertices after its `g` (the reader takes
//! the hull of the vertices listed after a `g` when the piece has no face).

use crate::geom3::PartInput3;
use num_rational::BigRational;
use std::fmt::Write;

fn number(x: &BigRational) -> String {
    if x.is_integer() {
        x.numer().to_string()
    } else {
        format!("{}/{}", x.numer(), x.denom())
    }
}

/// The OBJ text of `parts`, with `comment` (one `#` line per line of it) at the top.
///
/// Complexity: linear in the vertices and faces.
///
/// ```
/// use apart::families::random_polycube;
/// use apart::io::{obj_text, read_obj};
/// let p = random_polycube(2, 2, 1);
/// let text = obj_text(&p.name, &p.parts_input());
/// let asm = read_obj(&text).unwrap();
/// assert_eq!(asm.parts.len(), 2);
/// assert_eq!(asm.piece_count(), 8);
/// ```
pub fn obj_text(comment: &str, parts: &[PartInput3]) -> String {
    let mut out = String::new();
    for line in comment.lines() {
        let _ = writeln!(out, "# {line}");
    }
    let mut base = 1;
    for part in parts {
        let _ = writeln!(out, "o {}", part.name);
        for piece in &part.pieces {
            let _ = writeln!(out, "g {}", piece.name);
            for v in &piece.vertices {
                let _ = writeln!(
                    out,
                    "v {} {} {}",
                    number(&v[0]),
                    number(&v[1]),
                    number(&v[2])
                );
            }
            for f in &piece.faces {
                let idx: Vec<String> = f.iter().map(|i| (base + i).to_string()).collect();
                let _ = writeln!(out, "f {}", idx.join(" "));
            }
            base += piece.vertices.len();
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom3::PieceInput;
    use crate::io::parts3_from_obj;

    #[test]
    fn written_parts_read_back_identical() {
        let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
        let tet = PieceInput {
            name: "t".into(),
            vertices: vec![
                [q(0, 1), q(0, 1), q(0, 1)],
                [q(1, 3), q(0, 1), q(0, 1)],
                [q(0, 1), q(-5, 2), q(0, 1)],
                [q(0, 1), q(0, 1), q(7, 1)],
            ],
            faces: Vec::new(),
        };
        let mut parts = crate::families::random_polycube(2, 3, 5).parts_input();
        parts[0].pieces.push(tet);
        let text = obj_text("a\nb", &parts);
        assert!(text.starts_with("# a\n# b\no P0\n"));
        let (_, back) = parts3_from_obj(&text).unwrap();
        assert_eq!(back, parts);
    }
}
