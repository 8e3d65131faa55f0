//! The widening chain of exact integers: `i64` → `i128` → 256-bit → `BigInt`.
//!
//! Fraction-free algorithms (Bareiss elimination, the integer simplex, the
//! enumeration of flats) are generic over [`Int`]. Before one runs, its caller
//! proves a bound on the size of every intermediate value from the input
//! (Hadamard's inequality on the rows, see [`minor_bits`]) and [`Width::for_bits`]
//! picks the narrowest type that holds it. No arithmetic operation is checked
//! afterwards (checking every operation costs 5–8×, DESIGN.md); in debug builds
//! the fixed-width types panic on overflow, which would reveal a wrong bound.
//!
//! | width | type | magnitude held |
//! |---|---|---|
//! | [`Width::I64`] | `i64` | `< 2^63` |
//! | [`Width::I128`] | `i128` | `< 2^127` |
//! | [`Width::I256`] | [`I256`] (`ethnum`) | `< 2^255` |
//! | [`Width::Big`] | `BigInt` | unbounded |

use crate::exact::Sign;
use crate::exact::row_kernel::{Classes, FxHasher, RowNum};
use num_bigint::{BigInt, BigUint};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::hash::{Hash, Hasher};

pub use ethnum::I256;

/// An exact integer ring for fraction-free algorithms: a [`RowNum`] with the
/// operations only integers have.
///
/// Every operation is exact as long as its result is below `2^MAGNITUDE_BITS` in
/// absolute value; callers guarantee that by a bound proven before they start.
/// Division ([`RowNum::div`]) is exact division: callers only divide by divisors.
pub trait Int: RowNum + Eq + Hash + Ord {
    /// Every integer `x` with `|x| < 2^MAGNITUDE_BITS` is representable (`u64::MAX`: unbounded).
    const MAGNITUDE_BITS: u64;
    /// The width this type stands for.
    const WIDTH: Width;
    /// The value of a machine integer (every width holds `i64`).
    fn from_i64(v: i64) -> Self;
    /// The value of a big integer, `None` when it does not fit.
    fn from_bigint(v: &BigInt) -> Option<Self>;
    /// The value as a big integer.
    fn to_bigint(&self) -> BigInt;
    /// The greatest common divisor, non-negative (`gcd(0, 0) = 0`).
    fn gcd(&self, o: &Self) -> Self;
    /// Number of bits of `|self|` (0 for 0).
    fn bits(&self) -> u64;
}

/// A link of the widening chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Width {
    /// `i64`.
    I64,
    /// `i128`.
    I128,
    /// 256-bit two's complement ([`I256`]).
    I256,
    /// `BigInt`.
    Big,
}

impl Width {
    /// The narrowest width whose type holds every `x` with `|x| < 2^bits`.
    ///
    /// ```
    /// use apart::exact::wide::Width;
    /// assert_eq!(Width::for_bits(63), Width::I64);
    /// assert_eq!(Width::for_bits(64), Width::I128);
    /// assert_eq!(Width::for_bits(255), Width::I256);
    /// assert_eq!(Width::for_bits(256), Width::Big);
    /// ```
    pub fn for_bits(bits: u64) -> Width {
        if bits <= i64::MAGNITUDE_BITS {
            Width::I64
        } else if bits <= i128::MAGNITUDE_BITS {
            Width::I128
        } else if bits <= I256::MAGNITUDE_BITS {
            Width::I256
        } else {
            Width::Big
        }
    }

    /// The name of the width's type.
    pub fn name(self) -> &'static str {
        match self {
            Width::I64 => i64::NAME,
            Width::I128 => i128::NAME,
            Width::I256 => I256::NAME,
            Width::Big => BigInt::NAME,
        }
    }

    /// Runs `task` monomorphised on this width's type.
    pub fn run<T: IntTask>(self, task: T) -> T::Output {
        match self {
            Width::I64 => task.run::<i64>(),
            Width::I128 => task.run::<i128>(),
            Width::I256 => task.run::<I256>(),
            Width::Big => task.run::<BigInt>(),
        }
    }
}

/// A computation generic over the integer type, run by [`Width::run`].
pub trait IntTask {
    /// What the task returns (independent of the integer type).
    type Output;
    /// Runs on integers of type `I`.
    fn run<I: Int>(self) -> Self::Output;
}

