//! A brute-force oracle for single-translation partitioning of planar assemblies,
//! written independently of the planner.
//!
//! It uses nothing of `apart::plan`, `apart::arrangement`, `apart::blocking`, no Minkowski
//! difference, no blocked arc, no arrangement of S¹, no blocking graph: only exact integer
//! arithmetic (`BigInt`, from `BigRational` inputs) and the separating-axis theorem.
//!
//! **Input.** For every part, convex polygons with disjoint interiors whose union is the
//! part: the generator's own cells (unit squares, grid triangles, rectangles —
//! [`apart::families::Generated::pieces`]), *not* the decomposition `Assembly2` stores. The
//! planner triangulates and merges the outline polygons itself (ear clipping, Hertel–
//! Mehlhorn); the oracle never sees that decomposition, so a bug there (or in outline
//! normalisation) shows up as a disagreement instead of being shared. The union of the
//! cells is the part, and interiors of unions behave as follows: for parts `A = ⋃ A_k` and
//! `B = ⋃ B_l`, `int(A + v) ∩ int(B) ≠ ∅` iff `int(A_k + v) ∩ int(B_l) ≠ ∅` for some `k, l`
//! (an open set meeting `int(A + v)` contains a ball; the cell boundaries have measure zero,
//! so the ball meets some `int(A_k + v)`, and the same again for `B`). Hence any convex
//! decomposition gives the same answers.
//!
//! **Blocking.** Translating `S` to infinity along `d` is blocked by a part `Q` outside `S`
//! iff `int(P + [0, ∞)·d) ∩ int(Q) ≠ ∅` for a cell `P` of `S` and a cell `Q` (see
//! [`swept_meets`] for the proof of the test).
//!
//! **Directions.** Candidates are every vector `q − p` between vertices of cells of
//! different parts and every cell edge direction, both signs, made primitive and sorted
//! exactly by angle ([`angle_cmp`]), plus one direction strictly inside each open arc
//! between consecutive candidates. Whether a cell pair is blocked changes only at
//! directions of vertex differences (a tangent from the origin to `Q ⊖ P` passes through a
//! vertex `q − p`) and at edge directions (when `P` and `Q` touch, the boundary of the
//! blocked set runs along an edge); so the blocking relation is constant on each open arc
//! between consecutive candidates, and the candidates with the midpoints see every
//! blocking relation that occurs on S¹.

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;
use std::collections::BTreeSet;

/// An exact point or vector on the oracle's integer grid.
pub type V = [BigInt; 2];

fn sub(a: &V, b: &V) -> V {
    [&a[0] - &b[0], &a[1] - &b[1]]
}

fn dot(a: &V, b: &V) -> BigInt {
    &a[0] * &b[0] + &a[1] * &b[1]
}

fn cross(a: &V, b: &V) -> BigInt {
    &a[0] * &b[1] - &a[1] * &b[0]
}

fn perp(a: &V) -> V {
    [-&a[1], a[0].clone()]
}

fn neg(a: &V) -> V {
    [-&a[0], -&a[1]]
}

/// The primitive integer vector of the direction of `v ≠ 0`.
pub fn primitive(v: &V) -> V {
    let g = v[0].gcd(&v[1]);
    [&v[0] / &g, &v[1] / &g]
}

/// `true` for directions of angle in `[0, π)`.
fn upper(v: &V) -> bool {
    v[1].is_positive() || (v[1].is_zero() && v[0].is_positive())
}

/// Counter-clockwise angular order of nonzero vectors, from the direction `+x` (inclusive).
pub fn angle_cmp(a: &V, b: &V) -> Ordering {
    match (upper(a), upper(b)) {
        (true, false) => Ordering::Less,
        (false, true) => Ordering::Greater,
        _ => BigInt::zero().cmp(&cross(a, b)),
    }
}

