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
//! | vertex against vertex with an edge of each on one line | half-plane | [`Contact::Point`] |
//! | vertex against vertex, edges not aligned | pointed cone (less than a half-plane) | the contact of the two *parts* at that point ([`crate::contact::local`]) |
//!
//! A pointed cone is where the pieces' view and the parts' view differ: where a polygon is
//! cut into convex pieces, a piece may meet the other part only at a vertex of the cut, and
//! its small pointed cone would turn a motion that keeps the parts touching into a
//! "separating" one. So at every end of a pointed-cone contact the blocked cones of **every**
//! piece pair containing the point are merged into the parts' allowed cone `K_x` and emitted
//! canonically: one point contact per facet when `K_x` is convex (a corner inside an edge
//! contact, a vertex in a notch), an [`Contact::AnyOf`] of the two facets of the blocked cone
//! when that is convex (a true vertex against vertex: the allowed velocities, outside the open
//! cone, are the union of two closed half-planes, which is not convex). Every form is exact at
//! first order: a point contact has one velocity, and along a segment the constraint is a
//! half-plane whose row is affine in the point, so the endpoints suffice. Points are vertices
//! (grid points), normals primitive integer vectors. The answers depend only on the parts as
//! point sets: not on where a polygon's vertex list starts, its orientation, collinear
//! vertices, or how a part is split into touching polygons.
//!
//! Complexity: `O(n_P · n_Q)` orientation tests per touching piece pair, in big integers,
//! plus, at each end of a pointed-cone contact, one membership test per piece pair of the two
//! parts and the merge of [`crate::contact::local`].

use super::cone::blocked_generators;
use super::local::{BlockedCone, point_contacts};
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

/// The contact of one pair of convex pieces (`P` of part `i`, `Q` of part `j`), in grid
/// coordinates: the extreme points of `P ∩ Q` (one, or the two ends of a segment) and the
/// blocked cone; `None` when the pieces do not touch.
pub fn piece_contact(p: &[Pt], q: &[Pt]) -> Option<(Vec<Pt>, BlockedCone)> {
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
    // no facet: impossible for a valid assembly (the interiors would overlap)
    let cone = BlockedCone::new(gens)?;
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
    Some((ends, cone))
}

/// The exact contacts of a planar assembly, as a contact model with the same parts.
///
/// Each touching pair of convex pieces whose blocked cone is a half-plane gives its segment or
/// point contact; at the ends of the others the contact of the two parts is built from every
/// piece pair containing the point ([`crate::contact::local`]); coordinates are the
/// assembly's exact rationals.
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
            // the touching piece pairs of parts i and j: (piece of i, piece of j, cone)
            let mut pairs: Vec<(usize, usize, BlockedCone)> = Vec::new();
            let mut points: Vec<Pt> = Vec::new();
            for (a, p) in asm.parts[i].pieces.iter().enumerate() {
                for (b, q) in asm.parts[j].pieces.iter().enumerate() {
                    if !boxes_touch(&boxes[i][a], &boxes[j][b]) {
                        continue;
                    }
                    let Some((ends, cone)) = piece_contact(p, q) else {
                        continue;
                    };
                    if cone.is_half_space() {
                        let normal = ratn(&cone.facets[0]);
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
                        points.extend(ends);
                    }
                    pairs.push((a, b, cone));
                }
            }
            points.sort();
            points.dedup();
            for x in &points {
                let cones: Vec<&BlockedCone> = pairs
                    .iter()
                    .filter(|(a, b, _)| {
                        inside(&asm.parts[i].pieces[*a], x) && inside(&asm.parts[j].pieces[*b], x)
                    })
                    .map(|(_, _, c)| c)
                    .collect();
                contacts.extend(point_contacts([i, j], &rat(x), &cones));
            }
        }
    }
    ContactModel::new(asm.name.clone(), 2, asm.names(), contacts)
        .expect("contacts computed from a valid assembly are valid")
}
