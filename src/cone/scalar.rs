//! Integer scalars and 3-vectors for the cone module.
//!
//! Every cone computation is done on integer vectors: inputs are scaled by a
//! positive factor to primitive integer vectors (gcd 1), constructions are
//! cross products of two inputs (divided by their gcd), and predicates are
//! signs of dot and triple products. Nothing is ever normalised to unit length.
//!
//! Two scalar types implement [`Scalar`]: `i128` (machine integers, used when
//! every input coordinate is below `2^`[`MAX_I128_BITS`] in absolute value) and
//! `BigInt` (any size). The bound makes `i128` overflow impossible: the
//! procedures of this module evaluate polynomials of degree at most 3 in the
//! input coordinates with at most 6 terms, `6·(2^40)^3 < 2^123`.

use crate::exact::Sign;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{Signed, ToPrimitive, Zero};
use std::fmt::Debug;
use std::hash::Hash;

/// Inputs whose coordinates all have at most this many bits run on `i128`.
pub const MAX_I128_BITS: u64 = 40;

/// An exact integer type the cone procedures run on.
pub trait Scalar: Clone + Debug + PartialEq + Eq + Hash + Ord + Send + Sync + 'static {
    /// Zero.
    fn zero() -> Self;
    /// From a small integer.
    fn from_i64(x: i64) -> Self;
    /// From a big integer, if it fits.
    fn from_bigint(x: &BigInt) -> Option<Self>;
    /// As a big integer.
    fn to_bigint(&self) -> BigInt;
    /// `self + o`.
    fn add(&self, o: &Self) -> Self;
    /// `self − o`.
    fn sub(&self, o: &Self) -> Self;
    /// `self · o`.
    fn mul(&self, o: &Self) -> Self;
    /// `−self`.
    fn neg(&self) -> Self;
    /// The sign.
    fn sign(&self) -> Sign;
    /// The non-negative gcd.
    fn gcd(&self, o: &Self) -> Self;
    /// `self / o`, `o` dividing `self` exactly.
    fn div_exact(&self, o: &Self) -> Self;
}

impl Scalar for i128 {
    #[inline]
    fn zero() -> Self {
        0
    }
    #[inline]
    fn from_i64(x: i64) -> Self {
        x as i128
    }
    fn from_bigint(x: &BigInt) -> Option<Self> {
        x.to_i128()
    }
    fn to_bigint(&self) -> BigInt {
        BigInt::from(*self)
    }
    #[inline]
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    #[inline]
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    #[inline]
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    #[inline]
    fn neg(&self) -> Self {
        -self
    }
    #[inline]
    fn sign(&self) -> Sign {
        Sign::of_i128(*self)
    }
    #[inline]
    fn gcd(&self, o: &Self) -> Self {
        Integer::gcd(self, o)
    }
    #[inline]
    fn div_exact(&self, o: &Self) -> Self {
        self / o
    }
}

impl Scalar for BigInt {
    fn zero() -> Self {
        Zero::zero()
    }
    fn from_i64(x: i64) -> Self {
        BigInt::from(x)
    }
    fn from_bigint(x: &BigInt) -> Option<Self> {
        Some(x.clone())
    }
    fn to_bigint(&self) -> BigInt {
        self.clone()
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn neg(&self) -> Self {
        -self
    }
    fn sign(&self) -> Sign {
        if self.is_positive() {
            Sign::Positive
        } else if self.is_negative() {
            Sign::Negative
        } else {
            Sign::Zero
        }
    }
    fn gcd(&self, o: &Self) -> Self {
        crate::exact::wide::gcd_big(self, o)
    }
    fn div_exact(&self, o: &Self) -> Self {
        self / o
    }
}

/// An integer vector of R³.
pub type V3<T> = [T; 3];

/// `a · b`.
#[inline]
pub fn dot<T: Scalar>(a: &V3<T>, b: &V3<T>) -> T {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}

/// The sign of `a · b`.
#[inline]
pub fn dot_sign<T: Scalar>(a: &V3<T>, b: &V3<T>) -> Sign {
    dot(a, b).sign()
}

/// `a × b`.
#[inline]
pub fn cross<T: Scalar>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}

/// The sign of the triple product `(a × b) · c` (positive when `a, b, c` is a right-handed basis).
#[inline]
pub fn triple_sign<T: Scalar>(a: &V3<T>, b: &V3<T>, c: &V3<T>) -> Sign {
    dot(&cross(a, b), c).sign()
}

/// Whether every coordinate is zero.
#[inline]
pub fn is_zero<T: Scalar>(v: &V3<T>) -> bool {
    v.iter().all(|x| x.sign().is_zero())
}