/// Whether `d` lies on the closed arc running counter-clockwise from `from` to `to`
/// (`from == to` as directions: that one direction).
pub fn on_closed_arc(from: &V, to: &V, d: &V) -> bool {
    // angle from `from`, in [0, 2π), compared through `angle_cmp` on rotated frames:
    // d is on the arc iff angle(from → d) ≤ angle(from → to)
    let rel = |x: &V| -> V {
        // coordinates of x in the frame whose +x axis is `from` (scaled by |from|²)
        [dot(from, x), cross(from, x)]
    };
    angle_cmp(&rel(d), &rel(to)) != Ordering::Greater
}

/// Whether two nonzero vectors have the same direction.
pub fn same_direction(a: &V, b: &V) -> bool {
    cross(a, b).is_zero() && dot(a, b).is_positive()
}

/// A direction strictly inside the open arc counter-clockwise from `a` to `b`
/// (`a`, `b` distinct directions; when they are equal, the arc is all of S¹ but `a`).
pub fn inside(a: &V, b: &V) -> V {
    let c = cross(a, b);
    if same_direction(a, b) {
        neg(a)
    } else if c.is_positive() {
        primitive(&[&a[0] + &b[0], &a[1] + &b[1]]) // angle < π: a positive combination
    } else if c.is_negative() {
        primitive(&neg(&[&a[0] + &b[0], &a[1] + &b[1]])) // angle > π
    } else {
        primitive(&perp(a)) // antipodal: a quarter turn
    }
}

/// One convex cell, its vertices on the oracle's grid (orientation irrelevant).
#[derive(Clone, Debug)]
struct Cell {
    part: usize,
    verts: Vec<V>,
}

/// Whether `P` swept to infinity along `d` meets `Q` in interior points:
/// `int(P + [0, ∞)·d) ∩ int(Q) ≠ ∅`, for convex polygons `P`, `Q` with nonempty interiors.
///
/// Proof of the test. Let `S = P + [0, ∞)·d`, a closed convex polyhedral set.
/// (⇐, a certificate) If some `n ≠ 0` has `n·d ≤ 0` and `max_P n·x ≤ min_Q n·x =: c`, then
/// every point `p + t·d` of `S` has `n·(p + t·d) ≤ n·p ≤ c` (`t ≥ 0`, `n·d ≤ 0`) and `Q`
/// lies in `n·x ≥ c`; the interiors lie in the disjoint open half-planes `n·x < c` and
/// `n·x > c`, so they do not meet.
/// (⇒, completeness of the candidates) If the interiors are disjoint, `0 ∉ int(K)` for
/// `K = Q − S = Q ⊕ (−P) ⊕ (−[0, ∞)·d)`, a closed polyhedral convex set with nonempty
/// interior, which is the intersection of the half-planes `m·x ≤ h_m` of its edges. As
/// `0 ∉ int(K)`, one of them has `h_m ≤ 0`. An edge of a Minkowski sum in outer direction
/// `m` is the sum of the faces of the summands in direction `m`, and one of those must be
/// an edge: so `m` is ± an edge normal of `Q`, of `P`, or `±perp(d)` (the ray's face in
/// direction `m` is the whole ray only when `m ⊥ d`). Now
/// `h_m = max_Q m·x + max_P (−m·x) + sup_{t ≥ 0} (−t·m·d)`, finite only if `m·d ≥ 0`, and then
/// the last term is 0. With `n = −m`: `n·d ≤ 0` and `max_P n·x − min_Q n·x = h_m ≤ 0`.
/// So trying both signs of every edge normal of `P` and `Q` and of `perp(d)`, keeping those
/// with `n·d ≤ 0`, finds a certificate whenever one exists.
///
/// Complexity: O((|P| + |Q|)²).
fn swept_meets(p: &[V], q: &[V], d: &V) -> bool {
    let mut normals: Vec<V> = Vec::new();
    for poly in [p, q] {
        for k in 0..poly.len() {
            let e = sub(&poly[(k + 1) % poly.len()], &poly[k]);
            normals.push(perp(&e));
            normals.push(neg(&perp(&e)));
        }
    }
    normals.push(perp(d));
    normals.push(neg(&perp(d)));
    !normals.iter().any(|n| separates(n, p, q, d))
}

