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
//! Hence two regimes on `i128` (the bounds [`MOTION_UNCHECKED_BITS`] and
//! [`MOTION_I128_BITS`] of the one table, [`crate::exact::num::bounds`]):
//! - `b ≤ 23`: every predicate is below `2^124` — no overflow is possible;
//! - `b ≤ 40`: every stored number and every construction fits (`3·40 + 5 = 125`); the three
//!   predicates above are evaluated with overflow detection and recomputed on `BigInt` when
//!   `i128` overflows ([`vec::cmp_prod`], [`vec::sign_prod3`], the number layer's filter) —
//!   exact either way.
//!
//! Beyond 40 bits the planner stores and computes on `BigInt`. The same generic code
//! serves both widths ([`Int`]); debug builds trap any unchecked overflow.
//!
//! [`MOTION_UNCHECKED_BITS`]: crate::exact::num::bounds::MOTION_UNCHECKED_BITS
//! [`MOTION_I128_BITS`]: crate::exact::num::bounds::MOTION_I128_BITS

use crate::exact::Sign;
pub(crate) use crate::exact::num::vec::{cross2 as cross, dot2 as dot, sub2};
use crate::exact::num::{Int, vec};
use num_bigint::BigInt;
use std::cmp::Ordering;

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

impl<T: Int> HPoint<T> {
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
        let [x, y, w] = if w.sign().is_negative() {
            [x.neg(), y.neg(), w.neg()]
        } else {
            [x, y, w]
        };
        let [x, y, w] = vec::primitive([x, y, w]);
        HPoint { x, y, w }
    }

    /// The point `u + (num/den)(v − u)` of the segment `u v` (`den > 0`).
    pub fn on_segment(u: &[T; 2], v: &[T; 2], num: &T, den: &T) -> HPoint<T> {
        let d = sub2(v, u);
        HPoint::new(
            u[0].mul(den).add(&num.mul(&d[0])),
            u[1].mul(den).add(&num.mul(&d[1])),
            den.clone(),
        )
    }

    /// Lexicographic order (x, then y).
    pub fn cmp_lex(&self, o: &HPoint<T>) -> Ordering {
        self.cmp_x(o)
            .then_with(|| vec::cmp_prod(&self.y, &o.w, &o.y, &self.w))
    }

    /// Order of the x-coordinates.
    pub fn cmp_x(&self, o: &HPoint<T>) -> Ordering {
        vec::cmp_prod(&self.x, &o.w, &o.x, &self.w)
    }

    /// The same point in big integers.
    pub fn to_big(&self) -> HPoint<BigInt> {
        self.convert()
    }

    /// The same point in another planner integer type.
    pub fn convert<Q: Int>(&self) -> HPoint<Q> {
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

impl<T: Int> Line<T> {
    /// The line through two distinct integer points, and whether `a → b` runs against the
    /// canonical direction.
    pub fn through(a: &[T; 2], b: &[T; 2]) -> (Line<T>, bool) {
        let mut d = vec::primitive(sub2(b, a));
        let reversed =
            d[0].sign().is_negative() || (d[0].sign().is_zero() && d[1].sign().is_negative());
        if reversed {
            d = [d[0].neg(), d[1].neg()];
        }
        let c = cross(&d, a);
        (Line { d, c }, reversed)
    }

    /// Whether the line is vertical.
    pub fn is_vertical(&self) -> bool {
        self.d[0].sign().is_zero()
    }

    /// Side of a point: positive on the left of `d` (above, or west for vertical lines).
    pub fn side(&self, p: &HPoint<T>) -> Sign {
        vec::sign_prod3(&self.d[0], &p.y, &self.d[1], &p.x, &self.c, &p.w)
    }

    /// The line in big integers.
    pub fn to_big(&self) -> Line<BigInt> {
        self.convert()
    }

    /// The line in another planner integer type.
    pub fn convert<Q: Int>(&self) -> Line<Q> {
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

impl<T: Int> Param<T> {
    /// `num/den` for `den ≠ 0`.
    pub fn new(num: T, den: T) -> Param<T> {
        if den.sign().is_negative() {
            Param {
                num: num.neg(),
                den: den.neg(),
            }
        } else {
            Param { num, den }
        }
    }
    /// An integer.
    pub fn int(v: i64) -> Param<T> {
        Param {
            num: T::from_i64(v),
            den: T::one(),
        }
    }
}

impl<T: Int> PartialEq for Param<T> {
    fn eq(&self, o: &Param<T>) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}

impl<T: Int> Eq for Param<T> {}

impl<T: Int> PartialOrd for Param<T> {
    fn partial_cmp(&self, o: &Param<T>) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl<T: Int> Ord for Param<T> {
    fn cmp(&self, o: &Param<T>) -> Ordering {
        vec::cmp_prod(&self.num, &o.den, &o.num, &self.den)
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
        let p: HPoint<i128> = HPoint::new(big + 1, 0, big);
        let q: HPoint<i128> = HPoint::new(1, 0, 1);
        assert_eq!(p.cmp_x(&q), Ordering::Greater);
    }
}
