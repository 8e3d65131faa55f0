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
//!
//! Bound: the lcm of many large denominators grows with their product (60 vertices with
//! 400-digit denominators give an 80,000-bit grid, on which every predicate crawls), so
//! the readers build the grid with [`Grid::common_bounded`], which refuses, checking after
//! every lcm step (it never computes an lcm much beyond the limit), a grid whose
//! denominator or whose largest coordinate needs more than [`max_grid_bits`] bits (default
//! [`DEFAULT_MAX_GRID_BITS`], raised with the command line's `--max-grid-bits`).

use super::format_rational;
use super::text::quote;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::One;
use std::fmt;
use std::sync::atomic::{AtomicU64, Ordering};

/// Default of [`max_grid_bits`]: grid coordinates of up to 4096 bits (1233 decimal digits).
/// Predicates on such coordinates cost microseconds each, so every subcommand still answers
/// on the fixtures' sizes within seconds; the machine-integer kernel needs below 60 bits.
pub const DEFAULT_MAX_GRID_BITS: u64 = 4096;

static MAX_GRID_BITS: AtomicU64 = AtomicU64::new(DEFAULT_MAX_GRID_BITS);

/// The largest bit size the readers accept for a model's common denominator and for each
/// of its grid coordinates ([`Grid::common_bounded`]).
pub fn max_grid_bits() -> u64 {
    MAX_GRID_BITS.load(Ordering::Relaxed)
}

/// Sets [`max_grid_bits`] for the whole process (the command line's `--max-grid-bits`; at
/// least 1).
pub fn set_max_grid_bits(bits: u64) {
    MAX_GRID_BITS.store(bits.max(1), Ordering::Relaxed);
}

/// A common grid beyond the limit of [`Grid::common_bounded`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum GridTooLarge {
    /// The lcm of the denominators needs more bits than the limit.
    Denominator {
        /// Bits of the lcm when the limit was crossed (a lower bound on the whole lcm).
        bits: u64,
        /// The limit.
        limit: u64,
    },
    /// A coordinate times the common denominator needs more bits than the limit.
    Coordinate {
        /// The coordinate (exact, as `p/q`).
        value: String,
        /// Bits of its grid integer (within one bit).
        bits: u64,
        /// Bits of the common denominator.
        denominator_bits: u64,
        /// The limit.
        limit: u64,
    },
}

impl fmt::Display for GridTooLarge {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GridTooLarge::Denominator { bits, limit } => write!(
                f,
                "the common denominator of the coordinates (the lcm of their denominators) needs at least {bits} bits, more than the limit of {limit} (raise it with --max-grid-bits)"
            ),
            GridTooLarge::Coordinate {
                value,
                bits,
                denominator_bits,
                limit,
            } => write!(
                f,
                "the coordinate {} needs about {bits} bits on the common grid (denominator of {denominator_bits} bits), more than the limit of {limit} (raise it with --max-grid-bits)",
                quote(value)
            ),
        }
    }
}

impl std::error::Error for GridTooLarge {}

/// A rational point of R^N (`N = 2` by default): the one type of exact input and output
/// points, planar ([`crate::geom2::RatPoint`], [`crate::motion::RatPoint2`]) and spatial
/// ([`crate::geom3::RatPoint3`]).
pub type RatPoint<const N: usize = 2> = [BigRational; N];

/// The grid of a model and its size bound: what [`Assembly2::new`](crate::geom2::Assembly2::new)
/// and [`Assembly3::new`](crate::geom3::Assembly3::new) share. The bound picks the exact
/// kernel's coordinate width through the kernel table
/// ([`KernelChoice::resolve`](crate::exact::KernelChoice::resolve), [`with_exact_kernel!`](crate::with_exact_kernel)).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelGrid {
    /// The common grid of every coordinate of the model.
    pub grid: Grid,
    /// Bits of the largest grid coordinate.
    pub max_bits: u64,
}

impl ModelGrid {
    /// The common grid of a model's coordinates and the bits of its largest grid coordinate.
    ///
    /// ```
    /// use apart::exact::{ModelGrid, parse_rational};
    /// let xs = ["1/2", "0.25", "3"].map(|s| parse_rational(s).unwrap());
    /// let m = ModelGrid::of(xs.iter());
    /// assert_eq!((m.grid.denominator.clone(), m.max_bits), (4.into(), 4)); // 3 is 12 on the grid
    /// assert!(m.fits_exact_i64());
    /// ```
    pub fn of<'a, I>(values: I) -> ModelGrid
    where
        I: IntoIterator<Item = &'a BigRational>,
        I::IntoIter: Clone,
    {
        let values = values.into_iter();
        let grid = Grid::common(values.clone());
        let max_bits = values.map(|x| bits(&grid.scale(x))).max().unwrap_or(0);
        ModelGrid { grid, max_bits }
    }

    /// Whether the grid fits the exact kernel on machine integers ([`Exact`](crate::exact::Exact)).
    pub fn fits_exact_i64(&self) -> bool {
        fits_exact_i64(self.max_bits)
    }
}

