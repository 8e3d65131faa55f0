//! Exact rows of linear forms on R^d: the input of the linear algebra, the LP and
//! the hyperplane arrangements.
//!
//! A [`RowSet`] keeps every row twice: as the exact rationals it was given, and as
//! its primitive integer multiple (multiply by the lcm of the denominators, divide
//! by the gcd of the numerators). The integer row is a *positive* multiple of the
//! rational one, so the sign of every linear form, every determinant up to a
//! positive factor and every face of an arrangement is the same on both.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::fmt;

/// Why a set of rows is not valid.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RowError {
    /// The dimension is 0.
    ZeroDimension,
    /// A row does not have `dimension` entries.
    WrongLength {
        /// Index of the row (0-based, as in the input array).
        row: usize,
        /// Entries found.
        found: usize,
        /// The dimension.
        expected: usize,
    },
    /// A row's primitive integer multiple, or the lcm of its denominators, needs more bits
    /// than allowed ([`RowSet::new_bounded`]).
    TooManyBits {
        /// Index of the row (0-based).
        row: usize,
        /// Bits found (of the lcm when the limit was crossed, or of the largest entry).
        bits: u64,
        /// The limit.
        limit: u64,
    },
}

impl fmt::Display for RowError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RowError::ZeroDimension => write!(f, "the dimension must be at least 1"),
            RowError::WrongLength {
                row,
                found,
                expected,
            } => write!(
                f,
                "rows[{row}] has {found} entries, expected {expected} (the dimension)"
            ),
            RowError::TooManyBits { row, bits, limit } => write!(
                f,
                "rows[{row}] needs {bits} bits as an integer row (for the lcm of its denominators or an entry of its primitive multiple), more than the limit of {limit} (raise it with --max-row-bits)"
            ),
        }
    }
}

impl std::error::Error for RowError {}

/// Exact rows `a_i ∈ Q^d`, each standing for the linear form `x ↦ a_i · x`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RowSet {
    dimension: usize,
    rationals: Vec<Vec<BigRational>>,
    integers: Vec<Vec<BigInt>>,
    scales: Vec<BigRational>,
}

/// The shape [`RowSet::new`] and [`RowSet::new_bounded`] require: a dimension `d ≥ 1`, and
/// `d` entries in every row (the first row of another length is the error).
fn check_shape(dimension: usize, rows: &[Vec<BigRational>]) -> Result<(), RowError> {
    if dimension == 0 {
        return Err(RowError::ZeroDimension);
    }
    if let Some((row, r)) = rows.iter().enumerate().find(|(_, r)| r.len() != dimension) {
        return Err(RowError::WrongLength {
            row,
            found: r.len(),
            expected: dimension,
        });
    }
    Ok(())
}

impl RowSet {
    /// Rows from exact rationals.
    ///
    /// Arguments: the dimension `d ≥ 1` and the rows, each with `d` entries.
    /// Returns the row set, or the first row of the wrong length.
    /// Complexity: `O(m·d)` big-number operations.
    ///
    /// ```
    /// use apart::exact::{RowSet, parse_rational};
    /// let r = |s: &str| parse_rational(s).unwrap();
    /// let rows = RowSet::new(2, vec![vec![r("1/2"), r("-0.75")], vec![r("0"), r("0")]]).unwrap();
    /// assert_eq!(rows.integer(0), &[2.into(), (-3).into()]);
    /// assert_eq!(rows.integer(1), &[0.into(), 0.into()]);
    /// ```
    pub fn new(dimension: usize, rows: Vec<Vec<BigRational>>) -> Result<RowSet, RowError> {
        check_shape(dimension, &rows)?;
        let mut integers = Vec::with_capacity(rows.len());
        let mut scales = Vec::with_capacity(rows.len());
        for r in &rows {
            let (ints, scale) = primitive_row(r);
            integers.push(ints);
            scales.push(scale);
        }
        Ok(RowSet {
            dimension,
            rationals: rows,
            integers,
            scales,
        })
    }

    /// [`RowSet::new`], refusing a row whose primitive integer multiple, or the lcm of its
    /// denominators, needs more than `max_bits` bits; the lcm is checked after every step,
    /// so no number much beyond the limit is ever built.
    ///
    /// ```
    /// use apart::exact::{RowError, RowSet, parse_rational};
    /// let r = |s: &str| parse_rational(s).unwrap();
    /// assert!(RowSet::new_bounded(2, vec![vec![r("1/3"), r("1/5")]], 8).is_ok());
    /// assert!(matches!(
    ///     RowSet::new_bounded(2, vec![vec![r("1e-40"), r("1")]], 64),
    ///     Err(RowError::TooManyBits { row: 0, .. })
    /// ));
    /// ```
    pub fn new_bounded(
        dimension: usize,
        rows: Vec<Vec<BigRational>>,
        max_bits: u64,
    ) -> Result<RowSet, RowError> {
        check_shape(dimension, &rows)?;
        for (i, r) in rows.iter().enumerate() {
            if let Some(bits) = primitive_bits_beyond(r, max_bits) {
                return Err(RowError::TooManyBits {
                    row: i,
                    bits,
                    limit: max_bits,
                });
            }
        }
        RowSet::new(dimension, rows)
    }

    /// Bits of the numbers the exact flat search and eliminations on these rows may handle:
    /// `2·h + 1`, `h` Hadamard's bound on the `(d−1)`-minors of the integer rows (as
    /// [`crate::exact::RowTask::required_bits`] of the arrangement's search), and at least the
    /// bits of the largest entry.
    pub fn arithmetic_bits(&self) -> u64 {
        let entries = self.max_bits();
        if self.dimension < 2 {
            return entries;
        }
        let h = super::num::minor_bits(&super::num::norms_sq(&self.integers), self.dimension - 1);
        entries.max(2 * h + 1)
    }

