//! Vertical decomposition (trapezoidal map) of the free-boundary graph, by a sweep.
//!
//! The graph's edges meet only at vertices, so between two consecutive vertex
//! x-coordinates the edges crossing the sweep line keep their vertical order; every gap
//! between two consecutive edges (or below the lowest, above the highest) is a trapezoid.
//! At an x-coordinate `X`, the vertices there split the vertical line into open
//! intervals; an interval not covered by a vertical edge joins the trapezoid ending
//! at `X` on its left to the one starting at `X` on its right (the same face). Vertices
//! and vertical edges on that line touch the trapezoids on both sides. These incidences,
//! with the implicit ones (a trapezoid and its bottom and top edges, an edge and its
//! endpoints), are the adjacency of the cell complex of the free space.
//!
//! A trapezoid is free iff its bottom edge is free above and its top edge free below
//! ([`super::graph::GEdge`] flags); unbounded trapezoids are free.
//!
//! Complexity: O((V + E) log E) comparisons plus O(active) work per x-coordinate to
//! rebuild the status (a sorted vector).

use super::graph::Graph;
use super::num::cross;
use crate::exact::Sign;
use crate::exact::num::Int;

/// A trapezoid: `x` bounds as vertices whose x-coordinate it is (`None`: infinite), and
/// the edges below and above (`None`: unbounded).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Trap {
    pub xl: Option<u32>,
    pub xr: Option<u32>,
    pub bottom: Option<u32>,
    pub top: Option<u32>,
    pub free: bool,
}

/// A bound of an interval of a vertical line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Bound {
    Vertex(u32),
    /// A non-vertical edge, at the line's x.
    Edge(u32),
    Infinite,
}

/// Where a path crosses from one cell to an adjacent one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Portal {
    Vertex(u32),
    /// The midpoint of a (vertical) edge.
    EdgeMid(u32),
    /// The midpoint of an open interval of the vertical line through vertex `xv`.
    Interval {
        xv: u32,
        lo: Bound,
        hi: Bound,
    },
    /// The point of a trapezoid's bottom or top edge at the trapezoid's middle x.
    EdgeInTrap {
        edge: u32,
        trap: u32,
    },
}

/// A cell: vertex, edge or trapezoid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) enum CellRef {
    V(u32),
    E(u32),
    T(u32),
}

/// The decomposition and the recorded incidences (the implicit ones are not listed).
#[derive(Clone, Debug)]
pub(crate) struct Decomposition {
    pub traps: Vec<Trap>,
    pub adjacent: Vec<(CellRef, CellRef, Portal)>,
}

