//! An independent brute-force oracle for single translations to infinity of parts made of
//! convex pieces.
//!
//! **Independence.** This file uses only `num-bigint` / `num-rational` and apart's *input*
//! types (`PartInput3`, rational vertex lists). It does not use `apart::geom3`'s hulls or
//! blocked regions, `apart::arrangement`, `apart::blocking` or `apart::plan`: facets and
//! edges of the pieces are found here by brute force over vertex triples and pairs, and
//! blocking is decided by the separating-axis theorem, not by projecting Minkowski
//! differences onto S².
//!
//! **The predicate.** Part `i` translating to infinity along `d` (the others fixed) is blocked
//! by part `j` iff for some convex piece `P` of `i` and `Q` of `j`
//! `int(P + [0, ∞)·d) ∩ int(Q) ≠ ∅`. A subset `S` can translate along `d` iff no part of
//! `S` is blocked by a part outside `S`.
//!
//! **Why the separating-axis test below is exact and complete** (touching included).
//! Let `A = P + [0, ∞)·d` (closed, convex, unbounded) and `D = A − Q = (P − Q) + [0, ∞)·d`.
//! 1. *Reduction.* `int A` and `int Q` are nonempty open convex sets, and for convex sets
//!    with nonempty interiors `int(A − Q) = int A − int Q` (the right side is open, convex
//!    and dense in `A − Q`). So `int A ∩ int Q = ∅ ⇔ 0 ∉ int D`.
//! 2. *Facets.* `D` is a full-dimensional polyhedron, `D = {x : nₖ · x ≤ cₖ}` over its
//!    facets, and `0 ∉ int D ⇔ ∃k: cₖ ≤ 0`, i.e. some facet normal `n` has
//!    `max_{x∈D} n · x ≤ 0`. Conversely any `n ≠ 0` with `max_D n · x ≤ 0` puts `D` in a
//!    closed half-space bounded by a plane through 0, so `0 ∉ int D`. Hence: *blocked iff
//!    no candidate `n` satisfies `n · d ≤ 0` and `max_P n · p ≤ min_Q n · q`*, provided the
//!    candidates contain (positive multiples of) all facet normals of `D`. (`max_D n · x`
//!    is finite iff `n · d ≤ 0`, and then equals `max_P n·p − min_Q n·q`.) Equality — a
//!    touching contact, a face sliding along a face — is the `≤`, never a block.
//! 3. *Candidates.* The faces of a Minkowski sum are sums of faces with a common normal. For
//!    the ray `[0, ∞)·d` the face of normal `n` is `{0}` if `n · d < 0`, the ray if
//!    `n · d = 0`. So a facet of `D` is (i) a facet of `P − Q` with `n · d ≤ 0`, or
//!    (ii) an edge `e` of `P − Q` swept along `d`, with `n ⊥ e, n ⊥ d`: `n ∥ d × e`. The
//!    facets of `P − Q` have normals: facet normals of `P`, of `Q` (negated), and `e_P × e_Q`
//!    for non-parallel edges of `P` and `Q`; its edges are parallel to edges of `P` or `Q`.
//!    So both signs of: facet normals of `P` and `Q`, the nonzero `e_P × e_Q`, and the
//!    nonzero `d × e` (`e` an edge of `P` or `Q`) are a complete candidate set. `d × e` has
//!    `n · d = 0`, so both of its signs are admissible.
//!
//! Everything is exact: coordinates are scaled by the common denominator to integers, and
//! the test runs in `i128` with checked operations when a bit bound proves it cannot
//! overflow, in `BigInt` otherwise.

use apart::geom3::PartInput3;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::collections::BTreeSet;
use std::fmt::Debug;

/// The integers the oracle computes in.
pub trait Z: Clone + Debug + Ord {
    /// Zero.
    fn nil() -> Self;
    /// From a big integer known to fit.
    fn of(x: &BigInt) -> Self;
    /// `self + o`.
    fn add(&self, o: &Self) -> Self;
    /// `self − o`.
    fn sub(&self, o: &Self) -> Self;
    /// `self · o`.
    fn mul(&self, o: &Self) -> Self;
}

/// `i128` whose every operation is checked: an overflow is a panic (a wrong bit bound), never
/// a silently wrong sign.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct C128(i128);

const OVERFLOW: &str = "oracle arithmetic overflowed i128: its bit bound is wrong";