/// `−v`.
#[inline]
pub fn neg<T: Scalar>(v: &V3<T>) -> V3<T> {
    [v[0].neg(), v[1].neg(), v[2].neg()]
}

/// Whether `a` and `b` are parallel (`a × b = 0`; a zero vector is parallel to everything).
#[inline]
pub fn parallel<T: Scalar>(a: &V3<T>, b: &V3<T>) -> bool {
    is_zero(&cross(a, b))
}

/// `v` divided by the gcd of its coordinates (the zero vector stays zero).
pub fn primitive<T: Scalar>(v: V3<T>) -> V3<T> {
    let g = v[0].gcd(&v[1]).gcd(&v[2]);
    if g.sign().is_zero() || g == T::from_i64(1) {
        return v;
    }
    [v[0].div_exact(&g), v[1].div_exact(&g), v[2].div_exact(&g)]
}

/// `e` if `e · w > 0`, else `−e`: the orientation of `e` towards `w`.
#[inline]
pub fn orient<T: Scalar>(e: V3<T>, w: &V3<T>) -> V3<T> {
    if dot_sign(&e, w).is_negative() {
        neg(&e)
    } else {
        e
    }
}

/// A basis `(a, b)` of the plane `n⊥`, of degree 1 in `n` (no product of two
/// coordinates of `n`): with `k` the index of the largest `|n_k|` and `i < j`
/// the others, `a = n_k e_i − n_i e_k`, `b = n_k e_j − n_j e_k`, made
/// primitive and with a positive coefficient on `e_i` (resp. `e_j`).
/// For `n = (1 0 0)` this is `(0 1 0), (0 0 1)`. `n` must be nonzero.
pub fn perp_basis<T: Scalar>(n: &V3<T>) -> (V3<T>, V3<T>) {
    let abs = |x: &T| {
        if x.sign().is_negative() {
            x.neg()
        } else {
            x.clone()
        }
    };
    let mut k = 0;
    for c in 1..3 {
        if abs(&n[c]) > abs(&n[k]) {
            k = c;
        }
    }
    let others: Vec<usize> = (0..3).filter(|&c| c != k).collect();
    let make = |i: usize| {
        let mut v = [T::zero(), T::zero(), T::zero()];
        v[i] = n[k].clone();
        v[k] = n[i].neg();
        if n[k].sign().is_negative() {
            v = neg(&v);
        }
        primitive(v)
    };
    (make(others[0]), make(others[1]))
}

/// Converts a vector to another scalar type, if every coordinate fits.
pub fn convert<S: Scalar, T: Scalar>(v: &V3<S>) -> Option<V3<T>> {
    Some([
        T::from_bigint(&v[0].to_bigint())?,
        T::from_bigint(&v[1].to_bigint())?,
        T::from_bigint(&v[2].to_bigint())?,
    ])
}

/// The vector as big integers.
pub fn to_big<T: Scalar>(v: &V3<T>) -> V3<BigInt> {
    [v[0].to_bigint(), v[1].to_bigint(), v[2].to_bigint()]
}

/// Whether every coordinate of `v` has at most [`MAX_I128_BITS`] bits.
pub fn fits_small(v: &V3<BigInt>) -> bool {
    v.iter().all(|x| x.bits() <= MAX_I128_BITS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vector_algebra() {
        let a: V3<i128> = [1, 0, 0];
        let b: V3<i128> = [0, 0, 1];
        assert_eq!(cross(&a, &b), [0, -1, 0]);
        assert_eq!(triple_sign(&a, &[0, 1, 0], &b), Sign::Positive);
        assert_eq!(primitive([0i128, -4, 6]), [0, -2, 3]);
        assert_eq!(primitive([0i128, 0, 0]), [0, 0, 0]);
        assert!(parallel(&[2i128, 4, 6], &[-1, -2, -3]));
        assert_eq!(orient([0i128, -1, 0], &[0, 2, 1]), [0, 1, 0]);
        let (p, q) = perp_basis(&[1i128, 0, 0]);
        assert_eq!((p, q), ([0, 1, 0], [0, 0, 1]));
        for n in [[3i128, -5, 2], [0, 0, -7], [-2, 9, 9]] {
            let (p, q) = perp_basis(&n);
            assert!(dot(&p, &n) == 0 && dot(&q, &n) == 0);
            assert!(!parallel(&p, &q));
        }
        let big: V3<BigInt> = to_big(&[1i128 << 40, 0, 0]);
        assert!(!fits_small(&big));
        assert_eq!(convert::<BigInt, i128>(&big), Some([1i128 << 40, 0, 0]));
    }
}
