//! Regression family (issue 10), in space: cutting a convex piece of a polyhedral assembly
//! into two touching convex pieces of the same part changes neither the locally free splits
//! nor their kinds nor their sliding dimensions.
//!
//! Every polyhedral fixture with infinitesimal answers is cut piece by piece by planes through
//! the piece (axis-parallel and oblique, through a vertex or through the interior of a contact
//! face, so that the cut's new vertices and edges land on contact faces and edges), exactly:
//! the two pieces are the hulls of the vertices on each side and of the crossings of every
//! segment between two vertices with the plane. Before the fix the pieces' new corners met
//! the other part in pointed blocked cones whose `any_of`s called sliding motions separating.

use super::common::{search, splits_of};
use apart::contact::{polyhedral_contacts, simplify};
use apart::exact::{Exact, format_rational};
use apart::geom3::Assembly3;
use apart::io::assembly3_from_json;
use apart::plan::MotionKind;
use num_rational::BigRational;
use num_traits::Signed;
use std::collections::BTreeMap;
use std::path::Path;

type P3 = [BigRational; 3];

fn dot(a: &[BigRational; 3], b: &P3) -> BigRational {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

/// The two sides of the convex piece `v` (its vertices) cut by `{a·x = b}`; `None` when the
/// plane misses the piece's interior.
fn cut(v: &[P3], a: &[BigRational; 3], b: &BigRational) -> Option<(Vec<P3>, Vec<P3>)> {
    let s: Vec<BigRational> = v.iter().map(|p| dot(a, p) - b).collect();
    if !s.iter().any(|x| x.is_negative()) || !s.iter().any(|x| x.is_positive()) {
        return None;
    }
    let mut lo: Vec<P3> = Vec::new();
    let mut hi: Vec<P3> = Vec::new();
    for (p, sp) in v.iter().zip(&s) {
        if !sp.is_positive() {
            lo.push(p.clone());
        }
        if !sp.is_negative() {
            hi.push(p.clone());
        }
    }
    for i in 0..v.len() {
        for j in i + 1..v.len() {
            if (s[i].is_negative() && s[j].is_positive())
                || (s[i].is_positive() && s[j].is_negative())
            {
                let t = &s[i] / (&s[i] - &s[j]);
                let x: P3 = [0, 1, 2].map(|k| &v[i][k] + &t * (&v[j][k] - &v[i][k]));
                lo.push(x.clone());
                hi.push(x);
            }
        }
    }
    Some((lo, hi))
}

fn json_of(asm: &Assembly3, pieces: &[Vec<Vec<P3>>]) -> serde_json::Value {
    let parts: Vec<serde_json::Value> = asm
        .parts
        .iter()
        .zip(pieces)
        .map(|(p, ps)| {
            let ps: Vec<serde_json::Value> = ps
                .iter()
                .map(|v| {
                    let vs: Vec<Vec<String>> = v
                        .iter()
                        .map(|x| x.iter().map(format_rational).collect())
                        .collect();
                    serde_json::json!({ "vertices": vs })
                })
                .collect();
            serde_json::json!({"name": p.name, "pieces": ps})
        })
        .collect();
    serde_json::json!({ "parts": parts })
}

fn answer(doc: &serde_json::Value) -> BTreeMap<Vec<usize>, (MotionKind, usize)> {
    let asm = assembly3_from_json(doc).unwrap_or_else(|e| panic!("{e}: {doc}"));
    let rows = simplify(&polyhedral_contacts(&asm).unwrap()).rows();
    let found = search::<Exact>(&rows).unwrap();
    splits_of(&found)
        .into_iter()
        .map(|(k, kind)| {
            let moving: Vec<bool> = (0..rows.part_count()).map(|i| k.contains(&i)).collect();
            let dim = rows.sliding_dimension(&moving);
            (k, (kind, dim))
        })
        .collect()
}

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(n.into(), d.into())
}

/// Cutting planes for a piece: through its vertices' mean, axis-parallel and oblique, and
/// through each vertex with an oblique normal.
fn planes(v: &[P3]) -> Vec<([BigRational; 3], BigRational)> {
    let n = BigRational::from_integer((v.len() as i64).into());
    let mean: P3 = [0, 1, 2].map(|k| v.iter().map(|p| p[k].clone()).sum::<BigRational>() / &n);
    let normals = [
        [q(1, 1), q(0, 1), q(0, 1)],
        [q(0, 1), q(1, 1), q(0, 1)],
        [q(0, 1), q(0, 1), q(1, 1)],
        [q(1, 1), q(1, 1), q(0, 1)],
        [q(1, 1), q(-2, 1), q(3, 1)],
    ];
    let mut out = Vec::new();
    for a in &normals {
        out.push((a.clone(), dot(a, &mean)));
    }
    let a = [q(2, 1), q(1, 1), q(-1, 1)];
    for p in v.iter().take(4) {
        out.push((a.clone(), dot(&a, p)));
    }
    out
}

#[test]
fn cutting_a_piece_keeps_the_infinitesimal_answer() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files = [
        "fixtures/3d/stack3d.json",
        "fixtures/3d/peg_square_hole.json",
        "fixtures/3d/box_in_open_box.json",
        "fixtures/3d/box_in_closed_box.json",
        "fixtures/contact/peg_in_hole_geometry.json",
        "fixtures/contact/crossed_ridges.json",
        "fixtures/contact/apex_to_apex.json",
        "fixtures/contact/block_on_table.json",
        "fixtures/contact/corner_to_corner.json",
    ];
    let mut checks = 0;
    for f in files {
        let text = std::fs::read_to_string(root.join(f)).unwrap();
        let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
        if !apart::io::is_assembly3_json(&doc) {
            continue;
        }
        let asm = assembly3_from_json(&doc).unwrap();
        let pieces: Vec<Vec<Vec<P3>>> = asm
            .parts
            .iter()
            .map(|p| {
                p.pieces
                    .iter()
                    .map(|v| v.iter().map(|x| asm.rational(x)).collect())
                    .collect()
            })
            .collect();
        let base = answer(&json_of(&asm, &pieces));
        for (i, part) in pieces.iter().enumerate() {
            for (k, piece) in part.iter().enumerate() {
                for (a, b) in planes(piece) {
                    let Some((lo, hi)) = cut(piece, &a, &b) else {
                        continue;
                    };
                    let mut ps = pieces.clone();
                    ps[i][k] = lo;
                    ps[i].push(hi);
                    let doc = json_of(&asm, &ps);
                    assert_eq!(
                        answer(&doc),
                        base,
                        "{f}: part {} piece {k} cut by {a:?}·x = {b}",
                        asm.parts[i].name
                    );
                    checks += 1;
                }
            }
        }
    }
    assert!(checks >= 100, "only {checks} cuts checked");
}
