//! The exact contacts of a planar assembly, as a contact model.
//!
//! For every pair of parts and every pair of their convex pieces `P`, `Q` whose closed
//! bounding boxes meet, the contact set `P ∩ Q` is empty, a point or a segment (interiors
//! are disjoint; two edges cannot cross properly, that would make the interiors meet), and
//! its extreme points are vertices of `P` lying in `Q` or vertices of `Q` lying in `P`. The
//! blocked cone `C = cone(Q − P)` ([`crate::contact::cone`]) decides the contact's form:
//!
//! | contact set | `C` | emitted |
//! |---|---|---|
//! | segment (collinear edges overlapping) | half-plane | [`Contact::Polygon`] with both endpoints, normal = outward normal of `Q`'s edge |
//! | a vertex of one piece in the relative interior of an edge of the other | half-plane | [`Contact::Point`] |
//! | vertex against vertex, edges not aligned | pointed cone (less than a half-plane) | [`Contact::AnyOf`] of the two facet constraints of `C` at the point |
//! | vertex against vertex with an edge of each on one line | half-plane | [`Contact::Point`] |
//!
//! So `any_of` appears exactly for a vertex of `P` against a vertex of `Q` whose blocked cone
//! is pointed: the allowed velocities (outside the open cone) are the union of two closed
//! half-planes, which is not convex. Every form is exact at first order: a point contact has
//! one velocity, and along a segment the constraint is a half-plane whose row is affine in
//! the point, so the endpoints suffice. Points are vertices (grid points), normals primitive
//! integer vectors; a part made of several pieces gets one contact per touching piece pair
//! (their conjunction is the part's constraint: the interiors of two parts meet iff those of
//! two of their pieces do).
//!
//! Complexity: `O(n_P · n_Q)` orientation tests per touching piece pair, in big integers.

use super::cone::{blocked_generators, facet_normals};
use super::model::{Contact, ContactModel};
use crate::geom2::Assembly2;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Signed;

type Pt = [BigInt; 2];

fn orient(a: &Pt, b: &Pt, c: &Pt) -> BigInt {
    (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0])
}

/// Whether `x` lies in the closed convex counter-clockwise polygon `poly`.
fn inside(poly: &[Pt], x: &Pt) -> bool {
    let n = poly.len();
    (0..n).all(|k| !orient(&poly[k], &poly[(k + 1) % n], x).is_negative())
}

fn bbox(poly: &[Pt]) -> [BigInt; 4] {
    let mut b = [
        poly[0][0].clone(),
        poly[0][1].clone(),
        poly[0][0].clone(),
        poly[0][1].clone(),
    ];
    for p in poly {
        for k in 0..2 {
            if p[k] < b[k] {
                b[k] = p[k].clone();
            }
            if p[k] > b[k + 2] {
                b[k + 2] = p[k].clone();
            }
        }
    }
    b
}

fn boxes_touch(a: &[BigInt; 4], b: &[BigInt; 4]) -> bool {
    a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3]
}

/// The contacts of one pair of convex pieces (`P` of part `i`, `Q` of part `j`), in grid
/// coordinates: the contact points and the facet normals of the blocked cone.
pub fn piece_contact(p: &[Pt], q: &[Pt]) -> Option<(Vec<Pt>, Vec<Vec<BigInt>>)> {
    let mut pts: Vec<Pt> = p
        .iter()
        .filter(|v| inside(q, v))
        .chain(q.iter().filter(|v| inside(p, v)))
        .cloned()
        .collect();
    pts.sort();
    pts.dedup();
    let first = pts.first()?.clone();
    let moving: Vec<Vec<BigInt>> = p.iter().map(|v| v.to_vec()).collect();
    let fixed: Vec<Vec<BigInt>> = q.iter().map(|v| v.to_vec()).collect();
    let gens = blocked_generators(&moving, &fixed, &first, &BigInt::from(1));
    let normals = facet_normals(&gens);
    // the extreme points along the (collinear) contact set
    let ends = if pts.len() == 1 {
        pts
    } else {
        let dir = [&pts[1][0] - &first[0], &pts[1][1] - &first[1]];
        let key = |v: &Pt| &v[0] * &dir[0] + &v[1] * &dir[1];
        let lo = pts
            .iter()
            .min_by_key(|v| key(v))
            .cloned()
            .expect("nonempty");
        let hi = pts
            .iter()
            .max_by_key(|v| key(v))
            .cloned()
            .expect("nonempty");
        vec![lo, hi]
    };
    Some((ends, normals))
}

/// The exact contacts of a planar assembly, as a contact model with the same parts.
///
/// Each touching pair of convex pieces gives one contact (see the module documentation);
/// coordinates are the assembly's exact rationals.
///
/// ```
/// use apart::contact::planar_contacts;
/// use apart::io::read_assembly2;
/// // a unit square standing on a wider block: one segment contact, normal +y
/// let a = read_assembly2(r#"{"parts": [{"name": "base", "polygon": [[0,0],[4,0],[4,1],[0,1]]},
///                                      {"name": "box", "polygon": [[1,1],[2,1],[2,2],[1,2]]}]}"#).unwrap();
/// let m = planar_contacts(&a);
/// assert_eq!(m.contacts.len(), 1);
/// let rows = m.rows();
/// assert_eq!(rows.rows.len(), 2);
/// ```
pub fn planar_contacts(asm: &Assembly2) -> ContactModel {
    let n = asm.parts.len();
    let boxes: Vec<Vec<[BigInt; 4]>> = asm
        .parts
        .iter()
        .map(|p| p.pieces.iter().map(|q| bbox(q)).collect())
        .collect();
    let rat = |v: &Pt| -> Vec<BigRational> { asm.rational(v).to_vec() };
    let ratn = |m: &[BigInt]| -> Vec<BigRational> {
        m.iter()
            .map(|x| BigRational::from_integer(x.clone()))
            .collect()
    };
    let mut contacts = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for (a, p) in asm.parts[i].pieces.iter().enumerate() {
                for (b, q) in asm.parts[j].pieces.iter().enumerate() {
                    if !boxes_touch(&boxes[i][a], &boxes[j][b]) {
                        continue;
                    }
                    let Some((ends, normals)) = piece_contact(p, q) else {
                        continue;
                    };
                    if normals.is_empty() {
                        // impossible for a valid assembly (the interiors would overlap)
                        continue;
                    }
                    if normals.len() == 1 {
                        let normal = ratn(&normals[0]);
                        contacts.push(if ends.len() == 1 {
                            Contact::Point {
                                parts: [i, j],
                                point: rat(&ends[0]),
                                normal,
                            }
                        } else {
                            Contact::Polygon {
                                parts: [i, j],
                                points: ends.iter().map(rat).collect(),
                                normal,
                            }
                        });
                    } else {
                        for e in &ends {
                            contacts.push(Contact::AnyOf(
                                normals
                                    .iter()
                                    .map(|m| Contact::Point {
                                        parts: [i, j],
                                        point: rat(e),
                                        normal: ratn(m),
                                    })
                                    .collect(),
                            ));
                        }
                    }
                }
            }
        }
    }
    ContactModel::new(asm.name.clone(), 2, asm.names(), contacts)
        .expect("contacts computed from a valid assembly are valid")
}
