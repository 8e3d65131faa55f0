//! Exact ear-clipping triangulation of a simple polygon.
//!
//! Meisters' two-ears theorem: every simple polygon with more than three
//! vertices has an ear (a convex vertex whose triangle with its neighbours
//! contains no other vertex, closed triangle), and clipping it leaves a simple
//! polygon. All tests are orientation signs, exact on exact kernels.

use super::polygon::P2;
use crate::exact::{Kernel, Sign};

/// Why a triangulation failed (only possible for rings that are not simple, or in a float kernel).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NoEar {
    /// Vertices left when no ear could be found.
    pub remaining: usize,
}

/// Triangulates a counter-clockwise simple ring; returns triangles as vertex-index triples,
/// each counter-clockwise.
///
/// Straight vertices are allowed (they never become ears); the result has `n − 2`
/// triangles when there are none, and never a zero-area triangle.
/// Complexity: O(n³) worst case (O(n) ear test, O(n) candidates per clip), ample for part outlines.
///
/// ```
/// use apart::exact::Exact;
/// use apart::geom2::triangulate;
/// let l = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]];
/// assert_eq!(triangulate::<Exact>(&l).unwrap().len(), 4);
/// ```
pub fn triangulate<K: Kernel>(pts: &[P2<K>]) -> Result<Vec<[usize; 3]>, NoEar> {
    let n = pts.len();
    let mut next: Vec<usize> = (0..n).map(|i| (i + 1) % n).collect();
    let mut prev: Vec<usize> = (0..n).map(|i| (i + n - 1) % n).collect();
    let mut alive = vec![true; n];
    let mut remaining = n;
    let mut tris = Vec::with_capacity(n.saturating_sub(2));
    let mut i = 0usize;
    let mut misses = 0usize;
    while remaining > 3 {
        if misses > remaining {
            return Err(NoEar { remaining });
        }
        let (a, c) = (prev[i], next[i]);
        if is_ear::<K>(pts, &alive, a, i, c) {
            tris.push([a, i, c]);
            alive[i] = false;
            next[a] = c;
            prev[c] = a;
            remaining -= 1;
            misses = 0;
            i = a;
        } else {
            misses += 1;
            i = c;
        }
    }
    let a = prev[i];
    let c = next[i];
    if K::orient2d(&pts[a], &pts[i], &pts[c]) != Sign::Positive {
        return Err(NoEar { remaining });
    }
    tris.push([a, i, c]);
    Ok(tris)
}

fn is_ear<K: Kernel>(pts: &[P2<K>], alive: &[bool], a: usize, b: usize, c: usize) -> bool {
    if K::orient2d(&pts[a], &pts[b], &pts[c]) != Sign::Positive {
        return false;
    }
    for (k, p) in pts.iter().enumerate() {
        if !alive[k] || k == a || k == b || k == c {
            continue;
        }
        if K::orient2d(&pts[a], &pts[b], p) != Sign::Negative
            && K::orient2d(&pts[b], &pts[c], p) != Sign::Negative
            && K::orient2d(&pts[c], &pts[a], p) != Sign::Negative
        {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Exact;

    fn area2(pts: &[[i64; 2]], t: &[usize; 3]) -> i128 {
        let [a, b, c] = t.map(|i| pts[i]);
        (b[0] - a[0]) as i128 * (c[1] - a[1]) as i128
            - (b[1] - a[1]) as i128 * (c[0] - a[0]) as i128
    }

    #[test]
    fn comb_area_is_preserved() {
        // a comb: many reflex vertices
        let mut pts = vec![[0i64, 0], [9, 0]];
        for k in (0..4).rev() {
            let x = 2 * k as i64 + 1;
            pts.extend_from_slice(&[[x + 1, 3], [x + 1, 1], [x, 1], [x, 3]]);
        }
        pts.push([0, 3]);
        let pts = crate::geom2::normalize_ring::<Exact>(pts).unwrap();
        let tris = triangulate::<Exact>(&pts).unwrap();
        assert_eq!(tris.len(), pts.len() - 2);
        let total: i128 = tris.iter().map(|t| area2(&pts, t)).sum();
        let n = pts.len();
        let shoelace: i128 = (0..n)
            .map(|i| {
                pts[i][0] as i128 * pts[(i + 1) % n][1] as i128
                    - pts[(i + 1) % n][0] as i128 * pts[i][1] as i128
            })
            .sum();
        assert_eq!(total, shoelace);
        assert!(tris.iter().all(|t| area2(&pts, t) > 0));
    }

    #[test]
    fn straight_vertices_are_never_ears() {
        // triangle with an extra vertex in the middle of one side
        let pts = [[0i64, 0], [2, 0], [4, 0], [2, 3]];
        let tris = triangulate::<Exact>(&pts).unwrap();
        assert_eq!(tris.len(), 2);
        assert!(tris.iter().all(|t| area2(&pts, t) > 0));
    }
}
