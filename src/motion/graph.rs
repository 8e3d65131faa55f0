//! The planar graph of the free boundary: kept edge pieces merged per supporting line.
//!
//! The free parts of the supporting lines ([`super::prune`]), split at every
//! point where something happens, are the edges of a planar straight-line graph whose
//! edges meet only at their endpoints; vertices shared by several lines are numbered once. Every vertex and every edge lies in the closed
//! free space. Each edge records on which sides an obstacle lies along it: an obstacle
//! edge on the same line covering it with the obstacle on that side. A side without one
//! is free (a face of the graph meets the obstacles' interiors only where some obstacle
//! edge bounds it), so these flags classify every face — no sample points needed.
//!
//! Complexity: O(P) expected for P free points (hashing).

use super::num::{HPoint, Line};
use super::prune::LineFree;
use crate::exact::num::Int;
use std::collections::HashMap;

/// An edge of the free-boundary graph, `a < b` lexicographically.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct GEdge {
    pub a: u32,
    pub b: u32,
    pub line: u32,
    /// An obstacle lies on the left of the line's canonical direction (above; west if vertical).
    pub left_blocked: bool,
    /// An obstacle lies on the right (below; east if vertical).
    pub right_blocked: bool,
}

/// The planar graph.
#[derive(Clone, Debug)]
pub(crate) struct Graph<T> {
    pub vertices: Vec<HPoint<T>>,
    pub index: HashMap<HPoint<T>, u32>,
    pub lines: Vec<Line<T>>,
    pub edges: Vec<GEdge>,
    /// Obstacle edges on the free lines (for statistics).
    pub pieces: usize,
}

impl<T: Int> Graph<T> {
    fn vertex(&mut self, p: &HPoint<T>) -> u32 {
        if let Some(&i) = self.index.get(p) {
            return i;
        }
        let i = self.vertices.len() as u32;
        self.vertices.push(p.clone());
        self.index.insert(p.clone(), i);
        i
    }
}

/// The graph of the free parts of all supporting lines: global vertex numbering.
pub(crate) fn build_graph<T: Int>(lines: Vec<LineFree<T>>) -> Graph<T> {
    let mut g = Graph {
        vertices: Vec::new(),
        index: HashMap::new(),
        lines: Vec::with_capacity(lines.len()),
        edges: Vec::new(),
        pieces: 0,
    };
    for lf in lines {
        g.pieces += lf.pieces;
        if lf.points.is_empty() {
            continue;
        }
        let li = g.lines.len() as u32;
        let ids: Vec<u32> = lf.points.iter().map(|p| g.vertex(p)).collect();
        for (i, l, r) in lf.edges {
            g.edges.push(GEdge {
                a: ids[i],
                b: ids[i + 1],
                line: li,
                left_blocked: l,
                right_blocked: r,
            });
        }
        g.lines.push(lf.line);
    }
    g
}
