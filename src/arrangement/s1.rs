//! The arrangement of open arcs on the circle of directions S¹.
//!
//! Wilson et al. (`000`, Section 5): the blocked arcs of all pairs of parts cut
//! S¹ into cells — the critical directions (arc endpoints) and the open arcs
//! between consecutive ones; the blocking graph is constant on each cell.
//! Critical directions are sorted exactly (half-plane, then the sign of a
//! cross product: no angles, no square roots) and equal directions are merged,
//! so a single free direction — a tight slot — is a cell of its own.
//!
//! Cells are numbered `0..2k` for `k` critical directions: cell `2t` is the
//! direction `t`, cell `2t + 1` the open arc from direction `t` to `t + 1`
//! (cyclically). An arc from direction `a` to direction `b` covers cells
//! `2a + 1 ..= 2b − 1` (cyclically).

use crate::exact::{Kernel, Sign};
use crate::geom2::OpenArc;
use std::cmp::Ordering;
use std::fmt;

/// The first invariant an S¹ arrangement violates ([`S1Arrangement::sanity_check`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum S1SanityError {
    /// Critical directions `index` and `index + 1` are not strictly increasing.
    OutOfOrder {
        /// The first of the two directions.
        index: usize,
    },
    /// An arc whose endpoints are not two distinct critical directions.
    InvalidEndpoints {
        /// The arc's index.
        arc: usize,
        /// The arc.
        value: IndexArc,
    },
    /// An arc of angle more than π.
    BeyondHalfCircle {
        /// The arc's index.
        arc: usize,
        /// The arc.
        value: IndexArc,
    },
}

impl fmt::Display for S1SanityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            S1SanityError::OutOfOrder { index } => write!(
                f,
                "critical directions out of order: {index} then {}",
                index + 1
            ),
            S1SanityError::InvalidEndpoints { value, .. } => {
                write!(f, "arc {value:?} has invalid endpoints")
            }
            S1SanityError::BeyondHalfCircle { value, .. } => {
                write!(f, "arc {value:?} spans more than a half-circle")
            }
        }
    }
}

impl std::error::Error for S1SanityError {}

/// An open arc with its endpoints as indices of critical directions, and a label
/// (the caller's: e.g. the ordered pair of parts whose blocked set it is part of).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IndexArc {
    /// The caller's label.
    pub label: u32,
    /// Index of the start direction (excluded).
    pub from: u32,
    /// Index of the end direction (excluded).
    pub to: u32,
}

/// Sorted critical directions and the arcs between them.
#[derive(Clone, Debug)]
pub struct S1Arrangement<K: Kernel> {
    /// Distinct critical directions in the kernel's counter-clockwise order.
    pub directions: Vec<[K::Coord; 2]>,
    /// The arcs, with endpoint indices. Arcs whose two endpoints are the same critical
    /// direction (only a float kernel can produce them: an arc thinner than its tolerance)
    /// are dropped as empty.
    pub arcs: Vec<IndexArc>,
}

impl<K: Kernel> S1Arrangement<K> {
    /// Sorts the endpoints of `arcs` and merges equal directions.
    ///
    /// Complexity: O(A log A) comparisons for A arcs.
    ///
    /// ```
    /// use apart::arrangement::S1Arrangement;
    /// use apart::exact::Exact;
    /// use apart::geom2::OpenArc;
    /// let arcs = vec![
    ///     (0, OpenArc { from: [1, 0], to: [-1, 0] }),  // upper half-circle
    ///     (1, OpenArc { from: [0, 1], to: [0, -2] }),  // left half-circle
    /// ];
    /// let arr = S1Arrangement::<Exact>::new(arcs);
    /// assert_eq!(arr.directions, vec![[1, 0], [0, 1], [-1, 0], [0, -2]]);
    /// assert_eq!(arr.cell_count(), 8);
    /// ```
    pub fn new(arcs: Vec<(u32, OpenArc<K::Coord>)>) -> S1Arrangement<K> {
        let mut ends: Vec<(u32, bool)> = Vec::with_capacity(2 * arcs.len());
        for i in 0..arcs.len() as u32 {
            ends.push((i, false));
            ends.push((i, true));
        }
        let dir = |e: &(u32, bool)| -> &[K::Coord; 2] {
            let a = &arcs[e.0 as usize].1;
            if e.1 { &a.to } else { &a.from }
        };
        K::sort_by_direction(&mut ends, dir);
        let mut directions: Vec<[K::Coord; 2]> = Vec::new();
        let mut index = vec![[0u32; 2]; arcs.len()];
        for e in &ends {
            let d = dir(e);
            if directions.last().is_none_or(|last| !K::dir_same(last, d)) {
                directions.push(d.clone());
            }
            index[e.0 as usize][e.1 as usize] = (directions.len() - 1) as u32;
        }
        // the first and last groups may be the same direction for a tolerance-based kernel
        if directions.len() > 1 && K::dir_same(&directions[0], &directions[directions.len() - 1]) {
            let last = (directions.len() - 1) as u32;
            for ix in index.iter_mut() {
                for v in ix.iter_mut() {
                    if *v == last {
                        *v = 0;
                    }
                }
            }
            directions.pop();
        }
        let arcs = arcs
            .iter()
            .zip(index)
            .filter(|(_, [f, t])| f != t)
            .map(|((label, _), [from, to])| IndexArc {
                label: *label,
                from,
                to,
            })
            .collect();
        S1Arrangement { directions, arcs }
    }

