//! The sign type every predicate returns.

use std::cmp::Ordering;
use std::ops::{Mul, Neg};

/// The sign of an exactly evaluated quantity.
///
/// Every predicate in `apart` returns a `Sign` (or an [`Ordering`]), never a
/// raw number, and documents what `Positive` means for it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Sign {
    /// Strictly below zero.
    Negative = -1,
    /// Exactly zero (a degenerate configuration).
    Zero = 0,
    /// Strictly above zero.
    Positive = 1,
}

impl Sign {
    /// The sign of an ordering (`Less` is `Negative`).
    pub fn from_ordering(o: Ordering) -> Sign {
        match o {
            Ordering::Less => Sign::Negative,
            Ordering::Equal => Sign::Zero,
            Ordering::Greater => Sign::Positive,
        }
    }

    /// The sign of `x` compared with zero (`T::default()`): the one sign function of the
    /// crate, for every integer width and for `f64` (a NaN is `Zero`).
    #[inline]
    pub fn of<T: PartialOrd + Default>(x: &T) -> Sign {
        match x.partial_cmp(&T::default()) {
            Some(o) => Sign::from_ordering(o),
            None => Sign::Zero,
        }
    }

    /// `true` for `Positive`.
    #[inline]
    pub fn is_positive(self) -> bool {
        self == Sign::Positive
    }

    /// `true` for `Negative`.
    #[inline]
    pub fn is_negative(self) -> bool {
        self == Sign::Negative
    }

    /// `true` for `Zero`.
    #[inline]
    pub fn is_zero(self) -> bool {
        self == Sign::Zero
    }

    /// The sign as an integer in {-1, 0, 1}.
    #[inline]
    pub fn to_i32(self) -> i32 {
        self as i32
    }

    /// The ordering with the same meaning (`Negative` is `Less`).
    #[inline]
    pub fn to_ordering(self) -> Ordering {
        match self {
            Sign::Negative => Ordering::Less,
            Sign::Zero => Ordering::Equal,
            Sign::Positive => Ordering::Greater,
        }
    }
}

impl Neg for Sign {
    type Output = Sign;
    fn neg(self) -> Sign {
        match self {
            Sign::Negative => Sign::Positive,
            Sign::Zero => Sign::Zero,
            Sign::Positive => Sign::Negative,
        }
    }
}

impl Mul for Sign {
    type Output = Sign;
    fn mul(self, other: Sign) -> Sign {
        match (self, other) {
            (Sign::Zero, _) | (_, Sign::Zero) => Sign::Zero,
            (a, b) if a == b => Sign::Positive,
            _ => Sign::Negative,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_algebra() {
        assert_eq!(Sign::of(&-5i128), Sign::Negative);
        assert_eq!(Sign::of(&f64::NAN), Sign::Zero);
        assert_eq!(Sign::of(&0i64), Sign::Zero);
        assert_eq!(-Sign::Positive, Sign::Negative);
        assert_eq!(Sign::Negative * Sign::Negative, Sign::Positive);
        assert_eq!(Sign::Negative * Sign::Zero, Sign::Zero);
        assert_eq!(Sign::Positive * Sign::Negative, Sign::Negative);
        assert_eq!(Sign::Negative.to_i32(), -1);
    }
}