impl Z for C128 {
    fn nil() -> Self {
        C128(0)
    }
    fn of(x: &BigInt) -> Self {
        C128(x.to_i128().expect("fits by the bit bound"))
    }
    fn add(&self, o: &Self) -> Self {
        C128(self.0.checked_add(o.0).expect(OVERFLOW))
    }
    fn sub(&self, o: &Self) -> Self {
        C128(self.0.checked_sub(o.0).expect(OVERFLOW))
    }
    fn mul(&self, o: &Self) -> Self {
        C128(self.0.checked_mul(o.0).expect(OVERFLOW))
    }
}

impl Z for BigInt {
    fn nil() -> Self {
        Zero::zero()
    }
    fn of(x: &BigInt) -> Self {
        x.clone()
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
}

type V<T> = [T; 3];

fn dot<T: Z>(a: &V<T>, b: &V<T>) -> T {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}

fn cross<T: Z>(a: &V<T>, b: &V<T>) -> V<T> {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}

fn is_zero<T: Z>(a: &V<T>) -> bool {
    a.iter().all(|x| *x == T::nil())
}

fn conv<T: Z>(a: &[BigInt; 3]) -> V<T> {
    [T::of(&a[0]), T::of(&a[1]), T::of(&a[2])]
}

/// `b − a`.
pub fn sub3(a: &[BigInt; 3], b: &[BigInt; 3]) -> [BigInt; 3] {
    [&b[0] - &a[0], &b[1] - &a[1], &b[2] - &a[2]]
}

/// `a × b` on big integers.
pub fn cross3(a: &[BigInt; 3], b: &[BigInt; 3]) -> [BigInt; 3] {
    cross::<BigInt>(a, b)
}

/// `a · b` on big integers.
pub fn dot3(a: &[BigInt; 3], b: &[BigInt; 3]) -> BigInt {
    dot::<BigInt>(a, b)
}

/// The primitive vector (gcd 1) of a nonzero integer vector: a positive multiple.
pub fn primitive(a: &[BigInt; 3]) -> [BigInt; 3] {
    let g = a[0].gcd(&a[1]).gcd(&a[2]);
    if g.is_zero() || g.is_one() {
        return a.clone();
    }
    [&a[0] / &g, &a[1] / &g, &a[2] / &g]
}

/// The primitive vector of the line of `a`, with its first nonzero component positive (a
/// canonical representative of `±a`).
pub fn canonical_line(a: &[BigInt; 3]) -> [BigInt; 3] {
    let p = primitive(a);
    match p.iter().find(|x| !x.is_zero()) {
        Some(x) if x.is_negative() => [-&p[0], -&p[1], -&p[2]],
        _ => p,
    }
}

/// `−a`.
pub fn neg3(a: &[BigInt; 3]) -> [BigInt; 3] {
    [-&a[0], -&a[1], -&a[2]]
}

fn bits3(a: &[BigInt; 3]) -> u64 {
    a.iter().map(|x| x.bits()).max().unwrap_or(0)
}

/// A convex piece: its vertices (scaled integer coordinates), its outward facet normals
/// (primitive, distinct) and its edge directions (canonical lines, distinct).
#[derive(Clone, Debug)]
pub struct ConvexPiece {
    /// The part it belongs to.
    pub part: usize,
    /// Its vertices (the input points, deduplicated).
    pub vertices: Vec<[BigInt; 3]>,
    /// Outward facet normals.
    pub facets: Vec<[BigInt; 3]>,
    /// Edge directions up to sign.
    pub edges: Vec<[BigInt; 3]>,
}

/// Facets and edges of the convex hull of `points` by brute force: a triple spans a facet
/// plane iff it is not collinear and every point lies on one side of its plane (O(v⁴)); two
/// points span an edge line iff they lie together on two distinct facet planes (the
/// intersection of two facets is a face; holding two points it is an edge).
///
/// # Panics
/// If the points are coplanar (not a solid).
pub fn convex_piece(part: usize, points: &[[BigInt; 3]]) -> ConvexPiece {
    let mut vertices: Vec<[BigInt; 3]> = Vec::new();
    for p in points {
        if !vertices.contains(p) {
            vertices.push(p.clone());
        }
    }
    let n = vertices.len();
    let mut planes: Vec<([BigInt; 3], BigInt)> = Vec::new();
    let mut solid = false;
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let nrm = cross3(
                    &sub3(&vertices[i], &vertices[j]),
                    &sub3(&vertices[i], &vertices[k]),
                );
                if nrm.iter().all(|x| x.is_zero()) {
                    continue;
                }
                let nrm = primitive(&nrm);
                let c = dot3(&nrm, &vertices[i]);
                let (mut pos, mut neg) = (false, false);
                for v in &vertices {
                    let s = dot3(&nrm, v) - &c;
                    pos |= s.is_positive();
                    neg |= s.is_negative();
                }
                if pos || neg {
                    solid = true;
                }
                let plane = match (pos, neg) {
                    (false, true) => (nrm, c),
                    (true, false) => (neg3(&nrm), -c),
                    _ => continue,
                };
                if !planes.contains(&plane) {
                    planes.push(plane);
                }
            }
        }
    }
    assert!(solid && planes.len() >= 4, "a flat piece: {points:?}");
    let on: Vec<Vec<usize>> = vertices
        .iter()
        .map(|v| {
            (0..planes.len())
                .filter(|&f| dot3(&planes[f].0, v) == planes[f].1)
                .collect()
        })
        .collect();
    let mut edges: Vec<[BigInt; 3]> = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            let common = on[a].iter().filter(|f| on[b].contains(f)).count();
            if common >= 2 {
                let e = canonical_line(&sub3(&vertices[a], &vertices[b]));
                if !edges.contains(&e) {
                    edges.push(e);
                }
            }
        }
    }
    ConvexPiece {
        part,
        vertices,
        facets: planes.into_iter().map(|(nrm, _)| nrm).collect(),
        edges,
    }
}

