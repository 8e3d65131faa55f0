//! The one set of integer vector helpers: dot, cross, determinant, primitive, orientation,
//! over every width of the chain ([`Int`]).
//!
//! Vectors are arrays of [`Int`]s: `[T; 2]` in the plane, [`V3`] in space. Nothing is ever
//! normalised to unit length; a direction is kept primitive (divided by the gcd of its
//! components: a positive scaling, which keeps every sign). The bounds that make a width
//! hold these values are in [`super::bounds`]; each caller proves its inputs within one.

use super::filter::filtered;
use super::stats::{self, Predicate};
use super::{I256, Int};
use crate::exact::Sign;
use num_bigint::BigInt;
use num_rational::BigRational;
use std::cmp::Ordering;

/// An integer vector of R³.
pub type V3<T> = [T; 3];

/// `a · b`.
#[inline]
pub fn dot<T: Int>(a: &V3<T>, b: &V3<T>) -> T {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}

/// The sign of `a · b`.
#[inline]
pub fn dot_sign<T: Int>(a: &V3<T>, b: &V3<T>) -> Sign {
    dot(a, b).sign()
}

/// `a × b`.
#[inline]
pub fn cross<T: Int>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}

/// `det(a, b, c) = a · (b × c) = (a × b) · c`, the determinant of the rows `a, b, c`.
#[inline]
pub fn det3<T: Int>(a: &V3<T>, b: &V3<T>, c: &V3<T>) -> T {
    a[0].mul(&b[1].mul(&c[2]).sub(&b[2].mul(&c[1])))
        .sub(&a[1].mul(&b[0].mul(&c[2]).sub(&b[2].mul(&c[0]))))
        .add(&a[2].mul(&b[0].mul(&c[1]).sub(&b[1].mul(&c[0]))))
}

/// The sign of the triple product `(a × b) · c` (positive when `a, b, c` is a right-handed
/// basis).
#[inline]
pub fn triple_sign<T: Int>(a: &V3<T>, b: &V3<T>, c: &V3<T>) -> Sign {
    det3(a, b, c).sign()
}

/// `a + b`.
#[inline]
pub fn add<T: Int>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [a[0].add(&b[0]), a[1].add(&b[1]), a[2].add(&b[2])]
}

/// Whether every coordinate is zero.
#[inline]
pub fn is_zero<T: Int>(v: &V3<T>) -> bool {
    v.iter().all(|x| x.sign().is_zero())
}

/// `−v`.
#[inline]
pub fn neg<T: Int>(v: &V3<T>) -> V3<T> {
    [v[0].neg(), v[1].neg(), v[2].neg()]
}

/// Whether `a` and `b` are parallel (`a × b = 0`; a zero vector is parallel to everything).
#[inline]
pub fn parallel<T: Int>(a: &V3<T>, b: &V3<T>) -> bool {
    is_zero(&cross(a, b))
}

/// `v` divided by the gcd of its coordinates (the zero vector stays zero).
#[inline]
pub fn primitive<T: Int, const N: usize>(mut v: [T; N]) -> [T; N] {
    super::int_normalize(&mut v);
    v
}

