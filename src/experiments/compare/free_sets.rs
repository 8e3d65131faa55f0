//! Exact comparison of free sets of S¹ (finite unions of closed arcs and isolated
//! directions), and how a float kernel's answer differs from the exact one.

use super::Answer;
use crate::arrangement::in_closed_arc;
use crate::exact::{ExactBig, Kernel, Sign};
use crate::plan::FreeDirections;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::Zero;
use std::cmp::Ordering;

type V = [BigInt; 2];

fn is_zero(v: &V) -> bool {
    v[0].is_zero() && v[1].is_zero()
}

fn member(set: &[FreeDirections], d: &V) -> bool {
    set.iter().any(|f| match f {
        FreeDirections::At(p) => !is_zero(p) && ExactBig::dir_same(p, d),
        FreeDirections::Arc { from, to } => {
            !is_zero(from) && !is_zero(to) && in_closed_arc::<ExactBig>(from, to, d)
        }
        FreeDirections::Circle => true,
    })
}

/// A direction strictly inside the open counter-clockwise arc from `a` to `b` (all of S¹
/// but `a` when they are the same direction).
fn inside(a: &V, b: &V) -> V {
    let sum = ExactBig::add2(a, b);
    let v = match ExactBig::cross_sign(a, b) {
        Sign::Positive => sum,
        Sign::Negative => ExactBig::neg2(&sum),
        Sign::Zero if ExactBig::dir_same(a, b) => ExactBig::neg2(a),
        Sign::Zero => [-&a[1], a[0].clone()],
    };
    let g = v[0].gcd(&v[1]);
    [&v[0] / &g, &v[1] / &g]
}

/// `(exact ⊆ float, float ⊆ exact)` for two finite unions of closed arcs and points of S¹,
/// decided exactly: both sets are constant on the open arcs between consecutive endpoints,
/// so testing every endpoint and one direction inside each such arc decides both inclusions.
pub fn inclusions(exact: &[FreeDirections], float: &[FreeDirections]) -> (bool, bool) {
    let mut points: Vec<V> = exact
        .iter()
        .chain(float)
        .flat_map(|f| match f {
            FreeDirections::At(p) => vec![p.clone()],
            FreeDirections::Arc { from, to } => vec![from.clone(), to.clone()],
            FreeDirections::Circle => vec![],
        })
        .filter(|v| !is_zero(v))
        .collect();
    points.sort_by(ExactBig::polar_cmp);
    points.dedup_by(|a, b| ExactBig::polar_cmp(a, b) == Ordering::Equal);
    let mut tests = Vec::with_capacity(2 * points.len() + 1);
    for k in 0..points.len() {
        tests.push(points[k].clone());
        tests.push(inside(&points[k], &points[(k + 1) % points.len()]));
    }
    if tests.is_empty() {
        tests.push([BigInt::from(1), BigInt::zero()]);
    }
    let (mut e_in_f, mut f_in_e) = (true, true);
    for d in &tests {
        let (e, f) = (member(exact, d), member(float, d));
        e_in_f &= !e || f;
        f_in_e &= !f || e;
    }
    (e_in_f, f_in_e)
}

/// `(isolated directions, arcs, whole circle)` of a free set.
pub fn shape(set: &[FreeDirections]) -> (usize, usize, bool) {
    let points = set
        .iter()
        .filter(|f| matches!(f, FreeDirections::At(_)))
        .count();
    let arcs = set
        .iter()
        .filter(|f| matches!(f, FreeDirections::Arc { .. }))
        .count();
    (points, arcs, set.contains(&FreeDirections::Circle))
}

/// How a float kernel's answer differs from the exact one on one input.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Diff {
    /// Exact splits the float kernel does not find.
    pub missed: usize,
    /// Splits the float kernel finds that are not exact splits.
    pub spurious: usize,
    /// Whether the float kernel sees two parts overlapping (blocked in every direction).
    pub overlap: bool,
    /// Common splits whose free sets differ.
    pub free_differ: usize,
    /// Common splits whose float free set contains directions the exact one does not.
    pub unsafe_free: usize,
    /// Common splits whose exact free set contains directions the float one does not.
    pub lost_free: usize,
    /// Common splits whose free sets differ in shape (number of isolated directions, of
    /// arcs, or the whole circle), not only in where the endpoints are.
    pub shape_differ: usize,
    /// Splits found by both kernels.
    pub common: usize,
}

