//! Geometry on the sphere of directions: order along a great circle, membership in open
//! convex regions, midpoints, the boundary arc of one constraint of a region and the parts
//! of an arc that other regions leave uncovered. Every function is a sign computation of
//! the kernel; nothing here knows about the arrangement's cells.

use super::SphericalRegion;
use crate::arrangement::sort::merge_sort_by;
use crate::exact::{Kernel3, Sign};
use std::cmp::Ordering;

/// Counter-clockwise comparison, around normal `n`, of the angles from `base` to `a` and
/// to `b` (all three on the circle of `n`), in `[0, 2π)`.
pub fn ccw_cmp_on_circle<K: Kernel3>(
    n: &K::Dir,
    base: &K::Dir,
    a: &K::Dir,
    b: &K::Dir,
) -> Ordering {
    crate::arrangement::sort::ccw_cmp(
        a,
        b,
        |x| K::det3(n, base, x),
        |x| K::dot3(base, x).is_positive(),
        |a, b| K::det3(n, a, b),
    )
}

/// Whether `x` (on the circle of `n`) lies on the closed arc from `s` to `e`, counter-clockwise.
pub fn on_arc<K: Kernel3>(n: &K::Dir, s: &K::Dir, e: &K::Dir, x: &K::Dir) -> bool {
    ccw_cmp_on_circle::<K>(n, s, x, e) != Ordering::Greater
}

/// Whether a direction is in an open convex region.
pub fn in_region<K: Kernel3>(normals: &[K::Dir], d: &K::Dir) -> bool {
    normals.iter().all(|h| K::dot3(h, d) == Sign::Positive)
}

/// Whether a direction is in a blocked set (in one of its regions).
pub fn in_set<K: Kernel3>(set: &SphericalRegion<K::Dir>, d: &K::Dir) -> bool {
    set.regions.iter().any(|r| in_region::<K>(r, d))
}

/// A direction strictly inside the arc from `a` to `b` around `n` (or, for `a == b`, the
/// point opposite `a`).
pub fn arc_midpoint<K: Kernel3>(n: &K::Dir, a: &K::Dir, b: &K::Dir) -> K::Dir {
    if K::same_key3(a, b) {
        return K::neg3(a);
    }
    match K::det3(n, a, b) {
        Sign::Positive => K::add3(a, b),
        Sign::Zero => K::cross3(n, a),
        Sign::Negative => K::neg3(&K::add3(a, b)),
    }
}

/// The boundary arc of constraint `k` of a region, counter-clockwise around `normals[k]`
/// (`Some(None)`: the whole circle; `None`: no arc, the constraint only touches).
pub(super) fn boundary_arc<K: Kernel3>(
    normals: &[K::Dir],
    k: usize,
) -> Option<Option<(K::Dir, K::Dir)>> {
    let hk = &normals[k];
    let mut starts = Vec::new();
    let mut ends = Vec::new();
    let mut candidates = Vec::new();
    for (j, hj) in normals.iter().enumerate() {
        if j == k {
            continue;
        }
        let s = K::cross3(hj, hk);
        if K::is_zero3(&s) {
            if K::dot3(hj, hk).is_negative() {
                return None; // opposite constraints: the circle is not in the closure
            }
            continue;
        }
        candidates.push((K::neg3(&s), false, j));
        candidates.push((s, true, j));
    }
    if candidates.is_empty() {
        return Some(None);
    }
    for (x, is_start, j) in candidates {
        // x = ±(hⱼ × hₖ) is orthogonal to hⱼ and hₖ: on an exact kernel those two signs are
        // zero and not asked (a float kernel's rounded cross product is asked, as it always was)
        let ok = normals
            .iter()
            .enumerate()
            .all(|(i, h)| i == k || (K::EXACT && i == j) || K::dot3(h, &x) != Sign::Negative);
        if ok {
            if is_start {
                starts.push(x);
            } else {
                ends.push(x);
            }
        }
    }
    if starts.is_empty() || ends.is_empty() {
        return None;
    }
    let all: Vec<&K::Dir> = starts.iter().chain(ends.iter()).collect();
    let start = starts
        .iter()
        .find(|x| all.iter().all(|y| K::det3(hk, x, y) != Sign::Negative))?;
    let end = ends
        .iter()
        .find(|y| all.iter().all(|z| K::det3(hk, z, y) != Sign::Negative))?;
    if K::same_key3(start, end) {
        return None;
    }
    Some(Some((start.clone(), end.clone())))
}