pub(crate) fn decompose<T: Int>(
    g: &Graph<T>,
    progress: &mut dyn FnMut(&'static str, usize, usize),
) -> Decomposition {
    let nv = g.vertices.len();
    let mut order: Vec<u32> = (0..nv as u32).collect();
    order.sort_by(|&a, &b| g.vertices[a as usize].cmp_lex(&g.vertices[b as usize]));
    let mut out_nv: Vec<Vec<u32>> = vec![Vec::new(); nv];
    let mut up: Vec<Option<u32>> = vec![None; nv];
    let mut in_nv = vec![0u32; nv];
    for (ei, e) in g.edges.iter().enumerate() {
        if g.lines[e.line as usize].is_vertical() {
            debug_assert!(up[e.a as usize].is_none());
            up[e.a as usize] = Some(ei as u32);
        } else {
            out_nv[e.a as usize].push(ei as u32);
            in_nv[e.b as usize] += 1;
        }
    }
    let dir = |e: u32| &g.lines[g.edges[e as usize].line as usize].d;
    for outs in out_nv.iter_mut() {
        // bottom to top just right of the vertex: e1 below e2 iff d1 × d2 > 0
        outs.sort_by(|&a, &b| cross(dir(b), dir(a)).cmp(&T::zero()));
    }
    let side = |e: u32, v: u32| -> Sign {
        g.lines[g.edges[e as usize].line as usize].side(&g.vertices[v as usize])
    };
    let mut traps: Vec<Trap> = Vec::new();
    let mut adjacent: Vec<(CellRef, CellRef, Portal)> = Vec::new();
    let free_of = |bottom: Option<u32>, top: Option<u32>| -> bool {
        !(bottom.is_some_and(|e| g.edges[e as usize].left_blocked)
            || top.is_some_and(|e| g.edges[e as usize].right_blocked))
    };
    traps.push(Trap {
        xl: None,
        xr: None,
        bottom: None,
        top: None,
        free: true,
    });
    let mut status: Vec<u32> = Vec::new();
    let mut gaps: Vec<u32> = vec![0];
    let mut i = 0usize;
    let mut groups = 0usize;
    while i < nv {
        groups += 1;
        if groups.is_multiple_of(4096) {
            progress("free space: sweep", i, nv);
        }
        let mut j = i + 1;
        while j < nv
            && g.vertices[order[j] as usize].cmp_x(&g.vertices[order[i] as usize])
                == std::cmp::Ordering::Equal
        {
            j += 1;
        }
        let vs = &order[i..j];
        let xv = vs[0];
        let mut lower = Vec::with_capacity(vs.len());
        let mut ending = Vec::with_capacity(vs.len());
        for &v in vs {
            let lo = status.partition_point(|&e| side(e, v) == Sign::Positive);
            let mut k = 0usize;
            while lo + k < status.len() && side(status[lo + k], v) == Sign::Zero {
                assert_eq!(
                    g.edges[status[lo + k] as usize].b,
                    v,
                    "free-boundary graph: a vertex inside an edge (missed split)"
                );
                k += 1;
            }
            debug_assert_eq!(k as u32, in_nv[v as usize]);
            lower.push(lo);
            ending.push(k);
        }
        let mut new_status: Vec<u32> = Vec::with_capacity(status.len() + 4);
        let mut new_gaps: Vec<u32> = Vec::with_capacity(gaps.len() + 4);
        let (mut si, mut gi) = (0usize, 0usize);
        let mut s = 0usize;
        while s < vs.len() {
            let s0 = s;
            let mut s1 = s;
            while s1 + 1 < vs.len() && lower[s1 + 1] == lower[s1] + ending[s1] {
                s1 += 1;
            }
            s = s1 + 1;
            let i0 = lower[s0];
            let i1 = lower[s1] + ending[s1];
            new_status.extend_from_slice(&status[si..i0]);
            new_gaps.extend_from_slice(&gaps[gi..i0]);
            si = i1;
            gi = i1 + 1;
            for &t in &gaps[i0..=i1] {
                traps[t as usize].xr = Some(xv);
            }
            let below = if i0 > 0 { Some(status[i0 - 1]) } else { None };
            let above = status.get(i1).copied();
            let mut starting: Vec<u32> = Vec::new();
            for &v in &vs[s0..=s1] {
                starting.extend_from_slice(&out_nv[v as usize]);
            }
            let first_new = traps.len() as u32;
            for k in 0..=starting.len() {
                let bottom = if k == 0 { below } else { Some(starting[k - 1]) };
                let top = if k == starting.len() {
                    above
                } else {
                    Some(starting[k])
                };
                traps.push(Trap {
                    xl: Some(xv),
                    xr: None,
                    bottom,
                    top,
                    free: free_of(bottom, top),
                });
                new_gaps.push(first_new + k as u32);
            }
            new_status.extend_from_slice(&starting);
            // the intervals of the vertical line in this cluster
            let r = s1 - s0 + 1;
            let mut left_idx = i0;
            let mut right_idx = first_new;
            let mut left_of: Vec<u32> = Vec::with_capacity(r + 1);
            let mut right_of: Vec<u32> = Vec::with_capacity(r + 1);
            for t in 0..=r {
                if t > 0 {
                    let v = vs[s0 + t - 1] as usize;
                    left_idx += ending[s0 + t - 1];
                    right_idx += out_nv[v].len() as u32;
                }
                let lt = gaps[left_idx];
                let rt = right_idx;
                left_of.push(lt);
                right_of.push(rt);
                let vertical = if t >= 1 && t < r {
                    up[vs[s0 + t - 1] as usize].filter(|&e| g.edges[e as usize].b == vs[s0 + t])
                } else {
                    None
                };
                match vertical {
                    Some(e) => {
                        adjacent.push((CellRef::T(lt), CellRef::E(e), Portal::EdgeMid(e)));
                        adjacent.push((CellRef::T(rt), CellRef::E(e), Portal::EdgeMid(e)));
                    }
                    None => {
                        let lo = if t == 0 {
                            below.map_or(Bound::Infinite, Bound::Edge)
                        } else {
                            Bound::Vertex(vs[s0 + t - 1])
                        };
                        let hi = if t == r {
                            above.map_or(Bound::Infinite, Bound::Edge)
                        } else {
                            Bound::Vertex(vs[s0 + t])
                        };
                        adjacent.push((
                            CellRef::T(lt),
                            CellRef::T(rt),
                            Portal::Interval { xv, lo, hi },
                        ));
                    }
                }
            }
            for u in 0..r {
                let v = vs[s0 + u];
                let mut ts = [left_of[u], left_of[u + 1], right_of[u], right_of[u + 1]];
                ts.sort_unstable();
                for (k, &t) in ts.iter().enumerate() {
                    if k == 0 || ts[k - 1] != t {
                        adjacent.push((CellRef::T(t), CellRef::V(v), Portal::Vertex(v)));
                    }
                }
            }
        }
        new_status.extend_from_slice(&status[si..]);
        new_gaps.extend_from_slice(&gaps[gi..]);
        debug_assert_eq!(new_gaps.len(), new_status.len() + 1);
        status = new_status;
        gaps = new_gaps;
        i = j;
    }
    assert!(status.is_empty(), "every edge ends");
    progress("free space: sweep", nv, nv);
    Decomposition { traps, adjacent }
}
