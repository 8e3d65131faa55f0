//! The one table of proven bit bounds: every size bound an exact computation of the crate
//! relies on to run on machine integers, with its derivation.
//!
//! A bound says: when every input has at most so many bits, every value the computation
//! forms fits a given width of the chain ([`super::Width`]). It is checked once, when the
//! input is built (a model's grid, a cone's normals, the obstacles of a free space, a row
//! set), never per operation. The arithmetic of each derivation is also checked by the
//! compiler (the `const` assertions at the end of this file), against the magnitudes of
//! the widths ([`super::Int::MAGNITUDE_BITS`]: `i64` holds `< 2^63`, `i128` `< 2^127`,
//! `I256` `< 2^255`).
//!
//! | bound | inputs | width | derivation |
//! |---|---|---|---|
//! | [`EXACT_I64_BITS`] `= 60` | grid coordinates of a model on [`Exact`](crate::exact::Exact) | `i64` values, `i128` predicates | a Minkowski-difference vertex `q − p` is `< 2^61`, an edge (difference of two vertices) `< 2^62`, a sum of two edges `< 2^63` (`i64`); a 2×2 determinant of two edges `< 2·2^124 = 2^125` (`i128`); in R³, `orient3d`'s differences are `< 2^61`, within [`DIR_I64_BITS`] |
//! | [`DIR_I64_BITS`] `= 62` | components of a primitive S² direction ([`IntVec3`](crate::exact::IntVec3)) stored in `i64` | `i128` dot and cross, `I256` det | dot: three products `< 2^124`, sum `< 2^126`; cross: two products `< 2^124`, difference `< 2^125`; det: six products of three `< 2^186`, sum `< 2^189` |
//! | [`DIR_I128_BITS`] `= 126`, [`DIR_I256_BITS`] `= 254` | a direction's components stored in `i128` / [`I256`]; the bit bound of an exact sign or construction of directions (`bits(a) + bits(b) + 1` for `a × b`, `+ 2` for `a · b`, `bits(a) + bits(b) + bits(c) + 3` for `det(a, b, c)`) | `i128` below `2^126`, `I256` below `2^254`, else `BigInt` | a product of values below `2^p` and `2^q` is below `2^(p+q)`; a sum of `k ≤ 2` (cross), `3` (dot) or `6` (det, `< 2^3`) such terms gains at most 1, 2 or 3 bits; `i128` holds `< 2^127`, `I256` `< 2^255` |
//! | [`DIR_DOT3_F64_ERROR`] `= 2·10^-15`, [`DIR_DET3_F64_ERROR`] `= 4·10^-15`, [`DIR_F64_ABS_ERROR`] `= 10^-300` | the `f64` images `ã = fl(a · 2^-e)` of directions (`e` the bits of the largest component, so `|ã| ≤ 1`) | (filter) | each image component has relative error `δ ≤ 2^-53 + 2^-62 < 2u` (`u = 2^-53`; the rounding of the top 63 bits and the bits dropped) plus `η ≤ 2^-1074` absolute (underflow). Dot: the inputs move each product by `≤ (2δ + δ²)|ãᵢb̃ᵢ|` + `O(η)`, the evaluation of a 3-term sum errs by `≤ γ₃ Σ|ãᵢb̃ᵢ|` (Higham, Thm 3.1; `γₙ = nu/(1−nu)`): in all `≤ 7.01u · Σ|ãᵢb̃ᵢ|`, and the computed `Σ` is within `γ₃` of the true one: `< 8u < 9·10^-16`, doubled. Det: each triple product moves by `≤ ((1+δ)³−1) < 6.01u` of its magnitude, the evaluation (three 2×2 minors, three products, two sums) errs by `≤ γ₅` of the permanent: `< 11.1u < 1.3·10^-15`, tripled. Underflow: at most 20 operations each adding `≤ 2^-1075`, and the `η` terms times factors `≤ 1`: `< 2^-1060 < 10^-300`. Scaling by `2^-e` keeps every sign |
//! | [`DET3_I128_BITS`] `= 40` | components of a 3×3 determinant evaluated directly in `i128` | `i128` | six products of three `< 2^120`, sum `< 6·2^120 < 2^123` |
//! | [`DET3_F64_ERROR`] `= 10^-14` | the `f64` stage of a 3×3 determinant of components `< 2^62` | (filter) | each component rounds with relative error `≤ 2^-53`; Shewchuk's `orient3d` error bound (`≈ 7.8·10^-16` of the permanent) widened for the input rounding stays below `10^-14` of the permanent |
//! | [`CONE_I128_BITS`] `= 40` | coordinates of the normals of a cone ([`crate::cone`]) | `i128` | SOLVE and INTER evaluate polynomials of degree at most 3 with at most 6 terms: `6·(2^40)^3 < 2^123` |
//! | [`MOTION_I128_BITS`] `= 40` | obstacle coordinates of the planar free space ([`crate::motion`]) | `i128` values, checked `i128` predicates (then `BigInt`) | stored points `(X, Y, W)`: `|X|, |Y| < 2^(3b+5)`, `W < 2^(2b+3)`, constructions `< 2^(3b+5)`: `3·40 + 5 = 125`; the predicates reach `2^(5b+9)` and are evaluated with overflow detection ([`super::vec::cmp_prod`], [`super::vec::sign_prod3`]) |
//! | [`MOTION_QUERY_I128_BITS`] `= 125` | homogeneous coordinates of a query point of that free space | `i128`, checked predicates | the size of the stored points, `3·40 + 5` |
//! | [`MOTION_UNCHECKED_BITS`] `= 23` | the same | `i128`, no predicate can overflow | `5·23 + 9 = 124` |
//! | [`minor_bits`] | rows of linear forms (linear algebra, LP, arrangements) | per computation, [`super::Width::for_bits`] | Hadamard: a `k × k` minor is at most the product of the `k` largest row norms |
//! | [`echelon_bits`] | rows of an echelon form ([`crate::exact::linalg::echelon`]) | per computation | every entry is a minor of size at most the rank (Sylvester's identity), every product before a division `< 2^(2h+1)` |
//! | [`det_bits_i64`] | an `n × n` determinant of `i64` entries (Bareiss) | per computation | as [`echelon_bits`], with the `(n−1)`-minors bounded from the bit lengths of the squared row norms |
//!
//! Sources: the planar bound follows DESIGN.md ("integer grid, i128, bound checked once at
//! model construction"); the motion bounds, the free-space construction of 000 §4.1; the
//! cone bound, procedures SOLVE and INTER of Homem de Mello & Sanderson, Appendix I.4;
//! Hadamard's inequality and Bareiss' fraction-free elimination, Bareiss (1968) and
//! Edmonds (1967); the filter constant, Shewchuk (1997), §4.

