//! Merging a part's convex pieces into fewer convex pieces, exactly: voxels into boxes, and
//! any two pieces sharing a facet whose union is convex.
//!
//! Latombe, Wilson & Cazals (`002`, §7) take a polyhedral part as a union of convex pieces,
//! and Wilson et al.'s single-translation algorithm (`000`, §5) pays for every pair of pieces
//! of two parts. The blocked set of a pair of parts is a property of the two point sets, not
//! of how they are cut: `P + t·d` and `Q` have interiors that meet iff some piece of each
//! does (the open intersection of the interiors avoids the finitely many piece boundaries,
//! which are nowhere dense, so it holds a point interior to a piece of each). Any other
//! decomposition of the same part into convex solids therefore gives the same blocked sets,
//! and the union of two pieces may replace them exactly when it is convex.
//!
//! [`merge_pieces`] does, in order:
//! 1. drops repeated pieces (equal vertex sets);
//! 2. *boxes* (axis-aligned, the common case of voxels): the union of two boxes is convex iff
//!    it is a box iff they have the same extent on two axes and touching or overlapping
//!    extents on the third; passes along each axis merge such runs until none is left,
//!    for every order of the axes, keeping the fewest boxes;
//! 3. *other pieces* (when a part has any): two pieces whose facets lie on one plane with
//!    opposite outward normals are separated by it (interiors disjoint), so their union is
//!    convex iff `vol(hull(P ∪ Q)) = vol(P) + vol(Q)` (the union is closed and inside the
//!    hull; a non-empty open part of the hull outside it would have positive volume). Volumes
//!    are exact (six times the volume, an integer, from the exact hull [`super::Hull`]);
//!    merged pieces are tried again, greedily, at most [`MAX_GENERAL_TESTS`] tests per part.
//!
//! The result covers the same point set with convex pieces, so every blocked set, and so
//! every answer, is unchanged.

use super::hull::Hull;
use crate::exact::{Kernel3, fits_exact_i64};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use std::collections::{HashMap, HashSet};

/// A convex piece: the vertices of its hull, in grid integers.
pub type Piece = Vec<[BigInt; 3]>;

/// The most union tests of step 3 per part (each an exact hull of two pieces).
pub const MAX_GENERAL_TESTS: usize = 4096;

/// What [`merge_pieces`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MergeCounts {
    /// Pieces given.
    pub before: usize,
    /// Pieces returned.
    pub after: usize,
    /// Repeated pieces dropped.
    pub repeated: usize,
    /// Union tests of step 3 (exact hulls).
    pub general_tests: usize,
}

/// An axis-aligned box `[lo, hi]`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
struct GBox {
    lo: [BigInt; 3],
    hi: [BigInt; 3],
}

impl GBox {
    /// The piece as a box, if its hull vertices are the eight corners of a box.
    fn of(piece: &Piece) -> Option<GBox> {
        if piece.len() != 8 {
            return None;
        }
        let lo: [BigInt; 3] = [0, 1, 2].map(|t| piece.iter().map(|p| &p[t]).min().unwrap().clone());
        let hi: [BigInt; 3] = [0, 1, 2].map(|t| piece.iter().map(|p| &p[t]).max().unwrap().clone());
        let mut corners = HashSet::new();
        for p in piece {
            let mut bits = 0u8;
            for t in 0..3 {
                if p[t] == hi[t] {
                    bits |= 1 << t;
                } else if p[t] != lo[t] {
                    return None;
                }
            }
            corners.insert(bits);
        }
        (corners.len() == 8).then_some(GBox { lo, hi })
    }

    fn corners(&self) -> Piece {
        (0..8)
            .map(|k| {
                [0, 1, 2].map(|t| {
                    if k >> (2 - t) & 1 == 0 {
                        self.lo[t].clone()
                    } else {
                        self.hi[t].clone()
                    }
                })
            })
            .collect()
    }
}

/// The extent `(lo, hi)` of a piece that is an axis-aligned box (its hull vertices are the eight
/// corners of `[lo, hi]`), `None` otherwise.
///
/// ```
/// use apart::geom3::box_extent;
/// use num_bigint::BigInt;
/// let cube: Vec<[BigInt; 3]> =
///     (0..8).map(|k| [k >> 2 & 1, k >> 1 & 1, k & 1].map(BigInt::from)).collect();
/// assert_eq!(box_extent(&cube), Some(([0, 0, 0].map(BigInt::from), [1, 1, 1].map(BigInt::from))));
/// assert_eq!(box_extent(&cube[..7].to_vec()), None);
/// ```
pub fn box_extent(piece: &Piece) -> Option<([BigInt; 3], [BigInt; 3])> {
    GBox::of(piece).map(|b| (b.lo, b.hi))
}