/// What is left of a closed arc of the circle of `n` (counter-clockwise; `None` = whole
/// circle) once the open regions `covering` are removed.
pub(super) enum Leftover<D> {
    Arc(Option<(D, D)>),
    Point(D),
}

pub(super) fn uncovered<K: Kernel3>(
    n: &K::Dir,
    arc: Option<(K::Dir, K::Dir)>,
    covering: &[&Vec<K::Dir>],
) -> Vec<Leftover<K::Dir>> {
    // the open arcs cut on the circle by the covering regions: their endpoints are breakpoints
    let mut cuts: Vec<&Vec<K::Dir>> = Vec::new();
    let mut breaks: Vec<K::Dir> = Vec::new();
    for r in covering {
        if r.iter().any(|g| K::is_zero3(&K::cross3(g, n))) {
            continue; // a constraint vanishes on the circle: the region misses it
        }
        let mut with = Vec::with_capacity(r.len() + 1);
        with.push(n.clone());
        with.extend(r.iter().cloned());
        match boundary_arc::<K>(&with, 0) {
            None => continue,
            Some(None) => {}
            Some(Some((u, v))) => {
                breaks.push(u);
                breaks.push(v);
            }
        }
        cuts.push(r);
    }
    if cuts.is_empty() {
        return vec![Leftover::Arc(arc)];
    }
    let covered = |x: &K::Dir| cuts.iter().any(|r| in_region::<K>(r, x));
    let (base, end) = match &arc {
        Some((s, e)) => (s.clone(), Some(e.clone())),
        None => match breaks.first() {
            Some(b) => (b.clone(), None),
            None => (K::cross3(n, &K::from_ints3([0, 0, 1])), None),
        },
    };
    // breakpoints on the arc, in order from its start
    let mut pts: Vec<K::Dir> = vec![base.clone()];
    for b in breaks {
        let inside = match &end {
            Some(e) => on_arc::<K>(n, &base, e, &b),
            None => true,
        };
        if inside {
            pts.push(b);
        }
    }
    if let Some(e) = &end {
        pts.push(e.clone());
    }
    merge_sort_by(&mut pts, |a, b| ccw_cmp_on_circle::<K>(n, &base, a, b));
    pts.dedup_by(|a, b| K::same_key3(a, b));
    let closed = end.is_none();
    let m = pts.len();
    let pieces = if closed { m } else { m - 1 };
    let point_free: Vec<bool> = pts.iter().map(|p| !covered(p)).collect();
    let piece_free: Vec<bool> = (0..pieces)
        .map(|i| {
            let (a, b) = (&pts[i], &pts[(i + 1) % m]);
            !covered(&arc_midpoint::<K>(n, a, b))
        })
        .collect();
    if closed && piece_free.iter().all(|&f| f) && point_free.iter().all(|&f| f) {
        return vec![Leftover::Arc(None)];
    }
    // maximal runs point, piece, point, … of free items; a closed circle is read from a
    // point that no run can enter from behind
    let s0 = if closed {
        (0..m)
            .find(|&i| !point_free[i] || !piece_free[(i + m - 1) % m])
            .unwrap_or(0)
    } else {
        0
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i < m {
        let a = (s0 + i) % m;
        if !point_free[a] {
            i += 1;
            continue;
        }
        let mut j = i;
        while j + 1 < m && piece_free[(s0 + j) % m] && point_free[(s0 + j + 1) % m] {
            j += 1;
        }
        let b = (s0 + j) % m;
        if j == i {
            out.push(Leftover::Point(pts[a].clone()));
        } else {
            out.push(Leftover::Arc(Some((pts[a].clone(), pts[b].clone()))));
        }
        i = j + 1;
    }
    out
}
