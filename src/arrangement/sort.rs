//! A merge sort that never panics, whatever the comparison.
//!
//! The standard library's sorts may panic when a comparison is not a total
//! order. Exact predicates always give one; a float kernel's tolerance-based
//! predicates may not, and a float planner must still answer (wrongly,
//! perhaps), never crash. Arrangement code sorts with this.

use std::cmp::Ordering;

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
