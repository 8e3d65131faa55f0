//! Exact numbers of the planar motion planner: integer types, rational points in
//! homogeneous coordinates, supporting lines, and the few predicates the planner needs.
//!
//! Every C-obstacle vertex is an integer point with `|coordinate| < 2^b`. Every other
//! point the planner creates is a point of an obstacle edge at a rational parameter
//! `t = num/den` whose numerator and denominator are cross or dot products of edge
//! vectors (`|num| ≤ den < 2^(2b+3)`), stored reduced as `(X, Y, W)` with `W > 0`,
//! `|X|, |Y| < 2^(3b+5)`, `W < 2^(2b+3)`. Constructions (cross and dot products of edge
//! vectors, `u·den + num·d`) stay below `2^(3b+5)`. The predicates and their largest
//! intermediate:
//!
//! | predicate | largest value |
//! |---|---|
//! | compare two parameters `α₁/β₁`, `α₂/β₂` | `2^(4b+6)` |
//! | lexicographic order of two points (`X₁W₂` vs `X₂W₁`) | `2^(5b+9)` |
//! | side of a point w.r.t. a supporting line (`d.x·Y − d.y·X − c·W`) | `2^(4b+8)` |
//! | order of two directions (cross product) | `2^(2b+3)` |
//!
//! Hence two regimes on `i128`, the widening chain of the design notes:
//! - `b ≤ 23`: every predicate is below `2^124` — no overflow is possible;
//! - `b ≤` [`I128_MAX_BITS`] `= 40`: every stored number and every construction fits
//!   (`3·40 + 5 = 125`); the three predicates above are evaluated with overflow detection
//!   (`checked_mul`/`checked_sub`) and recomputed on `BigInt` when `i128` overflows
//!   ([`PInt::cmp_prod`], [`PInt::sign_prod3`]) — exact either way.
//!
//! Beyond 40 bits the planner stores and computes on `BigInt`. The same generic code
//! serves both types ([`PInt`]); debug builds trap any unchecked overflow.

use crate::exact::Sign;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{Signed, ToPrimitive};
use std::cmp::Ordering;
use std::fmt::Debug;
use std::hash::Hash;

/// Largest bit size of obstacle coordinates for which the planner stores `i128`.
pub const I128_MAX_BITS: u64 = 40;

/// The integer types the planner computes in: `i128` (bounded inputs) and `BigInt`.
pub trait PInt:
    Clone + Debug + PartialEq + Eq + Hash + Ord + Send + Sync + Integer + Signed + From<i64> + 'static
{
    /// The exact value as a big integer.
    fn to_big(&self) -> BigInt;
    /// The value of a big integer, if it fits.
    fn from_big(b: &BigInt) -> Option<Self>;
    /// A saturating `i64` (for bounding boxes of the spatial index).
    fn to_i64_sat(&self) -> i64;
    /// The value as `i128`, if it fits.
    fn to_i128(&self) -> Option<i128>;
    /// An `i128` value.
    fn from_i128(v: i128) -> Self;
    /// `a·b` compared with `c·d`, exactly.
    fn cmp_prod(a: &Self, b: &Self, c: &Self, d: &Self) -> Ordering;
    /// The sign of `a·b − c·d − e·f`, exactly.
    fn sign_prod3(a: &Self, b: &Self, c: &Self, d: &Self, e: &Self, f: &Self) -> Sign;
    /// The same value in another planner integer type (which must hold it).
    fn convert<Q: PInt>(&self) -> Q {
        match self.to_i128() {
            Some(v) => Q::from_i128(v),
            None => Q::from_big(&self.to_big()).expect("the target type holds the value"),
        }
    }
}

impl PInt for i128 {
    fn to_big(&self) -> BigInt {
        BigInt::from(*self)
    }
    fn from_big(b: &BigInt) -> Option<i128> {
        ToPrimitive::to_i128(b)
    }
    fn to_i64_sat(&self) -> i64 {
        (*self).clamp(i64::MIN as i128, i64::MAX as i128) as i64
    }
    fn to_i128(&self) -> Option<i128> {
        Some(*self)
    }
    fn from_i128(v: i128) -> i128 {
        v
    }
    #[inline]
    fn cmp_prod(a: &i128, b: &i128, c: &i128, d: &i128) -> Ordering {
        match (a.checked_mul(*b), c.checked_mul(*d)) {
            (Some(l), Some(r)) => l.cmp(&r),
            _ => (BigInt::from(*a) * b).cmp(&(BigInt::from(*c) * d)),
        }
    }
    #[inline]
    fn sign_prod3(a: &i128, b: &i128, c: &i128, d: &i128, e: &i128, f: &i128) -> Sign {
        let v = a
            .checked_mul(*b)
            .zip(c.checked_mul(*d))
            .zip(e.checked_mul(*f))
            .and_then(|((x, y), z)| x.checked_sub(y)?.checked_sub(z));
        match v {
            Some(v) => Sign::of_i128(v),
            None => {
                let big = |x: &i128| BigInt::from(*x);
                sign_of(&(big(a) * b - big(c) * d - big(e) * f))
            }
        }
    }
}

