//! The planar graph of the free boundary: kept edge pieces merged per supporting line.
//!
//! Collinear pieces of different obstacles are merged into maximal segments and split at
//! every point of the line that is an endpoint or a mark (see
//! [`super::motion2_prune`]), giving the edges of a planar straight-line graph whose
//! edges meet only at their endpoints. Every vertex and every edge lies in the closed
//! free space. Each edge records on which sides an obstacle lies along it: an obstacle
//! edge on the same line covering it with the obstacle on that side. A side without one
//! is free (a face of the graph meets the obstacles' interiors only where some obstacle
//! edge bounds it), so these flags classify every face — no sample points needed.
//!
//! Complexity: O(P log P) for P pieces and marks (sorting along each line).

use super::motion2_num::{HPoint, Line, PInt};
use super::motion2_prune::EdgePieces;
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
    /// Kept pieces before merging (for statistics).
    pub pieces: usize,
}

impl<T: PInt> Graph<T> {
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

/// Merges the pieces of all edges into the graph.
pub(crate) fn build_graph<T: PInt>(edges: Vec<EdgePieces<T>>) -> Graph<T> {
    let mut by_line: HashMap<Line<T>, Vec<usize>> = HashMap::new();
    let mut pieces = 0usize;
    for (i, e) in edges.iter().enumerate() {
        pieces += e.pieces.len();
        if !e.pieces.is_empty() {
            by_line.entry(e.line.clone()).or_default().push(i);
        }
    }
    let mut g = Graph {
        vertices: Vec::new(),
        index: HashMap::new(),
        lines: Vec::new(),
        edges: Vec::new(),
        pieces,
    };
    // deterministic order of lines: by their first edge
    let mut lines: Vec<(Line<T>, Vec<usize>)> = by_line.into_iter().collect();
    lines.sort_by_key(|(_, ids)| ids[0]);
    for (line, ids) in lines {
        let li = g.lines.len() as u32;
        g.lines.push(line);
        let mut pts: Vec<HPoint<T>> = Vec::new();
        for &i in &ids {
            for (p, q) in &edges[i].pieces {
                pts.push(p.clone());
                pts.push(q.clone());
            }
            pts.extend(edges[i].marks.iter().cloned());
        }
        pts.sort_by(|a, b| a.cmp_lex(b));
        pts.dedup();
        let n = pts.len();
        let pos = |p: &HPoint<T>| -> usize {
            pts.binary_search_by(|x| x.cmp_lex(p))
                .expect("piece endpoints are among the points")
        };
        // per point: pieces starting / ending there, by side
        let mut start = vec![[0u32; 3]; n];
        let mut end = vec![[0u32; 3]; n];
        for &i in &ids {
            let (l, r) = if edges[i].obstacle_left {
                (1, 0)
            } else {
                (0, 1)
            };
            for (p, q) in &edges[i].pieces {
                let (a, b) = (pos(p), pos(q));
                start[a][0] += 1;
                start[a][1] += l;
                start[a][2] += r;
                end[b][0] += 1;
                end[b][1] += l;
                end[b][2] += r;
            }
        }
        let mut active = [0u32; 3];
        let mut prev: Option<u32> = None; // vertex at the previous point, if the interval after it is covered
        let mut prev_flags = (false, false);
        for k in 0..n {
            for s in 0..3 {
                active[s] += start[k][s];
            }
            let in_union = active[0] > 0;
            let here = if in_union {
                Some(g.vertex(&pts[k]))
            } else {
                None
            };
            if let (Some(a), Some(b)) = (prev, here) {
                g.edges.push(GEdge {
                    a,
                    b,
                    line: li,
                    left_blocked: prev_flags.0,
                    right_blocked: prev_flags.1,
                });
            }
            for s in 0..3 {
                active[s] -= end[k][s];
            }
            if active[0] > 0 {
                prev = here;
                prev_flags = (active[1] > 0, active[2] > 0);
            } else {
                prev = None;
            }
        }
        debug_assert_eq!(active, [0, 0, 0]);
    }
    g
}