/// One pass along axis `t`: boxes with the same extents on the other two axes and touching or
/// overlapping extents on `t` become one. Returns whether anything merged.
fn merge_along(boxes: &mut Vec<GBox>, t: usize) -> bool {
    let (u, w) = ((t + 1) % 3, (t + 2) % 3);
    let mut groups: HashMap<[&BigInt; 4], Vec<usize>> = HashMap::new();
    for (i, b) in boxes.iter().enumerate() {
        groups
            .entry([&b.lo[u], &b.hi[u], &b.lo[w], &b.hi[w]])
            .or_default()
            .push(i);
    }
    let mut keys: Vec<_> = groups.into_iter().collect();
    keys.sort();
    let mut out = Vec::with_capacity(boxes.len());
    let mut merged = false;
    for (_, mut idx) in keys {
        idx.sort_by(|&a, &b| boxes[a].lo[t].cmp(&boxes[b].lo[t]));
        let mut cur = boxes[idx[0]].clone();
        for &i in &idx[1..] {
            let b = &boxes[i];
            if b.lo[t] <= cur.hi[t] {
                if b.hi[t] > cur.hi[t] {
                    cur.hi[t] = b.hi[t].clone();
                }
                merged = true;
            } else {
                out.push(std::mem::replace(&mut cur, b.clone()));
            }
        }
        out.push(cur);
    }
    *boxes = out;
    merged
}

/// Boxes merged along the axes in `order`, cyclically, until a round of three passes merges
/// nothing.
fn merge_boxes_in(mut boxes: Vec<GBox>, order: [usize; 3]) -> Vec<GBox> {
    loop {
        let mut any = false;
        for t in order {
            any |= merge_along(&mut boxes, t);
        }
        if !any {
            break;
        }
    }
    boxes.sort();
    boxes
}

/// The fewest boxes over the six orders of the axes (ties: the first order).
fn merge_boxes(boxes: Vec<GBox>) -> Vec<GBox> {
    if boxes.len() < 2 {
        return boxes;
    }
    let mut best: Option<Vec<GBox>> = None;
    for order in [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ] {
        let m = merge_boxes_in(boxes.clone(), order);
        if best.as_ref().is_none_or(|b| m.len() < b.len()) {
            best = Some(m);
        }
    }
    best.expect("six orders")
}

/// A piece's hull data for step 3: its vertices, six times its volume and its facet planes
/// `(primitive outward normal, offset)`.
struct Solid {
    vertices: Piece,
    vol6: BigInt,
    planes: Vec<([BigInt; 3], BigInt)>,
}

fn solid_of(points: &[[BigInt; 3]]) -> Option<Solid> {
    let bits = points
        .iter()
        .flatten()
        .map(crate::exact::bits)
        .max()
        .unwrap_or(0);
    crate::with_exact_kernel!(fits_exact_i64(bits), solid_in, points)
}

fn solid_in<K: Kernel3>(points: &[[BigInt; 3]]) -> Option<Solid> {
    let zero = BigRational::zero();
    let c = |x: &BigInt| K::coord(x, &zero).expect("the kernel table's bound holds");
    let hull = Hull::<K>::new(
        points
            .iter()
            .map(|p| [c(&p[0]), c(&p[1]), c(&p[2])])
            .collect(),
    )
    .ok()?;
    let det = |a: &[BigInt; 3], b: &[BigInt; 3], d: &[BigInt; 3]| {
        &a[0] * (&b[1] * &d[2] - &b[2] * &d[1]) - &a[1] * (&b[0] * &d[2] - &b[2] * &d[0])
            + &a[2] * (&b[0] * &d[1] - &b[1] * &d[0])
    };
    let mut vol6 = BigInt::zero();
    let mut planes = Vec::with_capacity(hull.facets.len());
    for f in &hull.facets {
        let v = &f.vertices;
        for k in 1..v.len() - 1 {
            vol6 += det(&points[v[0]], &points[v[k]], &points[v[k + 1]]);
        }
        let n = K::ints3(&hull.normal(f));
        let g = n[0].gcd(&n[1]).gcd(&n[2]);
        let n = n.map(|x| x / &g);
        let p = &points[v[0]];
        let off = &n[0] * &p[0] + &n[1] * &p[1] + &n[2] * &p[2];
        planes.push((n, off));
    }
    Some(Solid {
        vertices: hull.vertices.iter().map(|&i| points[i].clone()).collect(),
        vol6: vol6.abs(),
        planes,
    })
}