use super::{I256, Int};
use num_bigint::BigInt;
use num_traits::{One, Zero};

/// Grid coordinates of models run on [`Exact`](crate::exact::Exact) with `i64` coordinates
/// must be below `2^EXACT_I64_BITS` in absolute value (derivation: the table above).
pub const EXACT_I64_BITS: u64 = 60;

/// A primitive direction of S² ([`IntVec3`](crate::exact::IntVec3)) is stored in `i64` when
/// every component is below `2^DIR_I64_BITS` in absolute value.
pub const DIR_I64_BITS: u64 = 62;

/// A direction of S² ([`IntVec3`](crate::exact::IntVec3)) is stored in `i128` when every
/// component is below `2^DIR_I128_BITS`, and an exact sign or construction whose bit bound
/// is at most `DIR_I128_BITS` is computed in `i128`.
pub const DIR_I128_BITS: u64 = 126;

/// The same for [`I256`]: directions below `2^DIR_I256_BITS` are stored in `I256`, and
/// exact signs and constructions whose bound is at most `DIR_I256_BITS` run in `I256`.
pub const DIR_I256_BITS: u64 = 254;

/// The relative error bound of the `f64` stage of the sign of a dot product (and of a 2×2
/// minor) of two directions' scaled images: `|d̃ − d| ≤ DIR_DOT3_F64_ERROR · Σ|ãᵢ b̃ᵢ| +
/// DIR_F64_ABS_ERROR` (derivation in the table above).
pub const DIR_DOT3_F64_ERROR: f64 = 2e-15;

