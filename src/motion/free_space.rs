//! Exact translational motion planning in the plane: the free space of a rigid set of
//! polygons translating among fixed polygons, its connected components, and paths.
//!
//! Wilson et al. (`000`), Section 4.1: the C-obstacle of a moving piece `A` among a fixed
//! piece `B` (reference point at the origin of the assembled placement) is `B ⊖ A`;
//! translating by `t` makes the interiors meet iff `t ∈ int(B ⊖ A)`. The free space of
//! a rigid subassembly `S` is `F = R² ∖ ⋃ int(B ⊖ A)` over the convex pieces `A` of `S` and
//! `B` of the rest: a **closed** set, so contacts and sliding are allowed, and `F` may
//! contain zero-width corridors (edges with obstacles on both sides) and isolated points.
//! These are exactly what the tight gates of the NP-hardness gadget
//! ([`crate::hardness::gadget`]) are made of.
//!
//! [`FreeSpace2`] builds `F` as an exact cell complex:
//! 1. the free part of every supporting line of obstacle edges, every free interval
//!    knowing on which sides an obstacle lies ([`super::prune`]);
//! 2. the planar graph of those intervals ([`super::graph`]);
//! 3. its vertical decomposition ([`super::trap`]): trapezoids, free or not by the
//!    flags of their bottom and top edges;
//! 4. cells = graph vertices (all free), graph edges (all free), free trapezoids;
//!    adjacency = incidence; connected components by union-find; paths by breadth-first
//!    search, as polygonal chains with rational vertices (consecutive vertices lie in the
//!    closure of one convex cell, so every segment is free).
//!
//! Arithmetic is exact: `i128` when the obstacle coordinates have at most
//! [`MOTION_I128_BITS`] bits (no predicate can overflow up to
//! [`MOTION_UNCHECKED_BITS`](crate::exact::num::bounds::MOTION_UNCHECKED_BITS) bits;
//! beyond, predicates detect overflow and recompute on big integers — see `num`),
//! `BigInt` otherwise. Paths can be checked independently by
//! [`super::check_translation_path`], which never looks at the arrangement.
//!
//! This is the first piece of the interference diagram of Section 4: [`super::c_obstacles`] gives
//! the labelled C-obstacles `X/Y` of any pairs of parts, and the free space of any
//! subassembly is the complement of the obstacles of its pairs with the rest.
//!
//! Complexity: for `N` obstacles with `v` vertices in all, pruning costs O(v log v + Σ k)
//! for `k` candidates per cluster of collinear edges; the graph and the decomposition are
//! O(P log P) for `P` free points — the free boundary, not the full arrangement of all
//! obstacle edges.

use super::graph::{Graph, build_graph};
use super::index::Bvh;
use super::num::HPoint;
use crate::exact::num::Int;
use crate::exact::num::bounds::{MOTION_I128_BITS, MOTION_QUERY_I128_BITS};

/// A progress callback: `(stage, done, total)`.
pub(crate) type Progress<'a> = &'a mut dyn FnMut(&'static str, usize, usize);
use super::obstacles::{c_obstacles, translation_obstacles};
use super::prune::{Obstacle, prune_lines};
use super::trap::{Bound, CellRef, Decomposition, Portal, decompose};
use crate::blocking::PartSet;
use crate::exact::{Sign, bits};
use crate::geom2::Assembly2;
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed};
use std::collections::VecDeque;

/// A point of the translation plane (exact): the one rational point type.
pub use crate::exact::RatPoint as RatPoint2;

/// A cell of the free space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum FreeCell {
    /// A vertex of the free-boundary graph.
    Vertex(usize),
    /// An open edge of the free-boundary graph.
    Edge(usize),
    /// An open trapezoid of a free face.
    Trapezoid(usize),
}

/// Sizes of a free-space computation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FreeSpaceStats {
    /// C-obstacles.
    pub obstacles: usize,
    /// Bits of the largest obstacle coordinate.
    pub obstacle_bits: u64,
    /// Whether the computation ran on `i128` (else `BigInt`).
    pub machine_integers: bool,
    /// Obstacle edges (before merging collinear ones).
    pub obstacle_edges: usize,
    /// Vertices of the free-boundary graph.
    pub vertices: usize,
    /// Edges of the free-boundary graph.
    pub edges: usize,
    /// Trapezoids of the vertical decomposition (free and not).
    pub trapezoids: usize,
    /// Free trapezoids.
    pub free_trapezoids: usize,
    /// Connected components of the free space.
    pub components: usize,
}

