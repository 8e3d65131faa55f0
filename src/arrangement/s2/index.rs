//! Which pairs of circles can cross on their arcs: bounding boxes of the arcs on the unit
//! sphere, and a sweep over them — the candidates of step 3 (vertices) without looking at
//! all pairs of circles.
//!
//! Every arc is a piece of a great circle; its bounding box in R³ is the box of its
//! endpoints and of the points of the circle extreme along an axis that lie on the arc
//! (for an arc of normal `n` with orthonormal basis `u, v` of its plane, the coordinate
//! `i` along the circle is `uᵢ cos θ + vᵢ sin θ`, extreme at `θ = atan2(vᵢ, uᵢ)` and
//! `θ + π`). A point where arcs of two circles cross lies in both boxes, so two circles
//! can only meet on their arcs if boxes of their arcs overlap. The boxes are computed in
//! `f64` from unit approximations of the exact directions ([`Kernel3::approx3`], within
//! `10^-14`) and padded by [`PAD`], far beyond every rounding, so the candidates are a
//! superset of the crossing pairs: the index only prunes, every vertex is still decided
//! by the exact predicates.
//!
//! Complexity: O(A log A + P) for A arcs and P pairs of overlapping boxes (a sweep along x
//! with an active list), instead of the C² circle pairs of the direct loop; for arcs short
//! against the sphere P is of the order of the crossings.

use super::CircleArc;
use crate::exact::Kernel3;
use std::f64::consts::TAU;

/// Padding of every box: the approximations are within `10^-14`, angles within `10^-13`.
pub const PAD: f64 = 1e-9;

/// An axis-aligned box in R³.
#[derive(Clone, Copy, Debug)]
struct Box3 {
    lo: [f64; 3],
    hi: [f64; 3],
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = dot(&a, &a).sqrt();
    a.map(|x| x / n)
}