/// Upper bound (in bits) on the absolute value of every `k × k` minor of a matrix
/// whose rows (or columns) have the given squared Euclidean norms.
///
/// By Hadamard's inequality a `k × k` minor is at most the product of the norms of
/// its rows, so at most the product of the `k` largest norms. Returns `b` with
/// `|minor| < 2^b` (0 when there are no rows).
///
/// ```
/// use apart::exact::wide::minor_bits;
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

macro_rules! binary_gcd {
    ($name:ident, $u:ty, $zero:expr) => {
        #[inline]
        fn $name(mut a: $u, mut b: $u) -> $u {
            if a == $zero {
                return b;
            }
            if b == $zero {
                return a;
            }
            let shift = (a | b).trailing_zeros();
            a >>= a.trailing_zeros();
            loop {
                b >>= b.trailing_zeros();
                if a > b {
                    std::mem::swap(&mut a, &mut b);
                }
                b -= a;
                if b == $zero {
                    break;
                }
            }
            a << shift
        }
    };
}

binary_gcd!(gcd_u64, u64, 0u64);
binary_gcd!(gcd_u128_slow, u128, 0u128);
binary_gcd!(gcd_u256, ethnum::U256, ethnum::U256::ZERO);

#[inline]
fn gcd_u128(a: u128, b: u128) -> u128 {
    if (a | b) >> 64 == 0 {
        gcd_u64(a as u64, b as u64) as u128
    } else {
        gcd_u128_slow(a, b)
    }
}

#[inline]
fn sign_of<T: Ord + Default>(x: &T) -> Sign {
    Sign::from_ordering(x.cmp(&T::default()))
}

/// Divides a row by the gcd of its entries (a positive scaling); `false` for a zero row.
fn int_normalize<I: Int>(row: &mut [I]) -> bool {
    let one = I::one();
    let mut g = I::zero();
    for x in row.iter() {
        if !x.sign().is_zero() {
            g = Int::gcd(&g, x);
            if g == one {
                return true;
            }
        }
    }
    if g.sign().is_zero() {
        return false;
    }
    for x in row.iter_mut() {
        *x = x.div(&g);
    }
    true
}

fn first_sign<I: Int>(r: &[I]) -> Sign {
    r.iter()
        .map(RowNum::sign)
        .find(|s| !s.is_zero())
        .unwrap_or(Sign::Zero)
}

fn canonical_hash<I: Int>(r: &[I], s: Sign) -> u64 {
    let mut h = FxHasher::default();
    for x in r {
        if s.is_negative() {
            x.neg().hash(&mut h);
        } else {
            x.hash(&mut h);
        }
    }
    h.finish()
}

fn canonical_eq<I: Int>(a: &[I], sa: Sign, b: &[I], sb: Sign) -> bool {
    if sa == sb {
        a == b
    } else {
        a.iter().zip(b).all(|(x, y)| *x == y.neg())
    }
}

/// Classes of parallel primitive rows: rows with the same canonical form (first nonzero
/// entry positive) are parallel. Hash, then compare exactly within a bucket.
fn int_group_parallel<I: Int>(rows: &[&[I]]) -> Classes {
    let n = rows.len();
    let signs: Vec<Sign> = rows.iter().map(|r| first_sign(r)).collect();
    let mut keyed: Vec<(u64, usize)> = rows
        .iter()
        .enumerate()
        .map(|(i, r)| (canonical_hash(r, signs[i]), i))
        .collect();
    keyed.sort_unstable();
    let mut leader: Vec<usize> = (0..n).collect();
    let mut start = 0;
    while start < n {
        let mut end = start + 1;
        while end < n && keyed[end].0 == keyed[start].0 {
            end += 1;
        }
        // within a bucket (indices increasing) a row follows the first equal earlier row
        for a in start + 1..end {
            let i = keyed[a].1;
            for &(_, j) in &keyed[start..a] {
                if leader[j] == j && canonical_eq(rows[i], signs[i], rows[j], signs[j]) {
                    leader[i] = j;
                    break;
                }
            }
        }
        start = end;
    }
    Classes::from_leaders(&leader, &signs)
}