impl Diff {
    /// How `float` differs from `exact`.
    pub(super) fn new(exact: &Answer, float: &Answer) -> Diff {
        let mut d = Diff {
            overlap: float.overlap,
            ..Diff::default()
        };
        for (s, free) in &exact.splits {
            match float.splits.get(s) {
                None => d.missed += 1,
                Some(ffree) => {
                    d.common += 1;
                    let (e_in_f, f_in_e) = inclusions(free, ffree);
                    d.free_differ += (!e_in_f || !f_in_e) as usize;
                    d.lost_free += !e_in_f as usize;
                    d.unsafe_free += !f_in_e as usize;
                    d.shape_differ += (shape(free) != shape(ffree)) as usize;
                }
            }
        }
        d.spurious = float
            .splits
            .keys()
            .filter(|s| !exact.splits.contains_key(s))
            .count();
        d
    }

    /// Whether the sets of splits differ.
    pub fn splits_differ(&self) -> bool {
        self.missed > 0 || self.spurious > 0
    }

    /// Whether the answers differ at all.
    pub fn any(&self) -> bool {
        self.splits_differ() || self.free_differ > 0 || self.overlap
    }
}

/// Totals of one float kernel over the inputs.
#[derive(Clone, Debug, Default)]
pub struct Tally {
    /// Inputs compared (not refused, not truncated).
    pub compared: usize,
    /// Inputs the kernel refused (coordinates beyond the `f64` range).
    pub refused: usize,
    /// Inputs whose sets of splits differ.
    pub splits_differ: usize,
    /// Inputs whose splits agree but some free set differs.
    pub free_differ_only: usize,
    /// Of those, inputs where some free set differs in shape.
    pub shape_differ_only: usize,
    /// Exact splits missed, over all inputs.
    pub missed: usize,
    /// Inputs with a missed split.
    pub inputs_missed: usize,
    /// Spurious splits, over all inputs.
    pub spurious: usize,
    /// Inputs with a spurious split.
    pub inputs_spurious: usize,
    /// Inputs where the kernel reports an overlap.
    pub overlap: usize,
    /// Free sets (of splits both found) claiming blocked directions free.
    pub unsafe_free: usize,
    /// Free sets (of splits both found) losing free directions.
    pub lost_free: usize,
    /// Free sets (of splits both found) differing in shape.
    pub shape_free: usize,
    /// Splits both kernels found (free sets compared).
    pub free_sets: usize,
}

impl Tally {
    /// Counts one compared input.
    pub fn add(&mut self, d: &Diff) {
        self.compared += 1;
        if d.splits_differ() {
            self.splits_differ += 1;
        } else if d.free_differ > 0 {
            self.free_differ_only += 1;
            self.shape_differ_only += (d.shape_differ > 0) as usize;
        }
        self.missed += d.missed;
        self.inputs_missed += (d.missed > 0) as usize;
        self.spurious += d.spurious;
        self.inputs_spurious += (d.spurious > 0) as usize;
        self.overlap += d.overlap as usize;
        self.unsafe_free += d.unsafe_free;
        self.lost_free += d.lost_free;
        self.shape_free += d.shape_differ;
        self.free_sets += d.common;
    }

    /// Inputs on which the kernel is wrong (splits or free sets differ).
    pub fn wrong(&self) -> usize {
        self.splits_differ + self.free_differ_only
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: i64, y: i64) -> V {
        [BigInt::from(x), BigInt::from(y)]
    }

    #[test]
    fn free_set_inclusions_are_exact() {
        let half = vec![FreeDirections::Arc {
            from: v(1, 0),
            to: v(-1, 0),
        }];
        let quarter = vec![FreeDirections::Arc {
            from: v(1, 0),
            to: v(0, 1),
        }];
        assert_eq!(inclusions(&half, &half), (true, true));
        assert_eq!(inclusions(&half, &quarter), (false, true));
        assert_eq!(inclusions(&quarter, &half), (true, false));
        // a tight slot rounded to a nearby direction: both unsafe and lost
        let slot = vec![FreeDirections::At(v(3, 4))];
        let rounded = vec![FreeDirections::At(v(6305039478318695, 8406719304424927))];
        assert_eq!(inclusions(&slot, &rounded), (false, false));
        // the same directions written with other (non-primitive) vectors are equal
        let slot2 = vec![FreeDirections::At(v(6, 8))];
        assert_eq!(inclusions(&slot, &slot2), (true, true));
        // an arc with an extra point, an arc wrapping through +x
        let wrap = vec![FreeDirections::Arc {
            from: v(0, -1),
            to: v(0, 1),
        }];
        let wrap_and_point = vec![wrap[0].clone(), FreeDirections::At(v(-1, 0))];
        assert_eq!(inclusions(&wrap, &wrap_and_point), (true, false));
        assert_eq!(inclusions(&[FreeDirections::Circle], &wrap), (false, true));
        assert_eq!(inclusions(&[], &[]), (true, true));
    }
}