/// An input polygon the planner cannot take.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FreeSpaceError {
    /// Obstacle `index` (or, for [`FreeSpace2::translating`], the moving or fixed piece) is
    /// not a convex counter-clockwise polygon with at least three distinct consecutive
    /// vertices and positive area.
    NotConvex {
        /// `"obstacle"`, `"moving piece"` or `"fixed piece"`.
        what: &'static str,
        /// Its index.
        index: usize,
    },
}

impl std::fmt::Display for FreeSpaceError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FreeSpaceError::NotConvex { what, index } => write!(
                f,
                "{what} {index} is not a convex counter-clockwise polygon with positive area"
            ),
        }
    }
}

impl std::error::Error for FreeSpaceError {}

/// Whether a ring is convex, counter-clockwise (straight vertices allowed), without
/// repeated consecutive vertices, with positive area. Exact; O(n).
pub fn is_convex_ccw_polygon(p: &[[BigInt; 2]]) -> bool {
    let n = p.len();
    if n < 3 {
        return false;
    }
    let mut area = BigInt::from(0);
    for i in 0..n {
        let (a, b, c) = (&p[i], &p[(i + 1) % n], &p[(i + 2) % n]);
        if a == b {
            return false;
        }
        let turn = (&b[0] - &a[0]) * (&c[1] - &b[1]) - (&b[1] - &a[1]) * (&c[0] - &b[0]);
        if turn.is_negative() {
            return false;
        }
        area += &a[0] * &b[1] - &a[1] * &b[0];
    }
    area.is_positive()
}

fn check_all(polys: &[Vec<[BigInt; 2]>], what: &'static str) -> Result<(), FreeSpaceError> {
    match polys.iter().position(|p| !is_convex_ccw_polygon(p)) {
        Some(index) => Err(FreeSpaceError::NotConvex { what, index }),
        None => Ok(()),
    }
}

/// A query point is not in the free space (it lies inside an obstacle).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NotFree {
    /// The point.
    pub point: Box<RatPoint2>,
}

impl std::fmt::Display for NotFree {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the translation ({}, {}) is not free",
            self.point[0], self.point[1]
        )
    }
}

impl std::error::Error for NotFree {}

struct Arr<T> {
    graph: Graph<T>,
    dec: Decomposition,
    comp: Vec<u32>,
    ncomp: usize,
    adj_start: Vec<u32>,
    adj: Vec<(u32, Portal)>,
}

enum Core {
    Small(Arr<i128>),
    Big(Arr<BigInt>),
}

/// The exact free space of a translating rigid set (see the module documentation).
pub struct FreeSpace2 {
    core: Core,
    /// Sizes.
    pub stats: FreeSpaceStats,
}

const NONE: u32 = u32::MAX;

fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let p = parent[x as usize];
        parent[x as usize] = parent[p as usize];
        x = p;
    }
    x
}

fn unite(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        parent[ra.max(rb) as usize] = ra.min(rb);
    }
}

