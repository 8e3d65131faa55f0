//! A merge sort that never panics, whatever the comparison, and the angular order that the
//! arrangements on S¹ and S² sort by.
//!
//! The standard library's sorts may panic when a comparison is not a total
//! order. Exact predicates always give one; a float kernel's tolerance-based
//! predicates may not, and a float planner must still answer (wrongly,
//! perhaps), never crash. Arrangement code sorts with this.

use crate::exact::Sign;
use std::cmp::Ordering;

/// Counter-clockwise comparison of the angles (in `[0, 2π)`) from a base direction to `a`
/// and to `b`, from three sign tests of a kernel: `side(x)` is the orientation of
/// `(base, x)`, `along(x)` whether `x` points the way of `base` (positive dot product), and
/// `turn(a, b)` the orientation of `(a, b)`. The directions in the half-turn `[0, π)` come
/// first; within a half-turn, the orientation decides. The order of
/// [`crate::arrangement::ccw_cmp_from`] (the plane) and of the great circles of S².
#[inline]
pub fn ccw_cmp<T>(
    a: &T,
    b: &T,
    side: impl Fn(&T) -> Sign,
    along: impl Fn(&T) -> bool,
    turn: impl Fn(&T, &T) -> Sign,
) -> Ordering {
    let half = |x: &T| -> u8 {
        match side(x) {
            Sign::Positive => 0,
            Sign::Negative => 1,
            Sign::Zero => u8::from(!along(x)),
        }
    };
    let (ha, hb) = (half(a), half(b));
    if ha != hb {
        return ha.cmp(&hb);
    }
    match turn(a, b) {
        Sign::Positive => Ordering::Less,
        Sign::Negative => Ordering::Greater,
        Sign::Zero => Ordering::Equal,
    }
}

/// Sorts `v` stably by `cmp` (O(n log n) comparisons; any `cmp` is accepted).
///
/// ```
/// use apart::arrangement::merge_sort_by;
/// let mut v = vec![3, 1, 2];
/// merge_sort_by(&mut v, |a, b| a.cmp(b));
/// assert_eq!(v, vec![1, 2, 3]);
/// // an inconsistent comparison does not panic
/// merge_sort_by(&mut v, |_, _| std::cmp::Ordering::Less);
/// assert_eq!(v.len(), 3);
/// ```
pub fn merge_sort_by<T: Clone>(v: &mut Vec<T>, mut cmp: impl FnMut(&T, &T) -> Ordering) {
    let n = v.len();
    if n < 2 {
        return;
    }
    let mut src = v.clone();
    let mut dst = v.clone();
    let mut width = 1;
    while width < n {
        let mut i = 0;
        while i < n {
            let mid = (i + width).min(n);
            let hi = (i + 2 * width).min(n);
            let (mut a, mut b, mut k) = (i, mid, i);
            while a < mid && b < hi {
                if cmp(&src[b], &src[a]) == Ordering::Less {
                    dst[k] = src[b].clone();
                    b += 1;
                } else {
                    dst[k] = src[a].clone();
                    a += 1;
                }
                k += 1;
            }
            while a < mid {
                dst[k] = src[a].clone();
                a += 1;
                k += 1;
            }
            while b < hi {
                dst[k] = src[b].clone();
                b += 1;
                k += 1;
            }
            i = hi;
        }
        std::mem::swap(&mut src, &mut dst);
        width *= 2;
    }
    *v = src;
}
