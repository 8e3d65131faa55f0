//! The NDBG of a polyhedral assembly for single translations to infinity.
//!
//! Wilson et al. (`000`, Section 5, the O(n²v⁴) algorithm) and Latombe, Wilson
//! & Cazals (`002`, Section 7): for every ordered pair of parts and every pair
//! of their convex pieces, the open region of S² along which the moving piece
//! sweeps into the other ([`crate::geom3::blocked_region`]); the regions of
//! `(j, i)` are the antipodal ones. Their boundary arcs form the exact
//! arrangement of [`S2Arrangement`], with the set of regions containing every
//! cell. The DBG of a vertex is contained in the DBGs of the edges and faces
//! around it (regions are open), so the planners visit vertices only; a
//! subassembly visits the vertices of its own (coarser) arrangement, those
//! where its own arcs end or cross.

use super::pieces::{PiecePreparation, prepare_regions};
use crate::arrangement::{S2Arrangement, SphericalRegion, arc_midpoint, in_region, in_set};
use crate::blocking::{Dbg, Ndbg, PartSet};
use crate::exact::{Kernel3, KernelError};
use crate::geom3::Assembly3;
use num_bigint::BigInt;
use std::convert::Infallible;
use std::ops::ControlFlow;

/// A cell visited on S².
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum S2Cell {
    /// A vertex of the arrangement (its index).
    Vertex(u32),
    /// A piece of edge (its index), visited when a subassembly's arrangement has no vertex.
    Edge(u32),
    /// The whole sphere (no arc at all).
    Sphere,
}

/// The exact set of directions along which one side of a split can leave: the free cells
/// of the arrangement of the regions between the two sides that are not on the boundary
/// of a larger free cell (the set is the closure of these cells).
#[derive(Clone, Debug)]
pub struct S2FreeSet<D> {
    /// The convex regions blocking the moving side (their normals).
    pub blocking: Vec<Vec<D>>,
    /// Free faces, each with a direction strictly inside.
    pub faces: Vec<D>,
    /// Free arcs not bounding a free face: `(ends, circle normal)`, ends `None` for a whole circle.
    pub arcs: Vec<(Option<(D, D)>, D)>,
    /// Free directions not bounding a free arc or face.
    pub points: Vec<D>,
    /// Some pair between the sides is blocked everywhere (float kernels only).
    pub nowhere: bool,
}

/// One exact free cell of the output.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FreeCell3 {
    /// A single free direction.
    At([BigInt; 3]),
    /// A free arc of a great circle, counter-clockwise around `normal` from `from` to `to`.
    Arc {
        /// Start.
        from: [BigInt; 3],
        /// End.
        to: [BigInt; 3],
        /// The circle's normal.
        normal: [BigInt; 3],
    },
    /// A whole free great circle.
    Circle {
        /// Its normal.
        normal: [BigInt; 3],
    },
    /// A free face, with one direction strictly inside.
    Face {
        /// A direction inside the face.
        interior: [BigInt; 3],
    },
}

/// The translational NDBG of a polyhedral assembly in kernel `K`.
#[derive(Clone, Debug)]
pub struct TranslationNdbg3<K: Kernel3> {
    n: usize,
    /// The arrangement of all blocked regions; region labels are ordered pairs `i·n + j`.
    pub arrangement: S2Arrangement<K>,
    full: Vec<(u32, u32)>,
    /// Number of convex-piece pairs examined.
    pub piece_pairs: usize,
}

impl<K: Kernel3> TranslationNdbg3<K> {
    /// Builds the NDBG of a polyhedral assembly.
    pub fn new(asm: &Assembly3) -> Result<TranslationNdbg3<K>, KernelError> {
        Self::with_progress(asm, &mut |_, _| {})
    }