impl<T: Int> Arr<T> {
    fn build(
        obstacles: Vec<Vec<[T; 2]>>,
        stats: &mut FreeSpaceStats,
        progress: Progress,
    ) -> Arr<T> {
        let obs: Vec<Obstacle<T>> = obstacles.into_iter().map(Obstacle::new).collect();
        let bvh = Bvh::new(obs.iter().map(|o| o.bbox).collect());
        let graph = build_graph(prune_lines(&obs, &bvh, progress));
        let dec = decompose(&graph, progress);
        let (nv, ne, nt) = (graph.vertices.len(), graph.edges.len(), dec.traps.len());
        let node = |c: CellRef| -> u32 {
            match c {
                CellRef::V(v) => v,
                CellRef::E(e) => nv as u32 + e,
                CellRef::T(t) => (nv + ne) as u32 + t,
            }
        };
        let total = nv + ne + nt;
        let free_node =
            |x: u32| -> bool { (x as usize) < nv + ne || dec.traps[x as usize - nv - ne].free };
        // adjacency lists (both directions), free cells only
        let mut pairs: Vec<(u32, u32, Portal)> = Vec::new();
        for (ei, e) in graph.edges.iter().enumerate() {
            let en = nv as u32 + ei as u32;
            pairs.push((en, e.a, Portal::Vertex(e.a)));
            pairs.push((en, e.b, Portal::Vertex(e.b)));
        }
        for (ti, t) in dec.traps.iter().enumerate() {
            if !t.free {
                continue;
            }
            let tn = (nv + ne + ti) as u32;
            for e in [t.bottom, t.top].into_iter().flatten() {
                pairs.push((
                    tn,
                    nv as u32 + e,
                    Portal::EdgeInTrap {
                        edge: e,
                        trap: ti as u32,
                    },
                ));
            }
        }
        for &(ca, cb, p) in &dec.adjacent {
            let (a, b) = (node(ca), node(cb));
            if let (CellRef::T(_), CellRef::T(_)) = (ca, cb) {
                debug_assert_eq!(
                    free_node(a),
                    free_node(b),
                    "two trapezoids of one face disagree"
                );
            }
            if free_node(a) && free_node(b) {
                pairs.push((a, b, p));
            }
        }
        let mut deg = vec![0u32; total + 1];
        for &(a, b, _) in &pairs {
            deg[a as usize] += 1;
            deg[b as usize] += 1;
        }
        let mut adj_start = vec![0u32; total + 1];
        for i in 0..total {
            adj_start[i + 1] = adj_start[i] + deg[i];
        }
        let mut fill = adj_start.clone();
        let mut adj = vec![(0u32, Portal::Vertex(0)); pairs.len() * 2];
        let mut parent: Vec<u32> = (0..total as u32).collect();
        for &(a, b, p) in &pairs {
            adj[fill[a as usize] as usize] = (b, p);
            fill[a as usize] += 1;
            adj[fill[b as usize] as usize] = (a, p);
            fill[b as usize] += 1;
            unite(&mut parent, a, b);
        }
        let mut comp = vec![NONE; total];
        let mut ncomp = 0usize;
        let mut label = vec![NONE; total];
        for x in 0..total as u32 {
            if !free_node(x) {
                continue;
            }
            let r = find(&mut parent, x);
            if label[r as usize] == NONE {
                label[r as usize] = ncomp as u32;
                ncomp += 1;
            }
            comp[x as usize] = label[r as usize];
        }
        stats.obstacle_edges = graph.pieces;
        stats.vertices = nv;
        stats.edges = ne;
        stats.trapezoids = nt;
        stats.free_trapezoids = dec.traps.iter().filter(|t| t.free).count();
        stats.components = ncomp;
        Arr {
            graph,
            dec,
            comp,
            ncomp,
            adj_start,
            adj,
        }
    }

    fn nv(&self) -> usize {
        self.graph.vertices.len()
    }

    fn ne(&self) -> usize {
        self.graph.edges.len()
    }

    fn node_of(&self, c: FreeCell) -> u32 {
        match c {
            FreeCell::Vertex(v) => v as u32,
            FreeCell::Edge(e) => (self.nv() + e) as u32,
            FreeCell::Trapezoid(t) => (self.nv() + self.ne() + t) as u32,
        }
    }

    fn cell_of(&self, x: u32) -> FreeCell {
        let (nv, ne) = (self.nv(), self.ne());
        let x = x as usize;
        if x < nv {
            FreeCell::Vertex(x)
        } else if x < nv + ne {
            FreeCell::Edge(x - nv)
        } else {
            FreeCell::Trapezoid(x - nv - ne)
        }
    }

