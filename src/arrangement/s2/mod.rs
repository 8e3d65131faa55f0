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
//! Files: geometry (predicates and constructions on S², nothing combinatorial) in
//! `geometry.rs`; steps 1–5 in `construction.rs`; steps 6–7 (faces, true cells: no
//! geometry) in `topology.rs`; the sets containing every cell in `membership.rs`; the
//! invariant checker in `sanity.rs`.
//!
//! Complexity: O(C²·a) for the vertices (C circles, a arcs per circle), O(V log V)
//! for edges and faces, plus O(Σ incidences) region updates.

mod construction;
mod geometry;
mod index;
mod membership;
mod sanity;
mod topology;

pub use geometry::{arc_midpoint, ccw_cmp_on_circle, in_region, in_set, on_arc};
pub use sanity::S2SanityError;

use crate::exact::Kernel3;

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

impl<K: Kernel3> S2Arrangement<K> {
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
