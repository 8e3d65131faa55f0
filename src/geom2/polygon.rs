//! Simple polygons: validation and normalisation.
//!
//! A part of a planar assembly is one or more simple polygons. Validation is
//! exact (run on an exact kernel): at least three vertices, no repeated
//! vertex, non-zero area, simple (no two edges meet except consecutive edges
//! at their shared vertex). Normalisation makes the boundary counter-clockwise
//! and drops straight (collinear) vertices, which change nothing of the shape.

use crate::exact::{Kernel, Sign};
use std::fmt;

/// A point or vector of kernel `K`.
pub type P2<K> = [<K as Kernel>::Coord; 2];

/// Why a vertex ring is not a valid simple polygon. Vertex and edge indices refer to the
/// ring as given (edge `k` joins vertex `k` to vertex `k+1`), after dropping a closing
/// vertex equal to the first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PolygonError {
    /// Fewer than three vertices.
    TooFewVertices(usize),
    /// Two consecutive vertices are equal.
    RepeatedVertex(usize),
    /// All vertices are on one line.
    ZeroArea,
    /// Two edges that are not consecutive meet.
    EdgesCross(usize, usize),
    /// Two consecutive edges overlap (the boundary doubles back at a vertex).
    Spike(usize),
    /// No ear could be clipped with this many vertices left: the ring is not simple after all
    /// (cannot happen for a ring that passed the simplicity test; reported, never a panic).
    NotTriangulable(usize),
}

impl fmt::Display for PolygonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PolygonError::TooFewVertices(n) => write!(f, "has {n} vertices (at least 3 needed)"),
            PolygonError::RepeatedVertex(i) => write!(f, "vertex {i} repeats the vertex before it"),
            PolygonError::ZeroArea => write!(f, "has zero area (all vertices on one line)"),
            PolygonError::EdgesCross(a, b) => {
                write!(f, "is not simple: edges {a} and {b} intersect")
            }
            PolygonError::Spike(i) => {
                write!(f, "is not simple: the boundary doubles back at vertex {i}")
            }
            PolygonError::NotTriangulable(n) => {
                write!(
                    f,
                    "could not be triangulated ({n} vertices left without an ear): it is not a simple polygon"
                )
            }
        }
    }
}

impl std::error::Error for PolygonError {}

/// Whether point `p` lies on the closed segment `a b`, given that the three are collinear.
fn between<K: Kernel>(a: &P2<K>, b: &P2<K>, p: &P2<K>) -> bool {
    K::dot_sign(&K::sub2(p, a), &K::sub2(p, b)) != Sign::Positive
}

/// Whether the closed segments `a b` and `c d` share at least one point (exact on exact kernels).
///
/// ```
/// use apart::exact::Exact;
/// use apart::geom2::segments_meet;
/// assert!(segments_meet::<Exact>(&[0, 0], &[2, 2], &[0, 2], &[2, 0]));
/// assert!(segments_meet::<Exact>(&[0, 0], &[2, 0], &[2, 0], &[3, 5])); // shared endpoint
/// assert!(!segments_meet::<Exact>(&[0, 0], &[1, 0], &[2, 0], &[3, 0]));
/// ```
pub fn segments_meet<K: Kernel>(a: &P2<K>, b: &P2<K>, c: &P2<K>, d: &P2<K>) -> bool {
    let o1 = K::orient2d(a, b, c);
    let o2 = K::orient2d(a, b, d);
    let o3 = K::orient2d(c, d, a);
    let o4 = K::orient2d(c, d, b);
    if o1 * o2 == Sign::Negative && o3 * o4 == Sign::Negative {
        return true;
    }
    (o1.is_zero() && between::<K>(a, b, c))
        || (o2.is_zero() && between::<K>(a, b, d))
        || (o3.is_zero() && between::<K>(c, d, a))
        || (o4.is_zero() && between::<K>(c, d, b))
}

