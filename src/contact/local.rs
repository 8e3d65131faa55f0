//! Part-level contacts at a point: the blocked cones of every touching pair of convex pieces
//! merged into the contact of the two *parts*.
//!
//! Contacts are computed between convex pieces ([`crate::contact::planar`],
//! [`crate::contact::polyhedral`]), but a contact is a property of the two parts: where a
//! part is cut into pieces, a piece may meet the other part only at a vertex or along an edge
//! of the cut, and the blocked cone `C = cone(Q − P)` of that piece pair
//! ([`crate::contact::cone`]) is smaller than the part's. Its constraint "`u ∉ int C`" is
//! true but its *kind* is not: a velocity on the boundary of the parts' blocked set (the two
//! parts keep touching) can lie strictly outside that small `C`, and the pair's `any_of` would
//! call the motion separating. That made answers depend on how a polygon was triangulated
//! (the start of its vertex list, collinear vertices, a polygon split into touching pieces).
//!
//! At a point `x` the parts' blocked set is exact and independent of the pieces:
//!
//! > `U_x = int T_B − int T_A = ⋃ { int C_PQ : P ∋ x a piece of A, Q ∋ x a piece of B }`
//!
//! (`T` the tangent cones at `x`; the union is over **every** piece pair containing `x`, also
//! those that touch only at `x`: a velocity along the seam between two pieces of `B` is blocked
//! by a pair across the seam). Its complement `K_x` is the cone of allowed velocities of `x`.
//! [`point_contacts`] emits `K_x` in the canonical form that makes both the allowed set and
//! the kind exact and piece-independent:
//!
//! | `K_x` | emitted | a velocity `u ∈ K_x` breaks the contact iff |
//! |---|---|---|
//! | convex (a half-space, a wedge, an orthant…, lower-dimensional in a tight slot) | one [`Contact::Point`] per facet of `K_x` (all must hold) | `u` leaves a facet plane of `K_x`: `u ∉ lin K_x` |
//! | `U_x` convex (vertex against vertex, crossing or touching edges) | one [`Contact::AnyOf`] of the facets of `cl U_x` | `u ∉ cl U_x` |
//! | neither | the maximal piece cones, each as above (a documented approximation of the kind only) | `u` leaves one of them |
//!
//! The first two rows are exact: for a convex `K` any description by half-spaces gives the
//! same kind (`u ∉ lin K` iff some row is positive), and an `any_of` of the facets of a convex
//! `cl U` breaks iff `u ∉ cl U`. The third needs a saddle-shaped point of a part (neither
//! locally convex nor locally the complement of a convex cone) against a non-face feature of
//! the other, or a part touching itself at `x`; the allowed set is still exact there.
//!
//! Method: the piece cones contained in another are dropped; if one cone is left, or only
//! half-spaces, they are emitted as they are; otherwise the central arrangement of all facet
//! planes ([`crate::arrangement::hyperplane`], exact) labels every face in or out of `U_x`,
//! and the two convexity tests are exact face checks: `K` is convex iff every face on the
//! inner side of every plane that bounds `K` is in `K`, `U` is convex (and open, `U = int
//! cl U`) iff every face strictly inside every plane that bounds `U` is in `U`.
//!
//! Complexity: `O(c²·g·f)` for `c` cones of `g` generators and `f` facets at the point, plus
//! one arrangement of at most `c·f` planes in R² or R³ when two or more cones neither nest nor
//! are half-spaces.

use super::model::{Contact, Vector};
use crate::arrangement::hyperplane::{Arrangement, Face, Options};
use crate::exact::{Exact, RowSet, Sign};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Signed;

/// The blocked cone of one touching piece pair: generators and outward facet normals
/// (`m·g ≤ 0` for every generator `g`, one `m` per facet), primitive integer vectors.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BlockedCone {
    /// Generators of `cone(Q − P)`.
    pub generators: Vec<Vec<BigInt>>,
    /// Outward facet normals, at least one (the cone is not the whole space).
    pub facets: Vec<Vec<BigInt>>,
}