    /// The cell containing a query point, `Err` when the point is inside an obstacle.
    /// Computes in `Q`, which must hold every predicate on the query (see [`FreeSpace2::locate`]).
    fn locate<Q: Int>(&self, q: &HPoint<Q>) -> Result<FreeCell, ()> {
        let g = &self.graph;
        if let (Some(x), Some(y), Some(w)) = (
            T::from_bigint(&q.x.to_bigint()),
            T::from_bigint(&q.y.to_bigint()),
            T::from_bigint(&q.w.to_bigint()),
        ) && let Some(&v) = g.index.get(&HPoint::new(x, y, w))
        {
            return Ok(FreeCell::Vertex(v as usize));
        }
        let vq = |v: u32| g.vertices[v as usize].convert::<Q>();
        let side = |e: u32| {
            g.lines[g.edges[e as usize].line as usize]
                .convert::<Q>()
                .side(q)
        };
        for (ei, e) in g.edges.iter().enumerate() {
            if side(ei as u32) == Sign::Zero
                && vq(e.a).cmp_lex(q).is_lt()
                && q.cmp_lex(&vq(e.b)).is_lt()
            {
                return Ok(FreeCell::Edge(ei));
            }
        }
        let mut inside_forbidden = false;
        for (ti, t) in self.dec.traps.iter().enumerate() {
            if t.xl.is_some_and(|v| vq(v).cmp_x(q).is_gt())
                || t.xr.is_some_and(|v| vq(v).cmp_x(q).is_lt())
            {
                continue;
            }
            let above = t.bottom.is_none_or(|e| side(e) == Sign::Positive);
            let below = t.top.is_none_or(|e| side(e) == Sign::Negative);
            if above && below {
                if t.free {
                    return Ok(FreeCell::Trapezoid(ti));
                }
                inside_forbidden = true;
            }
        }
        debug_assert!(
            inside_forbidden,
            "every point is in some trapezoid's closure"
        );
        Err(())
    }

    fn vertex_point(&self, v: u32) -> RatPoint2 {
        let p = self.graph.vertices[v as usize].to_big();
        [
            BigRational::new(p.x, p.w.clone()),
            BigRational::new(p.y, p.w),
        ]
    }

    fn line_y_at(&self, edge: u32, x: &BigRational) -> BigRational {
        let l = self.graph.lines[self.graph.edges[edge as usize].line as usize].to_big();
        // d.x·y − d.y·x = c
        (BigRational::from_integer(l.c) + BigRational::from_integer(l.d[1].clone()) * x)
            / BigRational::from_integer(l.d[0].clone())
    }

    fn portal_point(&self, p: Portal) -> RatPoint2 {
        let two = BigRational::from_integer(2.into());
        match p {
            Portal::Vertex(v) => self.vertex_point(v),
            Portal::EdgeMid(e) => {
                let e = &self.graph.edges[e as usize];
                let (a, b) = (self.vertex_point(e.a), self.vertex_point(e.b));
                [(&a[0] + &b[0]) / &two, (&a[1] + &b[1]) / &two]
            }
            Portal::Interval { xv, lo, hi } => {
                let x = self.vertex_point(xv)[0].clone();
                let y_of = |b: Bound| -> Option<BigRational> {
                    match b {
                        Bound::Vertex(v) => Some(self.vertex_point(v)[1].clone()),
                        Bound::Edge(e) => Some(self.line_y_at(e, &x)),
                        Bound::Infinite => None,
                    }
                };
                let one = BigRational::one();
                let y = match (y_of(lo), y_of(hi)) {
                    (Some(a), Some(b)) => (a + b) / &two,
                    (Some(a), None) => a + one,
                    (None, Some(b)) => b - one,
                    (None, None) => BigRational::from_integer(0.into()),
                };
                [x, y]
            }
            Portal::EdgeInTrap { edge, trap } => {
                let t = &self.dec.traps[trap as usize];
                let xl = self.vertex_point(t.xl.expect("bounded trapezoid"))[0].clone();
                let xr = self.vertex_point(t.xr.expect("bounded trapezoid"))[0].clone();
                let x = (xl + xr) / &two;
                let y = self.line_y_at(edge, &x);
                [x, y]
            }
        }
    }

    fn path(&self, from: u32, to: u32) -> Option<Vec<Portal>> {
        if self.comp[from as usize] != self.comp[to as usize] {
            return None;
        }
        let total = self.comp.len();
        let mut prev: Vec<(u32, Option<Portal>)> = vec![(NONE, None); total];
        let mut queue = VecDeque::new();
        prev[from as usize] = (from, None);
        queue.push_back(from);
        while let Some(x) = queue.pop_front() {
            if x == to {
                break;
            }
            let (s, e) = (self.adj_start[x as usize], self.adj_start[x as usize + 1]);
            for &(y, p) in &self.adj[s as usize..e as usize] {
                if prev[y as usize].0 == NONE {
                    prev[y as usize] = (x, Some(p));
                    queue.push_back(y);
                }
            }
        }
        if prev[to as usize].0 == NONE {
            return None;
        }
        let mut portals = Vec::new();
        let mut x = to;
        while x != from {
            let (p, portal) = prev[x as usize];
            portals.push(portal.expect("step"));
            x = p;
        }
        portals.reverse();
        Some(portals)
    }
}