/// Whether a model whose largest grid coordinate has `max_bits` bits fits the exact kernel
/// on machine integers: below [`EXACT_I64_BITS`](crate::exact::EXACT_I64_BITS) bits (the
/// table of bounds, [`crate::exact::num::bounds`]).
pub fn fits_exact_i64(max_bits: u64) -> bool {
    max_bits < crate::exact::num::bounds::EXACT_I64_BITS
}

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
                d = crate::exact::num::lcm_big(&d, v.denom());
            }
        }
        Grid { denominator: d }
    }

    /// The grid of a set of rationals, refused when its denominator or one of its grid
    /// coordinates needs more than `max_bits` bits.
    ///
    /// The lcm is checked after every step, so no lcm much larger than `2^max_bits` times
    /// one denominator is ever computed; a coordinate's grid size is estimated from bit
    /// sizes (exact within one bit; computed exactly only on the border).
    /// Complexity: one lcm per distinct denominator, `O(1)` big-number operations per value.
    ///
    /// ```
    /// use apart::exact::{Grid, GridTooLarge, parse_rational};
    /// let xs = ["1/3", "1/5", "7/9"].map(|s| parse_rational(s).unwrap());
    /// assert_eq!(Grid::common_bounded(xs.iter(), 64).unwrap().denominator, 45.into());
    /// assert!(matches!(Grid::common_bounded(xs.iter(), 5), Err(GridTooLarge::Denominator { .. })));
    /// let big = [parse_rational("1e30").unwrap(), parse_rational("1/7").unwrap()];
    /// assert!(matches!(Grid::common_bounded(big.iter(), 64), Err(GridTooLarge::Coordinate { .. })));
    /// ```
    pub fn common_bounded<'a, I>(values: I, max_bits: u64) -> Result<Grid, GridTooLarge>
    where
        I: IntoIterator<Item = &'a BigRational>,
        I::IntoIter: Clone,
    {
        let values = values.into_iter();
        let mut d = BigInt::one();
        for v in values.clone() {
            let q = v.denom();
            if q.is_one() || (&d % q).bits() == 0 {
                continue;
            }
            d = crate::exact::num::lcm_big(&d, q);
            if d.bits() > max_bits {
                return Err(GridTooLarge::Denominator {
                    bits: d.bits(),
                    limit: max_bits,
                });
            }
        }
        let bd = d.bits();
        for v in values {
            let (bn, bq) = (v.numer().bits(), v.denom().bits());
            if bn == 0 {
                continue;
            }
            // |n·(d/q)| has bn + bits(d/q) − 1 or bn + bits(d/q) bits, and bits(d/q) is
            // bd − bq or bd − bq + 1
            let upper = bn + bd + 1 - bq;
            if upper <= max_bits {
                continue;
            }
            let bits = if upper > max_bits + 2 {
                upper - 1
            } else {
                (v.numer() * (&d / v.denom())).bits()
            };
            if bits > max_bits {
                return Err(GridTooLarge::Coordinate {
                    value: format_rational(v),
                    bits,
                    denominator_bits: bd,
                    limit: max_bits,
                });
            }
        }
        Ok(Grid { denominator: d })
    }

    /// The grid integer of `x` (exact: `D` is a multiple of `x`'s denominator).
    pub fn scale(&self, x: &BigRational) -> BigInt {
        // the common cases without a division (or a product): integer coordinates, a grid of 1
        match (x.denom().is_one(), self.denominator.is_one()) {
            (true, true) => x.numer().clone(),
            (true, false) => x.numer() * &self.denominator,
            _ => x.numer() * (&self.denominator / x.denom()),
        }
    }

    /// The rational a grid integer stands for.
    pub fn unscale(&self, x: &BigInt) -> BigRational {
        BigRational::new(x.clone(), self.denominator.clone())
    }
}

/// Number of bits of `|x|` (0 for 0).
pub fn bits(x: &BigInt) -> u64 {
    x.bits() // of the magnitude: no copy of |x|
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

    #[test]
    fn bounded_grids() {
        let q = |s: &str| parse_rational(s).unwrap();
        // the same grid as `common` within the limit
        let xs: Vec<BigRational> = ["1/6", "1/4", "7", "-0.1", "5/12"].map(q).to_vec();
        assert_eq!(
            Grid::common_bounded(xs.iter(), 64).unwrap(),
            Grid::common(xs.iter())
        );
        // many coprime denominators: refused as soon as the lcm passes the limit
        let primes: Vec<BigRational> = (0..400u32)
            .map(|k| BigRational::new(1.into(), (2 * k + 1).into()))
            .collect();
        match Grid::common_bounded(primes.iter(), 256) {
            Err(GridTooLarge::Denominator { bits, limit }) => {
                assert!(bits > 256 && bits < 256 + 12 && limit == 256);
            }
            other => panic!("{other:?}"),
        }
        // a coordinate's grid integer: exact on the border
        let border = [q("255"), q("1/2")]; // 255·2 = 510: 9 bits
        assert!(Grid::common_bounded(border.iter(), 9).is_ok());
        assert!(matches!(
            Grid::common_bounded(border.iter(), 8),
            Err(GridTooLarge::Coordinate { bits: 9, .. })
        ));
        let e = Grid::common_bounded(border.iter(), 8)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("\"255\"") && e.contains("--max-grid-bits"),
            "{e}"
        );
        assert!(Grid::common_bounded(std::iter::empty(), 1).is_ok());
    }
}