    /// Checks the invariants: directions strictly increasing in the kernel's order (exact
    /// kernels: no two equal), arcs with valid endpoints, distinct and of angle at most π.
    pub fn sanity_check(&self) -> Result<(), S1SanityError> {
        let k = self.directions.len() as u32;
        for (index, w) in self.directions.windows(2).enumerate() {
            if K::dir_cmp(&w[0], &w[1]) != Ordering::Less && K::EXACT {
                return Err(S1SanityError::OutOfOrder { index });
            }
        }
        for (i, a) in self.arcs.iter().enumerate() {
            if a.from >= k || a.to >= k || a.from == a.to {
                return Err(S1SanityError::InvalidEndpoints { arc: i, value: *a });
            }
            let (f, t) = (
                &self.directions[a.from as usize],
                &self.directions[a.to as usize],
            );
            if K::EXACT && K::cross_sign(f, t) == Sign::Negative {
                return Err(S1SanityError::BeyondHalfCircle { arc: i, value: *a });
            }
        }
        Ok(())
    }

    /// Number of cells: `2k` for `k ≥ 1` critical directions, 1 (the whole circle) for none.
    pub fn cell_count(&self) -> usize {
        if self.directions.is_empty() {
            1
        } else {
            2 * self.directions.len()
        }
    }
}

/// Whether the open arc `a → b` (cyclic indices) covers the open cell after direction `t`.
pub fn covers_open(from: u32, to: u32, t: u32) -> bool {
    if from < to {
        from <= t && t < to
    } else {
        t >= from || t < to
    }
}

/// Whether the open arc `a → b` (cyclic indices) covers the direction `t`.
pub fn covers_point(from: u32, to: u32, t: u32) -> bool {
    if from < to {
        from < t && t < to
    } else {
        t > from || t < to
    }
}

/// Compares the counter-clockwise angles from `base` to `a` and to `b` (in `[0, 2π)`).
pub fn ccw_cmp_from<K: Kernel>(
    base: &[K::Coord; 2],
    a: &[K::Coord; 2],
    b: &[K::Coord; 2],
) -> Ordering {
    super::sort::ccw_cmp(
        a,
        b,
        |x| K::cross_sign(base, x),
        |x| K::dot_sign(base, x).is_positive(),
        |a, b| K::cross_sign(a, b),
    )
}

/// Whether `d` lies on the closed arc running counter-clockwise from `from` to `to`.
///
/// ```
/// use apart::arrangement::in_closed_arc;
/// use apart::exact::Exact;
/// assert!(in_closed_arc::<Exact>(&[1, 0], &[-1, 0], &[0, 1]));
/// assert!(in_closed_arc::<Exact>(&[1, 0], &[-1, 0], &[-3, 0]));
/// assert!(!in_closed_arc::<Exact>(&[1, 0], &[-1, 0], &[0, -1]));
/// assert!(in_closed_arc::<Exact>(&[0, 1], &[1, 0], &[0, -1])); // arc of 3π/2
/// ```
pub fn in_closed_arc<K: Kernel>(
    from: &[K::Coord; 2],
    to: &[K::Coord; 2],
    d: &[K::Coord; 2],
) -> bool {
    ccw_cmp_from::<K>(from, d, to) != Ordering::Greater
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{Exact, NaiveF64};

    #[test]
    fn coverage() {
        assert!(covers_open(1, 3, 1) && covers_open(1, 3, 2) && !covers_open(1, 3, 3));
        assert!(
            covers_open(3, 1, 3)
                && covers_open(3, 1, 0)
                && !covers_open(3, 1, 1)
                && !covers_open(3, 1, 2)
        );
        assert!(!covers_point(1, 3, 1) && covers_point(1, 3, 2) && !covers_point(1, 3, 3));
        assert!(covers_point(3, 1, 0) && !covers_point(3, 1, 3));
    }

    #[test]
    fn equal_directions_merge() {
        let arcs = vec![
            (
                0,
                OpenArc {
                    from: [1, 1],
                    to: [-1, 1],
                },
            ),
            (
                1,
                OpenArc {
                    from: [-2, 2],
                    to: [2, -2],
                },
            ),
            (
                2,
                OpenArc {
                    from: [3, 3],
                    to: [0, 5],
                },
            ),
        ];
        let arr = S1Arrangement::<Exact>::new(arcs);
        assert_eq!(arr.sanity_check(), Ok(()));
        assert_eq!(arr.directions.len(), 4);
        assert_eq!(
            arr.arcs[0],
            IndexArc {
                label: 0,
                from: 0,
                to: 2
            }
        );
        assert_eq!(
            arr.arcs[2],
            IndexArc {
                label: 2,
                from: 0,
                to: 1
            }
        );
        // the naive kernel merges directions within its tolerance and drops the empty arc
        let f = vec![
            (
                0,
                OpenArc {
                    from: [1.0, 0.0],
                    to: [1.0, 1e-12],
                },
            ),
            (
                1,
                OpenArc {
                    from: [0.0, 1.0],
                    to: [-1.0, 0.0],
                },
            ),
        ];
        let arr = S1Arrangement::<NaiveF64>::new(f);
        assert_eq!(arr.arcs.len(), 1);
    }
}