fn dot(a: &[BigInt], b: &[BigInt]) -> BigInt {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

impl BlockedCone {
    /// The cone of `generators` with its facets ([`crate::contact::cone::facet_normals`]);
    /// `None` when it has no facet (the whole space: the pieces overlap).
    pub fn new(generators: Vec<Vec<BigInt>>) -> Option<BlockedCone> {
        let facets = super::cone::facet_normals(&generators);
        if facets.is_empty() {
            return None;
        }
        Some(BlockedCone { generators, facets })
    }

    /// Whether the cone is a half-space (one facet).
    pub fn is_half_space(&self) -> bool {
        self.facets.len() == 1
    }

    /// Whether `other ⊆ self`: every generator of `other` is on the inner side of every
    /// facet of `self`. Exact.
    pub fn contains(&self, other: &BlockedCone) -> bool {
        other
            .generators
            .iter()
            .all(|g| self.facets.iter().all(|m| !dot(m, g).is_positive()))
    }
}

fn neg(v: &[BigInt]) -> Vec<BigInt> {
    v.iter().map(|x| -x).collect()
}

fn point_contact(parts: [usize; 2], point: &Vector, normal: &[BigInt]) -> Contact {
    Contact::Point {
        parts,
        point: point.clone(),
        normal: normal
            .iter()
            .map(|x| BigRational::from_integer(x.clone()))
            .collect(),
    }
}

/// The contact of one cone as the piece pair gives it: a point contact for a half-space, an
/// `any_of` of its facets otherwise.
fn cone_contact(parts: [usize; 2], point: &Vector, c: &BlockedCone) -> Contact {
    if c.is_half_space() {
        point_contact(parts, point, &c.facets[0])
    } else {
        Contact::AnyOf(
            c.facets
                .iter()
                .map(|m| point_contact(parts, point, m))
                .collect(),
        )
    }
}

/// The contacts of parts `parts = [A, B]` at the point `point`, from the blocked cones of
/// every piece pair (a piece of `A` moving, a piece of `B` fixed) that contains the point:
/// the canonical form of the parts' allowed cone `K_x` (see the module documentation), as
/// point contacts and `any_of`s at `point`.
///
/// Arguments: the part pair, the point (exact), the cones (at least one; all of one
/// dimension, 2 or 3). Returns the contacts; their conjunction allows exactly the velocities
/// of `K_x`, and a velocity breaks one of them iff it breaks the parts' contact at `x` (rows
/// one and two of the module's table).
///
/// ```
/// use apart::contact::local::{BlockedCone, point_contacts};
/// use apart::contact::Contact;
/// use num_bigint::BigInt;
/// use num_rational::BigRational;
/// let v = |x: &[i64]| x.iter().map(|&c| BigInt::from(c)).collect::<Vec<_>>();
/// // a peg corner at the origin on a wall x ≤ 0, with the peg cut into two pieces there:
/// // the sliver piece's cone is pointed, the wall's contact a half-plane that contains it
/// let wall = BlockedCone::new(vec![v(&[0, 1]), v(&[0, -1]), v(&[-1, 0])]).unwrap();
/// let sliver = BlockedCone::new(vec![v(&[0, 1]), v(&[-1, 0]), v(&[-1, -2])]).unwrap();
/// let point = vec![BigRational::from_integer(0.into()); 2];
/// let c = point_contacts([0, 1], &point, &[&wall, &sliver]);
/// assert_eq!(c.len(), 1);
/// assert!(matches!(&c[0], Contact::Point { normal, .. } if normal[0] > BigRational::from_integer(0.into())));
/// ```
pub fn point_contacts(parts: [usize; 2], point: &Vector, cones: &[&BlockedCone]) -> Vec<Contact> {
    // the maximal cones (equal ones kept once)
    let mut kept: Vec<&BlockedCone> = Vec::new();
    for (a, c) in cones.iter().enumerate() {
        let inside_other = cones
            .iter()
            .enumerate()
            .any(|(b, o)| a != b && o.contains(c) && (!c.contains(o) || b < a));
        if !inside_other {
            kept.push(c);
        }
    }
    if kept.len() == 1 || kept.iter().all(|c| c.is_half_space()) {
        return kept.iter().map(|c| cone_contact(parts, point, c)).collect();
    }
    match classify(&kept) {
        Some(Local::Convex(normals)) => normals
            .iter()
            .map(|m| point_contact(parts, point, m))
            .collect(),
        Some(Local::BlockedConvex(normals)) if normals.len() == 1 => {
            vec![point_contact(parts, point, &normals[0])]
        }
        Some(Local::BlockedConvex(normals)) => vec![Contact::AnyOf(
            normals
                .iter()
                .map(|m| point_contact(parts, point, m))
                .collect(),
        )],
        None => kept.iter().map(|c| cone_contact(parts, point, c)).collect(),
    }
}

/// The shape of the allowed cone at a point.
enum Local {
    /// `K` is convex: `K = {u : m·u ≥ 0 for every m}` (the facets of `K`).
    Convex(Vec<Vec<BigInt>>),
    /// `cl U` is convex and `U = int cl U`: `K = {u : m·u ≥ 0 for some m}` (the outward
    /// facets of `cl U`).
    BlockedConvex(Vec<Vec<BigInt>>),
}

/// Classifies `K = complement of ⋃ int C` by the faces of the arrangement of all facet planes;
/// `None` when neither `K` nor `U` is convex.
fn classify(cones: &[&BlockedCone]) -> Option<Local> {
    let d = cones[0].facets[0].len();
    // rows: every facet of every cone; cone k owns rows range[k]
    let mut rows: Vec<Vec<BigInt>> = Vec::new();
    let mut range = Vec::with_capacity(cones.len());
    for c in cones {
        let start = rows.len();
        rows.extend(c.facets.iter().cloned());
        range.push(start..rows.len());
    }
    let set = RowSet::from_bigints(d, &rows).expect("facet normals of one dimension");
    let arr = Arrangement::build::<Exact>(&set, &Options::faces())
        .expect("a few planes in R^2 or R^3 have few faces");
    let faces: &[Face] = arr.faces().expect("faces were asked for");
    let in_u: Vec<bool> = faces
        .iter()
        .map(|f| {
            range
                .iter()
                .any(|r| r.clone().all(|i| f.signs.get(i) == Sign::Negative))
        })
        .collect();
    let m = rows.len();
    // candidate half-spaces (row, orientation) containing every face of K, resp. of U
    let side = |i: usize, s: Sign, f: &Face| f.signs.get(i) * s;
    let orient = [Sign::Positive, Sign::Negative];
    let mut bound_k: Vec<(usize, Sign)> = Vec::new();
    let mut bound_u: Vec<(usize, Sign)> = Vec::new();
    for i in 0..m {
        for s in orient {
            if faces
                .iter()
                .zip(&in_u)
                .all(|(f, &u)| u || !side(i, s, f).is_negative())
            {
                bound_k.push((i, s));
            }
            if faces
                .iter()
                .zip(&in_u)
                .all(|(f, &u)| !u || !side(i, s, f).is_positive())
            {
                bound_u.push((i, s));
            }
        }
    }
    dedup_planes(&rows, &mut bound_k);
    dedup_planes(&rows, &mut bound_u);
    // K convex: every face on the inner side of every bounding plane of K is in K
    let k_convex = faces
        .iter()
        .zip(&in_u)
        .all(|(f, &u)| !u || bound_k.iter().any(|&(i, s)| side(i, s, f).is_negative()));
    if k_convex {
        let needed = minimal(&bound_k, faces, |i, s, f| !side(i, s, f).is_negative());
        return Some(Local::Convex(normals_of(&rows, &needed)));
    }
    // U convex and open: every face strictly inside every bounding plane of U is in U
    let u_convex = !bound_u.is_empty()
        && faces
            .iter()
            .zip(&in_u)
            .all(|(f, &u)| u || bound_u.iter().any(|&(i, s)| !side(i, s, f).is_negative()));
    if u_convex {
        // K = {u : s·row_i·u ≥ 0 for some (i, s)}; U = {s·row_i·u < 0 for all}
        let needed = minimal(&bound_u, faces, |i, s, f| side(i, s, f).is_negative());
        // U ⊆ {s·row_i·u ≤ 0}: the allowed normal of that facet is s·row_i
        return Some(Local::BlockedConvex(normals_of(&rows, &needed)));
    }
    None
}

/// Keeps one entry per oriented plane (rows can be parallel: several cones share a facet).
fn dedup_planes(rows: &[Vec<BigInt>], planes: &mut Vec<(usize, Sign)>) {
    let mut seen: Vec<Vec<BigInt>> = Vec::new();
    planes.retain(|&(i, s)| {
        let n = oriented(&rows[i], s);
        if seen.contains(&n) {
            false
        } else {
            seen.push(n);
            true
        }
    });
}

fn oriented(row: &[BigInt], s: Sign) -> Vec<BigInt> {
    let n = super::model::primitive_bigints(row);
    if s == Sign::Negative { neg(&n) } else { n }
}

/// The planes of `planes` that are not implied by the others: a plane is needed when some
/// face satisfies every other constraint but not this one (`holds(i, s, face)` says whether
/// the face satisfies the constraint of the oriented plane `(i, s)`).
fn minimal(
    planes: &[(usize, Sign)],
    faces: &[Face],
    holds: impl Fn(usize, Sign, &Face) -> bool,
) -> Vec<(usize, Sign)> {
    let mut out: Vec<(usize, Sign)> = planes.to_vec();
    let mut k = 0;
    while k < out.len() {
        let (i, s) = out[k];
        let needed = faces.iter().any(|f| {
            !holds(i, s, f)
                && out
                    .iter()
                    .enumerate()
                    .all(|(j, &(a, b))| j == k || holds(a, b, f))
        });
        if needed {
            k += 1;
        } else {
            out.remove(k);
        }
    }
    out
}

fn normals_of(rows: &[Vec<BigInt>], planes: &[(usize, Sign)]) -> Vec<Vec<BigInt>> {
    let mut out: Vec<Vec<BigInt>> = planes.iter().map(|&(i, s)| oriented(&rows[i], s)).collect();
    out.sort();
    out.dedup();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: &[i64]) -> Vec<BigInt> {
        x.iter().map(|&c| BigInt::from(c)).collect()
    }

    fn cone(gens: &[&[i64]]) -> BlockedCone {
        BlockedCone::new(gens.iter().map(|g| v(g)).collect()).unwrap()
    }

    fn origin(d: usize) -> Vector {
        vec![BigRational::from_integer(0.into()); d]
    }

    /// The normals of the point contacts, and of each any_of's alternatives, sorted.
    fn shape(c: &[Contact]) -> (Vec<Vec<BigInt>>, Vec<Vec<Vec<BigInt>>>) {
        let ints = |n: &Vector| n.iter().map(|x| x.to_integer()).collect::<Vec<_>>();
        let mut points = Vec::new();
        let mut anys = Vec::new();
        for x in c {
            match x {
                Contact::Point { normal, .. } => points.push(ints(normal)),
                Contact::AnyOf(alts) => {
                    let mut a: Vec<Vec<BigInt>> = alts
                        .iter()
                        .map(|y| match y {
                            Contact::Point { normal, .. } => ints(normal),
                            other => panic!("{other:?}"),
                        })
                        .collect();
                    a.sort();
                    anys.push(a);
                }
                other => panic!("{other:?}"),
            }
        }
        points.sort();
        anys.sort();
        (points, anys)
    }

    /// A vertex of `A` in a right-angled notch of `B` whose two pieces meet at the notch:
    /// each piece pair is a half-plane, the parts' allowed cone the quadrant: two facets.
    #[test]
    fn vertex_in_a_notch_is_convex() {
        // B's pieces: x ≤ 0 and y ≤ 0 (blocked half-planes for A's corner in the quadrant)
        let left = cone(&[&[0, 1], &[0, -1], &[-1, 0]]);
        let below = cone(&[&[1, 0], &[-1, 0], &[0, -1]]);
        // a cross pair whose cone is pointed (a sliver of B against A's corner)
        let sliver = cone(&[&[-1, 0], &[0, -1], &[-1, -1]]);
        let c = point_contacts([0, 1], &origin(2), &[&left, &below, &sliver]);
        assert_eq!(shape(&c), (vec![v(&[0, 1]), v(&[1, 0])], vec![]));
    }

    /// Vertex against vertex with both corners cut into pieces: the piece cones are pointed,
    /// none contains another, and their interiors overlap (a pair across a seam covers it),
    /// so their union is the parts' open pointed cone: one any_of of its two facets.
    #[test]
    fn vertex_against_vertex_split_is_one_any_of() {
        // the parts' blocked cone: the third quadrant (A's corner in the first quadrant, B's
        // in the third); cut into overlapping pointed sub-cones
        let a = cone(&[&[0, -1], &[-1, -1]]);
        let b = cone(&[&[-1, -2], &[-2, -1]]);
        let c = cone(&[&[-1, -1], &[-1, 0]]);
        let out = point_contacts([0, 1], &origin(2), &[&a, &b, &c]);
        assert_eq!(shape(&out), (vec![], vec![vec![v(&[0, 1]), v(&[1, 0])]]));
        // cones that only share their boundary rays leave the seams allowed: not convex
        let a = cone(&[&[0, -1], &[-1, -1]]);
        let b = cone(&[&[-1, -1], &[-1, 0]]);
        let out = point_contacts([0, 1], &origin(2), &[&a, &b]);
        assert_eq!(shape(&out).1.len(), 2);
    }

    /// A part touching itself at the point (two blocked cones on opposite sides): neither the
    /// allowed nor the blocked cone is convex; the maximal cones are kept as they are.
    #[test]
    fn neither_convex_keeps_the_maximal_cones() {
        let a = cone(&[&[1, 0], &[1, 1]]);
        let b = cone(&[&[-1, 0], &[-1, -1]]);
        let inner = cone(&[&[2, 1], &[1, 1]]);
        let out = point_contacts([0, 1], &origin(2), &[&a, &b, &inner]);
        let (points, anys) = shape(&out);
        assert!(points.is_empty());
        assert_eq!(anys.len(), 2);
    }

    /// In space: a box corner (A) in a concave corner of B made of three slabs; every piece
    /// pair is a half-space, and pointed cross pairs are contained in them: three facets.
    #[test]
    fn corner_in_a_concave_corner_of_three_pieces() {
        let hx = cone(&[
            &[-1, 0, 0],
            &[0, 1, 0],
            &[0, -1, 0],
            &[0, 0, 1],
            &[0, 0, -1],
        ]);
        let hy = cone(&[
            &[0, -1, 0],
            &[1, 0, 0],
            &[-1, 0, 0],
            &[0, 0, 1],
            &[0, 0, -1],
        ]);
        let hz = cone(&[
            &[0, 0, -1],
            &[1, 0, 0],
            &[-1, 0, 0],
            &[0, 1, 0],
            &[0, -1, 0],
        ]);
        let sliver = cone(&[&[-1, 0, 0], &[0, -1, 0], &[0, 0, -1]]);
        let out = point_contacts([0, 1], &origin(3), &[&hx, &hy, &hz, &sliver]);
        assert_eq!(
            shape(&out),
            (vec![v(&[0, 0, 1]), v(&[0, 1, 0]), v(&[1, 0, 0])], vec![])
        );
    }

    /// In space: two convex edges crossing, each edge's part cut by a plane through the
    /// contact point; the sub-wedges' cones are wedges whose union is the parts' half-space.
    #[test]
    fn crossing_edges_cut_through_the_point() {
        // the parts' blocked half-space z ≤ 0 (edges along x and y), as two wedges that
        // overlap in a pointed cone plus that pointed cone itself
        let w1 = cone(&[
            &[1, 0, 0],
            &[-1, 0, 0],
            &[0, 1, 0],
            &[0, -1, -1],
            &[0, 0, -1],
        ]);
        let w2 = cone(&[
            &[1, 0, 0],
            &[-1, 0, 0],
            &[0, -1, 0],
            &[0, 1, -1],
            &[0, 0, -1],
        ]);
        let p = cone(&[&[1, 0, -1], &[-1, 0, -1], &[0, 1, -1], &[0, -1, -1]]);
        let out = point_contacts([0, 1], &origin(3), &[&w1, &w2, &p]);
        assert_eq!(shape(&out), (vec![v(&[0, 0, 1])], vec![]));
    }
}