    /// Rows from machine integers (a convenience for tests, fixtures and benches).
    pub fn from_i64(dimension: usize, rows: &[Vec<i64>]) -> Result<RowSet, RowError> {
        RowSet::new(
            dimension,
            rows.iter()
                .map(|r| {
                    r.iter()
                        .map(|&x| BigRational::from_integer(x.into()))
                        .collect()
                })
                .collect(),
        )
    }

    /// Rows from big integers.
    pub fn from_bigints(dimension: usize, rows: &[Vec<BigInt>]) -> Result<RowSet, RowError> {
        RowSet::new(
            dimension,
            rows.iter()
                .map(|r| {
                    r.iter()
                        .map(|x| BigRational::from_integer(x.clone()))
                        .collect()
                })
                .collect(),
        )
    }

    /// The dimension `d` of the space the rows act on.
    pub fn dimension(&self) -> usize {
        self.dimension
    }

    /// The number of rows.
    pub fn len(&self) -> usize {
        self.rationals.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.rationals.is_empty()
    }

    /// Row `i` as given.
    pub fn rational(&self, i: usize) -> &[BigRational] {
        &self.rationals[i]
    }

    /// All rows as given.
    pub fn rationals(&self) -> &[Vec<BigRational>] {
        &self.rationals
    }

    /// Row `i` as its primitive integer multiple (zero rows stay zero).
    pub fn integer(&self, i: usize) -> &[BigInt] {
        &self.integers[i]
    }

    /// All rows as primitive integer multiples.
    pub fn integers(&self) -> &[Vec<BigInt>] {
        &self.integers
    }

    /// `s_i > 0` with `integer(i) = s_i · rational(i)` (1 for zero rows).
    pub fn scales(&self) -> &[BigRational] {
        &self.scales
    }

    /// Whether row `i` is zero.
    pub fn is_zero_row(&self, i: usize) -> bool {
        self.integers[i].iter().all(Zero::is_zero)
    }

    /// The rows with the given indices, in that order.
    pub fn select(&self, indices: &[usize]) -> RowSet {
        RowSet {
            dimension: self.dimension,
            rationals: indices.iter().map(|&i| self.rationals[i].clone()).collect(),
            integers: indices.iter().map(|&i| self.integers[i].clone()).collect(),
            scales: indices.iter().map(|&i| self.scales[i].clone()).collect(),
        }
    }

    /// Largest number of bits of an entry of the integer rows.
    pub fn max_bits(&self) -> u64 {
        self.integers
            .iter()
            .flatten()
            .map(|x| x.bits())
            .max()
            .unwrap_or(0)
    }
}

/// `Some(bits)` when the lcm of the denominators of `r` (checked after every step) or an
/// entry of its primitive integer multiple needs more than `max_bits` bits, `None` when
/// both fit.
fn primitive_bits_beyond(r: &[BigRational], max_bits: u64) -> Option<u64> {
    let mut den = BigInt::one();
    for x in r {
        let q = x.denom();
        if q.is_one() || (&den % q).is_zero() {
            continue;
        }
        den = super::num::lcm_big(&den, q);
        if den.bits() > max_bits {
            return Some(den.bits());
        }
    }
    let mut ints: Vec<BigInt> = r.iter().map(|x| x.numer() * (&den / x.denom())).collect();
    let mut g = BigInt::zero();
    for x in &ints {
        g = super::num::gcd_big(&g, x);
    }
    if !g.is_zero() {
        for x in &mut ints {
            *x /= &g;
        }
    }
    let bits = ints.iter().map(|x| x.bits()).max().unwrap_or(0);
    (bits > max_bits).then_some(bits)
}

/// The primitive integer multiple of a rational row and the positive factor used.
pub fn primitive_row(r: &[BigRational]) -> (Vec<BigInt>, BigRational) {
    let mut den = BigInt::one();
    for x in r {
        if !x.denom().is_one() {
            den = super::num::lcm_big(&den, x.denom());
        }
    }
    let mut ints: Vec<BigInt> = r.iter().map(|x| x.numer() * (&den / x.denom())).collect();
    let mut g = BigInt::zero();
    for x in &ints {
        g = super::num::gcd_big(&g, x);
    }
    if g.is_zero() {
        return (ints, BigRational::one());
    }
    for x in &mut ints {
        *x /= &g;
    }
    debug_assert!(g.is_positive());
    (ints, super::num::ratio_big(den, g))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::parse_rational;

    #[test]
    fn primitive_multiples_keep_signs() {
        let r = |s: &str| parse_rational(s).unwrap();
        let rows = RowSet::new(3, vec![vec![r("-1/6"), r("1/4"), r("0.5")]]).unwrap();
        assert_eq!(rows.integer(0), &[(-2).into(), 3.into(), 6.into()]);
        let s = &rows.scales()[0];
        for (a, b) in rows.rational(0).iter().zip(rows.integer(0)) {
            assert_eq!(a * s, BigRational::from_integer(b.clone()));
        }
        assert_eq!(
            RowSet::new(2, vec![vec![r("1")]]),
            Err(RowError::WrongLength {
                row: 0,
                found: 1,
                expected: 2
            })
        );
        assert_eq!(RowSet::new(0, vec![]), Err(RowError::ZeroDimension));
        let z = RowSet::from_i64(2, &[vec![0, 0], vec![4, -6]]).unwrap();
        assert!(z.is_zero_row(0) && !z.is_zero_row(1));
        assert_eq!(z.integer(1), &[2.into(), (-3).into()]);
        assert_eq!(z.max_bits(), 2);
    }
}