/// Validates a vertex ring and returns it counter-clockwise without straight vertices.
///
/// A closing vertex equal to the first is dropped first. Exact on exact kernels.
/// Complexity: O(n²) segment tests.
///
/// ```
/// use apart::exact::Exact;
/// use apart::geom2::{normalize_ring, PolygonError};
/// // clockwise square with a straight vertex on one side
/// let sq = vec![[0, 0], [0, 2], [1, 2], [2, 2], [2, 0]];
/// assert_eq!(normalize_ring::<Exact>(sq).unwrap(), vec![[2, 0], [2, 2], [0, 2], [0, 0]]);
/// let bow = vec![[0, 0], [2, 2], [2, 0], [0, 2]];
/// assert_eq!(normalize_ring::<Exact>(bow), Err(PolygonError::EdgesCross(0, 2)));
/// ```
pub fn normalize_ring<K: Kernel>(mut pts: Vec<P2<K>>) -> Result<Vec<P2<K>>, PolygonError> {
    if pts.len() >= 2 && K::same_point(&pts[0], &pts[pts.len() - 1]) {
        pts.pop();
    }
    let n = pts.len();
    if n < 3 {
        return Err(PolygonError::TooFewVertices(n));
    }
    for i in 0..n {
        if K::same_point(&pts[i], &pts[(i + 1) % n]) {
            return Err(PolygonError::RepeatedVertex((i + 1) % n));
        }
    }
    if (2..n).all(|k| K::orient2d(&pts[0], &pts[1], &pts[k]).is_zero()) {
        return Err(PolygonError::ZeroArea);
    }
    // consecutive edges must not overlap
    for i in 0..n {
        let prev = &pts[(i + n - 1) % n];
        let next = &pts[(i + 1) % n];
        let v = &pts[i];
        if K::orient2d(prev, v, next).is_zero()
            && K::dot_sign(&K::sub2(prev, v), &K::sub2(next, v)).is_positive()
        {
            return Err(PolygonError::Spike(i));
        }
    }
    // non-consecutive edges must not meet
    if n > 3 {
        for a in 0..n {
            for b in a + 2..n {
                if a == 0 && b == n - 1 {
                    continue;
                }
                if segments_meet::<K>(&pts[a], &pts[(a + 1) % n], &pts[b], &pts[(b + 1) % n]) {
                    return Err(PolygonError::EdgesCross(a, b));
                }
            }
        }
    }
    // orientation at the lowest-leftmost vertex (never straight in a simple polygon)
    let low = lowest_leftmost::<K>(&pts);
    let o = K::orient2d(&pts[(low + n - 1) % n], &pts[low], &pts[(low + 1) % n]);
    if o == Sign::Negative {
        pts.reverse();
    }
    Ok(drop_straight::<K>(pts))
}

/// Index of the vertex with the smallest y, then the smallest x.
pub fn lowest_leftmost<K: Kernel>(pts: &[P2<K>]) -> usize {
    let mut best = 0;
    for i in 1..pts.len() {
        let c = K::cmp_coord(&pts[i][1], &pts[best][1])
            .then_with(|| K::cmp_coord(&pts[i][0], &pts[best][0]));
        if c == std::cmp::Ordering::Less {
            best = i;
        }
    }
    best
}

/// Removes vertices where the boundary goes straight on (repeatedly, so the result has none).
pub fn drop_straight<K: Kernel>(pts: Vec<P2<K>>) -> Vec<P2<K>> {
    let mut out: Vec<P2<K>> = Vec::with_capacity(pts.len());
    for p in pts {
        while out.len() >= 2 && K::orient2d(&out[out.len() - 2], &out[out.len() - 1], &p).is_zero()
        {
            out.pop();
        }
        out.push(p);
    }
    // the seam: first and last vertices
    loop {
        let n = out.len();
        if n < 3 {
            break;
        }
        if K::orient2d(&out[n - 2], &out[n - 1], &out[0]).is_zero() {
            out.pop();
        } else if K::orient2d(&out[n - 1], &out[0], &out[1]).is_zero() {
            out.remove(0);
        } else {
            break;
        }
    }
    out
}

/// Whether a counter-clockwise ring is convex (no reflex vertex; straight vertices allowed).
pub fn is_convex_ccw<K: Kernel>(pts: &[P2<K>]) -> bool {
    let n = pts.len();
    (0..n).all(|i| K::orient2d(&pts[(i + n - 1) % n], &pts[i], &pts[(i + 1) % n]) != Sign::Negative)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Exact;

    #[test]
    fn errors() {
        assert_eq!(
            normalize_ring::<Exact>(vec![[0, 0], [1, 1]]),
            Err(PolygonError::TooFewVertices(2))
        );
        assert_eq!(
            normalize_ring::<Exact>(vec![[0, 0], [1, 0], [2, 0]]),
            Err(PolygonError::ZeroArea)
        );
        assert_eq!(
            normalize_ring::<Exact>(vec![[0, 0], [1, 0], [1, 0], [0, 1]]),
            Err(PolygonError::RepeatedVertex(2))
        );
        // spike: goes to (2,0) and back along the same line to (1,0)
        assert_eq!(
            normalize_ring::<Exact>(vec![[0, 0], [2, 0], [1, 0], [1, 1]]),
            Err(PolygonError::Spike(1))
        );
        // touching itself at a vertex (pinch) is not simple
        let pinch = vec![[0, 0], [2, 0], [1, 1], [2, 2], [0, 2], [1, 1]];
        assert!(matches!(
            normalize_ring::<Exact>(pinch),
            Err(PolygonError::EdgesCross(_, _))
        ));
        // a vertex on a non-adjacent edge
        let touch = vec![[0, 0], [4, 0], [4, 4], [2, 0], [0, 4]];
        assert!(matches!(
            normalize_ring::<Exact>(touch),
            Err(PolygonError::EdgesCross(_, _))
        ));
    }

    #[test]
    fn closing_vertex_and_orientation() {
        let tri = vec![[0, 0], [0, 3], [3, 0], [0, 0]];
        assert_eq!(
            normalize_ring::<Exact>(tri).unwrap(),
            vec![[3, 0], [0, 3], [0, 0]]
        );
        let l = vec![[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2], [0, 1]];
        let n = normalize_ring::<Exact>(l).unwrap();
        assert_eq!(n.len(), 6);
        assert!(!is_convex_ccw::<Exact>(&n));
    }
}