fn hpoint(p: &RatPoint2) -> HPoint<BigInt> {
    let w = p[0].denom().lcm(p[1].denom());
    HPoint::new(
        p[0].numer() * (&w / p[0].denom()),
        p[1].numer() * (&w / p[1].denom()),
        w,
    )
}

macro_rules! on_core {
    ($self:expr, $a:ident => $body:expr) => {
        match &$self.core {
            Core::Small($a) => $body,
            Core::Big($a) => $body,
        }
    };
}

impl FreeSpace2 {
    /// The free space among convex counter-clockwise obstacles (their interiors are
    /// forbidden), in grid units; an error names a polygon that is not convex
    /// counter-clockwise.
    ///
    /// ```
    /// use apart::motion::FreeSpace2;
    /// use num_bigint::BigInt;
    /// use num_rational::BigRational;
    /// let r = |x0: i64, y0: i64, x1: i64, y1: i64| -> Vec<[BigInt; 2]> {
    ///     vec![[x0.into(), y0.into()], [x1.into(), y0.into()], [x1.into(), y1.into()], [x0.into(), y1.into()]]
    /// };
    /// // two squares touching along x = 2: the shared edge is free (a zero-width corridor)
    /// let fs = FreeSpace2::new(vec![r(0, 0, 2, 2), r(2, 0, 4, 2)]).unwrap();
    /// let q = |x: i64, y: i64| [BigRational::from_integer(x.into()), BigRational::from_integer(y.into())];
    /// assert!(fs.locate(&q(2, 1)).is_ok());
    /// assert!(fs.locate(&q(1, 1)).is_err());
    /// assert_eq!(fs.stats.components, 1);
    /// let cw: Vec<[BigInt; 2]> = r(0, 0, 1, 1).into_iter().rev().collect();
    /// assert!(FreeSpace2::new(vec![cw]).is_err());
    /// ```
    pub fn new(obstacles: Vec<Vec<[BigInt; 2]>>) -> Result<FreeSpace2, FreeSpaceError> {
        FreeSpace2::with_progress(obstacles, &mut |_, _, _| {})
    }