/// `e` if `e · w ≥ 0`, else `−e`: the orientation of `e` towards `w`.
#[inline]
pub fn orient<T: Int>(e: V3<T>, w: &V3<T>) -> V3<T> {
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
pub fn perp_basis<T: Int>(n: &V3<T>) -> (V3<T>, V3<T>) {
    let mut k = 0;
    for c in 1..3 {
        if n[c].abs() > n[k].abs() {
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

/// Converts a vector to another width, if every coordinate fits.
pub fn convert<S: Int, T: Int>(v: &V3<S>) -> Option<V3<T>> {
    Some([
        T::from_bigint(&v[0].to_bigint())?,
        T::from_bigint(&v[1].to_bigint())?,
        T::from_bigint(&v[2].to_bigint())?,
    ])
}

/// The vector as big integers.
pub fn to_big<T: Int, const N: usize>(v: &[T; N]) -> [BigInt; N] {
    std::array::from_fn(|i| v[i].to_bigint())
}

/// Rationals scaled to integers by the lcm of their denominators (a positive factor).
pub fn integers<const N: usize>(v: &[BigRational; N]) -> [BigInt; N] {
    let d = v
        .iter()
        .fold(BigInt::from(1), |d, x| super::lcm_big(&d, x.denom()));
    std::array::from_fn(|i| v[i].numer() * (&d / v[i].denom()))
}

/// The primitive integer vector with the direction of a rational vector (scaled by the
/// positive lcm of the denominators, divided by the gcd; zero stays zero).
///
/// ```
/// use apart::exact::num::vec::primitive_rational;
/// use num_rational::BigRational;
/// let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
/// assert_eq!(primitive_rational(&[q(1, 2), q(-1, 3)]), [3.into(), (-2).into()]);
/// ```
pub fn primitive_rational<const N: usize>(v: &[BigRational; N]) -> [BigInt; N] {
    primitive(integers(v))
}

/// `v` divided by the gcd of its entries, for a vector of any length (zero stays zero).
///
/// ```
/// use apart::exact::num::vec::primitive_vec;
/// use num_bigint::BigInt;
/// let v: Vec<BigInt> = [4, -6, 0].map(BigInt::from).to_vec();
/// assert_eq!(primitive_vec(v), [2, -3, 0].map(BigInt::from).to_vec());
/// ```
pub fn primitive_vec<T: Int>(mut v: Vec<T>) -> Vec<T> {
    super::int_normalize(&mut v);
    v
}

/// The gcd of the entries (zero for the zero vector): what [`primitive_vec`] divides by.
pub fn content<T: Int>(v: &[T]) -> T {
    v.iter().fold(T::zero(), |g, x| Int::gcd(&g, x))
}

/// Rationals of any length scaled to integers by the lcm of their denominators, made
/// primitive: the primitive integer vector with the direction of `v`.
pub fn primitive_rational_vec(v: &[BigRational]) -> Vec<BigInt> {
    let d = v
        .iter()
        .fold(BigInt::from(1), |d, x| super::lcm_big(&d, x.denom()));
    primitive_vec(v.iter().map(|x| x.numer() * (&d / x.denom())).collect())
}

/// `a × b` of rational vectors of R³ (the first three entries of each): the one cross
/// product on rationals, for the contact rows and the fitted twist frame.
pub fn cross_rational(a: &[BigRational], b: &[BigRational]) -> [BigRational; 3] {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

/// `(a − o) × (b − o)` of rational points of the plane: twice the signed area of `o a b`.
pub fn orient2_rational(
    o: &[BigRational; 2],
    a: &[BigRational; 2],
    b: &[BigRational; 2],
) -> BigRational {
    (&a[0] - &o[0]) * (&b[1] - &o[1]) - (&a[1] - &o[1]) * (&b[0] - &o[0])
}

/// `u × v` in the plane.
#[inline]
pub fn cross2<T: Int>(u: &[T; 2], v: &[T; 2]) -> T {
    u[0].mul(&v[1]).sub(&u[1].mul(&v[0]))
}

/// `u · v` in the plane.
#[inline]
pub fn dot2<T: Int>(u: &[T; 2], v: &[T; 2]) -> T {
    u[0].mul(&v[0]).add(&u[1].mul(&v[1]))
}

/// `a − b` in the plane.
#[inline]
pub fn sub2<T: Int>(a: &[T; 2], b: &[T; 2]) -> [T; 2] {
    [a[0].sub(&b[0]), a[1].sub(&b[1])]
}

/// `a·b` compared with `c·d`, exactly: in `T` when neither product overflows, else in
/// [`I256`] when the four fit `i128` (a product of two `i128` has at most 254 bits of
/// magnitude), else in big integers ([`filtered`], the overflow-checked stage first).
#[inline]
pub fn cmp_prod<T: Int>(a: &T, b: &T, c: &T, d: &T) -> Ordering {
    stats::call(Predicate::CmpProd);
    filtered(
        || Some(a.checked_mul(b)?.cmp(&c.checked_mul(d)?)),
        || {
            stats::failure(Predicate::CmpProd);
            match (a.try_i128(), b.try_i128(), c.try_i128(), d.try_i128()) {
                (Some(a), Some(b), Some(c), Some(d)) => {
                    let w = I256::from;
                    (w(a) * w(b)).cmp(&(w(c) * w(d)))
                }
                _ => {
                    stats::big(Predicate::CmpProd);
                    (a.to_bigint() * b.to_bigint()).cmp(&(c.to_bigint() * d.to_bigint()))
                }
            }
        },
    )
}

/// The sign of `a·b − c·d − e·f`, exactly: in `T` when nothing overflows, else in big
/// integers ([`filtered`], the overflow-checked stage first).
#[inline]
pub fn sign_prod3<T: Int>(a: &T, b: &T, c: &T, d: &T, e: &T, f: &T) -> Sign {
    stats::call(Predicate::SignProd3);
    filtered(
        || {
            let v = a
                .checked_mul(b)?
                .checked_sub(&c.checked_mul(d)?)?
                .checked_sub(&e.checked_mul(f)?)?;
            Some(v.sign())
        },
        || {
            stats::failure(Predicate::SignProd3);
            stats::big(Predicate::SignProd3);
            let big = |x: &T| x.to_bigint();
            Sign::of(&(big(a) * big(b) - big(c) * big(d) - big(e) * big(f)))
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cmp_prod_in_every_stage() {
        // products within i128, beyond i128 (the I256 stage), and of operands beyond i128
        // (the BigInt stage), each against BigInt
        let big = |x: i128| BigInt::from(x);
        let m = i128::MAX;
        let cases: [[i128; 4]; 6] = [
            [3, 4, 2, 6],
            [m, m, m, m - 1],
            [m, -m, -m, m],
            [m, 2, 3, m / 2 + 1],
            [-(m / 3), m, m / 3, -m],
            [i128::MIN, i128::MIN, m, m],
        ];
        for [a, b, c, d] in cases {
            let want = (big(a) * big(b)).cmp(&(big(c) * big(d)));
            assert_eq!(cmp_prod(&a, &b, &c, &d), want, "{a}·{b} vs {c}·{d}");
            let w = I256::from;
            assert_eq!(cmp_prod(&w(a), &w(b), &w(c), &w(d)), want);
        }
        let huge = BigInt::from(m) * BigInt::from(m);
        let one = BigInt::from(1);
        assert_eq!(cmp_prod(&huge, &huge, &huge, &one), Ordering::Greater);
    }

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
        assert_eq!(convert::<BigInt, i128>(&big), Some([1i128 << 40, 0, 0]));
        assert_eq!(convert::<BigInt, i64>(&to_big(&[1i128 << 70, 0, 0])), None);
        let (x, y, z) = ([2i64, 1, 0], [1i64, 3, 0], [0i64, 0, 1]);
        assert_eq!(det3(&x, &y, &z), 5);
        assert_eq!(det3(&to_big(&x), &to_big(&y), &to_big(&z)), BigInt::from(5));
        assert_eq!(cross2(&[1i64, 0], &[0, 1]), 1);
        assert_eq!(dot2(&[1i64, 2], &[3, 4]), 11);
    }

    #[test]
    fn overflowing_products_fall_back_to_big_integers() {
        let big = 1i128 << 100;
        assert_eq!(
            cmp_prod(&(big + 1), &big, &big, &(big + 1)),
            Ordering::Equal
        );
        assert_eq!(
            cmp_prod(&(big + 2), &big, &big, &(big + 1)),
            Ordering::Greater
        );
        assert_eq!(
            sign_prod3(&big, &big, &big, &(big - 1), &1, &big),
            Sign::Zero
        );
        assert_eq!(sign_prod3(&3i128, &4, &2, &5, &1, &1), Sign::Positive);
    }
}
