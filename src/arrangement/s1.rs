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
use std::borrow::Cow;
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
    /// In the exact kernels the sort is stable, so the coordinates kept for a critical
    /// direction are those of its first endpoint in input order (arc by arc, `from` before
    /// `to`), whatever the sorting algorithm; the float kernels sort by
    /// [`Kernel::sort_by_direction`] (for [`crate::exact::NaiveF64`]: cached `atan2` keys).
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
        let labels: Vec<u32> = arcs.iter().map(|a| a.0).collect();
        if K::EXACT {
            let mut ends: Vec<([K::Coord; 2], u32)> = Vec::with_capacity(2 * arcs.len());
            for (i, (_, arc)) in arcs.into_iter().enumerate() {
                ends.push((arc.from, 2 * i as u32));
                ends.push((arc.to, 2 * i as u32 + 1));
            }
            ends.sort_by(|a, b| K::dir_cmp(&a.0, &b.0));
            return Self::from_sorted(
                &labels,
                ends.into_iter().map(|(d, pos)| (Cow::Owned(d), pos)),
            );
        }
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
        let sorted = (ends.iter()).map(|e| (Cow::Borrowed(dir(e)), 2 * e.0 + u32::from(e.1)));
        Self::from_sorted(&labels, sorted)
    }

    /// The arrangement of the arcs `arcs[p].2` (label `arcs[p].0`) and of their antipodes
    /// `{−d : d ∈ arcs[p].2}` (label `arcs[p].1`): the same as [`S1Arrangement::new`] on the
    /// list `arc 0, antipode of arc 0, arc 1, …` (arc `2p` is arc `p`, arc `2p + 1` its
    /// antipode), directions and their coordinates included.
    ///
    /// Wilson et al. (`000`, Section 5): the blocked arcs of `(j, i)` are the antipodes of
    /// those of `(i, j)`, and the antipodes of the endpoints sorted counter-clockwise are
    /// the same list turned by a half-turn: in the exact kernels only the endpoints of the
    /// given arcs are sorted, those of the antipodes follow by one rotation of the list and a
    /// merge. The float kernels sort all endpoints ([`S1Arrangement::new`]).
    ///
    /// Complexity: O(A log A) comparisons for A given arcs, half those of sorting all 2A.
    ///
    /// ```
    /// use apart::arrangement::S1Arrangement;
    /// use apart::exact::Exact;
    /// use apart::geom2::OpenArc;
    /// let arr = S1Arrangement::<Exact>::symmetric(vec![(0, 1, OpenArc { from: [2, -1], to: [1, 1] })]);
    /// assert_eq!(arr.directions, vec![[1, 1], [-2, 1], [-1, -1], [2, -1]]);
    /// assert_eq!((arr.arcs[0].from, arr.arcs[0].to), (3, 0));
    /// assert_eq!((arr.arcs[1].label, arr.arcs[1].from, arr.arcs[1].to), (1, 1, 2));
    /// ```
    pub fn symmetric(arcs: Vec<(u32, u32, OpenArc<K::Coord>)>) -> S1Arrangement<K> {
        if !K::EXACT {
            let mut all = Vec::with_capacity(2 * arcs.len());
            for (label, back, arc) in arcs {
                let anti = arc.antipodal::<K>();
                all.push((label, arc));
                all.push((back, anti));
            }
            return Self::new(all);
        }
        let mut labels = Vec::with_capacity(2 * arcs.len());
        // endpoint `2a + e` is end `e` (0 = from, 1 = to) of output arc `a`; arc p is
        // output arc 2p, its antipode output arc 2p + 1
        let mut ends: Vec<([K::Coord; 2], u32)> = Vec::with_capacity(2 * arcs.len());
        for (p, (label, back, arc)) in arcs.into_iter().enumerate() {
            labels.push(label);
            labels.push(back);
            ends.push((arc.from, 4 * p as u32));
            ends.push((arc.to, 4 * p as u32 + 1));
        }
        // stable: equal directions keep input order
        ends.sort_by(|a, b| K::dir_cmp(&a.0, &b.0));
        // the exact order starts at +x and runs the upper half-plane [0, π) first; negating
        // maps the lower half [π, 2π) onto [0, π) and the upper onto [π, 2π), each in order
        let upper = ends.partition_point(|e| K::upper_half(&e.0));
        let anti = (ends[upper..].iter().chain(&ends[..upper]))
            .map(|(d, pos)| (Cow::Owned(K::neg2(d)), pos + 2));
        type End<'a, C> = (Cow<'a, [C; 2]>, u32);
        let merged = Merge {
            a: ends
                .iter()
                .map(|(d, pos)| (Cow::Borrowed(d), *pos))
                .peekable(),
            b: anti.peekable(),
            cmp: |x: &End<K::Coord>, y: &End<K::Coord>| K::dir_cmp(&x.0, &y.0).then(x.1.cmp(&y.1)),
        };
        Self::from_sorted(&labels, merged)
    }

    /// The arrangement from the endpoints `(direction, 2·arc + end)` sorted in the kernel's
    /// order: consecutive equal directions merge into one critical direction (the first
    /// one's coordinates are kept).
    fn from_sorted<'a>(
        labels: &[u32],
        sorted: impl IntoIterator<Item = (Cow<'a, [K::Coord; 2]>, u32)>,
    ) -> S1Arrangement<K> {
        let mut directions: Vec<[K::Coord; 2]> = Vec::new();
        let mut index = vec![0u32; 2 * labels.len()];
        for (d, pos) in sorted {
            if directions.last().is_none_or(|last| !K::dir_same(last, &d)) {
                directions.push(d.into_owned());
            }
            index[pos as usize] = (directions.len() - 1) as u32;
        }
        // the first and last groups may be the same direction for a tolerance-based kernel
        if directions.len() > 1 && K::dir_same(&directions[0], &directions[directions.len() - 1]) {
            let last = (directions.len() - 1) as u32;
            for v in index.iter_mut() {
                if *v == last {
                    *v = 0;
                }
            }
            directions.pop();
        }
        let arcs = labels
            .iter()
            .zip(index.chunks_exact(2))
            .filter(|(_, ft)| ft[0] != ft[1])
            .map(|(&label, ft)| IndexArc {
                label,
                from: ft[0],
                to: ft[1],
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

/// The merge of two sorted iterators (ties: `cmp` decides; on equality `a` first).
struct Merge<T, A: Iterator<Item = T>, B: Iterator<Item = T>, F: Fn(&T, &T) -> Ordering> {
    a: std::iter::Peekable<A>,
    b: std::iter::Peekable<B>,
    cmp: F,
}

impl<T, A: Iterator<Item = T>, B: Iterator<Item = T>, F: Fn(&T, &T) -> Ordering> Iterator
    for Merge<T, A, B, F>
{
    type Item = T;

    fn next(&mut self) -> Option<T> {
        let take_a = match (self.a.peek(), self.b.peek()) {
            (Some(x), Some(y)) => (self.cmp)(x, y) != Ordering::Greater,
            (_, None) => true,
            (None, Some(_)) => false,
        };
        if take_a { self.a.next() } else { self.b.next() }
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
    use crate::exact::{Exact, ExactBig, NaiveF64, RobustF64};
    use num_bigint::BigInt;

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

    /// Random arcs of at most π on a small grid, with many equal directions.
    fn random_arcs(seed: u64, count: usize) -> Vec<OpenArc<i64>> {
        let mut s = seed;
        let mut next = |m: i64| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 33) as i64 % m
        };
        let mut out = Vec::new();
        while out.len() < count {
            let from = [next(7) - 3, next(7) - 3];
            let to = [next(7) - 3, next(7) - 3];
            let cross = from[0] * to[1] - from[1] * to[0];
            if from != [0, 0] && to != [0, 0] && cross > 0 {
                out.push(OpenArc { from, to });
            }
        }
        out
    }

    /// `symmetric` is `new` on the arcs interleaved with their antipodes: the same
    /// directions (coordinates included: the first endpoint in input order) and arcs, in
    /// every kernel.
    #[test]
    fn symmetric_is_new_on_the_antipodes() {
        fn both<K: Kernel>(arcs: &[OpenArc<K::Coord>]) {
            let given: Vec<(u32, u32, OpenArc<K::Coord>)> = (arcs.iter().enumerate())
                .map(|(p, a)| (10 * p as u32, 10 * p as u32 + 1, a.clone()))
                .collect();
            let mut all = Vec::new();
            for (l, b, a) in &given {
                all.push((*l, a.clone()));
                all.push((*b, a.antipodal::<K>()));
            }
            let s = S1Arrangement::<K>::symmetric(given);
            let n = S1Arrangement::<K>::new(all);
            assert_eq!(s.directions, n.directions);
            assert_eq!(s.arcs, n.arcs);
            if K::EXACT {
                assert_eq!(s.sanity_check(), Ok(()));
            }
        }
        for seed in 0..40 {
            let arcs = random_arcs(seed, 1 + seed as usize % 30);
            both::<Exact>(&arcs);
            let big: Vec<OpenArc<BigInt>> = (arcs.iter())
                .map(|a| OpenArc {
                    from: a.from.map(BigInt::from),
                    to: a.to.map(BigInt::from),
                })
                .collect();
            both::<ExactBig>(&big);
            let float: Vec<OpenArc<f64>> = (arcs.iter())
                .map(|a| OpenArc {
                    from: a.from.map(|x| x as f64),
                    to: a.to.map(|x| x as f64),
                })
                .collect();
            both::<NaiveF64>(&float);
            both::<RobustF64>(&float);
        }
    }

    /// The exact kernels keep the coordinates of a direction's first endpoint in input order.
    #[test]
    fn first_endpoint_names_the_direction() {
        let arcs = vec![
            (
                0,
                OpenArc {
                    from: [2, 0],
                    to: [0, 3],
                },
            ),
            (
                1,
                OpenArc {
                    from: [1, 0],
                    to: [0, 1],
                },
            ),
            (
                2,
                OpenArc {
                    from: [0, 5],
                    to: [-4, 0],
                },
            ),
        ];
        let arr = S1Arrangement::<Exact>::new(arcs);
        assert_eq!(arr.directions, vec![[2, 0], [0, 3], [-4, 0]]);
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