/// The separation data of an ordered pair of pieces (moving `p`, fixed `q`).
#[derive(Clone, Debug)]
struct PairData<T> {
    moving: usize,
    fixed: usize,
    /// Direction-independent separating normals `n` (facet normals and `e_P × e_Q`, both
    /// signs already resolved): `(n, le)` separates iff `n · d ≤ 0` when `le`, `n · d ≥ 0`
    /// otherwise (the normal used is then `−n`).
    fixed_seps: Vec<(V<T>, bool)>,
    /// Edge directions of both pieces (for the `d × e` candidates).
    edges: Vec<V<T>>,
}

#[derive(Clone, Debug)]
struct Geometry<T> {
    vertices: Vec<Vec<V<T>>>,
    pairs: Vec<PairData<T>>,
}

fn support<T: Z>(n: &V<T>, pts: &[V<T>]) -> (T, T) {
    let mut lo = dot(n, &pts[0]);
    let mut hi = lo.clone();
    for p in &pts[1..] {
        let x = dot(n, p);
        if x < lo {
            lo = x;
        } else if x > hi {
            hi = x;
        }
    }
    (lo, hi)
}

impl<T: Z> Geometry<T> {
    fn new(pieces: &[ConvexPiece]) -> Geometry<T> {
        let vertices: Vec<Vec<V<T>>> = pieces
            .iter()
            .map(|p| p.vertices.iter().map(conv::<T>).collect())
            .collect();
        let mut pairs = Vec::new();
        for (a, pa) in pieces.iter().enumerate() {
            for (b, pb) in pieces.iter().enumerate() {
                if pa.part == pb.part {
                    continue;
                }
                let mut lines: BTreeSet<[BigInt; 3]> = BTreeSet::new();
                for f in pa.facets.iter().chain(&pb.facets) {
                    lines.insert(canonical_line(f));
                }
                for ea in &pa.edges {
                    for eb in &pb.edges {
                        let c = cross3(ea, eb);
                        if !c.iter().all(|x| x.is_zero()) {
                            lines.insert(canonical_line(&c));
                        }
                    }
                }
                let mut fixed_seps = Vec::new();
                for l in &lines {
                    let n = conv::<T>(l);
                    let (plo, phi) = support(&n, &vertices[a]);
                    let (qlo, qhi) = support(&n, &vertices[b]);
                    if phi <= qlo {
                        fixed_seps.push((n.clone(), true));
                    }
                    if qhi <= plo {
                        fixed_seps.push((n, false));
                    }
                }
                let mut edges: BTreeSet<[BigInt; 3]> = BTreeSet::new();
                edges.extend(pa.edges.iter().cloned());
                edges.extend(pb.edges.iter().cloned());
                pairs.push(PairData {
                    moving: a,
                    fixed: b,
                    fixed_seps,
                    edges: edges.iter().map(conv::<T>).collect(),
                });
            }
        }
        Geometry { vertices, pairs }
    }

