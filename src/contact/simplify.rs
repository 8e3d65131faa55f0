//! Exact simplification of a contact model: fewer rows, the same allowed motions.
//!
//! Three rules, each exact (the allowed set of every pair of parts is unchanged):
//!
//! 1. **Merge.** The row of a point contact, `[n, p × n]`, is affine in the point `p`, so the
//!    conjunction of the rows of the points of a set with one normal is the conjunction of
//!    the rows at the vertices of its convex hull. All point and polygon contacts of a pair of
//!    parts with the same normal direction and the same plane `n·p = h` (a face split across
//!    several convex pieces, a bolt head resting on four pieces of a plate) become one
//!    polygon: the hull of their points.
//! 2. **Implied alternatives.** An `any_of` one of whose alternatives lies in such a merged
//!    polygon of the same pair (same normal, same plane, points inside the hull) always holds
//!    when the polygon's constraint does. It is dropped when, besides, every row of every one
//!    of its alternatives is a linear combination of the polygon's rows: then a twist that
//!    keeps the polygon's rows at zero keeps the `any_of`'s rows at zero too, so dropping it
//!    changes neither the allowed twists nor which of them break a contact.
//! 3. **Duplicates.** Point and polygon duplicates vanish in the merge of rule 1 (keyed by
//!    the pair oriented from the lower part index to the higher); `any_of`, cylinder and
//!    thread contacts equal as written are kept once.
//!
//! Every rule keeps, for every twist, both whether it is allowed and whether it is separating
//! (some row of an alternative that holds is strictly positive; rule 1 because a row is affine
//! in the point: positive at some point of a convex set iff at some vertex of its hull). So the
//! locally free splits **and their kinds** are the same. (An `any_of` inside a face with an
//! alternative of another normal is not implied in that sense: a twist sliding along the face
//! can be strictly positive on that alternative, which the model calls separating. Such
//! corner contacts between the pieces of two parts touching along a face are not produced by
//! [`crate::contact::planar`] and [`crate::contact::polyhedral`], which merge them into the
//! parts' contact at the point, see [`crate::contact::local`].) Assemblies' contacts are always
//! read simplified by the command line.
//!
//! Cylinders and threads are kept as they are. Complexity: `O(k log k)` rational operations
//! for `k` contact points, plus one planar hull per merged polygon.

use super::model::{Contact, ContactModel, Vector, point_plane_row, primitive_ints};
use super::polyhedral::coplanar_hull;
use crate::exact::{Exact, RowSet, linalg};
use num_bigint::BigInt;
use num_rational::BigRational;
use std::collections::HashMap;

/// (pair, primitive normal, plane offset `n·p`) of a convex point set, in the pair's
/// canonical orientation.
type Key = ([usize; 2], Vec<BigInt>, BigRational);

fn canonical(parts: [usize; 2], normal: &[BigRational]) -> ([usize; 2], Vec<BigInt>) {
    let n = primitive_ints(normal);
    if parts[0] < parts[1] {
        (parts, n)
    } else {
        ([parts[1], parts[0]], n.iter().map(|x| -x).collect())
    }
}

fn offset(n: &[BigInt], p: &[BigRational]) -> BigRational {
    n.iter()
        .zip(p)
        .map(|(a, x)| BigRational::from_integer(a.clone()) * x)
        .sum()
}

fn convex_parts(c: &Contact) -> Option<([usize; 2], &Vector, Vec<&Vector>)> {
    match c {
        Contact::Point {
            parts,
            point,
            normal,
        } => Some((*parts, normal, vec![point])),
        Contact::Polygon {
            parts,
            points,
            normal,
        } => Some((*parts, normal, points.iter().collect())),
        _ => None,
    }
}

fn key_of(c: &Contact) -> Option<(Key, Vec<Vector>)> {
    let (parts, normal, points) = convex_parts(c)?;
    let (pair, n) = canonical(parts, normal);
    let h = offset(&n, points[0]);
    Some(((pair, n, h), points.into_iter().cloned().collect()))
}

/// The hull vertices of points in a plane (or on a line) of R² or R³.
fn hull(points: &[Vector]) -> Vec<Vector> {
    let dim = points[0].len();
    let lifted: Vec<[BigRational; 3]> = points
        .iter()
        .map(|p| {
            let z = if dim == 3 {
                p[2].clone()
            } else {
                BigRational::from_integer(0.into())
            };
            [p[0].clone(), p[1].clone(), z]
        })
        .collect();
    coplanar_hull(&lifted)
        .expect("points of one plane")
        .into_iter()
        .map(|p| p[..dim].to_vec())
        .collect()
}

