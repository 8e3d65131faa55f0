//! The exact arrangement of great-circle arcs on the sphere of directions S².
//!
//! Wilson et al. (`000`, Section 5): the blocked regions of all pairs of
//! convex pieces are open convex spherical polygons `{d : hₖ · d > 0}`; their
//! boundary arcs cut S² into vertices (0-cells), edges (arcs of great circles)
//! and faces, and the blocking graph is constant on each cell. Single free
//! directions (vertices) and free arcs (edges) are cells of their own — that
//! is where tight insertions live.
//!
//! The input is a family of *blocked sets*, each a union of open convex regions
//! (for the planner: one set per ordered pair of parts, one region per pair of
//! their convex pieces). Only the boundaries of the unions matter, so:
//!
//! Construction, every step exact on the exact kernels:
//! 1. *Circles*: the distinct planes of all constraint normals (canonical sign).
//! 2. *Arcs*: constraint `k` of a region bounds it along `{hₖ · d = 0, hⱼ · d ≥ 0}`,
//!    an intersection of semicircles whose endpoints are among `±(hⱼ × hₖ)`; the
//!    parts of it inside another region of the same set are removed. What is left
//!    are closed arcs, and isolated points: directions not in the set although
//!    every direction around is — tight directions.
//! 3. *Vertices*: arc endpoints and the points `±(n_a × n_b)` lying on arcs of both
//!    circles, merged by their exact identity (primitive integer vectors).
//! 4. *Connectivity*: a face of an arrangement whose arcs form several connected
//!    pieces would have holes. Each piece is joined to a hub (+z) by a *virtual*
//!    connector arc; virtual arcs are no boundaries, and the faces they separate,
//!    the edge pieces they cut and the vertices they create are merged back into
//!    the true cells at the end.
//! 5. *Edges* between consecutive vertices of each circle's covered parts;
//!    *faces* by a half-edge structure (the outgoing half-edges of a vertex in
//!    counter-clockwise order around it, `next` = clockwise neighbour of the twin);
//!    Euler's relation `V − E + F = 2` holds for the connected graph.
//! 6. *Blocking*: the set of regions containing each vertex is updated
//!    incrementally along every covered run of every circle — at a vertex only the
//!    regions whose boundary passes through it can change — and cross-checked at
//!    vertices met from several circles.
//!
//! Complexity: O(C²·a) for the vertices (C circles, a arcs per circle), O(V log V)
//! for edges and faces, plus O(Σ incidences) region updates.

use super::sort::merge_sort_by;
use crate::exact::{Kernel3, Sign};
use std::cmp::Ordering;
use std::collections::HashMap;

/// A blocked set: a union of open convex spherical polygons `{d : h · d > 0 for every
/// normal h}`, with a label (the caller's: e.g. the ordered pair of parts it blocks).
#[derive(Clone, Debug)]
pub struct SphericalRegion<D> {
    /// The caller's label.
    pub label: u32,
    /// The convex regions, each given by its constraint normals (inward).
    pub regions: Vec<Vec<D>>,
}

impl<D> SphericalRegion<D> {
    /// A set made of one convex region.
    pub fn convex(label: u32, normals: Vec<D>) -> SphericalRegion<D> {
        SphericalRegion {
            label,
            regions: vec![normals],
        }
    }
}

/// An arc of a great circle, counter-clockwise around the circle's canonical normal.
#[derive(Clone, Debug)]
pub struct CircleArc {
    /// The circle.
    pub circle: usize,
    /// The blocked set whose boundary it is (`None`: a virtual connector).
    pub region: Option<usize>,
    /// Whether the set lies on the positive side of the canonical normal.
    pub inside_positive: bool,
    /// Start and end (counter-clockwise, closed), or `None` for the whole circle.
    pub ends: Option<(usize, usize)>,
}

/// A vertex of the arrangement.
#[derive(Clone, Debug)]
pub struct S2Vertex<D> {
    /// Its direction.
    pub dir: D,
    /// Whether it is a vertex of the true arrangement (an endpoint of a boundary arc, or
    /// where boundary arcs of two circles meet), not one created by a virtual connector.
    pub real: bool,
    /// Boundaries through it: `(set, circle, is an endpoint of the arc)`; an isolated
    /// boundary point has circle `u32::MAX` and counts as an endpoint.
    pub incidence: Vec<(u32, u32, bool)>,
    /// Sets containing it (sorted).
    pub inside: Vec<u32>,
}

/// An edge between consecutive vertices of a circle, counter-clockwise around its normal.
#[derive(Clone, Debug)]
pub struct S2Edge {
    /// The circle.
    pub circle: usize,
    /// Start vertex.
    pub from: usize,
    /// End vertex (equal to `from` for a whole circle with one vertex).
    pub to: usize,
    /// Whether a boundary arc covers it (otherwise only a virtual connector does).
    pub real: bool,
    /// Sets whose boundary contains it, with whether the set is on the positive side (a set
    /// on both sides, a crack, appears twice).
    pub bounding: Vec<(u32, bool)>,
    /// Sets containing its relative interior (sorted).
    pub inside: Vec<u32>,
}

/// An edge of the true arrangement: consecutive pieces along one circle.
#[derive(Clone, Debug)]
pub struct TrueEdge {
    /// The circle.
    pub circle: usize,
    /// The pieces (indices into [`S2Arrangement::edges`]), in counter-clockwise order.
    pub pieces: Vec<usize>,
    /// Start and end true vertices, or `None` for a whole circle without true vertices.
    pub ends: Option<(usize, usize)>,
}

/// A face of the true arrangement.
#[derive(Clone, Debug)]
pub struct TrueFace {
    /// A half-edge of its boundary (the face is on its left): `2·edge` runs along the edge,
    /// `2·edge + 1` against it.
    pub boundary: usize,
    /// Sets containing it (sorted).
    pub inside: Vec<u32>,
}