/// The relative error bound of the `f64` stage of a 3×3 determinant of three directions'
/// scaled images: `|d̃ − d| ≤ DIR_DET3_F64_ERROR · permanent + DIR_F64_ABS_ERROR`.
pub const DIR_DET3_F64_ERROR: f64 = 4e-15;

/// The absolute error term of the direction filters: what gradual underflow of the scaled
/// images can add (`< 2^-1060`), widened.
pub const DIR_F64_ABS_ERROR: f64 = 1e-300;

/// A 3×3 determinant whose components are all below `2^DET3_I128_BITS` is evaluated directly
/// in `i128`.
pub const DET3_I128_BITS: u64 = 40;

/// The relative error bound of the `f64` stage of a 3×3 determinant of components below
/// `2^`[`DIR_I64_BITS`]: `|d̃ − d| ≤ DET3_F64_ERROR · permanent`.
pub const DET3_F64_ERROR: f64 = 1e-14;

/// A cone whose normals' coordinates all have at most `CONE_I128_BITS` bits runs on `i128`.
pub const CONE_I128_BITS: u64 = 40;

/// The planar free space stores and computes on `i128` when every obstacle coordinate has
/// at most `MOTION_I128_BITS` bits (its predicates are then checked for overflow).
pub const MOTION_I128_BITS: u64 = 40;

/// A query point of the planar free space on `i128` (the planner's width within
/// [`MOTION_I128_BITS`]) is located in `i128` when its homogeneous coordinates have at most
/// `MOTION_QUERY_I128_BITS` bits, the size of every point the planner stores
/// (`3·40 + 5`); the location predicates are the checked ones.
pub const MOTION_QUERY_I128_BITS: u64 = 125;

/// Up to `MOTION_UNCHECKED_BITS` bits per obstacle coordinate no predicate of the planar
/// free space can overflow `i128` at all.
pub const MOTION_UNCHECKED_BITS: u64 = 23;

/// Upper bound (in bits) on the absolute value of every `k × k` minor of a matrix
/// whose rows (or columns) have the given squared Euclidean norms.
///
/// By Hadamard's inequality a `k × k` minor is at most the product of the norms of
/// its rows, so at most the product of the `k` largest norms. Returns `b` with
/// `|minor| < 2^b` (0 when there are no rows).
///
/// ```
/// use apart::exact::num::minor_bits;
/// use num_bigint::BigInt;
/// // rows (3, 4) and (1, 0): norms 5 and 1; every 2x2 minor is at most 5 < 2^3
/// let n: Vec<BigInt> = vec![25.into(), 1.into()];
/// assert_eq!(minor_bits(&n, 2), 3);
/// ```
pub fn minor_bits(norms_sq: &[BigInt], k: usize) -> u64 {
    let mut sorted: Vec<&BigInt> = norms_sq.iter().collect();
    sorted.sort_unstable_by(|a, b| b.cmp(a));
    let mut product = <BigInt as One>::one();
    for n in sorted.into_iter().take(k) {
        if !Zero::is_zero(n) {
            product *= n;
        }
    }
    // |minor| <= sqrt(P) < sqrt(2^bits(P)) <= 2^ceil(bits(P)/2)
    product.bits().div_ceil(2)
}

/// Squared Euclidean norms of integer rows.
pub fn norms_sq(rows: &[Vec<BigInt>]) -> Vec<BigInt> {
    rows.iter()
        .map(|r| r.iter().map(|x| x * x).sum::<BigInt>())
        .collect()
}

/// Bits needed by the fraction-free echelon form on these rows: products of two minors of
/// size at most the rank bound `min(m, n)`.
pub fn echelon_bits(rows: &[Vec<BigInt>], columns: usize) -> u64 {
    let r = rows.len().min(columns);
    let h = minor_bits(&norms_sq(rows), r);
    2 * h + 1
}