fn inside(hull_pts: &[Vector], extra: &[Vector]) -> bool {
    let mut all: Vec<Vector> = hull_pts.to_vec();
    all.extend(extra.iter().cloned());
    let mut h = hull(&all);
    let mut g = hull_pts.to_vec();
    h.sort();
    g.sort();
    h == g
}

/// Whether every row of every alternative is a linear combination of the rows of the merged
/// polygon `hull` (key `k`): a twist keeping the polygon's rows at zero keeps them at zero.
fn spans(k: &Key, hull: &[Vector], alts: &[&Contact]) -> bool {
    let normal: Vector =
        k.1.iter()
            .map(|x| BigRational::from_integer(x.clone()))
            .collect();
    let base: Vec<Vector> = hull.iter().map(|p| point_plane_row(p, &normal)).collect();
    let mut all = base.clone();
    for a in alts {
        let Some((_, n, pts)) = convex_parts(a) else {
            return false;
        };
        all.extend(pts.iter().map(|p| point_plane_row(p, n)));
    }
    let d = base[0].len();
    let rank = |rows: Vec<Vector>| {
        linalg::rank::<Exact>(&RowSet::new(d, rows).expect("rows of one dimension"))
            .expect("exact rank")
    };
    rank(base) == rank(all)
}

/// The simplified model (see the module documentation): the same parts and, for every pair
/// of parts, the same allowed twists and the same separating ones.
///
/// ```
/// use apart::contact::{simplify};
/// use apart::io::contact::{contact_model_from_json};
/// // a face split into two pieces, an edge contact along the seam written as an any_of of
/// // two points of the face, and a corner contact with another normal
/// let doc = serde_json::from_str(r#"{"dimension": 3, "parts": ["A", "B"], "contacts": [
///   {"parts": ["A", "B"], "polygon": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "normal": [0,0,1]},
///   {"parts": ["A", "B"], "polygon": [[1,0,0],[2,0,0],[2,1,0],[1,1,0]], "normal": [0,0,2]},
///   {"any_of": [{"parts": ["A", "B"], "point": [1,1,0], "normal": [0,0,1]},
///               {"parts": ["A", "B"], "point": [1,0,0], "normal": [0,0,1]}]},
///   {"any_of": [{"parts": ["A", "B"], "point": [1,1,0], "normal": [0,0,1]},
///               {"parts": ["A", "B"], "point": [1,1,0], "normal": [1,0,0]}]}]}"#).unwrap();
/// let m = contact_model_from_json(&doc).unwrap();
/// let s = simplify(&m);
/// // the face is one polygon; the seam's any_of is implied, the corner's is kept (sliding
/// // along +x keeps the face and breaks the corner alternative of normal +x)
/// assert_eq!(s.contacts.len(), 2);
/// assert_eq!(s.rows().rows.len(), 6);
/// ```
pub fn simplify(model: &ContactModel) -> ContactModel {
    let mut order: Vec<Key> = Vec::new();
    let mut groups: HashMap<Key, Vec<Vector>> = HashMap::new();
    for c in &model.contacts {
        if let Some((k, pts)) = key_of(c) {
            let e = groups.entry(k.clone()).or_insert_with(|| {
                order.push(k);
                Vec::new()
            });
            e.extend(pts);
        }
    }
    let hulls: HashMap<Key, Vec<Vector>> = groups
        .iter()
        .map(|(k, pts)| (k.clone(), hull(pts)))
        .collect();
    let mut out: Vec<Contact> = Vec::new();
    for k in &order {
        let (pair, n, _) = k;
        let normal: Vector = n
            .iter()
            .map(|x| BigRational::from_integer(x.clone()))
            .collect();
        let pts = &hulls[k];
        out.push(if pts.len() == 1 {
            Contact::Point {
                parts: *pair,
                point: pts[0].clone(),
                normal,
            }
        } else {
            Contact::Polygon {
                parts: *pair,
                points: pts.clone(),
                normal,
            }
        });
    }
    for c in &model.contacts {
        match c {
            Contact::AnyOf(_) => {
                let alts = c.alternatives();
                let implied = alts.iter().any(|a| {
                    key_of(a).is_some_and(|(k, pts)| {
                        hulls
                            .get(&k)
                            .is_some_and(|h| inside(h, &pts) && spans(&k, h, &alts))
                    })
                });
                if !implied && !out.contains(c) {
                    out.push(c.clone());
                }
            }
            Contact::Cylinder { .. } | Contact::Thread { .. } if !out.contains(c) => {
                out.push(c.clone());
            }
            _ => {}
        }
    }
    ContactModel::new(
        model.name.clone(),
        model.dimension,
        model.parts.clone(),
        out,
    )
    .expect("the simplified contacts of a valid model are valid")
}
