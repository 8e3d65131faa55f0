//! Blocked directions of one convex piece translating to infinity among another.
//!
//! Wilson et al. (`000`, Section 5 and its footnote 2): projecting the
//! C-obstacle `M = Q ⊖ P` from the origin onto S¹ gives one arc: the
//! directions `d` whose ray `{t·d : t > 0}` meets `int(M)`, i.e. along which
//! `P` sweeps into `Q`'s interior. This set is open: it is the interior of the
//! cone spanned by `M` seen from the origin. Contacts at `t = 0` are exact:
//!
//! | origin | blocked arc (open, counter-clockwise) |
//! |---|---|
//! | outside `M` | between the two tangent directions (angle < π) |
//! | in the relative interior of an edge `e` of `M` | the open half-circle on `M`'s side of `e` (angle π) |
//! | at a vertex `m` of `M` | between the directions of its two edges (angle < π) |
//! | inside `M` | every direction: the pieces overlap (an input error, or a float kernel's rounding) |

use super::minkowski::MinkowskiVertex;
use super::polygon::P2;
use crate::exact::{Kernel, Sign};

/// An open arc of S¹ running counter-clockwise from `from` to `to` (endpoints excluded).
/// Directions are never normalised.
#[derive(Clone, Debug, PartialEq)]
pub struct OpenArc<C> {
    /// Start direction (excluded).
    pub from: [C; 2],
    /// End direction (excluded).
    pub to: [C; 2],
}

impl<C: Clone> OpenArc<C> {
    /// The antipodal arc: `{−d : d in self}` (the blocked arc of the pair with roles swapped).
    pub fn antipodal<K: Kernel<Coord = C>>(&self) -> OpenArc<C> {
        OpenArc {
            from: K::neg2(&self.from),
            to: K::neg2(&self.to),
        }
    }
}

/// The blocked directions of a moving piece relative to a fixed one.
#[derive(Clone, Debug, PartialEq)]
pub enum Blocked<C> {
    /// An open arc of angle at most π.
    Arc(OpenArc<C>),
    /// Every direction (the interiors already meet).
    Full,
}

/// Where the origin lies relative to a convex C-obstacle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OriginPosition {
    /// Strictly outside: no contact.
    Outside,
    /// On an edge, not at a vertex: an edge contact.
    OnEdge,
    /// At a vertex: a vertex contact.
    AtVertex,
    /// Strictly inside: the pieces overlap.
    Inside,
}