    /// Whether moving piece `pair.moving` along `d` sweeps into the interior of `pair.fixed`.
    fn blocked(&self, pair: &PairData<T>, d: &V<T>) -> bool {
        let zero = T::nil();
        for (n, le) in &pair.fixed_seps {
            let s = dot(n, d);
            if (*le && s <= zero) || (!le && s >= zero) {
                return false;
            }
        }
        let (pv, qv) = (&self.vertices[pair.moving], &self.vertices[pair.fixed]);
        for e in &pair.edges {
            let n = cross(d, e);
            if is_zero(&n) {
                continue;
            }
            let (plo, phi) = support(&n, pv);
            let (qlo, qhi) = support(&n, qv);
            if phi <= qlo || qhi <= plo {
                return false;
            }
        }
        true
    }

    fn blockers(&self, pieces: &[ConvexPiece], n: usize, d: &V<T>) -> Vec<u64> {
        let mut out = vec![0u64; n];
        for pair in &self.pairs {
            let (i, j) = (pieces[pair.moving].part, pieces[pair.fixed].part);
            if out[i] >> j & 1 == 1 {
                continue;
            }
            if self.blocked(pair, d) {
                out[i] |= 1 << j;
            }
        }
        out
    }
}

/// The oracle of an assembly given by its input parts.
pub struct Oracle {
    /// Number of parts.
    pub n: usize,
    /// All convex pieces.
    pub pieces: Vec<ConvexPiece>,
    /// The largest absolute scaled coordinate.
    pub max_coord: BigInt,
    coord_bits: u64,
    big: Geometry<BigInt>,
    small: Option<Geometry<C128>>,
}

impl Oracle {
    /// The oracle of `parts` (at most 64 parts).
    pub fn new(parts: &[PartInput3]) -> Oracle {
        assert!(parts.len() <= 64);
        let mut den = BigInt::one();
        for v in parts
            .iter()
            .flat_map(|p| p.pieces.iter().flat_map(|q| q.vertices.iter().flatten()))
        {
            den = den.lcm(v.denom());
        }
        let mut pieces = Vec::new();
        for (i, p) in parts.iter().enumerate() {
            for q in &p.pieces {
                let pts: Vec<[BigInt; 3]> = q
                    .vertices
                    .iter()
                    .map(|v| v.clone().map(|x| (x * &den).to_integer()))
                    .collect();
                pieces.push(convex_piece(i, &pts));
            }
        }
        let max_coord = pieces
            .iter()
            .flat_map(|p| p.vertices.iter().flatten())
            .map(|x| x.abs())
            .max()
            .unwrap_or_default();
        let coord_bits = max_coord.bits();
        let big = Geometry::<BigInt>::new(&pieces);
        // |n · p| for the fixed normals (≤ 2^(2b+3) each component) stays below 2^(3b+5)
        let small = (3 * coord_bits + 8 < 120).then(|| Geometry::<C128>::new(&pieces));
        Oracle {
            n: parts.len(),
            pieces,
            max_coord,
            coord_bits,
            big,
            small,
        }
    }

    /// For every part `i`, the parts `j` (bit `j`) that block `i` translating along `d`.
    ///
    /// # Panics
    /// If `d` is zero.
    pub fn blockers(&self, d: &[BigInt; 3]) -> Vec<u64> {
        assert!(!d.iter().all(|x| x.is_zero()), "the zero direction");
        // |n · d| ≤ 2^(2b+db+5) for the fixed normals, |(d × e) · p| ≤ 2^(db+2b+4)
        let db = bits3(d);
        match &self.small {
            Some(g) if db + 2 * self.coord_bits + 8 < 120 => {
                g.blockers(&self.pieces, self.n, &conv::<C128>(d))
            }
            _ => self.big.blockers(&self.pieces, self.n, d),
        }
    }

    /// A perturbation scale `K` such that `K·f + e` lies in the same cell as directions
    /// just beside `f` towards `e`, for every integer direction `f` and `e ∈ {−1, 0, 1}³`:
    /// every circle bounding a free set has an integer normal `h` with `|h| ≤ 12·C²` (a
    /// facet normal, `e_P × e_Q` or `(q − p) × e` with coordinates bounded by `C`), so
    /// `K > 12·√3·C² ≥ |h|·|e|` keeps the sign of `h · (K f + e)` whenever `h · f ≠ 0`
    /// (then `|h · f| ≥ 1`).
    pub fn perturbation_scale(&self) -> BigInt {
        &self.max_coord * &self.max_coord * 21 + 1
    }