/// Step 3: pieces sharing a facet plane with opposite normals, merged while their union is
/// convex (greedy, at most [`MAX_GENERAL_TESTS`] tests).
fn merge_general(pieces: Vec<Piece>, counts: &mut MergeCounts) -> Vec<Piece> {
    let mut solids: Vec<Option<Solid>> = Vec::with_capacity(pieces.len());
    let mut kept: Vec<Piece> = Vec::new();
    for p in pieces {
        match solid_of(&p) {
            Some(s) => solids.push(Some(s)),
            // a piece the hull refuses (never, for a validated part) is kept as it is
            None => kept.push(p),
        }
    }
    // plane → pieces with a facet on it (outward normal as keyed)
    let mut by_plane: HashMap<([BigInt; 3], BigInt), Vec<usize>> = HashMap::new();
    for (i, s) in solids.iter().enumerate() {
        for pl in &s.as_ref().expect("a solid").planes {
            by_plane.entry(pl.clone()).or_default().push(i);
        }
    }
    let mut queue: Vec<usize> = (0..solids.len()).rev().collect();
    let mut tried: HashSet<(usize, usize)> = HashSet::new();
    while let Some(i) = queue.pop() {
        if solids[i].is_none() {
            continue;
        }
        let mut partners: Vec<usize> = Vec::new();
        for (n, off) in &solids[i].as_ref().expect("alive").planes {
            let opposite = (n.clone().map(|x| -x), -off);
            if let Some(v) = by_plane.get(&opposite) {
                partners.extend(v.iter().copied().filter(|&j| j != i));
            }
        }
        partners.sort_unstable();
        partners.dedup();
        for j in partners {
            if counts.general_tests >= MAX_GENERAL_TESTS {
                break;
            }
            if solids[j].is_none() || !tried.insert((i.min(j), i.max(j))) {
                continue;
            }
            counts.general_tests += 1;
            let (a, b) = (
                solids[i].as_ref().expect("alive"),
                solids[j].as_ref().expect("alive"),
            );
            let mut both = a.vertices.clone();
            both.extend(b.vertices.iter().cloned());
            let Some(u) = solid_of(&both) else { continue };
            if u.vol6 != &a.vol6 + &b.vol6 {
                continue;
            }
            // the union is convex: it replaces both
            solids[i] = None;
            solids[j] = None;
            let k = solids.len();
            for pl in &u.planes {
                by_plane.entry(pl.clone()).or_default().push(k);
            }
            solids.push(Some(u));
            queue.push(k);
            break;
        }
    }
    kept.extend(solids.into_iter().flatten().map(|s| s.vertices));
    kept
}