    /// Builds the NDBG, reporting `(pairs done, pairs)` of parts: the blocked sets of every
    /// pair of parts from their merged pieces, contained regions pruned
    /// ([`prepare_regions`]), then their arrangement.
    pub fn with_progress(
        asm: &Assembly3,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<TranslationNdbg3<K>, KernelError> {
        Self::with_preparation(asm, PiecePreparation::default(), progress)
    }

    /// [`TranslationNdbg3::with_progress`] with the piece reductions chosen (both by default;
    /// the answers are the same without them, only slower).
    pub fn with_preparation(
        asm: &Assembly3,
        prep: PiecePreparation,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<TranslationNdbg3<K>, KernelError> {
        let prepared = prepare_regions::<K>(asm, prep, progress)?;
        let arrangement = S2Arrangement::<K>::new(prepared.regions);
        Ok(TranslationNdbg3 {
            n: asm.parts.len(),
            arrangement,
            full: prepared.full,
            piece_pairs: prepared.counts.piece_pairs,
        })
    }

    /// Ordered pairs blocked in every direction (float kernels only, for valid assemblies).
    pub fn full_pairs(&self) -> &[(u32, u32)] {
        &self.full
    }

    fn pair_in(&self, label: u32, a: &PartSet, b: &PartSet) -> bool {
        let (i, j) = (label as usize / self.n, label as usize % self.n);
        a.contains(i) && b.contains(j)
    }

    /// The free cells of a free set as exact integer vectors.
    pub fn describe(&self, free: &S2FreeSet<K::Dir>) -> Vec<FreeCell3> {
        let mut out = Vec::new();
        for f in &free.faces {
            out.push(FreeCell3::Face {
                interior: K::ints3(f),
            });
        }
        // normals are printed with their first nonzero component positive (an arc then runs
        // counter-clockwise about the printed normal)
        let positive_first = |v: &[BigInt; 3]| {
            v.iter()
                .find(|x| x.sign() != num_bigint::Sign::NoSign)
                .is_none_or(|x| x.sign() == num_bigint::Sign::Plus)
        };
        for (ends, n) in &free.arcs {
            let normal = K::ints3(n);
            let flip = !positive_first(&normal);
            let normal = if flip { normal.map(|x| -x) } else { normal };
            match ends {
                Some((a, b)) => {
                    let (a, b) = if flip { (b, a) } else { (a, b) };
                    out.push(FreeCell3::Arc {
                        from: K::ints3(a),
                        to: K::ints3(b),
                        normal,
                    })
                }
                None => out.push(FreeCell3::Circle { normal }),
            }
        }
        for p in &free.points {
            out.push(FreeCell3::At(K::ints3(p)));
        }
        out
    }

    fn dbg_of(&self, parts: &[usize], local: &[u32], inside: &[u32]) -> Dbg {
        let mut dbg = Dbg::new(parts.to_vec());
        for &r in inside {
            let label = self.arrangement.regions[r as usize].label as usize;
            let (li, lj) = (local[label / self.n], local[label % self.n]);
            if li != u32::MAX && lj != u32::MAX {
                dbg.add_arc(li as usize, lj as usize);
            }
        }
        for &(i, j) in &self.full {
            let (li, lj) = (local[i as usize], local[j as usize]);
            if li != u32::MAX && lj != u32::MAX {
                dbg.add_arc(li as usize, lj as usize);
            }
        }
        dbg
    }
}

impl<K: Kernel3> Ndbg for TranslationNdbg3<K> {
    type Cell = S2Cell;
    type FreeSet = S2FreeSet<K::Dir>;
    type Motion = [BigInt; 3];
    type Error = Infallible;

    fn part_count(&self) -> usize {
        self.n
    }

    fn cell_count(&self) -> usize {
        let (v, e, f) = self.arrangement.cell_counts();
        v + e + f
    }

    fn visit(
        &self,
        sub: &PartSet,
        visitor: &mut dyn FnMut(S2Cell, &Dbg) -> ControlFlow<()>,
    ) -> Result<(), Infallible> {
        if sub.len() < 2 {
            return Ok(());
        }
        let parts = sub.to_vec();
        let mut local = vec![u32::MAX; self.n];
        for (k, &p) in parts.iter().enumerate() {
            local[p] = k as u32;
        }
        let arr = &self.arrangement;
        let mut visited = false;
        let mut circle_has_vertex = vec![false; arr.circles.len()];
        for (v, vert) in arr.vertices.iter().enumerate() {
            if !vert.real {
                continue;
            }
            // a vertex of sub's own arrangement: one of sub's arcs ends here, or two cross
            let mut circle = None;
            let mut is_vertex = false;
            for &(r, c, end) in &vert.incidence {
                if !self.pair_in(arr.regions[r as usize].label, sub, sub) {
                    continue;
                }
                if end || circle.is_some_and(|x| x != c) {
                    is_vertex = true;
                    break;
                }
                circle = Some(c);
            }
            if !is_vertex {
                continue;
            }
            for &(r, c, _) in &vert.incidence {
                if c != u32::MAX && self.pair_in(arr.regions[r as usize].label, sub, sub) {
                    circle_has_vertex[c as usize] = true;
                }
            }
            visited = true;
            let dbg = self.dbg_of(&parts, &local, &vert.inside);
            if visitor(S2Cell::Vertex(v as u32), &dbg).is_break() {
                return Ok(());
            }
        }
        // a whole circle of sub's boundaries without any of sub's vertices is a cell whose
        // closure holds no vertex (nor do the faces it bounds on its own): visit a piece of it
        let mut seen_circle = vec![false; arr.circles.len()];
        for arc in &arr.arcs {
            let Some(set) = arc.region else { continue };
            if arc.ends.is_some() || circle_has_vertex[arc.circle] || seen_circle[arc.circle] {
                continue;
            }
            if !self.pair_in(arr.regions[set].label, sub, sub) {
                continue;
            }
            seen_circle[arc.circle] = true;
            let Some((e, edge)) = arr
                .edges
                .iter()
                .enumerate()
                .find(|(_, e)| e.circle == arc.circle)
            else {
                continue;
            };
            visited = true;
            let dbg = self.dbg_of(&parts, &local, &edge.inside);
            if visitor(S2Cell::Edge(e as u32), &dbg).is_break() {
                return Ok(());
            }
        }
        if visited {
            return Ok(());
        }
        // no boundary of sub's sets at all: each is empty or the whole sphere
        let up = K::from_ints3([0, 0, 1]);
        let inside: Vec<u32> = (0..arr.regions.len() as u32)
            .filter(|&r| {
                self.pair_in(arr.regions[r as usize].label, sub, sub)
                    && in_set::<K>(&arr.regions[r as usize], &up)
            })
            .collect();
        let dbg = self.dbg_of(&parts, &local, &inside);
        let _ = visitor(S2Cell::Sphere, &dbg);
        Ok(())
    }

    fn free_set(&self, moving: &PartSet, rest: &PartSet) -> S2FreeSet<K::Dir> {
        let nowhere = self
            .full
            .iter()
            .any(|&(i, j)| moving.contains(i as usize) && rest.contains(j as usize));
        let blocking: Vec<Vec<K::Dir>> = self
            .arrangement
            .regions
            .iter()
            .filter(|r| self.pair_in(r.label, moving, rest))
            .flat_map(|r| r.regions.iter().cloned())
            .collect();
        let mut free = S2FreeSet {
            blocking: blocking.clone(),
            faces: Vec::new(),
            arcs: Vec::new(),
            points: Vec::new(),
            nowhere,
        };
        if nowhere {
            return free;
        }
        // one blocked set per pair between the sides (each already the union of its piece
        // pairs): an arc of one pair's boundary has that pair's set on one side, so free
        // faces stay maximal, and directions free between blocked sets of different pairs
        // are vertices where their arcs meet — without the cost of one merged union
        let regions: Vec<SphericalRegion<K::Dir>> = self
            .arrangement
            .regions
            .iter()
            .filter(|r| self.pair_in(r.label, moving, rest))
            .cloned()
            .collect();
        let arr = S2Arrangement::<K>::new(regions);
        let nh = 2 * arr.edges.len();
        let origin = |h: usize| {
            if h.is_multiple_of(2) {
                arr.edges[h / 2].from
            } else {
                arr.edges[h / 2].to
            }
        };
        let face_free: Vec<bool> = arr.true_faces.iter().map(|f| f.inside.is_empty()).collect();
        let mut vertex_covered = vec![false; arr.vertices.len()];
        for h in 0..nh {
            if face_free[arr.true_face_of[arr.face_of[h]]] {
                vertex_covered[origin(h)] = true;
            }
        }
        for (f, &is_free) in face_free.iter().enumerate() {
            if is_free {
                free.faces.push(arr.face_interior(f));
            }
        }
        for te in &arr.true_edges {
            if !arr.edge_inside(te).is_empty() {
                continue;
            }
            let e = te.pieces[0];
            let beside_free_face = face_free[arr.true_face_of[arr.face_of[2 * e]]]
                || face_free[arr.true_face_of[arr.face_of[2 * e + 1]]];
            for &p in &te.pieces {
                vertex_covered[arr.edges[p].from] = true;
                vertex_covered[arr.edges[p].to] = true;
            }
            if beside_free_face {
                continue;
            }
            let (ends, n) = arr.edge_geometry(te);
            free.arcs.push((ends, n));
        }
        for (v, vert) in arr.vertices.iter().enumerate() {
            if vert.real && vert.inside.is_empty() && !vertex_covered[v] {
                free.points.push(vert.dir.clone());
            }
        }
        if arr.regions.is_empty() {
            free.faces.push(K::from_ints3([0, 0, 1]));
        }
        free
    }

    fn free_set_is_empty(&self, free: &S2FreeSet<K::Dir>) -> bool {
        free.nowhere || (free.faces.is_empty() && free.arcs.is_empty() && free.points.is_empty())
    }

    fn pick_motion(&self, free: &S2FreeSet<K::Dir>) -> Option<[BigInt; 3]> {
        if self.free_set_is_empty(free) {
            return None;
        }
        for axis in [
            [0, 0, 1],
            [0, 0, -1],
            [0, 1, 0],
            [0, -1, 0],
            [1, 0, 0],
            [-1, 0, 0],
        ] {
            let d = K::from_ints3(axis);
            if !free.blocking.iter().any(|r| in_region::<K>(r, &d)) {
                return Some(K::ints3(&d));
            }
        }
        if let Some(f) = free.faces.first() {
            return Some(K::ints3(f));
        }
        if let Some((ends, n)) = free.arcs.first() {
            return Some(match ends {
                Some((a, b)) => K::ints3(&arc_midpoint::<K>(n, a, b)),
                None => {
                    let x = K::cross3(n, &K::from_ints3([0, 0, 1]));
                    K::ints3(&if K::is_zero3(&x) {
                        K::cross3(n, &K::from_ints3([1, 0, 0]))
                    } else {
                        x
                    })
                }
            });
        }
        free.points.first().map(|p| K::ints3(p))
    }

    fn cell_motion(&self, cell: S2Cell, reversed: bool) -> [BigInt; 3] {
        let d = match cell {
            S2Cell::Vertex(v) => self.arrangement.vertices[v as usize].dir.clone(),
            S2Cell::Edge(e) => {
                let edge = &self.arrangement.edges[e as usize];
                let n = &self.arrangement.circles[edge.circle];
                arc_midpoint::<K>(
                    n,
                    &self.arrangement.vertices[edge.from].dir,
                    &self.arrangement.vertices[edge.to].dir,
                )
            }
            S2Cell::Sphere => K::from_ints3([0, 0, 1]),
        };
        let [x, y, z] = K::ints3(&d);
        if reversed { [-x, -y, -z] } else { [x, y, z] }
    }
}
