//! The exact contacts of a polyhedral assembly (issue 4, item 4), as a contact model.
//!
//! For every pair of parts and every pair of their convex pieces `P`, `Q` whose closed
//! bounding boxes meet, the contact set `I = P ∩ Q` is a convex polytope of dimension 0, 1
//! or 2 (the interiors are disjoint). Every vertex of `I` is a vertex of `P` in `Q`, a vertex
//! of `Q` in `P`, the crossing of an edge of one with a facet plane of the other, or the
//! crossing of two coplanar, non-parallel edges; all these candidates are computed exactly
//! (homogeneous integer coordinates), those in both pieces kept, and `I` is their convex
//! hull: a point, a segment, or a polygon (its vertices by an exact planar hull).
//!
//! The blocked cone `C = cone(Q − P)` ([`crate::contact::cone`]) gives the normals:
//!
//! | contact | `I` | `C` | emitted |
//! |---|---|---|---|
//! | face-face | polygon | half-space | [`Contact::Polygon`]: rows at the vertices of `I` (Figure 13) |
//! | edge-face, edge on face | segment | half-space | [`Contact::Polygon`] with the two endpoints |
//! | vertex-face | point | half-space | [`Contact::Point`] |
//! | crossing edges | point | half-space, normal `e_P × e_Q` | [`Contact::Point`] |
//! | vertex-edge, vertex-vertex, touching edges not crossing | point | wedge or pointed cone | [`Contact::AnyOf`] of the facet constraints of `C` at the point |
//! | parallel edges overlapping along a segment, no facet of one in a facet plane of the other | segment | wedge | one [`Contact::AnyOf`] per endpoint |
//!
//! **Which cases give `any_of`, and why.** Exactly those whose blocked cone is not a
//! half-space: there is no unique common tangent plane, and the allowed velocities of the
//! contact point, the complement of the open cone, are a union of closed half-spaces
//! (`u ∉ int C ⟺ ∃k: m_k·u ≥ 0`), one per facet of `C`. For a point contact that `any_of`
//! is the exact first-order condition. **One case is not exact:** parallel edges touching
//! along a segment with a wedge-shaped `C` (two convex edges resting on each other, like two
//! roof ridges, or two boxes touching along an edge only). There the exact first-order
//! condition is that the velocities along the segment, an affine function of the point,
//! avoid the open wedge at *every* point, which for a rigid motion with rotation is a
//! quadratic condition (no finite union of polyhedral cones expresses it). We emit the
//! conditions at the two endpoints, which are necessary: the allowed set is
//! over-approximated, so the computed locally free subassemblies remain a superset of the
//! removable ones (the guarantee of Section 6), and the motions admitted in excess are those
//! whose velocity enters the wedge in the middle of the segment but at neither end.
//!
//! Complexity: per touching piece pair `O(e_P·f_Q + e_Q·f_P + e_P·e_Q)` candidate
//! constructions and `O(f)` plane tests each, plus `O(g³)` for the cone (`g` generators);
//! big integers.

use super::cone::blocked_generators;
use super::error::PolyhedralContactError;
use super::local::{BlockedCone, point_contacts};
use super::model::{Contact, ContactModel};
use crate::exact::num::vec::{content, cross, cross_rational};
use crate::exact::{ExactBig, Kernel3};
use crate::geom3::{Assembly3, Hull};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

type V3 = [BigInt; 3];