/// The arrangement of the boundaries of a family of blocked sets.
#[derive(Clone, Debug)]
pub struct S2Arrangement<K: Kernel3> {
    /// The blocked sets.
    pub regions: Vec<SphericalRegion<K::Dir>>,
    /// Isolated boundary points: `(set, vertex)`.
    pub isolated: Vec<(usize, usize)>,
    /// Canonical normals of the circles.
    pub circles: Vec<K::Dir>,
    /// Arcs (boundary arcs of regions, then virtual connectors).
    pub arcs: Vec<CircleArc>,
    /// Vertices (true ones and virtual ones).
    pub vertices: Vec<S2Vertex<K::Dir>>,
    /// Edges (pieces between consecutive vertices).
    pub edges: Vec<S2Edge>,
    /// `next` half-edge of each half-edge around its face.
    pub next: Vec<usize>,
    /// Face (of the refined arrangement) of each half-edge.
    pub face_of: Vec<usize>,
    /// Number of faces of the refined arrangement.
    pub refined_faces: usize,
    /// True face of each refined face.
    pub true_face_of: Vec<usize>,
    /// The true edges.
    pub true_edges: Vec<TrueEdge>,
    /// The true faces.
    pub true_faces: Vec<TrueFace>,
    /// Whether every step was consistent (always, on the exact kernels; a float kernel's
    /// contradictory signs are recorded here instead of crashing).
    pub consistent: bool,
}

/// Counter-clockwise comparison, around normal `n`, of the angles from `base` to `a` and
/// to `b` (all three on the circle of `n`), in `[0, 2π)`.
pub fn ccw_cmp_on_circle<K: Kernel3>(
    n: &K::Dir,
    base: &K::Dir,
    a: &K::Dir,
    b: &K::Dir,
) -> Ordering {
    let half = |x: &K::Dir| -> u8 {
        match K::det3(n, base, x) {
            Sign::Positive => 0,
            Sign::Negative => 1,
            Sign::Zero => {
                if K::dot3(base, x).is_positive() {
                    0
                } else {
                    1
                }
            }
        }
    };
    let (ha, hb) = (half(a), half(b));
    if ha != hb {
        return ha.cmp(&hb);
    }
    match K::det3(n, a, b) {
        Sign::Positive => Ordering::Less,
        Sign::Negative => Ordering::Greater,
        Sign::Zero => Ordering::Equal,
    }
}

/// Whether `x` (on the circle of `n`) lies on the closed arc from `s` to `e`, counter-clockwise.
pub fn on_arc<K: Kernel3>(n: &K::Dir, s: &K::Dir, e: &K::Dir, x: &K::Dir) -> bool {
    ccw_cmp_on_circle::<K>(n, s, x, e) != Ordering::Greater
}

/// Whether a direction is in an open convex region.
pub fn in_region<K: Kernel3>(normals: &[K::Dir], d: &K::Dir) -> bool {
    normals.iter().all(|h| K::dot3(h, d) == Sign::Positive)
}

/// Whether a direction is in a blocked set (in one of its regions).
pub fn in_set<K: Kernel3>(set: &SphericalRegion<K::Dir>, d: &K::Dir) -> bool {
    set.regions.iter().any(|r| in_region::<K>(r, d))
}

/// A direction strictly inside the arc from `a` to `b` around `n` (or, for `a == b`, the
/// point opposite `a`).
pub fn arc_midpoint<K: Kernel3>(n: &K::Dir, a: &K::Dir, b: &K::Dir) -> K::Dir {
    if K::key3(a) == K::key3(b) {
        return K::neg3(a);
    }
    match K::det3(n, a, b) {
        Sign::Positive => K::add3(a, b),
        Sign::Zero => K::cross3(n, a),
        Sign::Negative => K::neg3(&K::add3(a, b)),
    }
}

struct UnionFind(Vec<usize>);

impl UnionFind {
    fn new(n: usize) -> UnionFind {
        UnionFind((0..n).collect())
    }
    fn find(&mut self, x: usize) -> usize {
        let mut r = x;
        while self.0[r] != r {
            r = self.0[r];
        }
        let mut y = x;
        while self.0[y] != r {
            let n = self.0[y];
            self.0[y] = r;
            y = n;
        }
        r
    }
    fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.0[ra] = rb;
        }
    }
}

struct Builder<K: Kernel3> {
    circles: Vec<K::Dir>,
    circle_index: HashMap<K::DirKey, usize>,
    points: Vec<K::Dir>,
    point_index: HashMap<K::DirKey, usize>,
    consistent: bool,
}

impl<K: Kernel3> Builder<K> {
    /// The circle of normal `h`, and whether `h` is its canonical normal.
    fn circle(&mut self, h: &K::Dir) -> (usize, bool) {
        let (k, nk) = (K::key3(h), K::key3(&K::neg3(h)));
        let positive = k <= nk;
        let key = if positive { k } else { nk };
        if let Some(&c) = self.circle_index.get(&key) {
            return (c, positive);
        }
        let c = self.circles.len();
        self.circles
            .push(if positive { h.clone() } else { K::neg3(h) });
        self.circle_index.insert(key, c);
        (c, positive)
    }

    fn point(&mut self, d: K::Dir) -> usize {
        let key = K::key3(&d);
        if let Some(&p) = self.point_index.get(&key) {
            return p;
        }
        let p = self.points.len();
        self.points.push(d);
        self.point_index.insert(key, p);
        p
    }
}