#[inline]
fn div_i64(a: i64, b: i64) -> i64 {
    debug_assert!(a % b == 0, "inexact division {a} / {b}");
    a / b
}

#[inline]
fn div_i128(a: i128, b: i128) -> i128 {
    debug_assert!(a % b == 0, "inexact division {a} / {b}");
    // both fit 64 bits: the hardware division is much faster than __divti3 (but
    // `i64::MIN / -1` is 2^63, which only the wide division holds)
    if let (Ok(x), Ok(y)) = (i64::try_from(a), i64::try_from(b))
        && let Some(q) = x.checked_div(y)
    {
        return q as i128;
    }
    a / b
}

#[inline]
fn div_i256(a: I256, b: I256) -> I256 {
    debug_assert!(a % b == I256::ZERO, "inexact division");
    if let (Ok(x), Ok(y)) = (i128::try_from(a), i128::try_from(b))
        && (x != i128::MIN || y != -1)
    {
        return I256::from(div_i128(x, y));
    }
    a / b
}

macro_rules! fixed_width_row_num {
    ($t:ty, $name:expr, $zero:expr, $one:expr, $div:ident) => {
        impl RowNum for $t {
            const NAME: &'static str = $name;
            const EXACT: bool = true;
            #[inline]
            fn zero() -> Self {
                $zero
            }
            #[inline]
            fn one() -> Self {
                $one
            }
            #[inline]
            fn add(&self, o: &Self) -> Self {
                *self + *o
            }
            #[inline]
            fn sub(&self, o: &Self) -> Self {
                *self - *o
            }
            #[inline]
            fn mul(&self, o: &Self) -> Self {
                *self * *o
            }
            #[inline]
            fn neg(&self) -> Self {
                -*self
            }
            #[inline]
            fn abs(&self) -> Self {
                <$t>::abs(*self)
            }
            #[inline]
            fn sign(&self) -> Sign {
                sign_of(self)
            }
            #[inline]
            fn div(&self, o: &Self) -> Self {
                $div(*self, *o)
            }
            fn normalize(row: &mut [Self]) -> bool {
                int_normalize(row)
            }
            #[inline]
            fn better_pivot(candidate: &Self, current: &Self) -> bool {
                <$t>::abs(*candidate) < <$t>::abs(*current)
            }
            fn group_parallel(rows: &[&[Self]]) -> Classes {
                int_group_parallel(rows)
            }
            #[inline]
            fn pivot_update(
                x: &Self,
                x_r: &Self,
                alpha_i: &Self,
                alpha_r: &Self,
                d_prev: &Self,
            ) -> Self {
                $div(*alpha_r * *x - *alpha_i * *x_r, *d_prev)
            }
            #[inline]
            fn pivot_row(x_r: &Self, _alpha_r: &Self) -> Self {
                *x_r
            }
            #[inline]
            fn pivot_denominator(alpha_r: &Self) -> Self {
                *alpha_r
            }
            #[inline]
            fn ratio_cmp(b1: &Self, a1: &Self, b2: &Self, a2: &Self) -> Ordering {
                (*b1 * *a2).cmp(&(*b2 * *a1))
            }
            fn to_rational(&self) -> BigRational {
                BigRational::from_integer(Int::to_bigint(self))
            }
        }
    };
}

fixed_width_row_num!(i64, "i64", 0, 1, div_i64);
fixed_width_row_num!(i128, "i128", 0, 1, div_i128);
fixed_width_row_num!(I256, "i256", I256::ZERO, I256::ONE, div_i256);

impl Int for i64 {
    const MAGNITUDE_BITS: u64 = 63;
    const WIDTH: Width = Width::I64;
    #[inline]
    fn from_i64(v: i64) -> Self {
        v
    }
    fn from_bigint(v: &BigInt) -> Option<Self> {
        v.to_i64().filter(|x| *x != i64::MIN)
    }
    fn to_bigint(&self) -> BigInt {
        BigInt::from(*self)
    }
    #[inline]
    fn gcd(&self, o: &Self) -> Self {
        gcd_u64(self.unsigned_abs(), o.unsigned_abs()) as i64
    }
    #[inline]
    fn bits(&self) -> u64 {
        (64 - self.unsigned_abs().leading_zeros()) as u64
    }
}

