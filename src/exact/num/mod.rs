//! The number layer: one exact integer type family with width selection, its gcd, its
//! vector helpers, its proven bounds and its filter.
//!
//! Every exact computation of the crate runs on an [`Int`]: `i64` → `i128` → 256-bit →
//! `BigInt`, the narrowest width a proven bound allows. The bound is proven once, before the
//! computation starts, from the size of its input; [`bounds`] is the one table of every such
//! bound with its derivation, and [`Width::for_bits`] turns a bound into a width. No
//! arithmetic operation is checked afterwards (checking every operation costs 5–8×,
//! DESIGN.md); in debug builds the fixed-width types panic on overflow, which would reveal a
//! wrong bound. Generic code is monomorphised per width ([`Width::run`]): the choice is made
//! once per computation, never per operation.
//!
//! | width | type | magnitude held |
//! |---|---|---|
//! | [`Width::I64`] | `i64` | `< 2^63` |
//! | [`Width::I128`] | `i128` | `< 2^127` |
//! | [`Width::I256`] | [`I256`] (`ethnum`) | `< 2^255` |
//! | [`Width::Big`] | `BigInt` | unbounded |
//!
//! The parts:
//! - [`Int`], [`Width`], [`IntTask`]: the type family and the width choice (this file);
//! - [`gcd`]: the one gcd (binary on machine words, Lehmer on big integers);
//! - [`vec`](mod@vec): the one set of vector helpers (cross, dot, det, primitive, …) over [`Int`];
//! - [`bounds`]: every proven bit bound of the crate, with its derivation;
//! - [`filter`]: the one "approximate → certain? → exact" wrapper (CGAL's
//!   `Filtered_predicate`, spade's `math.rs`), used by every filtered predicate.
//!
//! Fraction-free algorithms (Bareiss elimination, the integer simplex, the enumeration of
//! flats) are generic over [`Int`] too: their bound is Hadamard's inequality on the rows
//! ([`minor_bits`]).

pub mod bounds;
pub mod filter;
pub mod gcd;
pub mod stats;
pub mod vec;

pub use bounds::{minor_bits, norms_sq};
pub use ethnum::I256;
pub use gcd::{gcd_big, lcm_big, ratio_big};
pub use vec::V3;

use crate::exact::Sign;
use crate::exact::row_kernel::{Classes, FxHasher, RowNum};
use gcd::{gcd_u64, gcd_u128, gcd_u256};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::hash::{Hash, Hasher};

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
    /// `self · o`, `None` when the product leaves the width (never for `BigInt`).
    fn checked_mul(&self, o: &Self) -> Option<Self>;
    /// `self − o`, `None` when the difference leaves the width (never for `BigInt`).
    fn checked_sub(&self, o: &Self) -> Option<Self>;
    /// The value as `i128`, `None` when it does not fit.
    fn try_i128(&self) -> Option<i128>;
    /// The value of an `i128`, `None` when it does not fit.
    fn try_from_i128(v: i128) -> Option<Self>;
    /// The value clamped to the `i64` range (for bounding boxes of spatial indexes).
    fn to_i64_saturating(&self) -> i64 {
        match self.try_i128() {
            Some(v) => v.clamp(i64::MIN as i128, i64::MAX as i128) as i64,
            None if self.sign().is_negative() => i64::MIN,
            None => i64::MAX,
        }
    }
    /// The same value in another width (which must hold it).
    fn convert<Q: Int>(&self) -> Q {
        match self.try_i128().and_then(Q::try_from_i128) {
            Some(v) => v,
            None => Q::from_bigint(&self.to_bigint()).expect("the target width holds the value"),
        }
    }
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
    /// use apart::exact::num::Width;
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
                Sign::of(self)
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
            // always: a call per update (its `I256` products do not inline by themselves)
            // costs a quarter more instructions in a 6×6 elimination (callgrind, det6/i256)
            #[inline(always)]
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
    fn checked_mul(&self, o: &Self) -> Option<Self> {
        i64::checked_mul(*self, *o)
    }
    #[inline]
    fn checked_sub(&self, o: &Self) -> Option<Self> {
        i64::checked_sub(*self, *o)
    }
    #[inline]
    fn try_i128(&self) -> Option<i128> {
        Some(*self as i128)
    }
    #[inline]
    fn try_from_i128(v: i128) -> Option<Self> {
        i64::try_from(v).ok()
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
    fn checked_mul(&self, o: &Self) -> Option<Self> {
        i128::checked_mul(*self, *o)
    }
    #[inline]
    fn checked_sub(&self, o: &Self) -> Option<Self> {
        i128::checked_sub(*self, *o)
    }
    #[inline]
    fn try_i128(&self) -> Option<i128> {
        Some(*self)
    }
    #[inline]
    fn try_from_i128(v: i128) -> Option<Self> {
        Some(v)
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
    fn checked_mul(&self, o: &Self) -> Option<Self> {
        I256::checked_mul(*self, *o)
    }
    #[inline]
    fn checked_sub(&self, o: &Self) -> Option<Self> {
        I256::checked_sub(*self, *o)
    }
    #[inline]
    fn try_i128(&self) -> Option<i128> {
        i128::try_from(*self).ok()
    }
    #[inline]
    fn try_from_i128(v: i128) -> Option<Self> {
        Some(I256::from(v))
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
    fn checked_mul(&self, o: &Self) -> Option<Self> {
        Some(self * o)
    }
    fn checked_sub(&self, o: &Self) -> Option<Self> {
        Some(self - o)
    }
    fn try_i128(&self) -> Option<i128> {
        ToPrimitive::to_i128(self)
    }
    fn try_from_i128(v: i128) -> Option<Self> {
        Some(BigInt::from(v))
    }
    fn bits(&self) -> u64 {
        BigInt::bits(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_integer::Integer;

    /// The fast paths of the exact divisions keep the quotients that overflow the narrower
    /// type (`i64::MIN / -1` panicked on a planar model with a coordinate of 2^63, fuzz).
    #[test]
    fn narrow_fast_paths_do_not_overflow() {
        assert_eq!(div_i128(i64::MIN as i128, -1), 1i128 << 63);
        assert_eq!(div_i128(-6, 3), -2);
        let m = I256::from(i128::MIN);
        assert_eq!(div_i256(m, I256::from(-1i128)), -m);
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
}
