//! The free part of every C-obstacle edge: `e ∖ ⋃ int(O')`.
//!
//! The free space is `F = R² ∖ ⋃ int(O)` (closed: contacts and sliding allowed), so its
//! boundary lies in the union of the obstacle edges, and the parts of those edges that
//! are in `F` are exactly what the arrangement needs: an edge piece inside another open
//! obstacle can never be touched by a free path. For an edge `e = u v` of obstacle `O`
//! and another convex obstacle `O'`, the parameters `t ∈ [0, 1]` with
//! `u + t(v − u) ∈ int(O')` form one open interval, cut out by the strict half-planes of
//! `O'`'s edges (`α + tβ > 0`, with `α`, `β` cross products). `[0, 1]` minus the union of
//! those intervals is a set of closed pieces (possibly single points, where two
//! obstacles overlap `e` from both sides and meet).
//!
//! After pruning, two kept pieces never cross properly: at a transversal crossing inside
//! an edge `e'` of `O'`, `O'` covers `e` on one side of the crossing. Kept pieces meet at
//! endpoints, overlap collinearly, or one ends inside another (a vertex of one obstacle on
//! an edge of another). So that every such point becomes a vertex, each edge also records
//! *marks*: the interval endpoints and the vertices of the obstacles it meets.
//!
//! Complexity: one candidate query per cluster of collinear overlapping edges (a
//! bounding-volume hierarchy over the obstacles' boxes) and O(|O'|) per candidate, plus a
//! sort of the breakpoints per cluster.

use super::index::{Bvh, IBox};
use super::num::{HPoint, Line, Param, cross, dot, sub2};
use crate::exact::num::Int;
use std::cmp::Ordering;
use std::collections::HashMap;

/// A convex counter-clockwise C-obstacle (its interior is the obstacle) and its box.
#[derive(Clone, Debug)]
pub(crate) struct Obstacle<T> {
    pub verts: Vec<[T; 2]>,
    pub bbox: IBox,
}

impl<T: Int> Obstacle<T> {
    pub fn new(verts: Vec<[T; 2]>) -> Obstacle<T> {
        let mut b = [i64::MAX, i64::MAX, i64::MIN, i64::MIN];
        for v in &verts {
            let (x, y) = (v[0].to_i64_saturating(), v[1].to_i64_saturating());
            b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
        }
        Obstacle { verts, bbox: b }
    }
}

/// The free part of one supporting line: points and the open intervals between
/// consecutive ones that are free, with the obstacle sides along them.
#[derive(Clone, Debug)]
pub(crate) struct LineFree<T> {
    /// The supporting line.
    pub line: Line<T>,
    /// Free points of the line where something happens (endpoints, marks), in order.
    pub points: Vec<HPoint<T>>,
    /// Free open intervals `(i, i + 1)` between consecutive points, with
    /// `(left_blocked, right_blocked)`: an obstacle edge on the line covers it with the
    /// obstacle on that side of the canonical direction.
    pub edges: Vec<(usize, bool, bool)>,
    /// Free obstacle-edge pieces before merging (for statistics).
    pub pieces: usize,
}

/// The open interval of parameters of `u + t(v − u)` inside `int(o)`, or `None`.
fn inside_interval<T: Int>(u: &[T; 2], v: &[T; 2], o: &[[T; 2]]) -> Option<(Param<T>, Param<T>)> {
    let d = sub2(v, u);
    let mut lo: Option<Param<T>> = None;
    let mut hi: Option<Param<T>> = None;
    let k = o.len();
    for i in 0..k {
        let a = &o[i];
        let e = sub2(&o[(i + 1) % k], a);
        let alpha = cross(&e, &sub2(u, a));
        let beta = cross(&e, &d);
        if beta.sign().is_zero() {
            if !alpha.sign().is_positive() {
                return None;
            }
            continue;
        }
        let p = Param::new(alpha.neg(), beta.clone());
        if beta.sign().is_positive() {
            if lo.as_ref().is_none_or(|l| p > *l) {
                lo = Some(p);
            }
        } else if hi.as_ref().is_none_or(|h| p < *h) {
            hi = Some(p);
        }
    }
    let (lo, hi) = (lo?, hi?);
    (lo < hi).then_some((lo, hi))
}

/// An obstacle edge on a line: canonical endpoints `u < v` and the obstacle's side.
struct LineEdge<T> {
    u: [T; 2],
    v: [T; 2],
    left: bool,
}

/// Breakpoint events along a cluster, at parameter `t`.
enum Event {
    /// An obstacle edge starts (`left`, `right` flags).
    EdgeStart(bool, bool),
    EdgeEnd(bool, bool),
    CoverStart,
    CoverEnd,
    Mark,
}