    /// Directions chosen without the planner: both senses of the coordinate axes, of every
    /// facet normal and edge direction, of the cross products of any two of those (where two
    /// contact circles cross), of up to `pairs` differences `q − p` of vertices of different
    /// parts (where a vertex meets a vertex), of `circle_points` random points on contact
    /// circles, and `random` random directions with small components. Deterministic in `seed`.
    pub fn independent_directions(
        &self,
        seed: u64,
        pairs: usize,
        circle_points: usize,
        random: usize,
    ) -> Vec<[BigInt; 3]> {
        let mut rng = SplitMix(seed);
        let mut lines: BTreeSet<[BigInt; 3]> = BTreeSet::new();
        for t in 0..3 {
            let mut e = [BigInt::zero(), BigInt::zero(), BigInt::zero()];
            e[t] = BigInt::one();
            lines.insert(e);
        }
        for p in &self.pieces {
            for f in p.facets.iter().chain(&p.edges) {
                lines.insert(canonical_line(f));
            }
        }
        let base: Vec<[BigInt; 3]> = lines.iter().cloned().collect();
        for (i, a) in base.iter().enumerate() {
            for b in &base[i + 1..] {
                let c = cross3(a, b);
                if !c.iter().all(|x| x.is_zero()) {
                    lines.insert(canonical_line(&c));
                }
            }
        }
        let verts: Vec<(usize, &[BigInt; 3])> = self
            .pieces
            .iter()
            .flat_map(|p| p.vertices.iter().map(move |v| (p.part, v)))
            .collect();
        for _ in 0..pairs {
            let (pa, a) = verts[rng.below(verts.len() as u64) as usize];
            let (pb, b) = verts[rng.below(verts.len() as u64) as usize];
            if pa != pb && a != b {
                lines.insert(canonical_line(&sub3(a, b)));
            }
        }
        let small = |rng: &mut SplitMix| -> [BigInt; 3] {
            [0; 3].map(|_| BigInt::from(rng.below(11) as i64 - 5))
        };
        for _ in 0..circle_points {
            let n = &base[rng.below(base.len() as u64) as usize];
            let c = cross3(n, &small(&mut rng));
            if !c.iter().all(|x| x.is_zero()) {
                lines.insert(canonical_line(&c));
            }
        }
        for _ in 0..random {
            let r = small(&mut rng);
            if !r.iter().all(|x| x.is_zero()) {
                lines.insert(canonical_line(&r));
            }
        }
        lines.into_iter().flat_map(|l| [neg3(&l), l]).collect()
    }
}

/// Whether the parts of `s` (a bit set) can translate together, given the blockers of every
/// part along one direction.
pub fn can_move(blockers: &[u64], s: u64) -> bool {
    (0..blockers.len()).all(|i| s >> i & 1 == 0 || blockers[i] & !s == 0)
}

/// SplitMix64, for the oracle's own random directions.
pub struct SplitMix(pub u64);

impl SplitMix {
    /// The next 64 bits.
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform-ish in `0..n` (modulo bias is irrelevant here).
    pub fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

/// A direction strictly inside the arc from `a` to `b`, counter-clockwise around `n` (`a`,
/// `b` on the circle of `n`; `a == b` means the circle minus `a`): `a + b` (up to the
/// lengths, a positive combination) inside an arc shorter than a half circle, `−(a + b)`
/// inside a longer one, `n × a` for a half circle.
pub fn arc_interior(n: &[BigInt; 3], a: &[BigInt; 3], b: &[BigInt; 3]) -> [BigInt; 3] {
    if primitive(a) == primitive(b) {
        return neg3(a);
    }
    let s = dot3(n, &cross3(a, b));
    let sum = [&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]];
    if s.is_positive() {
        sum
    } else if s.is_negative() {
        neg3(&sum)
    } else {
        cross3(n, a)
    }
}

/// Points of the great circle of normal `n`: `n × x`, `n × y`, `n × z` (the nonzero ones)
/// and their opposites.
pub fn circle_points(n: &[BigInt; 3]) -> Vec<[BigInt; 3]> {
    let mut out = Vec::new();
    for t in 0..3 {
        let mut e = [BigInt::zero(), BigInt::zero(), BigInt::zero()];
        e[t] = BigInt::one();
        let c = cross3(n, &e);
        if !c.iter().all(|x| x.is_zero()) {
            out.push(neg3(&c));
            out.push(c);
        }
    }
    out
}
