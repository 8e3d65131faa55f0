//! Construction of the arrangement (steps 1–5 of the module docs, up to the faces): circles, the boundary
//! arcs of the unions, vertices, connectors, the edge pieces and the rotation system around
//! every vertex — the geometric half. The combinatorial half (faces, true cells) is
//! [`super::topology`], the sets containing every cell [`super::membership`].

use super::geometry::{Leftover, arc_midpoint, boundary_arc, ccw_cmp_on_circle, on_arc, uncovered};
use super::index;
use super::topology::{self, UnionFind};
use super::{CircleArc, S2Arrangement, S2Edge, S2Vertex, SphericalRegion};
use crate::arrangement::sort::merge_sort_by;
use crate::exact::row_kernel::FxHasher;
use crate::exact::{Kernel3, Sign};
use std::collections::HashMap;
use std::hash::BuildHasherDefault;

/// The identities of circles and points: a fast hash (the keys are exact integers of the
/// kernel, no adversary chooses them).
type Index<K> = HashMap<<K as Kernel3>::DirKey, usize, BuildHasherDefault<FxHasher>>;

pub(super) struct Builder<K: Kernel3> {
    circles: Vec<K::Dir>,
    circle_index: Index<K>,
    points: Vec<K::Dir>,
    point_index: Index<K>,
    consistent: bool,
}

impl<K: Kernel3> Builder<K> {
    fn new() -> Builder<K> {
        Builder {
            circles: Vec::new(),
            circle_index: Index::<K>::default(),
            points: Vec::new(),
            point_index: Index::<K>::default(),
            consistent: true,
        }
    }

    /// The circle of normal `h`, and whether `h` is its canonical normal.
    fn circle(&mut self, h: &K::Dir) -> (usize, bool) {
        let h = &K::reduce3(h);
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
        let d = K::reduce3(&d);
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

/// The arcs on each circle (indices into `arcs`).
fn arcs_on(circles: usize, arcs: &[CircleArc]) -> Vec<Vec<usize>> {
    let mut on: Vec<Vec<usize>> = vec![Vec::new(); circles];
    for (a, arc) in arcs.iter().enumerate() {
        on[arc.circle].push(a);
    }
    on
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
        let mut b = Builder::<K>::new();
        // 1–2. circles, boundary arcs of the unions, isolated boundary points
        let (mut arcs, isolated) = Self::boundary_arcs(&mut b, &regions);
        let real_arcs = arcs.len();
        // 3. vertices of the real arcs; 4. connectors
        let on_circle = Self::connect(&mut b, &mut arcs, &isolated);
        let arcs_on = arcs_on(b.circles.len(), &arcs);
        let vertices = Self::vertex_records(&b, &arcs, real_arcs, &arcs_on, &on_circle, &isolated);
        // 5. edges, and the half-edges around every vertex in counter-clockwise order
        let (edges, circle_edges) = Self::edge_pieces(&b, &arcs, &arcs_on, &on_circle);
        let rotation = Self::rotation_system(&b, &edges);
        // faces of the refined arrangement; the true cells (step 4's virtual pieces merged back)
        let faces = topology::faces(&edges, &rotation);
        let true_cells = topology::true_cells(&edges, &vertices, &circle_edges, &faces);
        let mut arr = S2Arrangement {
            regions,
            isolated,
            circles: b.circles,
            arcs,
            vertices,
            edges,
            next: faces.next,
            face_of: faces.face_of,
            refined_faces: faces.count,
            true_face_of: true_cells.true_face_of,
            true_edges: true_cells.true_edges,
            true_faces: true_cells.true_faces,
            consistent: b.consistent && faces.consistent,
        };
        arr.compute_membership(&on_circle);
        arr
    }

    /// Steps 1–2: the boundary arcs of every set's union (parts of a region's boundary
    /// inside another region of the same set removed) and its isolated boundary points
    /// `(set, vertex)`.
    fn boundary_arcs(
        b: &mut Builder<K>,
        regions: &[SphericalRegion<K::Dir>],
    ) -> (Vec<CircleArc>, Vec<(usize, usize)>) {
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
        (arcs, isolated)
    }

    /// Steps 3–4: the vertices on every circle; when the arcs form several connected pieces,
    /// one virtual connector arc from each piece to the hub (+z), and the vertices again.
    fn connect(
        b: &mut Builder<K>,
        arcs: &mut Vec<CircleArc>,
        isolated: &[(usize, usize)],
    ) -> Vec<Vec<usize>> {
        let mut on_circle = Self::vertices(b, arcs, isolated);
        let components = Self::components(b, arcs, &on_circle);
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
            on_circle = Self::vertices(b, arcs, isolated);
            if Self::components(b, arcs, &on_circle).len() > 1 {
                b.consistent = false;
            }
        }
        on_circle
    }

    /// The vertex records: the real arcs through each vertex (with whether it is an
    /// endpoint), the isolated points, and which vertices are true ones.
    fn vertex_records(
        b: &Builder<K>,
        arcs: &[CircleArc],
        real_arcs: usize,
        arcs_on: &[Vec<usize>],
        on_circle: &[Vec<usize>],
        isolated: &[(usize, usize)],
    ) -> Vec<S2Vertex<K::Dir>> {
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
        for &(r, v) in isolated {
            vertices[v].incidence.push((r as u32, u32::MAX, true));
        }
        for v in vertices.iter_mut() {
            let mut circles: Vec<u32> = v.incidence.iter().map(|x| x.1).collect();
            circles.sort_unstable();
            circles.dedup();
            v.real = v.incidence.iter().any(|x| x.2) || circles.len() >= 2;
        }
        vertices
    }

    /// Step 5: the edge pieces between consecutive vertices of each circle's covered parts,
    /// and the pieces of each circle.
    fn edge_pieces(
        b: &Builder<K>,
        arcs: &[CircleArc],
        arcs_on: &[Vec<usize>],
        on_circle: &[Vec<usize>],
    ) -> (Vec<S2Edge>, Vec<Vec<usize>>) {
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
        (edges, circle_edges)
    }

    /// The rotation system: the outgoing half-edges of every vertex (`2e` along edge `e`,
    /// `2e + 1` against it) in counter-clockwise order around it.
    fn rotation_system(b: &Builder<K>, edges: &[S2Edge]) -> Vec<Vec<usize>> {
        let np = b.points.len();
        let nh = 2 * edges.len();
        let origin = |h: usize| topology::origin(edges, h);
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
        for (v, list) in out.iter_mut().enumerate() {
            if list.len() > 1 {
                let base = tangents[list[0]].clone();
                let vd = b.points[v].clone();
                merge_sort_by(list, |&x, &y| {
                    ccw_cmp_on_circle::<K>(&vd, &base, &tangents[x], &tangents[y])
                });
            }
        }
        out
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
        // the pairs of circles whose arcs' boxes overlap (a superset of the crossing pairs),
        // in the order of the pairs of the direct loop
        for (ca, cb) in index::candidate_pairs::<K>(&b.circles, &b.points, arcs) {
            {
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
}