/// Classifies the origin against a counter-clockwise convex polygon `m`, and returns the
/// blocked arc.
///
/// Complexity: O(|m|).
///
/// ```
/// use apart::exact::Exact;
/// use apart::geom2::{blocked_arc, minkowski_difference, Blocked, OriginPosition};
/// // a unit square resting on a wide slab: blocked downwards (open lower half-circle)
/// let slab = [[-5, -1], [5, -1], [5, 0], [-5, 0]];
/// let sq = [[0, 0], [1, 0], [1, 1], [0, 1]];
/// let m = minkowski_difference::<Exact>(&slab, &sq);
/// let (pos, arc) = blocked_arc::<Exact>(&m);
/// assert_eq!(pos, OriginPosition::OnEdge);
/// match arc { Blocked::Arc(a) => { assert_eq!(a.from, [-11, 0]); assert_eq!(a.to, [11, 0]); } _ => panic!() }
/// ```
pub fn blocked_arc<K: Kernel>(
    m: &[MinkowskiVertex<K::Coord>],
) -> (OriginPosition, Blocked<K::Coord>) {
    let k = m.len();
    if k < 3 {
        return (OriginPosition::Inside, Blocked::Full);
    }
    let pt = |i: usize| -> &P2<K> { &m[i % k].point };
    // Only a float kernel can meet a repeated vertex (pieces collapsed by rounding to f64):
    // an arc ending at the zero vector is no set of directions, and the pair is taken as
    // blocked everywhere, as when the signs are inconsistent.
    let degenerate = || (OriginPosition::Inside, Blocked::Full);
    // side[e]: sign of orient(m_e, m_{e+1}, origin) = cross(m_e, m_{e+1}); positive = inner side
    let side: Vec<Sign> = (0..k).map(|e| K::cross_sign(pt(e), pt(e + 1))).collect();
    if side.contains(&Sign::Negative) {
        // outside: the extreme directions of the vertices, all within an open half-plane
        let mut r = 0usize;
        let mut l = 0usize;
        for i in 1..k {
            if K::cross_sign(pt(r), pt(i)) == Sign::Negative {
                r = i;
            }
            if K::cross_sign(pt(l), pt(i)) == Sign::Positive {
                l = i;
            }
        }
        if K::cross_sign(pt(r), pt(l)) != Sign::Positive {
            // only a float kernel can get here (inconsistent signs)
            return (OriginPosition::Inside, Blocked::Full);
        }
        return (
            OriginPosition::Outside,
            Blocked::Arc(OpenArc {
                from: pt(r).clone(),
                to: pt(l).clone(),
            }),
        );
    }
    let zeros: Vec<usize> = (0..k).filter(|&e| side[e].is_zero()).collect();
    match zeros.as_slice() {
        [] => (OriginPosition::Inside, Blocked::Full),
        [e] => {
            let dir = K::sub2(pt(e + 1), pt(*e));
            if K::is_zero2(&dir) {
                return degenerate();
            }
            (
                OriginPosition::OnEdge,
                Blocked::Arc(OpenArc {
                    from: dir.clone(),
                    to: K::neg2(&dir),
                }),
            )
        }
        [a, b] if (a + 1) % k == *b || (b + 1) % k == *a => {
            // the origin is the vertex shared by the two edges
            let v = if (a + 1) % k == *b { *b } else { *a };
            let out = K::sub2(pt(v + 1), pt(v));
            let back = K::sub2(pt(v + k - 1), pt(v));
            if K::is_zero2(&out) || K::is_zero2(&back) {
                return degenerate();
            }
            (
                OriginPosition::AtVertex,
                Blocked::Arc(OpenArc {
                    from: out,
                    to: back,
                }),
            )
        }
        _ => (OriginPosition::Inside, Blocked::Full),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Exact;
    use crate::geom2::minkowski_difference;

    fn arc(fixed: &[[i64; 2]], moving: &[[i64; 2]]) -> (OriginPosition, Blocked<i64>) {
        blocked_arc::<Exact>(&minkowski_difference::<Exact>(fixed, moving))
    }

    /// Regression (found by `apart compare --offset 9007199254740993`): rounded to `f64`
    /// near 2^53, two pieces lose vertices to repeated points, their Minkowski difference
    /// repeats a vertex at the origin, and the arc ended at the zero vector (which then broke
    /// the total order of arc endpoints and made sorting panic).
    #[test]
    fn repeated_vertices_of_float_pieces_block_everywhere() {
        use crate::exact::RobustF64;
        let a = 9007199254740994.0f64; // 2^53 + 2: f64 spacing 2 here, neighbours collapse
        let moving = [[a + 2.0, a], [a + 2.0, a], [a + 2.0, a + 2.0]];
        let fixed = [[a, a], [a + 2.0, a], [a + 2.0, a + 2.0], [a + 2.0, a + 2.0]];
        let m = minkowski_difference::<RobustF64>(&fixed, &moving);
        assert!(m.windows(2).any(|w| w[0].point == w[1].point));
        assert_eq!(
            blocked_arc::<RobustF64>(&m),
            (OriginPosition::Inside, Blocked::Full)
        );
    }

    #[test]
    fn contact_cases() {
        let sq = [[0, 0], [1, 0], [1, 1], [0, 1]];
        // far away to the right: blocked towards it
        let far = [[5, 0], [6, 0], [6, 1], [5, 1]];
        let (p, b) = arc(&far, &sq);
        assert_eq!(p, OriginPosition::Outside);
        let Blocked::Arc(a) = b else { panic!() };
        assert_eq!(Exact::cross_sign(&a.from, &[1, 0]), Sign::Positive);
        assert_eq!(Exact::cross_sign(&[1, 0], &a.to), Sign::Positive);
        // corner to corner: vertex contact, blocked in the open quadrant towards it
        let diag = [[1, 1], [2, 1], [2, 2], [1, 2]];
        let (p, b) = arc(&diag, &sq);
        assert_eq!(p, OriginPosition::AtVertex);
        let Blocked::Arc(a) = b else { panic!() };
        assert!(Exact::dir_same(&a.from, &[1, 0]) && Exact::dir_same(&a.to, &[0, 1]));
        // overlap
        let over = [[0, 0], [2, 0], [2, 2], [0, 2]];
        assert_eq!(arc(&over, &sq).1, Blocked::Full);
        // edge contact along a shorter edge (origin strictly inside the edge)
        let right = [[1, 0], [2, 0], [2, 1], [1, 1]];
        let (p, b) = arc(&right, &sq);
        assert_eq!(p, OriginPosition::OnEdge);
        let Blocked::Arc(a) = b else { panic!() };
        assert!(Exact::dir_same(&a.from, &[0, -1]) && Exact::dir_same(&a.to, &[0, 1]));
        // collinear but apart: outside, tangent along the line
        let apart = [[3, 0], [4, 0], [4, 1], [3, 1]];
        let (p, b) = arc(&apart, &sq);
        assert_eq!(p, OriginPosition::Outside);
        let Blocked::Arc(a) = b else { panic!() };
        assert!(Exact::cross_sign(&a.from, &a.to).is_positive());
    }
}