impl PInt for BigInt {
    fn to_big(&self) -> BigInt {
        self.clone()
    }
    fn from_big(b: &BigInt) -> Option<BigInt> {
        Some(b.clone())
    }
    fn to_i64_sat(&self) -> i64 {
        self.to_i64().unwrap_or(if self.is_negative() {
            i64::MIN
        } else {
            i64::MAX
        })
    }
    fn to_i128(&self) -> Option<i128> {
        ToPrimitive::to_i128(self)
    }
    fn from_i128(v: i128) -> BigInt {
        BigInt::from(v)
    }
    fn cmp_prod(a: &BigInt, b: &BigInt, c: &BigInt, d: &BigInt) -> Ordering {
        (a * b).cmp(&(c * d))
    }
    fn sign_prod3(a: &BigInt, b: &BigInt, c: &BigInt, d: &BigInt, e: &BigInt, f: &BigInt) -> Sign {
        sign_of(&(a * b - c * d - e * f))
    }
}

#[inline]
pub(crate) fn mul<T: PInt>(a: &T, b: &T) -> T {
    a.clone() * b.clone()
}

#[inline]
pub(crate) fn sign_of<T: PInt>(a: &T) -> Sign {
    if a.is_positive() {
        Sign::Positive
    } else if a.is_negative() {
        Sign::Negative
    } else {
        Sign::Zero
    }
}

/// `u × v`.
#[inline]
pub(crate) fn cross<T: PInt>(u: &[T; 2], v: &[T; 2]) -> T {
    mul(&u[0], &v[1]) - mul(&u[1], &v[0])
}

/// `u · v`.
#[inline]
pub(crate) fn dot<T: PInt>(u: &[T; 2], v: &[T; 2]) -> T {
    mul(&u[0], &v[0]) + mul(&u[1], &v[1])
}

#[inline]
pub(crate) fn sub2<T: PInt>(a: &[T; 2], b: &[T; 2]) -> [T; 2] {
    [a[0].clone() - b[0].clone(), a[1].clone() - b[1].clone()]
}

/// A rational point `(x/w, y/w)` with `w > 0` and `gcd(x, y, w) = 1` (so equal points have
/// equal representations and hash alike).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct HPoint<T> {
    /// Numerator of x.
    pub x: T,
    /// Numerator of y.
    pub y: T,
    /// The common denominator, positive.
    pub w: T,
}

impl<T: PInt> HPoint<T> {
    /// An integer point.
    #[cfg(test)]
    pub fn int(p: &[T; 2]) -> HPoint<T> {
        HPoint {
            x: p[0].clone(),
            y: p[1].clone(),
            w: T::one(),
        }
    }

    /// The reduced point `(x/w, y/w)`, `w ≠ 0`.
    pub fn new(x: T, y: T, w: T) -> HPoint<T> {
        let (x, y, w) = if w.is_negative() {
            (-x, -y, -w)
        } else {
            (x, y, w)
        };
        let g = x.gcd(&y).gcd(&w);
        if g.is_one() || g.is_zero() {
            HPoint { x, y, w }
        } else {
            HPoint {
                x: x / g.clone(),
                y: y / g.clone(),
                w: w / g,
            }
        }
    }

    /// The point `u + (num/den)(v − u)` of the segment `u v` (`den > 0`).
    pub fn on_segment(u: &[T; 2], v: &[T; 2], num: &T, den: &T) -> HPoint<T> {
        let d = sub2(v, u);
        HPoint::new(
            mul(&u[0], den) + mul(num, &d[0]),
            mul(&u[1], den) + mul(num, &d[1]),
            den.clone(),
        )
    }

    /// Lexicographic order (x, then y).
    pub fn cmp_lex(&self, o: &HPoint<T>) -> Ordering {
        self.cmp_x(o)
            .then_with(|| T::cmp_prod(&self.y, &o.w, &o.y, &self.w))
    }

    /// Order of the x-coordinates.
    pub fn cmp_x(&self, o: &HPoint<T>) -> Ordering {
        T::cmp_prod(&self.x, &o.w, &o.x, &self.w)
    }

    /// The same point in big integers.
    pub fn to_big(&self) -> HPoint<BigInt> {
        self.convert()
    }

    /// The same point in another planner integer type.
    pub fn convert<Q: PInt>(&self) -> HPoint<Q> {
        HPoint {
            x: self.x.convert(),
            y: self.y.convert(),
            w: self.w.convert(),
        }
    }
}

/// A supporting line `{p : d × p = c}` with a primitive direction `d` oriented
/// canonically (`d.x > 0`, or `d.x = 0` and `d.y > 0`): along `d`, points increase in the
/// lexicographic order, and "left of `d`" is above (west for vertical lines).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Line<T> {
    /// Primitive canonical direction.
    pub d: [T; 2],
    /// `d × p` for every point `p` of the line.
    pub c: T,
}