/// `n·d ≤ 0` and `max_P n·x ≤ min_Q n·x`.
fn separates(n: &V, p: &[V], q: &[V], d: &V) -> bool {
    if dot(n, d).is_positive() {
        return false;
    }
    let maxp = p.iter().map(|x| dot(n, x)).max().expect("nonempty");
    let minq = q.iter().map(|x| dot(n, x)).min().expect("nonempty");
    maxp <= minq
}

/// The brute-force oracle of one assembly: candidate directions and the blocking relation at
/// each.
pub struct Oracle {
    n: usize,
    cells: Vec<Cell>,
    /// Both signs of every cell edge normal, primitive, distinct.
    normals: Vec<V>,
    /// For every ordered pair of cells `(a, b)` of different parts (index `a·cells + b`), the
    /// normals `n` (bits into `normals`) with `max_a n·x ≤ min_b n·x`: the certificates of
    /// [`swept_meets`] that do not depend on the direction except through the sign of `n·d`.
    /// (Normals of all cells are tried, a superset of those of `a` and `b`: every accepted
    /// certificate is still a valid one, and the needed ones are among them.)
    static_certificates: Vec<Vec<u64>>,
    /// Candidate directions and midpoints, sorted counter-clockwise from `+x`.
    pub directions: Vec<V>,
    /// `blocked[k][i]`: bit `j` set when part `i` translating along `directions[k]` (part `j`
    /// fixed) is blocked by `j`.
    blocked: Vec<Vec<u64>>,
}

impl Oracle {
    /// The oracle of an assembly given by the convex cells of every part (`[part][cell][vertex]`).
    /// At most 64 parts.
    pub fn new(parts: &[Vec<Vec<[BigRational; 2]>>]) -> Oracle {
        let n = parts.len();
        assert!(n <= 64, "the oracle handles at most 64 parts");
        // one integer grid: multiply by the lcm of all denominators
        let mut den = BigInt::one();
        for c in parts.iter().flatten().flatten().flatten() {
            den = den.lcm(c.denom());
        }
        let int = |x: &BigRational| -> BigInt { x.numer() * (&den / x.denom()) };
        let mut cells: Vec<Cell> = Vec::new();
        for (part, cs) in parts.iter().enumerate() {
            for c in cs {
                cells.push(Cell {
                    part,
                    verts: c.iter().map(|[x, y]| [int(x), int(y)]).collect(),
                });
            }
        }
        // candidates: vertex differences between parts, edge directions, both signs
        let mut part_verts: Vec<BTreeSet<V>> = vec![BTreeSet::new(); n];
        for c in &cells {
            part_verts[c.part].extend(c.verts.iter().cloned());
        }
        let mut cand: BTreeSet<V> = BTreeSet::new();
        for (i, vi) in part_verts.iter().enumerate() {
            for (j, vj) in part_verts.iter().enumerate() {
                if i == j {
                    continue;
                }
                for p in vi {
                    for q in vj {
                        let v = sub(q, p);
                        if !(v[0].is_zero() && v[1].is_zero()) {
                            cand.insert(primitive(&v));
                        }
                    }
                }
            }
        }
        let mut normals: BTreeSet<V> = BTreeSet::new();
        for c in &cells {
            for k in 0..c.verts.len() {
                let e = primitive(&sub(&c.verts[(k + 1) % c.verts.len()], &c.verts[k]));
                cand.insert(e.clone());
                cand.insert(neg(&e));
                normals.insert(perp(&e));
                normals.insert(neg(&perp(&e)));
            }
        }
        let mut cand: Vec<V> = cand.into_iter().collect();
        cand.sort_by(angle_cmp); // primitive vectors: equal directions are equal vectors
        let mut directions = Vec::with_capacity(2 * cand.len());
        for k in 0..cand.len() {
            directions.push(cand[k].clone());
            directions.push(inside(&cand[k], &cand[(k + 1) % cand.len()]));
        }
        if directions.is_empty() {
            directions.push([BigInt::one(), BigInt::zero()]);
        }
        let normals: Vec<V> = normals.into_iter().collect();
        let words = normals.len().div_ceil(64).max(1);
        let m = cells.len();
        let mut static_certificates = vec![Vec::new(); m * m];
        for (a, ca) in cells.iter().enumerate() {
            for (b, cb) in cells.iter().enumerate() {
                if ca.part == cb.part {
                    continue;
                }
                let mut bits = vec![0u64; words];
                for (k, nk) in normals.iter().enumerate() {
                    let maxa = ca.verts.iter().map(|x| dot(nk, x)).max().expect("cell");
                    let minb = cb.verts.iter().map(|x| dot(nk, x)).min().expect("cell");
                    if maxa <= minb {
                        bits[k / 64] |= 1 << (k % 64);
                    }
                }
                static_certificates[a * m + b] = bits;
            }
        }
        let mut o = Oracle {
            n,
            cells,
            normals,
            static_certificates,
            directions,
            blocked: Vec::new(),
        };
        o.blocked = o.directions.iter().map(|d| o.blocking_at(d)).collect();
        o
    }

