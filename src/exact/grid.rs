//! One common integer grid per model.
//!
//! Every coordinate of a model is a rational `x`; the model is put on the grid
//! `X = x · D` where `D` is the least common multiple of all denominators, so
//! every grid coordinate is an integer and every predicate is an integer
//! polynomial. Scaling by a positive constant keeps every orientation and every
//! direction, so answers on the grid are answers on the input. The size bound
//! (how many bits the largest grid coordinate has) is measured once, when the
//! model is built; it decides whether the model runs on the machine-integer
//! kernel ([`crate::exact::Exact`], `|X| < 2^60`) or on big integers
//! ([`crate::exact::ExactBig`]).

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed};

/// The common denominator of a model.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Grid {
    /// `D > 0`: grid coordinate = coordinate · D.
    pub denominator: BigInt,
}

impl Grid {
    /// The grid of a set of rationals: `D` = lcm of their denominators.
    ///
    /// ```
    /// use apart::exact::{Grid, parse_rational};
    /// let xs = ["1/2", "0.25", "3"].map(|s| parse_rational(s).unwrap());
    /// let g = Grid::common(xs.iter());
    /// assert_eq!(g.denominator, 4.into());
    /// assert_eq!(g.scale(&xs[0]), 2.into());
    /// ```
    pub fn common<'a>(values: impl IntoIterator<Item = &'a BigRational>) -> Grid {
        let mut d = BigInt::one();
        for v in values {
            if !v.denom().is_one() {
                d = d.lcm(v.denom());
            }
        }
        Grid { denominator: d }
    }

    /// The grid integer of `x` (exact: `D` is a multiple of `x`'s denominator).
    pub fn scale(&self, x: &BigRational) -> BigInt {
        x.numer() * (&self.denominator / x.denom())
    }

    /// The rational a grid integer stands for.
    pub fn unscale(&self, x: &BigInt) -> BigRational {
        BigRational::new(x.clone(), self.denominator.clone())
    }
}

/// Number of bits of `|x|` (0 for 0).
pub fn bits(x: &BigInt) -> u64 {
    x.abs().bits()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::parse_rational;

    #[test]
    fn lcm_of_denominators() {
        let xs: Vec<BigRational> = ["1/6", "1/4", "7", "-0.1"]
            .iter()
            .map(|s| parse_rational(s).unwrap())
            .collect();
        let g = Grid::common(xs.iter());
        assert_eq!(g.denominator, BigInt::from(60));
        for x in &xs {
            assert_eq!(g.unscale(&g.scale(x)), *x);
        }
        assert_eq!(bits(&BigInt::from(-8)), 4);
        assert_eq!(bits(&BigInt::from(0)), 0);
    }
}