fn dot(a: &[BigInt], b: &[BigInt]) -> BigInt {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn sub(a: &V3, b: &V3) -> V3 {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}

fn is_zero(v: &V3) -> bool {
    v.iter().all(Zero::is_zero)
}

/// A convex piece: hull vertices, outward facet planes `n·x ≤ h`, edges, bounding box.
struct Piece {
    verts: Vec<V3>,
    planes: Vec<(V3, BigInt)>,
    edges: Vec<(usize, usize)>,
    bbox: [BigInt; 6],
}

impl Piece {
    fn new(points: &[V3]) -> Option<Piece> {
        let hull = Hull::<ExactBig>::new(points.to_vec()).ok()?;
        let index: std::collections::HashMap<usize, usize> = hull
            .vertices
            .iter()
            .enumerate()
            .map(|(k, &v)| (v, k))
            .collect();
        let verts: Vec<V3> = hull
            .vertices
            .iter()
            .map(|&v| hull.points[v].clone())
            .collect();
        let planes = hull
            .facets
            .iter()
            .map(|f| {
                let n = ExactBig::ints3(&hull.normal(f));
                let h = dot(&n, &hull.points[f.vertices[0]]);
                (n, h)
            })
            .collect();
        let edges = hull
            .edges()
            .into_iter()
            .map(|(a, b)| (index[&a], index[&b]))
            .collect();
        let mut bbox = [
            verts[0][0].clone(),
            verts[0][1].clone(),
            verts[0][2].clone(),
            verts[0][0].clone(),
            verts[0][1].clone(),
            verts[0][2].clone(),
        ];
        for v in &verts {
            for k in 0..3 {
                if v[k] < bbox[k] {
                    bbox[k] = v[k].clone();
                }
                if v[k] > bbox[k + 3] {
                    bbox[k + 3] = v[k].clone();
                }
            }
        }
        Some(Piece {
            verts,
            planes,
            edges,
            bbox,
        })
    }

    /// Whether the homogeneous point `c / w` (`w > 0`) is in the closed piece.
    fn contains(&self, c: &V3, w: &BigInt) -> bool {
        self.planes
            .iter()
            .all(|(n, h)| !(dot(n, c) - h * w).is_positive())
    }

    fn touches(&self, o: &Piece) -> bool {
        (0..3).all(|k| self.bbox[k] <= o.bbox[k + 3] && o.bbox[k] <= self.bbox[k + 3])
    }
}

/// A homogeneous point `c / w`, `w > 0`, in lowest terms.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct HPoint {
    c: V3,
    w: BigInt,
}

impl HPoint {
    fn new(mut c: V3, mut w: BigInt) -> HPoint {
        if w.is_negative() {
            w = -w;
            c = [-&c[0], -&c[1], -&c[2]];
        }
        let g = crate::exact::num::gcd_big(&w, &content(&c));
        if !g.is_one() && !g.is_zero() {
            c = [&c[0] / &g, &c[1] / &g, &c[2] / &g];
            w /= &g;
        }
        HPoint { c, w }
    }

    /// The homogeneous form of a rational point.
    fn from_rational(p: &[BigRational; 3]) -> HPoint {
        let den = p.iter().fold(BigInt::one(), |d, x| {
            num_integer::Integer::lcm(&d, x.denom())
        });
        let c = [0, 1, 2].map(|k| p[k].numer() * (&den / p[k].denom()));
        HPoint::new(c, den)
    }

    fn rational(&self) -> [BigRational; 3] {
        [0, 1, 2].map(|k| BigRational::new(self.c[k].clone(), self.w.clone()))
    }
}

/// The candidates for the vertices of `P ∩ Q` that lie in both pieces (deduplicated).
fn contact_points(p: &Piece, q: &Piece) -> Vec<HPoint> {
    let one = BigInt::one();
    let mut out: Vec<HPoint> = Vec::new();
    for v in &p.verts {
        if q.contains(v, &one) {
            out.push(HPoint::new(v.clone(), one.clone()));
        }
    }
    for v in &q.verts {
        if p.contains(v, &one) {
            out.push(HPoint::new(v.clone(), one.clone()));
        }
    }
    // an edge of one piece crossing a facet plane of the other
    for (a, b) in [(p, q), (q, p)] {
        for &(i, j) in &a.edges {
            let (x, y) = (&a.verts[i], &a.verts[j]);
            for (n, h) in &b.planes {
                let sx = dot(n, x) - h;
                let sy = dot(n, y) - h;
                if sx.is_zero() || sy.is_zero() || sx.is_positive() == sy.is_positive() {
                    continue;
                }
                // x + t(y − x) with t = sx / (sx − sy)
                let c = [0, 1, 2].map(|k| &sx * &y[k] - &sy * &x[k]);
                let w = &sx - &sy;
                let hp = HPoint::new(c, w);
                if b.contains(&hp.c, &hp.w) {
                    out.push(hp);
                }
            }
        }
    }
    // two coplanar, non-parallel edges crossing
    for &(i, j) in &p.edges {
        let (a, b) = (&p.verts[i], &p.verts[j]);
        let e1 = sub(b, a);
        for &(k, l) in &q.edges {
            let (c, d) = (&q.verts[k], &q.verts[l]);
            let e2 = sub(d, c);
            let n = cross(&e1, &e2);
            if is_zero(&n) {
                continue;
            }
            let w0 = sub(c, a);
            if !dot(&w0, &n).is_zero() {
                continue;
            }
            // a + s·e1 with s = ((c − a) × e2)·n / |n|²
            let s = dot(&cross(&w0, &e2), &n);
            let w = dot(&n, &n);
            let cc = [0, 1, 2].map(|m| &w * &a[m] + &s * &e1[m]);
            let hp = HPoint::new(cc, w);
            if p.contains(&hp.c, &hp.w) && q.contains(&hp.c, &hp.w) {
                out.push(hp);
            }
        }
    }
    out.sort();
    out.dedup();
    out
}

