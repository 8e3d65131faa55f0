//! Minkowski differences of convex polygons: the translational C-obstacles.
//!
//! Wilson et al. (`000`, Section 4.1): the C-obstacle of `X` moving among `Y`
//! is `Y ⊖ X = {y − x}`; translating `X` by `t` makes the interiors meet iff
//! `t ∈ int(Y ⊖ X)`. For convex pieces, `Y ⊖ X = Y ⊕ (−X)` is computed by the
//! classical merge of the two edge sequences in polar order, O(|X| + |Y|).
//! Every vertex remembers the two piece vertices it comes from (as parry's
//! `CSOPoint` does).

use super::polygon::{P2, lowest_leftmost};
use crate::exact::Kernel;
use std::cmp::Ordering;

/// A vertex `q − p` of a Minkowski difference, with its provenance.
#[derive(Clone, Debug, PartialEq)]
pub struct MinkowskiVertex<C> {
    /// The point `fixed[fixed_vertex] − moving[moving_vertex]`.
    pub point: [C; 2],
    /// Index of the vertex of the fixed polygon.
    pub fixed_vertex: usize,
    /// Index of the vertex of the moving polygon.
    pub moving_vertex: usize,
}

/// `fixed ⊖ moving` for convex counter-clockwise polygons: a convex counter-clockwise
/// polygon (consecutive parallel edges merged, so no straight vertices in exact kernels).
///
/// Complexity: O(|fixed| + |moving|).
///
/// ```
/// use apart::exact::Exact;
/// use apart::geom2::minkowski_difference;
/// let sq = [[0, 0], [1, 0], [1, 1], [0, 1]];
/// let m = minkowski_difference::<Exact>(&sq, &sq);
/// let pts: Vec<[i64; 2]> = m.iter().map(|v| v.point).collect();
/// assert_eq!(pts, vec![[-1, -1], [1, -1], [1, 1], [-1, 1]]);
/// ```
pub fn minkowski_difference<K: Kernel>(
    fixed: &[P2<K>],
    moving: &[P2<K>],
) -> Vec<MinkowskiVertex<K::Coord>> {
    let neg: Vec<P2<K>> = moving.iter().map(|p| K::neg2(p)).collect();
    let (nq, np) = (fixed.len(), neg.len());
    let sq = lowest_leftmost::<K>(fixed);
    let sp = lowest_leftmost::<K>(&neg);
    let edge = |poly: &[P2<K>], start: usize, k: usize| -> P2<K> {
        let n = poly.len();
        K::sub2(&poly[(start + k + 1) % n], &poly[(start + k) % n])
    };
    let mut out = Vec::with_capacity(nq + np);
    let (mut i, mut j) = (0usize, 0usize);
    while i < nq || j < np {
        let qi = (sq + i) % nq;
        let pj = (sp + j) % np;
        out.push(MinkowskiVertex {
            point: K::add2(&fixed[qi], &neg[pj]),
            fixed_vertex: qi,
            moving_vertex: pj,
        });
        let order = if i == nq {
            Ordering::Greater
        } else if j == np {
            Ordering::Less
        } else {
            K::polar_cmp(&edge(fixed, sq, i), &edge(&neg, sp, j))
        };
        match order {
            Ordering::Less => i += 1,
            Ordering::Greater => j += 1,
            Ordering::Equal => {
                i += 1;
                j += 1;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{Exact, NaiveF64, RobustF64};
    use crate::geom2::is_convex_ccw;

    #[test]
    fn triangle_minus_square() {
        let tri = [[0i64, 0], [4, 0], [0, 4]];
        let sq = [[0i64, 0], [1, 0], [1, 1], [0, 1]];
        let m = minkowski_difference::<Exact>(&tri, &sq);
        let pts: Vec<[i64; 2]> = m.iter().map(|v| v.point).collect();
        assert_eq!(pts, vec![[-1, -1], [4, -1], [4, 0], [0, 4], [-1, 4]]);
        assert!(is_convex_ccw::<Exact>(&pts));
        // provenance: each point is fixed - moving
        for v in &m {
            assert_eq!(
                v.point,
                [
                    tri[v.fixed_vertex][0] - sq[v.moving_vertex][0],
                    tri[v.fixed_vertex][1] - sq[v.moving_vertex][1]
                ]
            );
        }
        let mf = minkowski_difference::<RobustF64>(
            &[[0.0, 0.0], [4.0, 0.0], [0.0, 4.0]],
            &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        );
        assert_eq!(mf.len(), 5);
        let mn = minkowski_difference::<NaiveF64>(
            &[[0.0, 0.0], [4.0, 0.0], [0.0, 4.0]],
            &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        );
        assert_eq!(mn.len(), 5);
    }
}