/// The boundary arc of constraint `k` of a region, counter-clockwise around `normals[k]`
/// (`Some(None)`: the whole circle; `None`: no arc, the constraint only touches).
fn boundary_arc<K: Kernel3>(normals: &[K::Dir], k: usize) -> Option<Option<(K::Dir, K::Dir)>> {
    let hk = &normals[k];
    let mut starts = Vec::new();
    let mut ends = Vec::new();
    let mut candidates = Vec::new();
    for (j, hj) in normals.iter().enumerate() {
        if j == k {
            continue;
        }
        let s = K::cross3(hj, hk);
        if K::is_zero3(&s) {
            if K::dot3(hj, hk).is_negative() {
                return None; // opposite constraints: the circle is not in the closure
            }
            continue;
        }
        candidates.push((K::neg3(&s), false));
        candidates.push((s, true));
    }
    if candidates.is_empty() {
        return Some(None);
    }
    for (x, is_start) in candidates {
        let ok = normals
            .iter()
            .enumerate()
            .all(|(i, h)| i == k || K::dot3(h, &x) != Sign::Negative);
        if ok {
            if is_start {
                starts.push(x);
            } else {
                ends.push(x);
            }
        }
    }
    if starts.is_empty() || ends.is_empty() {
        return None;
    }
    let all: Vec<&K::Dir> = starts.iter().chain(ends.iter()).collect();
    let start = starts
        .iter()
        .find(|x| all.iter().all(|y| K::det3(hk, x, y) != Sign::Negative))?;
    let end = ends
        .iter()
        .find(|y| all.iter().all(|z| K::det3(hk, z, y) != Sign::Negative))?;
    if K::key3(start) == K::key3(end) {
        return None;
    }
    Some(Some((start.clone(), end.clone())))
}

/// What is left of a closed arc of the circle of `n` (counter-clockwise; `None` = whole
/// circle) once the open regions `covering` are removed.
enum Leftover<D> {
    Arc(Option<(D, D)>),
    Point(D),
}

