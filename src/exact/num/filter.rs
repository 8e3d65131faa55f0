//! The one filter of the number layer: approximate → certain? → exact.
//!
//! A filtered predicate is written as two stages handed to [`filtered`]: a cheap
//! approximation that answers only when its answer is certain, and the exact evaluation
//! that always answers. This is CGAL's `Filtered_predicate` (an interval stage in front of
//! an exact stage) and the pattern of spade's `math.rs` (a floating-point value with a
//! proven error bound in front of the adaptive-precision one); here the exact stage is an
//! integer evaluation in a width of the chain proven to hold it ([`super::bounds`]).
//!
//! The approximate stages in use:
//! - [`certain_sign`]: an `f64` value with a proven absolute error bound;
//! - a machine-integer evaluation with overflow detection
//!   ([`Int::checked_mul`](super::Int::checked_mul), [`Int::checked_sub`](super::Int::checked_sub)),
//!   certain whenever it did not overflow ([`super::vec::cmp_prod`], [`super::vec::sign_prod3`]).
//!
//! Every filtered predicate of the crate goes through [`filtered`]: there is no other
//! "try cheaply, else exactly" code path.

use crate::exact::Sign;

/// The answer of `approx` when it is certain (`Some`), otherwise the answer of `exact`.
///
/// ```
/// use apart::exact::Sign;
/// use apart::exact::num::filter::{certain_sign, filtered};
/// // 0.1 + 0.2 − 0.3 in f64 is 5.6e-17, within its error bound: the exact stage decides
/// let (a, b, c) = (0.1f64, 0.2, 0.3);
/// let approx = || certain_sign(a + b - c, 4.0 * f64::EPSILON);
/// assert_eq!(filtered(approx, || Sign::Zero), Sign::Zero);
/// assert_eq!(filtered(|| certain_sign(1.0, 1e-9), || unreachable!()), Sign::Positive);
/// ```
#[inline(always)]
pub fn filtered<T>(approx: impl FnOnce() -> Option<T>, exact: impl FnOnce() -> T) -> T {
    match approx() {
        Some(answer) => answer,
        None => exact(),
    }
}

/// The sign of an approximate value `v` whose distance to the exact value is at most
/// `error`, when that sign is certain (`|v| > error`).
#[inline(always)]
pub fn certain_sign(v: f64, error: f64) -> Option<Sign> {
    if v > error {
        Some(Sign::Positive)
    } else if v < -error {
        Some(Sign::Negative)
    } else {
        None
    }
}

/// The `f64` stage of a 3×3 determinant `det(a, b, c)` of integer components below
/// `2^`[`DIR_I64_BITS`](super::bounds::DIR_I64_BITS): its sign when the error bound
/// [`DET3_F64_ERROR`](super::bounds::DET3_F64_ERROR) of the permanent makes it certain.
#[inline]
pub fn det3_f64(a: &[i64; 3], b: &[i64; 3], c: &[i64; 3]) -> Option<Sign> {
    let f = |x: i64| x as f64;
    let (p, q, r) = (a.map(f), b.map(f), c.map(f));
    let d = p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0])
        + p[2] * (q[0] * r[1] - q[1] * r[0]);
    let perm = p[0].abs() * (q[1].abs() * r[2].abs() + q[2].abs() * r[1].abs())
        + p[1].abs() * (q[0].abs() * r[2].abs() + q[2].abs() * r[0].abs())
        + p[2].abs() * (q[0].abs() * r[1].abs() + q[1].abs() * r[0].abs());
    certain_sign(d, super::bounds::DET3_F64_ERROR * perm)
}