    /// `result[i]`: bit `j` set when part `i` moving along `d` is blocked by part `j`.
    ///
    /// The separating-axis test of [`swept_meets`], organised so that one direction costs a
    /// projection of every cell on `perp(d)` and one sign per normal: a certificate from a
    /// cell edge depends on `d` only through the sign of `n·d`. The cross-check against
    /// [`swept_meets`] itself is the test `fast_blocking_is_the_direct_test`.
    pub fn blocking_at(&self, d: &V) -> Vec<u64> {
        let mut out = vec![0u64; self.n];
        let pd = perp(d);
        let proj: Vec<(BigInt, BigInt)> = self
            .cells
            .iter()
            .map(|c| {
                let v: Vec<BigInt> = c.verts.iter().map(|x| dot(&pd, x)).collect();
                (
                    v.iter().min().expect("cell").clone(),
                    v.iter().max().expect("cell").clone(),
                )
            })
            .collect();
        let words = self.normals.len().div_ceil(64).max(1);
        let mut allowed = vec![0u64; words]; // normals with n·d ≤ 0
        for (k, nk) in self.normals.iter().enumerate() {
            if !dot(nk, d).is_positive() {
                allowed[k / 64] |= 1 << (k % 64);
            }
        }
        let m = self.cells.len();
        for (a, ca) in self.cells.iter().enumerate() {
            for (b, cb) in self.cells.iter().enumerate() {
                if ca.part == cb.part || out[ca.part] >> cb.part & 1 == 1 {
                    continue;
                }
                // certificate along ±perp(d): projections overlapping at most in a point
                let (pa, pb) = (&proj[a], &proj[b]);
                if pa.1 <= pb.0 || pb.1 <= pa.0 {
                    continue;
                }
                // certificates along edge normals of either cell
                let cert = &self.static_certificates[a * m + b];
                if cert.iter().zip(&allowed).any(|(c, ok)| c & ok != 0) {
                    continue;
                }
                out[ca.part] |= 1 << cb.part;
            }
        }
        out
    }

    /// The same relation from [`swept_meets`] directly, cell pair by cell pair.
    pub fn blocking_at_directly(&self, d: &V) -> Vec<u64> {
        let mut out = vec![0u64; self.n];
        for ca in &self.cells {
            for cb in &self.cells {
                if ca.part != cb.part && swept_meets(&ca.verts, &cb.verts, d) {
                    out[ca.part] |= 1 << cb.part;
                }
            }
        }
        out
    }

    fn free_mask(blocked: &[u64], moving: u64, rest: u64) -> bool {
        (0..blocked.len()).all(|i| moving >> i & 1 == 0 || blocked[i] & rest == 0)
    }