fn rsub(a: &[BigRational; 3], b: &[BigRational; 3]) -> [BigRational; 3] {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}

fn rdot(a: &[BigRational; 3], b: &[BigRational; 3]) -> BigRational {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

/// The vertices of the convex hull of a contact set of dimension ≤ 2 (`None` if the points
/// span a solid: the pieces overlap).
fn contact_vertices(pts: &[HPoint]) -> Option<Vec<[BigRational; 3]>> {
    let r: Vec<[BigRational; 3]> = pts.iter().map(HPoint::rational).collect();
    coplanar_hull(&r)
}

/// The vertices of the convex hull of nonempty rational points of one plane of R³: the point,
/// the two ends of a segment, or a polygon (cyclic order, no collinear vertices). `None` if
/// the points are not coplanar.
pub(crate) fn coplanar_hull(r: &[[BigRational; 3]]) -> Option<Vec<[BigRational; 3]>> {
    let o = &r[0];
    let Some(k) = (1..r.len()).find(|&k| r[k] != *o) else {
        return Some(vec![o.clone()]);
    };
    let u = rsub(&r[k], o);
    let normal = (1..r.len())
        .map(|m| cross_rational(&u, &rsub(&r[m], o)))
        .find(|c| c.iter().any(|x| !x.is_zero()));
    let Some(normal) = normal else {
        // collinear: the two extreme points
        let key = |p: &[BigRational; 3]| rdot(&rsub(p, o), &u);
        let lo = r.iter().min_by(|a, b| key(a).cmp(&key(b)))?.clone();
        let hi = r.iter().max_by(|a, b| key(a).cmp(&key(b)))?.clone();
        return Some(vec![lo, hi]);
    };
    if r.iter().any(|p| !rdot(&rsub(p, o), &normal).is_zero()) {
        return None;
    }
    // planar hull: project by dropping the coordinate where the normal is largest
    let drop = (0..3)
        .max_by(|&a, &b| normal[a].abs().cmp(&normal[b].abs()))
        .expect("three coordinates");
    let (x, y) = match drop {
        0 => (1, 2),
        1 => (2, 0),
        _ => (0, 1),
    };
    let mut idx: Vec<usize> = (0..r.len()).collect();
    idx.sort_by(|&a, &b| (&r[a][x], &r[a][y]).cmp(&(&r[b][x], &r[b][y])));
    idx.dedup_by(|a, b| r[*a] == r[*b]);
    let turn = |a: usize, b: usize, c: usize| {
        (&r[b][x] - &r[a][x]) * (&r[c][y] - &r[a][y])
            - (&r[b][y] - &r[a][y]) * (&r[c][x] - &r[a][x])
    };
    let mut hull: Vec<usize> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let seq: Vec<usize> = if pass == 0 {
            idx.clone()
        } else {
            idx.iter().rev().copied().collect()
        };
        for &p in &seq {
            while hull.len() >= start + 2
                && !turn(hull[hull.len() - 2], hull[hull.len() - 1], p).is_positive()
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    Some(hull.into_iter().map(|i| r[i].clone()).collect())
}

/// The exact contacts of a polyhedral assembly, as a contact model with the same parts.
///
/// Each touching pair of convex pieces gives one contact, or one `any_of` per vertex of its
/// contact set (see the module documentation for which and why); coordinates are the
/// assembly's exact rationals, normals primitive integer vectors.
///
/// ```
/// use apart::contact::polyhedral_contacts;
/// use apart::io::assembly3_from_json;
/// // a unit cube on a 2x2x1 slab: one face-face contact, a square of four points, normal +z
/// let doc = serde_json::from_str(r#"{"parts": [
///   {"name": "slab", "pieces": [{"vertices": [[0,0,0],[2,0,0],[0,2,0],[2,2,0],[0,0,1],[2,0,1],[0,2,1],[2,2,1]]}]},
///   {"name": "cube", "pieces": [{"vertices": [[0,0,1],[1,0,1],[0,1,1],[1,1,1],[0,0,2],[1,0,2],[0,1,2],[1,1,2]]}]}]}"#).unwrap();
/// let asm = assembly3_from_json(&doc).unwrap();
/// let m = polyhedral_contacts(&asm).unwrap();
/// assert_eq!(m.contacts.len(), 1);
/// assert_eq!(m.rows().rows.len(), 4);
/// ```
pub fn polyhedral_contacts(asm: &Assembly3) -> Result<ContactModel, PolyhedralContactError> {
    let den = asm.grid.denominator.clone();
    let mut pieces: Vec<Vec<Piece>> = Vec::with_capacity(asm.parts.len());
    for part in &asm.parts {
        let mut ps = Vec::new();
        for (k, v) in part.pieces.iter().enumerate() {
            ps.push(
                Piece::new(v).ok_or_else(|| PolyhedralContactError::FlatPiece {
                    part: part.name.clone(),
                    piece: part.piece_names.get(k).cloned().unwrap_or_default(),
                })?,
            );
        }
        pieces.push(ps);
    }
    let scale = |p: &[BigRational; 3]| -> Vec<BigRational> {
        p.iter()
            .map(|x| x / BigRational::from_integer(den.clone()))
            .collect()
    };
    let ratn = |m: &[BigInt]| -> Vec<BigRational> {
        m.iter()
            .map(|x| BigRational::from_integer(x.clone()))
            .collect()
    };
    let mut contacts = Vec::new();
    let n = asm.parts.len();
    for i in 0..n {
        for j in i + 1..n {
            // the touching piece pairs of parts i and j, and the contact points where the
            // parts' contact is built from every piece pair there (crate::contact::local)
            let mut pairs: Vec<(usize, usize, BlockedCone)> = Vec::new();
            let mut local: Vec<HPoint> = Vec::new();
            for (a, p) in pieces[i].iter().enumerate() {
                for (b, q) in pieces[j].iter().enumerate() {
                    if !p.touches(q) {
                        continue;
                    }
                    let pts = contact_points(p, q);
                    let Some(first) = pts.first() else { continue };
                    let overlap = || PolyhedralContactError::Overlap {
                        parts: [asm.parts[i].name.clone(), asm.parts[j].name.clone()],
                        pieces: [
                            asm.parts[i].piece_names.get(a).cloned().unwrap_or_default(),
                            asm.parts[j].piece_names.get(b).cloned().unwrap_or_default(),
                        ],
                    };
                    let moving: Vec<Vec<BigInt>> = p.verts.iter().map(|v| v.to_vec()).collect();
                    let fixed: Vec<Vec<BigInt>> = q.verts.iter().map(|v| v.to_vec()).collect();
                    let cone =
                        BlockedCone::new(blocked_generators(&moving, &fixed, &first.c, &first.w))
                            .ok_or_else(overlap)?;
                    let verts = contact_vertices(&pts).ok_or_else(overlap)?;
                    if cone.is_half_space() {
                        let normal = ratn(&cone.facets[0]);
                        let points: Vec<Vec<BigRational>> = verts.iter().map(scale).collect();
                        contacts.push(if points.len() == 1 {
                            Contact::Point {
                                parts: [i, j],
                                point: points[0].clone(),
                                normal,
                            }
                        } else {
                            Contact::Polygon {
                                parts: [i, j],
                                points,
                                normal,
                            }
                        });
                    } else {
                        local.extend(verts.iter().map(HPoint::from_rational));
                    }
                    pairs.push((a, b, cone));
                }
            }
            local.sort();
            local.dedup();
            for x in &local {
                let cones: Vec<&BlockedCone> = pairs
                    .iter()
                    .filter(|(a, b, _)| {
                        pieces[i][*a].contains(&x.c, &x.w) && pieces[j][*b].contains(&x.c, &x.w)
                    })
                    .map(|(_, _, c)| c)
                    .collect();
                contacts.extend(point_contacts([i, j], &scale(&x.rational()), &cones));
            }
        }
    }
    Ok(ContactModel::new(
        asm.name.clone(),
        3,
        asm.names(),
        contacts,
    )?)
}