/// A part's convex pieces merged into fewer convex pieces with the same union (see the
/// module docs), and what was done.
///
/// Complexity: O(m log m) per box pass for m boxes (a constant number of rounds in practice,
/// at most m), six orders; step 3 at most [`MAX_GENERAL_TESTS`] exact hulls of two pieces.
///
/// ```
/// use apart::geom3::merge_pieces;
/// use num_bigint::BigInt;
/// let cube = |x: i64| -> Vec<[BigInt; 3]> {
///     (0..8).map(|k| [x + (k >> 2 & 1), k >> 1 & 1, k & 1].map(BigInt::from)).collect()
/// };
/// // a row of four unit cubes is one box; a repeated cube is dropped
/// let (merged, counts) = merge_pieces(&[cube(0), cube(1), cube(2), cube(3), cube(1)]);
/// assert_eq!(merged.len(), 1);
/// assert_eq!(counts.repeated, 1);
/// // two cubes apart stay two
/// assert_eq!(merge_pieces(&[cube(0), cube(2)]).0.len(), 2);
/// ```
pub fn merge_pieces(pieces: &[Piece]) -> (Vec<Piece>, MergeCounts) {
    let mut counts = MergeCounts {
        before: pieces.len(),
        ..MergeCounts::default()
    };
    let mut seen = HashSet::new();
    let mut boxes = Vec::new();
    let mut others = Vec::new();
    for p in pieces {
        let mut key = p.clone();
        key.sort();
        if !seen.insert(key) {
            counts.repeated += 1;
            continue;
        }
        match GBox::of(p) {
            Some(b) => boxes.push(b),
            None => others.push(p.clone()),
        }
    }
    let boxes = merge_boxes(boxes);
    let out = if others.is_empty() {
        boxes.iter().map(GBox::corners).collect()
    } else {
        let mut all: Vec<Piece> = boxes.iter().map(GBox::corners).collect();
        all.extend(others);
        merge_general(all, &mut counts)
    };
    counts.after = out.len();
    (out, counts)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn b(lo: [i64; 3], hi: [i64; 3]) -> Piece {
        GBox {
            lo: lo.map(BigInt::from),
            hi: hi.map(BigInt::from),
        }
        .corners()
    }

    fn pts(v: &[[i64; 3]]) -> Piece {
        v.iter().map(|p| p.map(BigInt::from)).collect()
    }

    /// Exact membership of a point (scaled by 2, to probe cell centres) in a union of boxes.
    fn in_boxes(boxes: &[Piece], p: [i64; 3]) -> bool {
        boxes.iter().any(|q| {
            let g = GBox::of(q).unwrap();
            (0..3).all(|t| {
                BigInt::from(2) * &g.lo[t] < p[t].into()
                    && BigInt::from(p[t]) < BigInt::from(2) * &g.hi[t]
            })
        })
    }

    #[test]
    fn voxels_merge_into_boxes_covering_the_same_cells() {
        let mut rng = crate::families::SplitMix64::new(9);
        for _ in 0..30 {
            let mut cells = Vec::new();
            for x in 0..4 {
                for y in 0..4 {
                    for z in 0..3 {
                        if rng.chance(2, 3) {
                            cells.push([x, y, z]);
                        }
                    }
                }
            }
            let pieces: Vec<Piece> = cells
                .iter()
                .map(|c| b(*c, [c[0] + 1, c[1] + 1, c[2] + 1]))
                .collect();
            let (m, counts) = merge_pieces(&pieces);
            assert_eq!(counts.before, cells.len());
            assert!(m.len() <= pieces.len());
            // the same cells, each covered once (the merged boxes do not overlap)
            for x in 0..4 {
                for y in 0..4 {
                    for z in 0..3 {
                        let c = [2 * x + 1, 2 * y + 1, 2 * z + 1];
                        let covered = m
                            .iter()
                            .filter(|q| in_boxes(std::slice::from_ref(q), c))
                            .count();
                        assert_eq!(covered, usize::from(cells.contains(&[x, y, z])));
                    }
                }
            }
            // no two boxes left whose union is a box
            let boxes: Vec<GBox> = m.iter().map(|q| GBox::of(q).unwrap()).collect();
            for i in 0..boxes.len() {
                for j in i + 1..boxes.len() {
                    for t in 0..3 {
                        let (u, w) = ((t + 1) % 3, (t + 2) % 3);
                        let same = [u, w].iter().all(|&s| {
                            boxes[i].lo[s] == boxes[j].lo[s] && boxes[i].hi[s] == boxes[j].hi[s]
                        });
                        let touch =
                            boxes[i].lo[t] <= boxes[j].hi[t] && boxes[j].lo[t] <= boxes[i].hi[t];
                        assert!(!(same && touch), "{:?} {:?}", boxes[i], boxes[j]);
                    }
                }
            }
        }
        // a full 3×3×3 block is one box
        let mut block = Vec::new();
        for x in 0..3 {
            for y in 0..3 {
                for z in 0..3 {
                    block.push(b([x, y, z], [x + 1, y + 1, z + 1]));
                }
            }
        }
        assert_eq!(merge_pieces(&block).0, vec![b([0; 3], [3; 3])]);
    }

    #[test]
    fn general_pieces_merge_only_when_the_union_is_convex() {
        // two halves of a cube cut by a diagonal plane: one convex union
        let lower = pts(&[
            [0, 0, 0],
            [2, 0, 0],
            [0, 2, 0],
            [0, 0, 2],
            [2, 0, 2],
            [0, 2, 2],
        ]);
        let upper = pts(&[
            [2, 0, 0],
            [0, 2, 0],
            [2, 2, 0],
            [2, 0, 2],
            [0, 2, 2],
            [2, 2, 2],
        ]);
        let (m, counts) = merge_pieces(&[lower.clone(), upper.clone()]);
        assert_eq!(m.len(), 1);
        assert_eq!(counts.general_tests, 1);
        let mut v = m[0].clone();
        v.sort();
        assert_eq!(v, {
            let mut c = b([0; 3], [2; 3]);
            c.sort();
            c
        });
        // a tetrahedron on a cube's face: they share a plane but the union is not convex
        let cube = b([0; 3], [2; 3]);
        let tet = pts(&[[0, 0, 2], [2, 0, 2], [0, 2, 2], [0, 0, 3]]);
        let (m, counts) = merge_pieces(&[cube.clone(), tet.clone()]);
        assert_eq!(m.len(), 2);
        assert_eq!(counts.general_tests, 1);
        // a prism on top of a cube with the same square: a convex union (a taller box? no: a
        // roof), merged
        let roof = pts(&[
            [0, 0, 2],
            [2, 0, 2],
            [0, 2, 2],
            [2, 2, 2],
            [1, 0, 3],
            [1, 2, 3],
        ]);
        let (m, _) = merge_pieces(&[cube.clone(), roof]);
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].len(), 10);
        // an L of three boxes with a triangle prism: boxes merge first, the rest is kept
        let (m, _) = merge_pieces(&[
            b([0; 3], [1; 3]),
            b([1, 0, 0], [2, 1, 1]),
            b([0, 1, 0], [1, 2, 1]),
            tet,
        ]);
        assert_eq!(m.len(), 3);
    }
}