    /// Whether the parts of `moving` (a bit mask) translate to infinity along candidate
    /// direction `k` without their interiors meeting those of `rest`.
    pub fn free_at_index(&self, moving: u64, rest: u64, k: usize) -> bool {
        Self::free_mask(&self.blocked[k], moving, rest)
    }

    /// The same along any direction `d ≠ 0`.
    pub fn free_along(&self, moving: u64, rest: u64, d: &V) -> bool {
        Self::free_mask(&self.blocking_at(d), moving, rest)
    }

    /// Every split `{S, A ∖ S}` that some direction separates (one side translating to
    /// infinity along it), each identified by the side `S` not containing part 0, as a bit
    /// mask. Exhaustive: every subset, every candidate direction.
    ///
    /// Complexity: O(2ⁿ · n) per candidate direction.
    pub fn splits(&self) -> BTreeSet<u64> {
        let all: u64 = if self.n == 64 {
            u64::MAX
        } else {
            (1 << self.n) - 1
        };
        let mut out = BTreeSet::new();
        // S ranges over the nonempty subsets of parts 1..n
        let mut s: u64 = 2;
        while s & all == s && s != 0 {
            let t = all & !s;
            if (0..self.blocked.len()).any(|k| {
                Self::free_mask(&self.blocked[k], s, t) || Self::free_mask(&self.blocked[k], t, s)
            }) {
                out.insert(s);
            }
            s += 2;
        }
        out
    }
}