impl Int for i128 {
    const MAGNITUDE_BITS: u64 = 127;
    const WIDTH: Width = Width::I128;
    #[inline]
    fn from_i64(v: i64) -> Self {
        v as i128
    }
    fn from_bigint(v: &BigInt) -> Option<Self> {
        v.to_i128().filter(|x| *x != i128::MIN)
    }
    fn to_bigint(&self) -> BigInt {
        BigInt::from(*self)
    }
    #[inline]
    fn gcd(&self, o: &Self) -> Self {
        gcd_u128(self.unsigned_abs(), o.unsigned_abs()) as i128
    }
    #[inline]
    fn bits(&self) -> u64 {
        (128 - self.unsigned_abs().leading_zeros()) as u64
    }
}

impl Int for I256 {
    const MAGNITUDE_BITS: u64 = 255;
    const WIDTH: Width = Width::I256;
    #[inline]
    fn from_i64(v: i64) -> Self {
        I256::from(v)
    }
    fn from_bigint(v: &BigInt) -> Option<Self> {
        if v.bits() > 255 {
            return None;
        }
        let bytes = v.to_signed_bytes_le();
        let fill = if v.is_negative() { 0xffu8 } else { 0u8 };
        let mut buf = [fill; 32];
        buf[..bytes.len()].copy_from_slice(&bytes);
        Some(I256::from_le_bytes(buf))
    }
    fn to_bigint(&self) -> BigInt {
        BigInt::from_signed_bytes_le(&self.to_le_bytes())
    }
    #[inline]
    fn gcd(&self, o: &Self) -> Self {
        let (a, b) = (self.unsigned_abs(), o.unsigned_abs());
        if *a.high() == 0 && *b.high() == 0 {
            return I256::from(gcd_u128(*a.low(), *b.low()));
        }
        gcd_u256(a, b).as_i256()
    }
    #[inline]
    fn bits(&self) -> u64 {
        (256 - self.unsigned_abs().leading_zeros()) as u64
    }
}