impl<T: PInt> Line<T> {
    /// The line through two distinct integer points, and whether `a → b` runs against the
    /// canonical direction.
    pub fn through(a: &[T; 2], b: &[T; 2]) -> (Line<T>, bool) {
        let d0 = sub2(b, a);
        let g = d0[0].gcd(&d0[1]);
        let mut d = [d0[0].clone() / g.clone(), d0[1].clone() / g];
        let reversed = d[0].is_negative() || (d[0].is_zero() && d[1].is_negative());
        if reversed {
            d = [-d[0].clone(), -d[1].clone()];
        }
        let c = cross(&d, a);
        (Line { d, c }, reversed)
    }

    /// Whether the line is vertical.
    pub fn is_vertical(&self) -> bool {
        self.d[0].is_zero()
    }

    /// Side of a point: positive on the left of `d` (above, or west for vertical lines).
    pub fn side(&self, p: &HPoint<T>) -> Sign {
        T::sign_prod3(&self.d[0], &p.y, &self.d[1], &p.x, &self.c, &p.w)
    }

    /// The line in big integers.
    pub fn to_big(&self) -> Line<BigInt> {
        self.convert()
    }

    /// The line in another planner integer type.
    pub fn convert<Q: PInt>(&self) -> Line<Q> {
        Line {
            d: [self.d[0].convert(), self.d[1].convert()],
            c: self.c.convert(),
        }
    }
}

/// A rational parameter `num/den` with `den > 0`, not reduced: compare with [`Ord`] (two
/// representations of one value are `Equal`), never with `==` on the fields.
#[derive(Clone, Debug)]
pub struct Param<T> {
    /// Numerator.
    pub num: T,
    /// Denominator, positive.
    pub den: T,
}

impl<T: PInt> Param<T> {
    /// `num/den` for `den ≠ 0`.
    pub fn new(num: T, den: T) -> Param<T> {
        if den.is_negative() {
            Param {
                num: -num,
                den: -den,
            }
        } else {
            Param { num, den }
        }
    }
    /// An integer.
    pub fn int(v: i64) -> Param<T> {
        Param {
            num: T::from(v),
            den: T::one(),
        }
    }
}

impl<T: PInt> PartialEq for Param<T> {
    fn eq(&self, o: &Param<T>) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}

impl<T: PInt> Eq for Param<T> {}

impl<T: PInt> PartialOrd for Param<T> {
    fn partial_cmp(&self, o: &Param<T>) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl<T: PInt> Ord for Param<T> {
    fn cmp(&self, o: &Param<T>) -> Ordering {
        T::cmp_prod(&self.num, &o.den, &o.num, &self.den)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reduced_points_hash_alike() {
        let a: HPoint<i128> = HPoint::new(4, -6, 2);
        let b: HPoint<i128> = HPoint::new(-2, 3, -1);
        assert_eq!(a, b);
        assert_eq!(a, HPoint::int(&[2, -3]));
        let p: HPoint<i128> = HPoint::on_segment(&[0, 0], &[4, 2], &1, &2);
        assert_eq!(p, HPoint::int(&[2, 1]));
    }

    #[test]
    fn lines_and_sides() {
        let (l, rev) = Line::<i128>::through(&[4, 2], &[0, 0]);
        assert!(rev);
        assert_eq!(l.d, [2, 1]);
        assert_eq!(l.side(&HPoint::int(&[0, 1])), Sign::Positive);
        assert_eq!(l.side(&HPoint::new(1, 1, 2)), Sign::Positive);
        assert_eq!(l.side(&HPoint::new(2, 1, 4)), Sign::Zero);
        let (v, _) = Line::<BigInt>::through(&[3.into(), 5.into()], &[3.into(), 1.into()]);
        assert!(v.is_vertical());
        assert_eq!(v.side(&HPoint::int(&[2.into(), 0.into()])), Sign::Positive);
        assert!(Param::<i128>::new(1, -3) < Param::int(0));
    }

    #[test]
    fn overflowing_predicates_fall_back_to_big_integers() {
        let big = 1i128 << 100;
        // (2^100 + 1)·2^100 vs 2^100·(2^100 + 1) − tie; then one more
        assert_eq!(
            i128::cmp_prod(&(big + 1), &big, &big, &(big + 1)),
            Ordering::Equal
        );
        assert_eq!(
            i128::cmp_prod(&(big + 2), &big, &big, &(big + 1)),
            Ordering::Greater
        );
        assert_eq!(
            i128::sign_prod3(&big, &big, &big, &(big - 1), &1, &big),
            Sign::Zero
        );
        let p: HPoint<i128> = HPoint::new(big + 1, 0, big);
        let q: HPoint<i128> = HPoint::new(1, 0, 1);
        assert_eq!(p.cmp_x(&q), Ordering::Greater);
    }
}