/// Every proposition about the oracle is checked on hand-made cases with known answers,
/// so the oracle itself can fail.
#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: i64, y: i64) -> V {
        [BigInt::from(x), BigInt::from(y)]
    }

    fn r(x: i64) -> BigRational {
        BigRational::from_integer(x.into())
    }

    fn square(x: i64, y: i64, w: i64, h: i64) -> Vec<[BigRational; 2]> {
        vec![
            [r(x), r(y)],
            [r(x + w), r(y)],
            [r(x + w), r(y + h)],
            [r(x), r(y + h)],
        ]
    }

    fn verts(c: &[[BigRational; 2]]) -> Vec<V> {
        c.iter()
            .map(|[x, y]| [x.numer().clone(), y.numer().clone()])
            .collect()
    }

    #[test]
    fn angular_order_and_arcs() {
        let d = [
            v(1, 0),
            v(3, 1),
            v(0, 2),
            v(-1, 0),
            v(-1, -5),
            v(0, -1),
            v(4, -1),
        ];
        for (i, a) in d.iter().enumerate() {
            for (j, b) in d.iter().enumerate() {
                assert_eq!(angle_cmp(a, b), i.cmp(&j), "{a:?} {b:?}");
            }
        }
        assert!(on_closed_arc(&v(1, 0), &v(-1, 0), &v(0, 1)));
        assert!(on_closed_arc(&v(1, 0), &v(-1, 0), &v(-2, 0)));
        assert!(!on_closed_arc(&v(1, 0), &v(-1, 0), &v(0, -1)));
        assert!(on_closed_arc(&v(0, 1), &v(1, 0), &v(0, -1))); // 3π/2
        assert!(!on_closed_arc(&v(0, 1), &v(1, 0), &v(1, 1)));
        assert!(on_closed_arc(&v(2, 2), &v(1, 1), &v(1, 1))); // a single direction
        assert!(!on_closed_arc(&v(2, 2), &v(1, 1), &v(1, 2)));
        for (a, b) in [(v(1, 0), v(0, 1)), (v(0, 1), v(1, 0)), (v(1, 0), v(-1, 0))] {
            let m = inside(&a, &b);
            assert!(
                on_closed_arc(&a, &b, &m) && !same_direction(&m, &a) && !same_direction(&m, &b)
            );
        }
        assert!(same_direction(&inside(&v(1, 1), &v(2, 2)), &v(-1, -1)));
    }

    #[test]
    fn sweep_needs_the_normal_of_the_direction() {
        // the unit square sweeping along (1, 1) passes a square whose corner (3, 2) lies on
        // the strip's edge: only the normal (1, -1) of the direction certifies it
        let p = verts(&square(0, 0, 1, 1));
        let q = verts(&square(3, 1, 1, 1));
        assert!(!swept_meets(&p, &q, &v(1, 1)));
        let edge_normals_only = [v(1, 0), v(-1, 0), v(0, 1), v(0, -1)];
        assert!(
            !edge_normals_only
                .iter()
                .any(|n| separates(n, &p, &q, &v(1, 1)))
        );
        // slightly steeper: the strip's edge cuts into it
        assert!(swept_meets(&p, &q, &v(3, 2)));
        // a wall in front is hit, one behind is not, one touched is slid along
        let wall = verts(&square(2, -5, 1, 10));
        assert!(swept_meets(&p, &wall, &v(1, 0)));
        assert!(!swept_meets(&p, &wall, &v(-1, 0)));
        let touching = verts(&square(1, 0, 1, 1));
        assert!(!swept_meets(&p, &touching, &v(0, 1)));
        assert!(swept_meets(&p, &touching, &v(1, 7)));
    }

    #[test]
    fn fast_blocking_is_the_direct_test() {
        use apart::families::{Family, Placement, SplitMix64, random_assembly};
        for (k, family) in Family::ALL.into_iter().enumerate() {
            let mut rng = SplitMix64::new(k as u64);
            let g = random_assembly(family, 4, 100 + k as u64).placed(&Placement::random(
                &mut rng,
                k % 2 == 1,
                false,
            ));
            let o = Oracle::new(&g.pieces);
            for d in &o.directions {
                assert_eq!(
                    o.blocking_at(d),
                    o.blocking_at_directly(d),
                    "{} {d:?}",
                    g.name
                );
            }
        }
    }

    #[test]
    fn tight_slot_has_one_free_direction() {
        // a peg in a slot: a U-shaped holder of three rectangles as one part
        let holder = vec![square(0, 0, 3, 1), square(0, 1, 1, 2), square(2, 1, 1, 2)];
        let peg = vec![square(1, 1, 1, 3)];
        let o = Oracle::new(&[holder, peg]);
        assert_eq!(o.splits(), BTreeSet::from([0b10]));
        let free: Vec<&V> = (0..o.directions.len())
            .filter(|&k| o.free_at_index(0b10, 0b01, k))
            .map(|k| &o.directions[k])
            .collect();
        assert_eq!(free, vec![&v(0, 1)]);
        assert!(o.free_along(0b01, 0b10, &v(0, -1)));
        assert!(!o.free_along(0b01, 0b10, &v(1, -100)));
    }

    #[test]
    fn stack_of_boxes() {
        // base, middle, top: {top}, {middle, top} free upwards; {middle} only sideways
        let o = Oracle::new(&[
            vec![square(0, 0, 4, 1)],
            vec![square(0, 1, 4, 1)],
            vec![square(0, 2, 4, 1)],
        ]);
        assert_eq!(o.splits(), BTreeSet::from([0b010, 0b100, 0b110]));
        let free: Vec<&V> = (0..o.directions.len())
            .filter(|&k| o.free_at_index(0b010, 0b101, k))
            .map(|k| &o.directions[k])
            .collect();
        assert_eq!(free, vec![&v(1, 0), &v(-1, 0)]);
        // interlocked: B's stem sits in a unit slot of A (free only upwards) and B's top
        // bar is hooked under A's overhang
        let cells = |c: &[(i64, i64)]| c.iter().map(|&(x, y)| square(x, y, 1, 1)).collect();
        let a = cells(&[
            (0, 0),
            (1, 0),
            (2, 0),
            (0, 1),
            (2, 1),
            (2, 2),
            (2, 3),
            (1, 3),
        ]);
        let b = cells(&[(1, 1), (0, 2), (1, 2)]);
        let o = Oracle::new(&[a, b]);
        assert_eq!(o.splits(), BTreeSet::new());
    }
}