    /// [`FreeSpace2::new`], reporting `(stage, done, total)` as it goes (stages
    /// `"free space: lines"` and `"free space: sweep"`).
    pub fn with_progress(
        obstacles: Vec<Vec<[BigInt; 2]>>,
        progress: &mut dyn FnMut(&'static str, usize, usize),
    ) -> Result<FreeSpace2, FreeSpaceError> {
        check_all(&obstacles, "obstacle")?;
        let b = obstacles
            .iter()
            .flatten()
            .flatten()
            .map(bits)
            .max()
            .unwrap_or(0);
        let mut stats = FreeSpaceStats {
            obstacles: obstacles.len(),
            obstacle_bits: b,
            machine_integers: b <= MOTION_I128_BITS,
            ..Default::default()
        };
        let core = if b <= MOTION_I128_BITS {
            let small: Vec<Vec<[i128; 2]>> = obstacles
                .iter()
                .map(|o| {
                    o.iter()
                        .map(|p| {
                            [
                                i128::from_bigint(&p[0]).expect("bounded"),
                                i128::from_bigint(&p[1]).expect("bounded"),
                            ]
                        })
                        .collect()
                })
                .collect();
            Core::Small(Arr::build(small, &mut stats, progress))
        } else {
            Core::Big(Arr::build(obstacles, &mut stats, progress))
        };
        Ok(FreeSpace2 { core, stats })
    }

    /// The free space of convex `moving` pieces translating among convex `fixed` pieces
    /// (translation 0 = the given placement).
    pub fn translating(
        moving: &[Vec<[BigInt; 2]>],
        fixed: &[Vec<[BigInt; 2]>],
    ) -> Result<FreeSpace2, FreeSpaceError> {
        check_all(moving, "moving piece")?;
        check_all(fixed, "fixed piece")?;
        FreeSpace2::new(translation_obstacles(moving, fixed))
    }

    /// The free space of the subassembly `moving` of an assembly, the other parts fixed.
    pub fn of_subassembly(asm: &Assembly2, moving: &PartSet) -> FreeSpace2 {
        FreeSpace2::new(
            c_obstacles(asm, moving)
                .into_iter()
                .map(|o| o.polygon)
                .collect(),
        )
        .expect("the pieces of a valid assembly are convex counter-clockwise")
    }

    /// The free cell containing a translation, or `NotFree`.
    ///
    /// Runs on `i128` when the planner does and the query fits it (predicates are checked
    /// and fall back to big integers), on big integers otherwise. Complexity: O(V + E + T).
    pub fn locate(&self, p: &RatPoint2) -> Result<FreeCell, NotFree> {
        let q = hpoint(p);
        let small = [&q.x, &q.y, &q.w]
            .iter()
            .all(|x| x.bits() <= MOTION_QUERY_I128_BITS);
        let r = match &self.core {
            Core::Small(a) if small => a.locate(&q.convert::<i128>()),
            Core::Small(a) => a.locate(&q),
            Core::Big(a) => a.locate(&q),
        };
        r.map_err(|_| NotFree {
            point: Box::new(p.clone()),
        })
    }

    /// Number of connected components of the free space.
    pub fn component_count(&self) -> usize {
        on_core!(self, a => a.ncomp)
    }

    /// The component of a free cell (`0..component_count()`).
    pub fn component(&self, c: FreeCell) -> usize {
        on_core!(self, a => a.comp[a.node_of(c) as usize] as usize)
    }

    /// Whether two free translations are connected in the free space.
    pub fn connected(&self, from: &RatPoint2, to: &RatPoint2) -> Result<bool, NotFree> {
        let (a, b) = (self.locate(from)?, self.locate(to)?);
        Ok(self.component(a) == self.component(b))
    }

    /// A free path from `from` to `to` as a polygonal chain (`None` when they are in
    /// different components): consecutive points lie in the closure of one convex free
    /// cell, so every segment is free.
    pub fn path(
        &self,
        from: &RatPoint2,
        to: &RatPoint2,
    ) -> Result<Option<Vec<RatPoint2>>, NotFree> {
        let (a, b) = (self.locate(from)?, self.locate(to)?);
        let pts = on_core!(self, arr => {
            arr.path(arr.node_of(a), arr.node_of(b)).map(|portals| {
                let mut pts = vec![from.clone()];
                pts.extend(portals.into_iter().map(|p| arr.portal_point(p)));
                pts.push(to.clone());
                pts
            })
        });
        Ok(pts.map(simplify))
    }

    /// Number of cells of the decomposition: graph vertices, graph edges and trapezoids,
    /// free or not.
    pub fn cells(&self) -> usize {
        on_core!(self, a => a.comp.len())
    }

    /// Every free cell with its component (for tests and pictures).
    pub fn free_cells(&self) -> Vec<(FreeCell, usize)> {
        on_core!(self, a => (0..a.comp.len() as u32)
            .filter(|&x| a.comp[x as usize] != NONE)
            .map(|x| (a.cell_of(x), a.comp[x as usize] as usize))
            .collect())
    }
}

/// Drops repeated points and middle points of collinear runs going one way.
fn simplify(pts: Vec<RatPoint2>) -> Vec<RatPoint2> {
    let mut out: Vec<RatPoint2> = Vec::with_capacity(pts.len());
    for p in pts {
        if out.last() == Some(&p) {
            continue;
        }
        if out.len() >= 2 {
            let a = &out[out.len() - 2];
            let b = &out[out.len() - 1];
            let u = [&b[0] - &a[0], &b[1] - &a[1]];
            let v = [&p[0] - &b[0], &p[1] - &b[1]];
            let cross = &u[0] * &v[1] - &u[1] * &v[0];
            let dot = &u[0] * &v[0] + &u[1] * &v[1];
            if num_traits::Zero::is_zero(&cross) && dot.is_positive() {
                out.pop();
            }
        }
        out.push(p);
    }
    out
}