/// The free part of every supporting line of the obstacles' edges.
///
/// Edges are grouped by supporting line and, on a line, into clusters of overlapping or
/// touching edges (the shifted copies of one wall edge that every moving piece
/// contributes fall on few lines). Per cluster `A B`, the candidate obstacles are queried
/// once; obstacles with an edge on the line never cover it (their interior lies on one
/// side). A sweep over the sorted breakpoints (edge endpoints, interval endpoints,
/// candidate vertices on the line) keeps the number of edges and of open intervals
/// covering the current position.
pub(crate) fn prune_lines<T: Int>(
    obstacles: &[Obstacle<T>],
    bvh: &Bvh,
    progress: &mut dyn FnMut(&'static str, usize, usize),
) -> Vec<LineFree<T>> {
    let mut by_line: HashMap<Line<T>, Vec<LineEdge<T>>> = HashMap::new();
    let mut order: Vec<Line<T>> = Vec::new();
    for o in obstacles {
        let k = o.verts.len();
        for i in 0..k {
            let (a, b) = (&o.verts[i], &o.verts[(i + 1) % k]);
            let (line, reversed) = Line::through(a, b);
            let (u, v) = if reversed { (b, a) } else { (a, b) };
            let entry = by_line.entry(line.clone()).or_insert_with(|| {
                order.push(line.clone());
                Vec::new()
            });
            entry.push(LineEdge {
                u: u.clone(),
                v: v.clone(),
                left: !reversed,
            });
        }
    }
    let zero = Param::<T>::int(0);
    let one = Param::<T>::int(1);
    let mut out = Vec::with_capacity(order.len());
    let mut cands = Vec::new();
    let total = order.len();
    for (li, line) in order.into_iter().enumerate() {
        if li.is_multiple_of(4096) {
            progress("free space: lines", li, total);
        }
        let mut edges = by_line.remove(&line).expect("grouped");
        let key = |p: &[T; 2]| dot(&line.d, p);
        edges.sort_by_key(|a| key(&a.u));
        let mut lf = LineFree {
            line: line.clone(),
            points: Vec::new(),
            edges: Vec::new(),
            pieces: 0,
        };
        let mut s = 0;
        while s < edges.len() {
            // a cluster: edges s..e overlapping or touching
            let mut e = s + 1;
            let mut end = edges[s].v.clone();
            while e < edges.len() && key(&edges[e].u) <= key(&end) {
                if key(&edges[e].v) > key(&end) {
                    end = edges[e].v.clone();
                }
                e += 1;
            }
            let a = edges[s].u.clone();
            let b = end;
            let d = sub2(&b, &a);
            let dd = dot(&d, &d);
            let at = |p: &[T; 2]| Param::new(dot(&sub2(p, &a), &d), dd.clone());
            let mut ev: Vec<(Param<T>, Event)> = Vec::new();
            for le in &edges[s..e] {
                let (l, r) = (le.left, !le.left);
                ev.push((at(&le.u), Event::EdgeStart(l, r)));
                ev.push((at(&le.v), Event::EdgeEnd(l, r)));
            }
            let bbox = {
                let (ax, ay, bx, by) = (
                    a[0].to_i64_saturating(),
                    a[1].to_i64_saturating(),
                    b[0].to_i64_saturating(),
                    b[1].to_i64_saturating(),
                );
                [ax.min(bx), ay.min(by), ax.max(bx), ay.max(by)]
            };
            cands.clear();
            bvh.query(&bbox, &mut |j| cands.push(j));
            let mut covered_from_start = 0u32;
            for &j in &cands {
                let w = &obstacles[j].verts;
                if let Some((lo, hi)) = inside_interval(&a, &b, w) {
                    if hi <= zero || lo >= one {
                        continue;
                    }
                    if lo < zero {
                        covered_from_start += 1;
                    } else {
                        ev.push((lo, Event::CoverStart));
                    }
                    if hi <= one {
                        ev.push((hi, Event::CoverEnd));
                    }
                }
                for p in w {
                    let r = sub2(p, &a);
                    if cross(&d, &r).sign().is_zero() {
                        let t = dot(&r, &d);
                        if !t.sign().is_negative() && t <= dd {
                            ev.push((Param::new(t, dd.clone()), Event::Mark));
                        }
                    }
                }
            }
            ev.sort_by(|x, y| x.0.cmp(&y.0));
            lf.pieces += e - s;
            // sweep: per breakpoint, point status then interval status
            let mut edges_on = [0u32; 3];
            let mut cover = covered_from_start;
            let mut prev_free_point: Option<usize> = None;
            let mut k = 0;
            while k < ev.len() {
                let mut m = k;
                let mut ends = [0u32; 3];
                let mut cover_ends = 0u32;
                let mut cover_starts = 0u32;
                while m < ev.len() && ev[m].0.cmp(&ev[k].0) == Ordering::Equal {
                    match ev[m].1 {
                        Event::EdgeStart(l, r) => {
                            edges_on[0] += 1;
                            edges_on[1] += u32::from(l);
                            edges_on[2] += u32::from(r);
                        }
                        Event::EdgeEnd(l, r) => {
                            ends[0] += 1;
                            ends[1] += u32::from(l);
                            ends[2] += u32::from(r);
                        }
                        Event::CoverStart => cover_starts += 1,
                        Event::CoverEnd => cover_ends += 1,
                        Event::Mark => {}
                    }
                    m += 1;
                }
                // intervals ending here do not contain the point; intervals starting here neither
                cover -= cover_ends;
                let point_free = edges_on[0] > 0 && cover == 0;
                let here = if point_free {
                    lf.points
                        .push(HPoint::on_segment(&a, &b, &ev[k].0.num, &ev[k].0.den));
                    Some(lf.points.len() - 1)
                } else {
                    None
                };
                if let (Some(p), Some(h)) = (prev_free_point, here) {
                    debug_assert_eq!(h, p + 1);
                    let flags = lf.edges.pop().expect("pending interval");
                    lf.edges.push((p, flags.1, flags.2));
                }
                for x in 0..3 {
                    edges_on[x] -= ends[x];
                }
                cover += cover_starts;
                // the open interval after this breakpoint
                if point_free && edges_on[0] > 0 && cover == 0 {
                    prev_free_point = here;
                    lf.edges
                        .push((usize::MAX, edges_on[1] > 0, edges_on[2] > 0));
                } else {
                    prev_free_point = None;
                }
                k = m;
            }
            debug_assert!(prev_free_point.is_none());
            s = e;
        }
        lf.edges.retain(|e| e.0 != usize::MAX);
        out.push(lf);
    }
    progress("free space: lines", total, total);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(x0: i128, y0: i128, x1: i128, y1: i128) -> Obstacle<i128> {
        Obstacle::new(vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
    }

    fn free_of(obs: &[Obstacle<i128>]) -> Vec<LineFree<i128>> {
        let bvh = Bvh::new(obs.iter().map(|o| o.bbox).collect());
        prune_lines(obs, &bvh, &mut |_, _, _| {})
    }

    fn line(lf: &[LineFree<i128>], d: [i128; 2], c: i128) -> &LineFree<i128> {
        lf.iter().find(|l| l.line == Line { d, c }).expect("line")
    }

    #[test]
    fn overlapping_and_touching_rectangles() {
        // A = [0,4]x[0,2]; B = [2,6]x[1,3] overlaps it; C = [4,5]x[-1,0] touches A's corner
        let lf = free_of(&[rect(0, 0, 4, 2), rect(2, 1, 6, 3), rect(4, -1, 5, 0)]);
        // y = 2 (d = (1,0), c = 2): A's top edge is free on [0, 2] (B covers (2, 4)), A below it
        let top = line(&lf, [1, 0], 2);
        assert_eq!(top.points, vec![HPoint::int(&[0, 2]), HPoint::int(&[2, 2])]);
        assert_eq!(top.edges, vec![(0, false, true)]);
        // x = 4 (d = (0,1), c = −4): A's right edge free on [0, 1], C's left edge on [−1, 0]
        let right = line(&lf, [0, 1], -4);
        assert_eq!(
            right.points,
            vec![
                HPoint::int(&[4, -1]),
                HPoint::int(&[4, 0]),
                HPoint::int(&[4, 1])
            ]
        );
        // west of x = 4 going up is "left": A lies west of its right edge, C east of its left edge
        assert_eq!(right.edges, vec![(0, false, true), (1, true, false)]);
    }

    #[test]
    fn two_obstacles_meeting_on_an_edge_leave_a_point() {
        // A's bottom edge is covered by B on (0, 2) and by C on (2, 4): the point (2, 0) is free
        let lf = free_of(&[rect(0, 0, 4, 2), rect(-1, -1, 2, 1), rect(2, -1, 5, 1)]);
        let bottom = line(&lf, [1, 0], 0);
        assert_eq!(bottom.points, vec![HPoint::int(&[2, 0])]);
        assert!(bottom.edges.is_empty());
    }
}