impl RowNum for BigInt {
    const NAME: &'static str = "bigint";
    const EXACT: bool = true;
    fn zero() -> Self {
        <BigInt as Zero>::zero()
    }
    fn one() -> Self {
        <BigInt as One>::one()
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
    fn abs(&self) -> Self {
        Signed::abs(self)
    }
    fn sign(&self) -> Sign {
        Sign::of(self)
    }
    fn div(&self, o: &Self) -> Self {
        debug_assert!(Zero::is_zero(&(self % o)), "inexact division");
        self / o
    }
    fn normalize(row: &mut [Self]) -> bool {
        int_normalize(row)
    }
    fn better_pivot(candidate: &Self, current: &Self) -> bool {
        candidate.magnitude() < current.magnitude()
    }
    fn group_parallel(rows: &[&[Self]]) -> Classes {
        int_group_parallel(rows)
    }
    fn pivot_update(x: &Self, x_r: &Self, alpha_i: &Self, alpha_r: &Self, d_prev: &Self) -> Self {
        let v = alpha_r * x - alpha_i * x_r;
        debug_assert!(Zero::is_zero(&(&v % d_prev)), "inexact division");
        v / d_prev
    }
    fn pivot_row(x_r: &Self, _alpha_r: &Self) -> Self {
        x_r.clone()
    }
    fn pivot_denominator(alpha_r: &Self) -> Self {
        alpha_r.clone()
    }
    fn ratio_cmp(b1: &Self, a1: &Self, b2: &Self, a2: &Self) -> Ordering {
        (b1 * a2).cmp(&(b2 * a1))
    }
    fn to_rational(&self) -> BigRational {
        BigRational::from_integer(self.clone())
    }
}

impl Int for BigInt {
    const MAGNITUDE_BITS: u64 = u64::MAX;
    const WIDTH: Width = Width::Big;
    fn from_i64(v: i64) -> Self {
        BigInt::from(v)
    }
    fn from_bigint(v: &BigInt) -> Option<Self> {
        Some(v.clone())
    }
    fn to_bigint(&self) -> BigInt {
        self.clone()
    }
    fn gcd(&self, o: &Self) -> Self {
        gcd_big(self, o)
    }
    fn bits(&self) -> u64 {
        BigInt::bits(self)
    }
}

/// The non-negative gcd of two big integers, by Lehmer's algorithm.
///
/// num-bigint's `gcd` is Stein's binary algorithm, which removes about one bit per pass over
/// the larger number: `gcd(9, 10^3352)` costs ~11,000 passes of 200 words (a millisecond),
/// a rows file of such numbers took seconds to read, and on a model with a 1,400-bit grid
/// 72% of `partition --motion infinitesimal --method rays` was spent there (fuzz, `perf`).
/// Here a Euclidean remainder is taken while one operand has 64 or more bits more than the
/// other (each `O(n·m)` and removing at least 64 bits), numbers that fit in 64 bits finish
/// with the machine gcd, and operands of about the same size take Lehmer's steps (Knuth,
/// TAOCP vol. 2, §4.5.2, Algorithm L): the quotients of the leading 63 bits, while they are
/// provably those of the whole numbers, are composed into a 2×2 cofactor matrix applied to
/// both numbers at once, removing ~30 bits per pass of four word-by-bignum products.
///
/// ```
/// use apart::exact::wide::gcd_big;
/// use num_bigint::BigInt;
/// let big = num_traits::pow(BigInt::from(10), 3352) * 3;
/// assert_eq!(gcd_big(&BigInt::from(-9), &big), BigInt::from(3));
/// assert_eq!(gcd_big(&BigInt::from(0), &BigInt::from(-4)), BigInt::from(4));
/// ```
pub fn gcd_big(a: &BigInt, b: &BigInt) -> BigInt {
    BigInt::from(gcd_biguint(a.magnitude().clone(), b.magnitude().clone()))
}

fn gcd_biguint(mut a: BigUint, mut b: BigUint) -> BigUint {
    loop {
        if a < b {
            std::mem::swap(&mut a, &mut b);
        }
        if b.is_zero() {
            return a;
        }
        if let (Some(x), Some(y)) = (a.to_u64(), b.to_u64()) {
            return BigUint::from(Integer::gcd(&x, &y));
        }
        if a.bits() >= b.bits() + 64 || b.bits() <= 64 {
            a %= &b;
            continue;
        }
        match lehmer_matrix(&a, &b) {
            None => a %= &b,
            Some([p, q, r, s]) => {
                let (na, nb) = (apply_row(&a, &b, p, q), apply_row(&a, &b, r, s));
                a = na;
                b = nb;
            }
        }
    }
}

/// The cofactors `[A, B, C, D]` (`|·| ≤ 2^63`, bounded by the leading digits) of Lehmer's inner
/// loop on the leading 63 bits of `a ≥ b` (`b` within 64 bits of `a`'s size): the pair
/// `(A·a + B·b, C·a + D·b)` is a pair of consecutive remainders of Euclid's algorithm on
/// `(a, b)`. `None` when not even the first quotient is certain (then one Euclidean step
/// is taken).
fn lehmer_matrix(a: &BigUint, b: &BigUint) -> Option<[i128; 4]> {
    let shift = a.bits().saturating_sub(63);
    let mut x = (a >> shift).to_u64().expect("63 bits") as i128;
    let mut y = (b >> shift).to_u64().expect("63 bits") as i128;
    let (mut p, mut q, mut r, mut s) = (1i128, 0i128, 0i128, 1i128);
    // the quotient is the whole numbers' one when both ends of the interval holding
    // `a / b` give it (Knuth's test; the ends are kept non-negative, so that integer
    // division is the floor)
    loop {
        if y + r <= 0 || y + s <= 0 || x + p < 0 || x + q < 0 {
            break;
        }
        let q1 = (x + p) / (y + r);
        let q2 = (x + q) / (y + s);
        if q1 != q2 {
            break;
        }
        let t = p - q1 * r;
        p = r;
        r = t;
        let t = q - q1 * s;
        q = s;
        s = t;
        let t = x - q1 * y;
        x = y;
        y = t;
    }
    if q == 0 {
        return None;
    }
    Some([p, q, r, s])
}

/// `p·a + q·b` for cofactors of opposite signs (or one zero) whose combination is known
/// to be non-negative.
fn apply_row(a: &BigUint, b: &BigUint, p: i128, q: i128) -> BigUint {
    let (pa, qb) = (a * p.unsigned_abs(), b * q.unsigned_abs());
    match (p < 0, q < 0) {
        (false, false) => pa + qb,
        (false, true) => pa - qb,
        (true, false) => qb - pa,
        (true, true) => unreachable!("Lehmer cofactors alternate in sign"),
    }
}

/// The non-negative lcm of two big integers (0 when either is 0), by [`gcd_big`].
pub fn lcm_big(a: &BigInt, b: &BigInt) -> BigInt {
    if a.is_zero() || b.is_zero() {
        return <BigInt as Zero>::zero();
    }
    Signed::abs(&(a / gcd_big(a, b) * b))
}

/// `n / d` in lowest terms with a positive denominator, reduced by [`gcd_big`] (what
/// `BigRational::new` does with Stein's gcd). Panics when `d` is zero, as `new` does.
pub fn ratio_big(n: BigInt, d: BigInt) -> BigRational {
    assert!(!d.is_zero(), "zero denominator");
    let g = gcd_big(&n, &d);
    let (mut n, mut d) = (n / &g, d / &g);
    if d.is_negative() {
        n = -n;
        d = -d;
    }
    BigRational::new_raw(n, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fast paths of the exact divisions keep the quotients that overflow the narrower
    /// type (`i64::MIN / -1` panicked on a planar model with a coordinate of 2^63, fuzz).
    #[test]
    fn narrow_fast_paths_do_not_overflow() {
        assert_eq!(div_i128(i64::MIN as i128, -1), 1i128 << 63);
        assert_eq!(div_i128(-6, 3), -2);
        let m = I256::from(i128::MIN);
        assert_eq!(div_i256(m, I256::from(-1i128)), -m);
    }

    /// `gcd_big`, `lcm_big` and `ratio_big` agree with num's on operands of every relative
    /// size and sign (the fast paths: unbalanced, machine-sized, balanced, zero).
    #[test]
    fn big_gcd_agrees_with_num() {
        fn next(x: &mut u64) -> u64 {
            *x ^= *x << 13;
            *x ^= *x >> 7;
            *x ^= *x << 17;
            *x
        }
        fn make(x: &mut u64, limbs: u64) -> BigInt {
            let mut v = <BigInt as Zero>::zero();
            for _ in 0..limbs {
                v = (v << 64) + BigInt::from(next(x));
            }
            if next(x) % 2 == 0 { -v } else { v }
        }
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..400 {
            let (la, lb, lc) = (next(&mut x) % 12, next(&mut x) % 12, next(&mut x) % 4);
            let common = make(&mut x, lc);
            let a = make(&mut x, la) * &common;
            let b = make(&mut x, lb) * &common;
            assert_eq!(gcd_big(&a, &b), Integer::gcd(&a, &b), "{a} {b}");
            assert_eq!(lcm_big(&a, &b), Integer::lcm(&a, &b), "{a} {b}");
            if !b.is_zero() {
                let r = ratio_big(a.clone(), b.clone());
                assert_eq!(r, BigRational::new(a.clone(), b.clone()));
                assert!(Signed::is_positive(r.denom()));
                assert_eq!(gcd_big(r.numer(), r.denom()), <BigInt as One>::one());
            }
        }
    }

    /// Lehmer's steps on operands of the same size, where they act: random balanced pairs
    /// with common factors, consecutive Fibonacci numbers (the most quotient steps), equal
    /// and adjacent numbers, powers of two, and numbers whose leading 63 bits agree.
    #[test]
    fn lehmer_gcd_agrees_with_num_on_balanced_operands() {
        let mut x: u64 = 0x2545_F491_4F6C_DD1D;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let mut make = |limbs: u64| {
            let mut v = BigUint::zero();
            for _ in 0..limbs {
                v = (v << 64) + BigUint::from(next());
            }
            v
        };
        let mut pairs: Vec<(BigUint, BigUint)> = Vec::new();
        for k in 0..300u64 {
            let limbs = 2 + k % 30;
            let common = make(k % 5);
            let (a, b) = (make(limbs), make(limbs));
            pairs.push((&a * &common, &b * &common));
            // the same leading bits, different tails
            let c = (&a >> 100u32 << 100u32) + make(1);
            pairs.push((a.clone(), c));
            pairs.push((a.clone(), &a + 1u32));
            pairs.push((a.clone(), a.clone()));
        }
        let (mut f0, mut f1) = (BigUint::one(), BigUint::one());
        for _ in 0..3000 {
            let f2 = &f0 + &f1;
            f0 = std::mem::replace(&mut f1, f2);
        }
        pairs.push((f1.clone(), f0.clone()));
        pairs.push((&f1 * 6u32, &f0 * 6u32));
        pairs.push((BigUint::one() << 1000u32, BigUint::one() << 999u32));
        pairs.push((
            (BigUint::one() << 1000u32) - 1u32,
            (BigUint::one() << 999u32) - 1u32,
        ));
        for (a, b) in pairs {
            let (ia, ib) = (BigInt::from(a.clone()), -BigInt::from(b.clone()));
            assert_eq!(
                gcd_big(&ia, &ib),
                BigInt::from(Integer::gcd(&a, &b)),
                "{a} {b}"
            );
            assert_eq!(
                gcd_big(&ib, &ia),
                BigInt::from(Integer::gcd(&a, &b)),
                "{b} {a}"
            );
        }
    }

    fn ring_laws<I: Int>(values: &[i64]) {
        for &a in values {
            for &b in values {
                let (x, y) = (I::from_i64(a), I::from_i64(b));
                let (ba, bb) = (BigInt::from(a), BigInt::from(b));
                assert_eq!(x.add(&y).to_bigint(), &ba + &bb, "{} add", I::NAME);
                assert_eq!(x.sub(&y).to_bigint(), &ba - &bb);
                assert_eq!(x.mul(&y).to_bigint(), &ba * &bb);
                assert_eq!(
                    Int::gcd(&x, &y).to_bigint(),
                    Integer::gcd(&ba, &bb),
                    "gcd {a} {b}"
                );
                if b != 0 {
                    let p = x.mul(&y);
                    assert_eq!(p.div(&y), x);
                }
                assert_eq!(x.sign(), Sign::of(&ba));
                assert_eq!(Int::bits(&x), ba.bits());
                assert_eq!(I::from_bigint(&ba).unwrap(), x);
            }
        }
    }

    #[test]
    fn every_width_is_a_ring() {
        let v = [
            0,
            1,
            -1,
            2,
            -6,
            12,
            35,
            -1 << 20,
            (1 << 30) - 1,
            -(1 << 31) + 3,
        ];
        ring_laws::<i64>(&v);
        ring_laws::<i128>(&v);
        ring_laws::<I256>(&v);
        ring_laws::<BigInt>(&v);
    }

    #[test]
    fn wide_values_round_trip() {
        let big: BigInt = BigInt::from(3).pow(90) * -7; // about 146 bits
        let x = I256::from_bigint(&big).unwrap();
        assert_eq!(x.to_bigint(), big);
        let y = I256::from_bigint(&(BigInt::from(5).pow(40))).unwrap();
        assert_eq!(x.mul(&y).div(&y), x);
        let g = Int::gcd(&x.mul(&y), &y.mul(&I256::from_i64(6)));
        assert_eq!(
            g.to_bigint(),
            Integer::gcd(
                &(&big * BigInt::from(5).pow(40)),
                &(BigInt::from(5).pow(40) * 6)
            )
        );
        let near: BigInt = BigInt::from(3).pow(150) * -7; // about 241 bits
        assert_eq!(I256::from_bigint(&near).unwrap().to_bigint(), near);
        assert!(I256::from_bigint(&(BigInt::from(1) << 255)).is_none());
        assert!(i128::from_bigint(&(BigInt::from(1) << 127)).is_none());
        assert!(i64::from_bigint(&BigInt::from(i64::MIN)).is_none());
        assert_eq!(Int::bits(&x), big.bits());
    }

    #[test]
    fn hadamard_bound_holds() {
        // [[3, 4], [4, -3]]: det -25, norms 5 and 5: bound 25 < 2^6
        let n = norms_sq(&[vec![3.into(), 4.into()], vec![4.into(), (-3).into()]]);
        let b = minor_bits(&n, 2);
        assert!(BigInt::from(25).bits() <= b);
        assert_eq!(minor_bits(&[], 3), 1);
    }
}