fn uncovered<K: Kernel3>(
    n: &K::Dir,
    arc: Option<(K::Dir, K::Dir)>,
    covering: &[&Vec<K::Dir>],
) -> Vec<Leftover<K::Dir>> {
    // the open arcs cut on the circle by the covering regions: their endpoints are breakpoints
    let mut cuts: Vec<&Vec<K::Dir>> = Vec::new();
    let mut breaks: Vec<K::Dir> = Vec::new();
    for r in covering {
        if r.iter().any(|g| K::is_zero3(&K::cross3(g, n))) {
            continue; // a constraint vanishes on the circle: the region misses it
        }
        let mut with = Vec::with_capacity(r.len() + 1);
        with.push(n.clone());
        with.extend(r.iter().cloned());
        match boundary_arc::<K>(&with, 0) {
            None => continue,
            Some(None) => {}
            Some(Some((u, v))) => {
                breaks.push(u);
                breaks.push(v);
            }
        }
        cuts.push(r);
    }
    if cuts.is_empty() {
        return vec![Leftover::Arc(arc)];
    }
    let covered = |x: &K::Dir| cuts.iter().any(|r| in_region::<K>(r, x));
    let (base, end) = match &arc {
        Some((s, e)) => (s.clone(), Some(e.clone())),
        None => match breaks.first() {
            Some(b) => (b.clone(), None),
            None => (K::cross3(n, &K::from_ints3([0, 0, 1])), None),
        },
    };
    // breakpoints on the arc, in order from its start
    let mut pts: Vec<K::Dir> = vec![base.clone()];
    for b in breaks {
        let inside = match &end {
            Some(e) => on_arc::<K>(n, &base, e, &b),
            None => true,
        };
        if inside {
            pts.push(b);
        }
    }
    if let Some(e) = &end {
        pts.push(e.clone());
    }
    merge_sort_by(&mut pts, |a, b| ccw_cmp_on_circle::<K>(n, &base, a, b));
    pts.dedup_by(|a, b| K::key3(a) == K::key3(b));
    let closed = end.is_none();
    let m = pts.len();
    let pieces = if closed { m } else { m - 1 };
    let point_free: Vec<bool> = pts.iter().map(|p| !covered(p)).collect();
    let piece_free: Vec<bool> = (0..pieces)
        .map(|i| {
            let (a, b) = (&pts[i], &pts[(i + 1) % m]);
            !covered(&arc_midpoint::<K>(n, a, b))
        })
        .collect();
    if closed && piece_free.iter().all(|&f| f) && point_free.iter().all(|&f| f) {
        return vec![Leftover::Arc(None)];
    }
    // maximal runs point, piece, point, … of free items; a closed circle is read from a
    // point that no run can enter from behind
    let s0 = if closed {
        (0..m)
            .find(|&i| !point_free[i] || !piece_free[(i + m - 1) % m])
            .unwrap_or(0)
    } else {
        0
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i < m {
        let a = (s0 + i) % m;
        if !point_free[a] {
            i += 1;
            continue;
        }
        let mut j = i;
        while j + 1 < m && piece_free[(s0 + j) % m] && point_free[(s0 + j + 1) % m] {
            j += 1;
        }
        let b = (s0 + j) % m;
        if j == i {
            out.push(Leftover::Point(pts[a].clone()));
        } else {
            out.push(Leftover::Arc(Some((pts[a].clone(), pts[b].clone()))));
        }
        i = j + 1;
    }
    out
}

impl<K: Kernel3> S2Arrangement<K> {
    /// Builds the arrangement of the boundaries of the blocked sets `regions`.
    ///
    /// ```
    /// use apart::arrangement::{S2Arrangement, SphericalRegion};
    /// use apart::exact::{Exact, Kernel3};
    /// // the open upper hemisphere and the open half-space x > 0: two circles, 2 vertices,
    /// // 4 edges, 4 faces
    /// let up = SphericalRegion::convex(0, vec![Exact::from_ints3([0, 0, 1])]);
    /// let east = SphericalRegion::convex(1, vec![Exact::from_ints3([1, 0, 0])]);
    /// let arr = S2Arrangement::<Exact>::new(vec![up, east]);
    /// assert_eq!(arr.cell_counts(), (2, 4, 4));
    /// // one set, the union of four open hemispheres: only the two poles are not in it
    /// let x = |v: [i64; 3]| Exact::from_ints3(v);
    /// let cross = SphericalRegion { label: 0, regions: vec![vec![x([1, 0, 0])], vec![x([-1, 0, 0])], vec![x([0, 1, 0])], vec![x([0, -1, 0])]] };
    /// let arr = S2Arrangement::<Exact>::new(vec![cross]);
    /// assert_eq!(arr.isolated.len(), 2);
    /// ```
    pub fn new(regions: Vec<SphericalRegion<K::Dir>>) -> S2Arrangement<K> {
        let mut b = Builder::<K> {
            circles: Vec::new(),
            circle_index: HashMap::new(),
            points: Vec::new(),
            point_index: HashMap::new(),
            consistent: true,
        };
        // 1–2. circles, boundary arcs of the unions, isolated boundary points
        let mut arcs: Vec<CircleArc> = Vec::new();
        let mut isolated: Vec<(usize, usize)> = Vec::new();
        for (r, set) in regions.iter().enumerate() {
            for (ci, reg) in set.regions.iter().enumerate() {
                for k in 0..reg.len() {
                    let Some(arc) = boundary_arc::<K>(reg, k) else {
                        continue;
                    };
                    let (c, positive) = b.circle(&reg[k]);
                    let n = b.circles[c].clone();
                    let arc = arc.map(|(s, e)| if positive { (s, e) } else { (e, s) });
                    let covering: Vec<&Vec<K::Dir>> = set
                        .regions
                        .iter()
                        .enumerate()
                        .filter(|&(j, _)| j != ci)
                        .map(|(_, x)| x)
                        .collect();
                    for piece in uncovered::<K>(&n, arc, &covering) {
                        match piece {
                            Leftover::Arc(a) => {
                                let ends = a.map(|(s, e)| (b.point(s), b.point(e)));
                                arcs.push(CircleArc {
                                    circle: c,
                                    region: Some(r),
                                    inside_positive: positive,
                                    ends,
                                });
                            }
                            Leftover::Point(x) => {
                                let v = b.point(x);
                                if !isolated.contains(&(r, v)) {
                                    isolated.push((r, v));
                                }
                            }
                        }
                    }
                }
            }
        }
        // an isolated point of one region may lie on another region's arc of the same set: then
        // it is an arc point, not isolated
        isolated.retain(|&(r, v)| {
            !arcs.iter().any(|a| {
                a.region == Some(r)
                    && match a.ends {
                        None => K::dot3(&b.circles[a.circle], &b.points[v]).is_zero(),
                        Some((s, e)) => {
                            K::dot3(&b.circles[a.circle], &b.points[v]).is_zero()
                                && on_arc::<K>(
                                    &b.circles[a.circle],
                                    &b.points[s],
                                    &b.points[e],
                                    &b.points[v],
                                )
                        }
                    }
            })
        });
        let real_arcs = arcs.len();
        // 3. vertices of the real arcs; 4. connectors
        let mut on_circle = Self::vertices(&mut b, &arcs, &isolated);
        let components = Self::components(&b, &arcs, &on_circle);
        if components.len() > 1 {
            let hub = b.point(K::from_ints3([0, 0, 1]));
            let anti = K::key3(&K::from_ints3([0, 0, -1]));
            for comp in &components {
                if comp.contains(&hub) {
                    continue;
                }
                let Some(&v) = comp.iter().find(|&&v| K::key3(&b.points[v]) != anti) else {
                    continue;
                };
                let n = K::cross3(&b.points[v], &b.points[hub]);
                if K::is_zero3(&n) {
                    continue;
                }
                let (c, _) = b.circle(&n);
                let cn = b.circles[c].clone();
                let ends = if K::det3(&cn, &b.points[v], &b.points[hub]) == Sign::Positive {
                    (v, hub)
                } else {
                    (hub, v)
                };
                arcs.push(CircleArc {
                    circle: c,
                    region: None,
                    inside_positive: true,
                    ends: Some(ends),
                });
            }
            on_circle = Self::vertices(&mut b, &arcs, &isolated);
            if Self::components(&b, &arcs, &on_circle).len() > 1 {
                b.consistent = false;
            }
        }
        // vertex records: incidence with real arcs, realness
        let np = b.points.len();
        let mut vertices: Vec<S2Vertex<K::Dir>> = b
            .points
            .iter()
            .map(|d| S2Vertex {
                dir: d.clone(),
                real: false,
                incidence: Vec::new(),
                inside: Vec::new(),
            })
            .collect();
        let mut arcs_on: Vec<Vec<usize>> = vec![Vec::new(); b.circles.len()];
        for (a, arc) in arcs.iter().enumerate() {
            arcs_on[arc.circle].push(a);
        }
        for (c, verts) in on_circle.iter().enumerate() {
            let n = &b.circles[c];
            for &v in verts {
                for &a in &arcs_on[c] {
                    if a >= real_arcs {
                        continue;
                    }
                    let arc = &arcs[a];
                    let (inside, is_end) = match arc.ends {
                        None => (true, false),
                        Some((s, e)) => {
                            if v == s || v == e {
                                (true, true)
                            } else {
                                (
                                    on_arc::<K>(n, &b.points[s], &b.points[e], &b.points[v]),
                                    false,
                                )
                            }
                        }
                    };
                    if inside {
                        vertices[v].incidence.push((
                            arc.region.expect("real arc") as u32,
                            c as u32,
                            is_end,
                        ));
                    }
                }
            }
        }
        for &(r, v) in &isolated {
            vertices[v].incidence.push((r as u32, u32::MAX, true));
        }
        for v in vertices.iter_mut() {
            let mut circles: Vec<u32> = v.incidence.iter().map(|x| x.1).collect();
            circles.sort_unstable();
            circles.dedup();
            v.real = v.incidence.iter().any(|x| x.2) || circles.len() >= 2;
        }
        // 5. edges
        let mut edges: Vec<S2Edge> = Vec::new();
        let mut circle_edges: Vec<Vec<usize>> = vec![Vec::new(); b.circles.len()];
        for (c, verts) in on_circle.iter().enumerate() {
            let n = b.circles[c].clone();
            let m = verts.len();
            if m == 0 {
                continue;
            }
            for k in 0..m {
                let (from, to) = (verts[k], verts[(k + 1) % m]);
                let mid = arc_midpoint::<K>(&n, &b.points[from], &b.points[to]);
                let mut covered = false;
                let mut real = false;
                let mut bounding = Vec::new();
                for &a in &arcs_on[c] {
                    let arc = &arcs[a];
                    let contains = match arc.ends {
                        None => true,
                        Some((s, e)) => on_arc::<K>(&n, &b.points[s], &b.points[e], &mid),
                    };
                    if contains {
                        covered = true;
                        if let Some(r) = arc.region {
                            real = true;
                            bounding.push((r as u32, arc.inside_positive));
                        }
                    }
                }
                bounding.sort_unstable();
                bounding.dedup();
                if covered {
                    circle_edges[c].push(edges.len());
                    edges.push(S2Edge {
                        circle: c,
                        from,
                        to,
                        real,
                        bounding,
                        inside: Vec::new(),
                    });
                }
            }
        }
        // half-edges: 2e along (from → to), 2e + 1 against
        let nh = 2 * edges.len();
        let origin = |h: usize| {
            if h.is_multiple_of(2) {
                edges[h / 2].from
            } else {
                edges[h / 2].to
            }
        };
        let tangent = |h: usize| -> K::Dir {
            let e = &edges[h / 2];
            let t = K::cross3(&b.circles[e.circle], &b.points[origin(h)]);
            if h.is_multiple_of(2) { t } else { K::neg3(&t) }
        };
        let mut out: Vec<Vec<usize>> = vec![Vec::new(); np];
        for h in 0..nh {
            out[origin(h)].push(h);
        }
        let tangents: Vec<K::Dir> = (0..nh).map(tangent).collect();
        let mut position = vec![0usize; nh];
        for (v, list) in out.iter_mut().enumerate() {
            if list.len() > 1 {
                let base = tangents[list[0]].clone();
                let vd = b.points[v].clone();
                merge_sort_by(list, |&x, &y| {
                    ccw_cmp_on_circle::<K>(&vd, &base, &tangents[x], &tangents[y])
                });
            }
            for (i, &h) in list.iter().enumerate() {
                position[h] = i;
            }
        }
        let mut next = vec![usize::MAX; nh];
        for h in 0..nh {
            let twin = h ^ 1;
            let v = origin(twin);
            let list = &out[v];
            let p = position[twin];
            next[h] = list[(p + list.len() - 1) % list.len()];
        }
        let mut face_of = vec![usize::MAX; nh];
        let mut refined_faces = 0usize;
        for h in 0..nh {
            if face_of[h] != usize::MAX {
                continue;
            }
            let mut x = h;
            let mut steps = 0;
            while face_of[x] == usize::MAX {
                face_of[x] = refined_faces;
                x = next[x];
                steps += 1;
                if steps > nh {
                    b.consistent = false;
                    break;
                }
            }
            refined_faces += 1;
        }
        if nh == 0 {
            refined_faces = 1;
        }
        let used_vertices = out.iter().filter(|l| !l.is_empty()).count();
        if nh > 0 && used_vertices as i64 - edges.len() as i64 + refined_faces as i64 != 2 {
            b.consistent = false;
        }
        // 7. true cells: faces merged across virtual edges, edges merged through non-true vertices
        let mut fu = UnionFind::new(refined_faces);
        for (e, edge) in edges.iter().enumerate() {
            if !edge.real {
                fu.union(face_of[2 * e], face_of[2 * e + 1]);
            }
        }
        let mut first_real = vec![usize::MAX; refined_faces];
        for h in 0..nh {
            if edges[h / 2].real && first_real[face_of[h]] == usize::MAX {
                first_real[face_of[h]] = h;
            }
        }
        let mut true_face_of = vec![usize::MAX; refined_faces];
        let mut root_face = vec![usize::MAX; refined_faces];
        let mut true_faces: Vec<TrueFace> = Vec::new();
        for f in 0..refined_faces {
            let r = fu.find(f);
            if root_face[r] == usize::MAX {
                root_face[r] = true_faces.len();
                true_faces.push(TrueFace {
                    boundary: usize::MAX,
                    inside: Vec::new(),
                });
            }
            let tf = root_face[r];
            true_face_of[f] = tf;
            if true_faces[tf].boundary == usize::MAX {
                true_faces[tf].boundary = first_real[f];
            }
        }
        let mut true_edges: Vec<TrueEdge> = Vec::new();
        for (c, list) in circle_edges.iter().enumerate() {
            let real: Vec<usize> = list.iter().copied().filter(|&e| edges[e].real).collect();
            if real.is_empty() {
                continue;
            }
            let is_true = |v: usize| vertices[v].real;
            let mut used = vec![false; real.len()];
            let pos_of: HashMap<usize, usize> = real
                .iter()
                .enumerate()
                .map(|(i, &e)| (edges[e].from, i))
                .collect();
            let ends_at: std::collections::HashSet<usize> = real
                .iter()
                .filter(|&&e| edges[e].from != edges[e].to)
                .map(|&e| edges[e].to)
                .collect();
            let starts: Vec<usize> = (0..real.len())
                .filter(|&i| {
                    is_true(edges[real[i]].from) || !ends_at.contains(&edges[real[i]].from)
                })
                .collect();
            for &s in &starts {
                if used[s] {
                    continue;
                }
                let mut pieces = Vec::new();
                let mut i = s;
                loop {
                    used[i] = true;
                    pieces.push(real[i]);
                    let to = edges[real[i]].to;
                    if is_true(to) {
                        break;
                    }
                    match pos_of.get(&to) {
                        Some(&j) if !used[j] => i = j,
                        _ => break,
                    }
                }
                let (from, to) = (edges[pieces[0]].from, edges[pieces[pieces.len() - 1]].to);
                // a chain closing on itself through no true vertex is a whole circle
                let ends = if from == to && !is_true(from) {
                    None
                } else {
                    Some((from, to))
                };
                true_edges.push(TrueEdge {
                    circle: c,
                    pieces,
                    ends,
                });
            }
            let rest: Vec<usize> = (0..real.len())
                .filter(|&i| !used[i])
                .map(|i| real[i])
                .collect();
            if !rest.is_empty() {
                true_edges.push(TrueEdge {
                    circle: c,
                    pieces: rest,
                    ends: None,
                });
            }
        }
        let mut arr = S2Arrangement {
            regions,
            isolated,
            circles: b.circles,
            arcs,
            vertices,
            edges,
            next,
            face_of,
            refined_faces,
            true_face_of,
            true_edges,
            true_faces,
            consistent: b.consistent,
        };
        arr.compute_membership(&on_circle);
        arr
    }

    /// Vertices on each circle, counter-clockwise: arc endpoints, crossings of arcs of two
    /// circles, isolated points on a circle's arcs, a virtual vertex on a whole circle
    /// without any.
    fn vertices(
        b: &mut Builder<K>,
        arcs: &[CircleArc],
        isolated: &[(usize, usize)],
    ) -> Vec<Vec<usize>> {
        let nc = b.circles.len();
        let mut arcs_on: Vec<Vec<usize>> = vec![Vec::new(); nc];
        for (a, arc) in arcs.iter().enumerate() {
            arcs_on[arc.circle].push(a);
        }
        let mut on: Vec<Vec<usize>> = vec![Vec::new(); nc];
        for arc in arcs {
            if let Some((s, e)) = arc.ends {
                on[arc.circle].push(s);
                on[arc.circle].push(e);
            }
        }
        let covers = |b: &Builder<K>, c: usize, x: &K::Dir| -> bool {
            arcs_on[c].iter().any(|&a| match arcs[a].ends {
                None => true,
                Some((s, e)) => on_arc::<K>(&b.circles[c], &b.points[s], &b.points[e], x),
            })
        };
        let with_arcs: Vec<usize> = (0..nc).filter(|&c| !arcs_on[c].is_empty()).collect();
        for (i, &ca) in with_arcs.iter().enumerate() {
            for &cb in &with_arcs[i + 1..] {
                let x = K::cross3(&b.circles[ca], &b.circles[cb]);
                if K::is_zero3(&x) {
                    continue;
                }
                for p in [x.clone(), K::neg3(&x)] {
                    if covers(b, ca, &p) && covers(b, cb, &p) {
                        let v = b.point(p);
                        on[ca].push(v);
                        on[cb].push(v);
                    }
                }
            }
        }
        for &(_, v) in isolated {
            for &c in &with_arcs {
                if K::dot3(&b.circles[c], &b.points[v]).is_zero() && covers(b, c, &b.points[v]) {
                    on[c].push(v);
                }
            }
        }
        for c in 0..nc {
            on[c].sort_unstable();
            on[c].dedup();
            if on[c].is_empty() && arcs_on[c].iter().any(|&a| arcs[a].ends.is_none()) {
                let n = b.circles[c].clone();
                let mut x = K::cross3(&n, &K::from_ints3([0, 0, 1]));
                if K::is_zero3(&x) {
                    x = K::from_ints3([1, 0, 0]);
                }
                let v = b.point(x);
                on[c].push(v);
            }
            let n = b.circles[c].clone();
            if on[c].len() > 1 {
                let base = b.points[on[c][0]].clone();
                let pts = &b.points;
                merge_sort_by(&mut on[c], |&x, &y| {
                    ccw_cmp_on_circle::<K>(&n, &base, &pts[x], &pts[y])
                });
            }
        }
        on
    }

    /// Connected components of the vertex graph (consecutive vertices on covered parts, and
    /// isolated points on their own).
    fn components(b: &Builder<K>, arcs: &[CircleArc], on: &[Vec<usize>]) -> Vec<Vec<usize>> {
        let np = b.points.len();
        let mut uf = UnionFind::new(np);
        let mut present = vec![false; np];
        let mut arcs_on: Vec<Vec<usize>> = vec![Vec::new(); b.circles.len()];
        for (a, arc) in arcs.iter().enumerate() {
            arcs_on[arc.circle].push(a);
        }
        for (c, verts) in on.iter().enumerate() {
            let n = &b.circles[c];
            let m = verts.len();
            for k in 0..m {
                present[verts[k]] = true;
                if m < 2 {
                    continue;
                }
                let (from, to) = (verts[k], verts[(k + 1) % m]);
                let mid = arc_midpoint::<K>(n, &b.points[from], &b.points[to]);
                let covered = arcs_on[c].iter().any(|&a| match arcs[a].ends {
                    None => true,
                    Some((s, e)) => on_arc::<K>(n, &b.points[s], &b.points[e], &mid),
                });
                if covered {
                    uf.union(from, to);
                }
            }
        }
        // isolated points are holes of dimension 0: they never split a face, so they need no
        // connector (those on a circle's arcs are already in its vertex list)
        let mut groups: HashMap<usize, Vec<usize>> = HashMap::new();
        for v in 0..np {
            if present[v] {
                let r = uf.find(v);
                groups.entry(r).or_default().push(v);
            }
        }
        let mut comps: Vec<Vec<usize>> = groups.into_values().collect();
        comps.sort();
        comps
    }

    /// Sets containing every vertex, edge and face, updated incrementally along circles.
    fn compute_membership(&mut self, on_circle: &[Vec<usize>]) {
        let nr = self.regions.len();
        let incident: Vec<Vec<u32>> = self
            .vertices
            .iter()
            .map(|v| {
                let mut r: Vec<u32> = v.incidence.iter().map(|x| x.0).collect();
                r.sort_unstable();
                r.dedup();
                r
            })
            .collect();
        let mut done = vec![false; self.vertices.len()];
        let mut member = vec![false; nr];
        let mut members: Vec<u32> = Vec::new();
        let direct = |regions: &[SphericalRegion<K::Dir>], d: &K::Dir| -> Vec<u32> {
            (0..regions.len() as u32)
                .filter(|&r| in_set::<K>(&regions[r as usize], d))
                .collect()
        };
        let collect = |member: &[bool], members: &mut Vec<u32>| -> Vec<u32> {
            members.retain(|&r| member[r as usize]);
            members.sort_unstable();
            members.dedup();
            members.clone()
        };
        let mut edge_from: HashMap<(usize, usize), usize> = HashMap::new();
        for (e, edge) in self.edges.iter().enumerate() {
            edge_from.insert((edge.circle, edge.from), e);
        }
        for (c, verts) in on_circle.iter().enumerate() {
            let m = verts.len();
            if m == 0 {
                continue;
            }
            let n = self.circles[c].clone();
            let covered = |k: usize| edge_from.contains_key(&(c, verts[k % m]));
            let start = (0..m)
                .find(|&k| covered(k) && !covered(k + m - 1))
                .unwrap_or(0);
            let mut have = false;
            for step in 0..=m {
                let k = start + step;
                let v = verts[k % m];
                if have {
                    for &r in &incident[v] {
                        member[r as usize] = false;
                    }
                    let inside = collect(&member, &mut members);
                    if done[v] {
                        if self.vertices[v].inside != inside {
                            self.consistent = false;
                        }
                    } else {
                        self.vertices[v].inside = inside;
                        done[v] = true;
                    }
                }
                if step == m {
                    break;
                }
                match edge_from.get(&(c, v)) {
                    Some(&e) => {
                        let to = self.edges[e].to;
                        let mid =
                            arc_midpoint::<K>(&n, &self.vertices[v].dir, &self.vertices[to].dir);
                        if !have {
                            for &r in &members {
                                member[r as usize] = false;
                            }
                            members = direct(&self.regions, &mid);
                            for &r in &members {
                                member[r as usize] = true;
                            }
                            have = true;
                        } else {
                            for &r in &incident[v] {
                                let now = in_set::<K>(&self.regions[r as usize], &mid);
                                member[r as usize] = now;
                                if now {
                                    members.push(r);
                                }
                            }
                        }
                        self.edges[e].inside = collect(&member, &mut members);
                    }
                    None => have = false,
                }
            }
        }
        for (v, d) in done.iter().enumerate() {
            if !d {
                self.vertices[v].inside = direct(&self.regions, &self.vertices[v].dir);
            }
        }
        // faces: an edge's sets plus the sets it bounds on the face's side
        let nh = 2 * self.edges.len();
        let mut any_half = vec![usize::MAX; self.true_faces.len()];
        for h in 0..nh {
            let tf = self.true_face_of[self.face_of[h]];
            if any_half[tf] == usize::MAX {
                any_half[tf] = h;
            }
        }
        for f in 0..self.true_faces.len() {
            let h = self.true_faces[f].boundary;
            let inside = if h == usize::MAX {
                // a face without real boundary: no arcs at all, or only virtual ones
                if any_half[f] != usize::MAX {
                    self.edges[any_half[f] / 2].inside.clone()
                } else {
                    // no edge at all: any direction that is not a vertex is in the face
                    direct(&self.regions, &self.probe_off_vertices())
                }
            } else {
                let e = &self.edges[h / 2];
                let left_positive = h.is_multiple_of(2);
                let mut inside = e.inside.clone();
                for &(r, pos) in &e.bounding {
                    if pos == left_positive {
                        inside.push(r);
                    }
                }
                inside.sort_unstable();
                inside.dedup();
                inside
            };
            self.true_faces[f].inside = inside;
        }
    }

    /// Checks the invariants (exact kernels): the construction was consistent (every vertex
    /// reached from several circles got the same sets, the graph is connected, Euler's
    /// relation V − E + F = 2 holds for the refined arrangement); vertices are distinct
    /// directions; every edge lies on its circle; a set contains a face iff it contains a
    /// direct test point of it. Returns the first violation.
    pub fn sanity_check(&self) -> Result<(), String> {
        if !self.consistent {
            return Err(
                "inconsistent construction (contradictory signs, or a disconnected graph)".into(),
            );
        }
        let mut keys = std::collections::HashSet::new();
        for (i, v) in self.vertices.iter().enumerate() {
            if !keys.insert(K::key3(&v.dir)) {
                return Err(format!("vertex {i} repeats another"));
            }
        }
        for (i, e) in self.edges.iter().enumerate() {
            let n = &self.circles[e.circle];
            for v in [e.from, e.to] {
                if !K::dot3(n, &self.vertices[v].dir).is_zero() {
                    return Err(format!("edge {i} has an endpoint off its circle"));
                }
            }
        }
        for f in 0..self.true_faces.len() {
            let p = self.face_interior(f);
            let direct: Vec<u32> = (0..self.regions.len() as u32)
                .filter(|&r| in_set::<K>(&self.regions[r as usize], &p))
                .collect();
            if direct != self.true_faces[f].inside {
                return Err(format!(
                    "face {f}: its sets differ from a direct test at an interior point"
                ));
            }
        }
        Ok(())
    }

    /// A direction that is not a vertex (for an arrangement without edges).
    fn probe_off_vertices(&self) -> K::Dir {
        let keys: std::collections::HashSet<K::DirKey> =
            self.vertices.iter().map(|v| K::key3(&v.dir)).collect();
        [
            [0, 0, 1],
            [1, 0, 0],
            [0, 1, 0],
            [1, 2, 3],
            [-3, 1, 2],
            [2, -3, 1],
        ]
        .into_iter()
        .map(|v| K::from_ints3(v))
        .find(|d| !keys.contains(&K::key3(d)))
        .unwrap_or_else(|| K::from_ints3([5, 7, 11]))
    }

    /// Numbers of true vertices, true edges and true faces.
    pub fn cell_counts(&self) -> (usize, usize, usize) {
        (
            self.vertices.iter().filter(|v| v.real).count(),
            self.true_edges.len(),
            self.true_faces.len(),
        )
    }

    /// Regions containing a true edge's relative interior.
    pub fn edge_inside(&self, e: &TrueEdge) -> &[u32] {
        &self.edges[e.pieces[0]].inside
    }

    /// The endpoints and normal of a true edge (`None` ends for a whole circle).
    pub fn edge_geometry(&self, e: &TrueEdge) -> (Option<(K::Dir, K::Dir)>, K::Dir) {
        let n = self.circles[e.circle].clone();
        (
            e.ends
                .map(|(a, b)| (self.vertices[a].dir.clone(), self.vertices[b].dir.clone())),
            n,
        )
    }

    /// A direction strictly inside a true face: from the midpoint of a boundary edge, towards
    /// the face, stopping halfway to the first arc met.
    pub fn face_interior(&self, f: usize) -> K::Dir {
        let h = self.true_faces[f].boundary;
        if h == usize::MAX {
            // no real arc at all: the face is the sphere minus isolated points
            return self.probe_off_vertices();
        }
        let e = &self.edges[h / 2];
        let n = &self.circles[e.circle];
        let m = arc_midpoint::<K>(n, &self.vertices[e.from].dir, &self.vertices[e.to].dir);
        let side = if h.is_multiple_of(2) {
            n.clone()
        } else {
            K::neg3(n)
        };
        let g = K::cross3(&m, &side);
        let mut closest = side.clone();
        // strictly between m and the current closest point, on the way towards `side`
        let ahead = |p: &K::Dir, closest: &K::Dir| {
            K::det3(&g, &m, p) == Sign::Positive && K::det3(&g, p, closest) == Sign::Positive
        };
        for arc in self.arcs.iter().filter(|a| a.region.is_some()) {
            let nc = &self.circles[arc.circle];
            let x = K::cross3(&g, nc);
            if K::is_zero3(&x) {
                // the arc lies on the circle we walk along (a crack, say): it starts where we
                // would first meet it — one of its endpoints (it cannot contain m: m would be
                // a vertex)
                if let Some((s, t)) = arc.ends {
                    for p in [&self.vertices[s].dir, &self.vertices[t].dir] {
                        if ahead(p, &closest) {
                            closest = p.clone();
                        }
                    }
                }
                continue;
            }
            for p in [x.clone(), K::neg3(&x)] {
                let on = match arc.ends {
                    None => true,
                    Some((s, t)) => {
                        on_arc::<K>(nc, &self.vertices[s].dir, &self.vertices[t].dir, &p)
                    }
                };
                if on && ahead(&p, &closest) {
                    closest = p;
                }
            }
        }
        // an isolated boundary point on the way is a cell of its own: stop before it too
        for &(_, v) in &self.isolated {
            let p = &self.vertices[v].dir;
            if K::dot3(&g, p).is_zero() && ahead(p, &closest) {
                closest = p.clone();
            }
        }
        K::add3(&m, &closest)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{Exact, IntVec3};

    fn d(x: i64, y: i64, z: i64) -> IntVec3 {
        Exact::from_ints3([x, y, z])
    }

    #[test]
    fn octant_and_lune() {
        // the open positive octant: 3 arcs, 3 vertices, 3 edges, 2 faces
        let oct = SphericalRegion::convex(0, vec![d(1, 0, 0), d(0, 1, 0), d(0, 0, 1)]);
        let arr = S2Arrangement::<Exact>::new(vec![oct.clone()]);
        assert!(arr.consistent);
        assert_eq!(arr.sanity_check(), Ok(()));
        assert_eq!(arr.cell_counts(), (3, 3, 2));
        let inside: Vec<usize> = (0..arr.true_faces.len())
            .filter(|&f| arr.true_faces[f].inside == vec![0])
            .collect();
        assert_eq!(inside.len(), 1);
        let p = arr.face_interior(inside[0]);
        assert!(in_set::<Exact>(&oct, &p));
        // a lune and a far small region: two components joined by a virtual connector
        let lune = SphericalRegion::convex(1, vec![d(0, 0, 1), d(1, 0, 0)]);
        let small = SphericalRegion::convex(
            2,
            vec![d(-10, 1, 0), d(-10, -1, 0), d(-10, 0, 1), d(-10, 0, -1)],
        );
        let arr = S2Arrangement::<Exact>::new(vec![lune, small.clone()]);
        assert!(arr.consistent);
        let (v, e, f) = arr.cell_counts();
        // lune: 2 vertices, 2 edges; small square: 4 vertices, 4 edges; faces: 2 + 1 (inside the square)
        assert_eq!((v, e, f), (6, 6, 3));
        for (fi, face) in arr.true_faces.iter().enumerate() {
            let p = arr.face_interior(fi);
            let direct: Vec<u32> = (0..arr.regions.len() as u32)
                .filter(|&r| in_set::<Exact>(&arr.regions[r as usize], &p))
                .collect();
            assert_eq!(direct, face.inside, "face {fi}");
        }
        for v in arr.vertices.iter().filter(|v| v.real) {
            let direct: Vec<u32> = (0..arr.regions.len() as u32)
                .filter(|&r| in_set::<Exact>(&arr.regions[r as usize], &v.dir))
                .collect();
            assert_eq!(direct, v.inside);
        }
    }
}