/// The box of an arc of the circle of unit normal `n`, from `s` to `e` counter-clockwise
/// (`None`: the whole circle); `None` when the approximations are unusable (then the arc
/// is a candidate with everything).
fn arc_box(n: [f64; 3], ends: Option<([f64; 3], [f64; 3])>) -> Option<Box3> {
    if !n.iter().all(|x| x.is_finite()) || dot(&n, &n) < 0.5 {
        return None;
    }
    // an orthonormal basis of the circle's plane with u × v = n
    let axis = if n[0].abs() <= n[1].abs() && n[0].abs() <= n[2].abs() {
        [1.0, 0.0, 0.0]
    } else if n[1].abs() <= n[2].abs() {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let u = unit(cross(&axis, &n));
    let v = cross(&n, &u);
    let at = |t: f64| -> [f64; 3] {
        let (c, s) = (t.cos(), t.sin());
        [
            u[0] * c + v[0] * s,
            u[1] * c + v[1] * s,
            u[2] * c + v[2] * s,
        ]
    };
    let angle = |p: &[f64; 3]| dot(p, &v).atan2(dot(p, &u));
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    let mut add = |p: &[f64; 3]| {
        for i in 0..3 {
            lo[i] = lo[i].min(p[i]);
            hi[i] = hi[i].max(p[i]);
        }
    };
    // the arc as an angle interval [t0, t1], t1 − t0 in [0, 2π]
    let (t0, t1) = match ends {
        None => (0.0, TAU),
        Some((s, e)) => {
            add(&s);
            add(&e);
            let (a, mut b) = (angle(&s), angle(&e));
            if b < a {
                b += TAU;
            }
            // endpoints too close in angle to tell a tiny arc from an almost whole circle:
            // the whole circle's box
            if b - a < 1e-7 || b - a > TAU - 1e-7 {
                (a, a + TAU)
            } else {
                (a, b)
            }
        }
    };
    for i in 0..3 {
        let phi = v[i].atan2(u[i]);
        for t in [phi, phi + std::f64::consts::PI] {
            // the extreme point's angle, brought into [t0, t0 + 2π)
            let mut t = t;
            while t < t0 {
                t += TAU;
            }
            while t >= t0 + TAU {
                t -= TAU;
            }
            if t <= t1 + 1e-12 {
                add(&at(t));
            }
        }
    }
    if ends.is_none() {
        for t in [0.0, TAU / 4.0, TAU / 2.0, 3.0 * TAU / 4.0] {
            add(&at(t));
        }
    }
    if !lo.iter().chain(&hi).all(|x| x.is_finite()) {
        return None;
    }
    Some(Box3 {
        lo: lo.map(|x| x - PAD),
        hi: hi.map(|x| x + PAD),
    })
}

/// The pairs `(a, b)`, `a < b`, of circles with arcs whose boxes overlap, sorted: every pair
/// of circles whose arcs cross is among them.
pub(super) fn candidate_pairs<K: Kernel3>(
    circles: &[K::Dir],
    points: &[K::Dir],
    arcs: &[CircleArc],
) -> Vec<(usize, usize)> {
    let approx_points: Vec<[f64; 3]> = points.iter().map(K::approx3).collect();
    let approx_circles: Vec<[f64; 3]> = circles.iter().map(K::approx3).collect();
    let mut boxes: Vec<(Box3, usize)> = Vec::with_capacity(arcs.len());
    let mut unbounded: Vec<usize> = Vec::new();
    for arc in arcs {
        let ends = arc.ends.map(|(s, e)| (approx_points[s], approx_points[e]));
        match arc_box(approx_circles[arc.circle], ends) {
            Some(b) => boxes.push((b, arc.circle)),
            None => unbounded.push(arc.circle),
        }
    }
    boxes.sort_by(|a, b| a.0.lo[0].total_cmp(&b.0.lo[0]));
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    let mut active: Vec<usize> = Vec::new();
    for (k, (bx, c)) in boxes.iter().enumerate() {
        active.retain(|&j| boxes[j].0.hi[0] >= bx.lo[0]);
        for &j in &active {
            let (by, d) = &boxes[j];
            if d != c
                && by.lo[1] <= bx.hi[1]
                && bx.lo[1] <= by.hi[1]
                && by.lo[2] <= bx.hi[2]
                && bx.lo[2] <= by.hi[2]
            {
                pairs.push(((*c).min(*d), (*c).max(*d)));
            }
        }
        active.push(k);
    }
    // circles whose box could not be computed are candidates with every circle
    if !unbounded.is_empty() {
        let mut with: Vec<usize> = arcs.iter().map(|a| a.circle).collect();
        with.sort_unstable();
        with.dedup();
        for &c in &unbounded {
            for &d in &with {
                if c != d {
                    pairs.push((c.min(d), c.max(d)));
                }
            }
        }
    }
    pairs.sort_unstable();
    pairs.dedup();
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arc_boxes_contain_their_arcs() {
        // a quarter of the equator from +x to +y, and the whole equator
        let n = [0.0, 0.0, 1.0];
        let b = arc_box(n, Some(([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]))).unwrap();
        assert!(b.lo[0] <= 0.0 && b.hi[0] >= 1.0 && b.lo[1] <= 0.0 && b.hi[1] >= 1.0);
        assert!(b.lo[0] > -0.1 && b.lo[1] > -0.1 && b.hi[2] < 0.1);
        // three quarters: from +y to +x counter-clockwise passes −x and −y
        let b = arc_box(n, Some(([0.0, 1.0, 0.0], [1.0, 0.0, 0.0]))).unwrap();
        assert!(b.lo[0] <= -1.0 && b.lo[1] <= -1.0);
        let full = arc_box(n, None).unwrap();
        assert!(full.lo[0] <= -1.0 && full.hi[0] >= 1.0 && full.lo[1] <= -1.0);
        // every point of a random arc is in its box
        let n = unit([0.3, -0.5, 0.8]);
        let u = unit(cross(&[1.0, 0.0, 0.0], &n));
        let v = cross(&n, &u);
        let p = |t: f64| [0, 1, 2].map(|i| u[i] * t.cos() + v[i] * t.sin());
        for (a, b) in [(0.1, 2.0), (5.0, 7.5), (1.0, 1.0 + 6.2)] {
            let bx = arc_box(n, Some((p(a), p(b)))).unwrap();
            for k in 0..=200 {
                let q = p(a + (b - a) * k as f64 / 200.0);
                for i in 0..3 {
                    assert!(bx.lo[i] <= q[i] && q[i] <= bx.hi[i], "{a} {b} {k}");
                }
            }
        }
    }
}
