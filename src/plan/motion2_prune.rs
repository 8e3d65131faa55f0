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
//! Complexity: one candidate query per edge (a bounding-volume hierarchy over the
//! obstacles' boxes) and O(|O'|) per candidate, plus a sort of the intervals per edge.

use super::motion2_index::{Bvh, IBox};
use super::motion2_num::{HPoint, Line, PInt, Param, cross, dot, sub2};

/// A convex counter-clockwise C-obstacle (its interior is the obstacle) and its box.
#[derive(Clone, Debug)]
pub(crate) struct Obstacle<T> {
    pub verts: Vec<[T; 2]>,
    pub bbox: IBox,
}

impl<T: PInt> Obstacle<T> {
    pub fn new(verts: Vec<[T; 2]>) -> Obstacle<T> {
        let mut b = [i64::MAX, i64::MAX, i64::MIN, i64::MIN];
        for v in &verts {
            let (x, y) = (v[0].to_i64_sat(), v[1].to_i64_sat());
            b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
        }
        Obstacle { verts, bbox: b }
    }
}

/// The free pieces of one obstacle edge.
#[derive(Clone, Debug)]
pub(crate) struct EdgePieces<T> {
    /// The supporting line.
    pub line: Line<T>,
    /// Whether the obstacle lies on the left of the line's canonical direction.
    pub obstacle_left: bool,
    /// Closed pieces `(p, q)`, `p ≤ q` lexicographically (equal for a single point).
    pub pieces: Vec<(HPoint<T>, HPoint<T>)>,
    /// Points of the edge where it meets another obstacle's boundary.
    pub marks: Vec<HPoint<T>>,
}

/// The open interval of parameters of `u + t(v − u)` inside `int(o)`, or `None`.
fn inside_interval<T: PInt>(u: &[T; 2], v: &[T; 2], o: &[[T; 2]]) -> Option<(Param<T>, Param<T>)> {
    let d = sub2(v, u);
    let mut lo: Option<Param<T>> = None;
    let mut hi: Option<Param<T>> = None;
    let k = o.len();
    for i in 0..k {
        let a = &o[i];
        let e = sub2(&o[(i + 1) % k], a);
        let alpha = cross(&e, &sub2(u, a));
        let beta = cross(&e, &d);
        if beta.is_zero() {
            if !alpha.is_positive() {
                return None;
            }
            continue;
        }
        let p = Param::new(-alpha, beta.clone());
        if beta.is_positive() {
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

/// Prunes every edge of every obstacle against the others.
pub(crate) fn prune<T: PInt>(obstacles: &[Obstacle<T>], bvh: &Bvh) -> Vec<EdgePieces<T>> {
    let zero = Param::<T>::int(0);
    let one = Param::<T>::int(1);
    let mut out = Vec::new();
    let mut cands = Vec::new();
    for (oi, o) in obstacles.iter().enumerate() {
        let k = o.verts.len();
        for i in 0..k {
            let u = &o.verts[i];
            let v = &o.verts[(i + 1) % k];
            let d = sub2(v, u);
            let dd = dot(&d, &d);
            let ebox: IBox = {
                let (ux, uy, vx, vy) = (
                    u[0].to_i64_sat(),
                    u[1].to_i64_sat(),
                    v[0].to_i64_sat(),
                    v[1].to_i64_sat(),
                );
                [ux.min(vx), uy.min(vy), ux.max(vx), uy.max(vy)]
            };
            cands.clear();
            bvh.query(&ebox, &mut |j| {
                if j != oi {
                    cands.push(j)
                }
            });
            let mut intervals: Vec<(Param<T>, Param<T>)> = Vec::new();
            let mut marks: Vec<Param<T>> = Vec::new();
            for &j in &cands {
                let w = &obstacles[j].verts;
                if let Some((lo, hi)) = inside_interval(u, v, w) {
                    if hi <= zero || lo >= one {
                        continue;
                    }
                    if lo >= zero {
                        marks.push(lo.clone());
                    }
                    if hi <= one {
                        marks.push(hi.clone());
                    }
                    intervals.push((lo, hi));
                }
                for p in w {
                    let r = sub2(p, u);
                    if cross(&d, &r).is_zero() {
                        let s = dot(&r, &d);
                        if !s.is_negative() && s <= dd {
                            marks.push(Param::new(s, dd.clone()));
                        }
                    }
                }
            }
            // [0, 1] minus the union of the open intervals
            intervals.sort_by(|a, b| a.0.cmp(&b.0));
            let mut kept: Vec<(Param<T>, Param<T>)> = Vec::new();
            let mut pos = zero.clone();
            let mut done = false;
            for (lo, hi) in intervals {
                if hi <= pos {
                    continue;
                }
                if lo >= pos {
                    let end = if lo > one { one.clone() } else { lo };
                    kept.push((pos.clone(), end));
                }
                pos = hi;
                if pos > one {
                    done = true;
                    break;
                }
            }
            if !done {
                kept.push((pos, one.clone()));
            }
            let (line, reversed) = Line::through(u, v);
            let at = |t: &Param<T>| HPoint::on_segment(u, v, &t.num, &t.den);
            let pieces = kept
                .iter()
                .map(|(a, b)| {
                    let (p, q) = (at(a), at(b));
                    if reversed { (q, p) } else { (p, q) }
                })
                .collect();
            marks.retain(|m| *m >= zero && *m <= one);
            marks.sort();
            marks.dedup();
            let marks = marks.iter().map(at).collect();
            out.push(EdgePieces {
                line,
                obstacle_left: !reversed,
                pieces,
                marks,
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(x0: i128, y0: i128, x1: i128, y1: i128) -> Obstacle<i128> {
        Obstacle::new(vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
    }

    #[test]
    fn overlapping_and_touching_rectangles() {
        // A = [0,4]x[0,2]; B = [2,6]x[1,3] overlaps it; C = [4,5]x[-1,0] touches A's corner
        let obs = vec![rect(0, 0, 4, 2), rect(2, 1, 6, 3), rect(4, -1, 5, 0)];
        let bvh = Bvh::new(obs.iter().map(|o| o.bbox).collect());
        let e = prune(&obs, &bvh);
        assert_eq!(e.len(), 12);
        // A's top edge (4,2)->(0,2): covered by int(B) for x in (2,4), kept [0,2]
        let top = &e[2];
        assert!(!top.obstacle_left); // runs right to left: A is below, i.e. right of +x
        assert_eq!(
            top.pieces,
            vec![(HPoint::int(&[0, 2]), HPoint::int(&[2, 2]))]
        );
        // A's right edge (4,0)->(4,2): covered for y in (1, 2]: kept [0,1]; C's corner (4,0) marks it
        let right = &e[1];
        assert_eq!(
            right.pieces,
            vec![(HPoint::int(&[4, 0]), HPoint::int(&[4, 1]))]
        );
        assert!(right.marks.contains(&HPoint::int(&[4, 0])));
    }

    #[test]
    fn two_obstacles_meeting_on_an_edge_leave_a_point() {
        // the bottom edge of A = [0,4]x[0,2] is covered from below by B = [0,2]x[-1,1] on (0,2)... and by C = [2,4]x[-1,1]
        let obs = vec![rect(0, 0, 4, 2), rect(-1, -1, 2, 1), rect(2, -1, 5, 1)];
        let bvh = Bvh::new(obs.iter().map(|o| o.bbox).collect());
        let e = prune(&obs, &bvh);
        assert_eq!(
            e[0].pieces,
            vec![(HPoint::int(&[2, 0]), HPoint::int(&[2, 0]))]
        );
    }
}