/// Bits needed by Bareiss on an `n × n` matrix of `i64` entries: every product is
/// below `2^(2h+1)` with `2^h` bounding the `(n−1)`-minors (Hadamard on the rows, with the
/// bit length of a squared norm as its logarithm: cheap, at most `n` bits loose).
pub fn det_bits_i64(entries: &[i64], n: usize) -> u64 {
    debug_assert_eq!(entries.len(), n * n);
    let mut stack = [0u64; 8];
    let mut heap = Vec::new();
    let bits: &mut [u64] = if n <= stack.len() {
        &mut stack[..n]
    } else {
        heap.resize(n, 0);
        &mut heap
    };
    let mut input = 0;
    for (i, b) in bits.iter_mut().enumerate() {
        let mut s: u128 = 0;
        for &x in &entries[i * n..(i + 1) * n] {
            let a = x.unsigned_abs();
            input = input.max(64 - a.leading_zeros() as u64);
            s = s.saturating_add(a as u128 * a as u128);
        }
        *b = (128 - s.leading_zeros()) as u64;
    }
    bits.sort_unstable_by(|a, b| b.cmp(a));
    // prod of the n-1 largest squared norms < 2^sum, so every (n-1)-minor < 2^ceil(sum/2)
    let sum: u64 = bits.iter().take(n.saturating_sub(1)).sum();
    let h = sum.div_ceil(2).max(1);
    (2 * h + 1).max(input + 1)
}

// The derivations of the table, checked by the compiler.
const _: () = {
    let (w64, w128, w256) = (
        i64::MAGNITUDE_BITS,
        i128::MAGNITUDE_BITS,
        I256::MAGNITUDE_BITS,
    );
    // planar: a sum of two Minkowski edges < 2^(b+3), a 2x2 determinant of two edges < 2^(2(b+2)+1)
    assert!(EXACT_I64_BITS + 3 <= w64);
    assert!(2 * (EXACT_I64_BITS + 2) + 1 <= w128);
    // spatial: orient3d's differences are directions of the i64 width
    assert!(EXACT_I64_BITS + 1 <= DIR_I64_BITS);
    // directions: dot (three products) and cross (two) in i128, det (six products of three) in I256
    assert!(2 * DIR_I64_BITS + 2 <= w128);
    assert!(DIR_I64_BITS + 1 <= w64);
    assert!(3 * DIR_I64_BITS + 3 <= w256);
    // directions stored in i128 / I256, and exact stages up to these bounds
    assert!(DIR_I128_BITS < w128);
    assert!(DIR_I256_BITS < w256);
    assert!(DIR_I64_BITS < DIR_I128_BITS);
    // the direct i128 determinant: six products of three
    assert!(3 * DET3_I128_BITS + 3 <= w128);
    assert!(DET3_I128_BITS <= DIR_I64_BITS);
    // cones: polynomials of degree 3 with 6 terms
    assert!(3 * CONE_I128_BITS + 3 <= w128);
    // the free space: stored values and constructions 3b + 5, unchecked predicates 5b + 9
    assert!(3 * MOTION_I128_BITS + 5 <= w128);
    assert!(5 * MOTION_UNCHECKED_BITS + 9 <= w128);
    assert!(MOTION_UNCHECKED_BITS <= MOTION_I128_BITS);
    assert!(MOTION_QUERY_I128_BITS == 3 * MOTION_I128_BITS + 5);
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hadamard_bound_holds() {
        // [[3, 4], [4, -3]]: det -25, norms 5 and 5: bound 25 < 2^6
        let n = norms_sq(&[vec![3.into(), 4.into()], vec![4.into(), (-3).into()]]);
        let b = minor_bits(&n, 2);
        assert!(BigInt::from(25).bits() <= b);
        assert_eq!(minor_bits(&[], 3), 1);
    }

    /// The extreme values of each bound fit their width (the derivations, on numbers).
    #[test]
    fn extreme_values_fit() {
        let m = (1i128 << DET3_I128_BITS) - 1;
        let d = 6 * m * m * m;
        assert!(d > 0);
        let e = (1i128 << (EXACT_I64_BITS + 2)) - 1;
        assert!(e.checked_mul(e).and_then(|p| p.checked_mul(2)).is_some());
    }
}
