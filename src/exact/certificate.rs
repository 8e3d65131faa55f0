//! The independent checker of LP answers.
//!
//! [`check`] verifies an [`LpAnswer`] against exact rows in rational arithmetic, by the
//! definitions alone, sharing no code with the simplex of [`crate::exact::lp`]:
//!
//! - a point `x` must satisfy every constraint of the pattern;
//! - multipliers `λ` must have `Σ λ_i a_i = 0`, `λ_i ≥ 0` on `> 0` and `≥ 0` rows,
//!   `λ_i ≤ 0` on `< 0` and `≤ 0` rows, `λ_i = 0` on free rows and `λ_i ≠ 0` on at least
//!   one strict row. Then no `x` satisfies the pattern: `0 = Σ λ_i (a_i·x)`, every term is
//!   `≥ 0` and the strict one is `> 0` (Motzkin's transposition theorem, the easy half).
//!
//! Slow on purpose (`BigRational`): it is an oracle, not a fast path.

use crate::exact::Sign;
use crate::exact::lp::{Constraint, LpAnswer};
use num_rational::BigRational;
use num_traits::Zero;
use std::fmt;

/// Why an LP answer is not a proof.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CertificateError {
    /// The point or the multipliers have the wrong length.
    Length {
        /// `"point"`, `"multipliers"` or `"row"` (rows of different lengths).
        what: &'static str,
        /// Entries found.
        found: usize,
        /// Entries expected.
        expected: usize,
    },
    /// The pattern does not have one constraint per row.
    PatternLength {
        /// Constraints given.
        found: usize,
        /// Rows.
        expected: usize,
    },
    /// The point violates a row.
    Violated {
        /// The row.
        row: usize,
        /// Its constraint.
        constraint: Constraint,
        /// The sign of `a_row · x`.
        found: Sign,
    },
    /// A multiplier has a sign its constraint forbids.
    WrongSign {
        /// The row.
        row: usize,
        /// Its constraint.
        constraint: Constraint,
        /// The sign of the multiplier.
        found: Sign,
    },
    /// Every multiplier of a strict row is zero.
    NoStrictRow,
    /// `Σ λ_i a_i` is not zero in some coordinate.
    NotInKernel {
        /// The coordinate.
        coordinate: usize,
    },
}

impl fmt::Display for CertificateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CertificateError::Length {
                what,
                found,
                expected,
            } => write!(f, "the {what} has {found} entries, expected {expected}"),
            CertificateError::PatternLength { found, expected } => write!(
                f,
                "the sign pattern has {found} constraints for {expected} rows"
            ),
            CertificateError::Violated {
                row,
                constraint,
                found,
            } => write!(
                f,
                "the point violates rows[{row}]: wanted {}, found sign {found:?}",
                constraint.symbol()
            ),
            CertificateError::WrongSign {
                row,
                constraint,
                found,
            } => write!(
                f,
                "the multiplier of rows[{row}] ({}) has sign {found:?}",
                constraint.symbol()
            ),
            CertificateError::NoStrictRow => {
                write!(f, "every multiplier of a strict row is zero")
            }
            CertificateError::NotInKernel { coordinate } => write!(
                f,
                "the multipliers do not combine the rows to zero (coordinate {coordinate})"
            ),
        }
    }
}

impl std::error::Error for CertificateError {}

fn dot(a: &[BigRational], x: &[BigRational]) -> BigRational {
    a.iter().zip(x).map(|(u, v)| u * v).sum()
}

/// Checks an LP answer against exact rows.
///
/// Arguments: the rows (exact rationals), the pattern, the answer.
/// Returns `Ok(())` when the answer proves itself, the first defect otherwise.
/// Complexity: `O(m·d)` rational operations.
///
/// ```
/// use apart::exact::{RowSet, certificate::check, lp::{Constraint, LpAnswer}};
/// use num_rational::BigRational;
/// let rows = RowSet::from_i64(1, &[vec![1], vec![-1]]).unwrap();
/// let p = [Constraint::Positive, Constraint::Positive];
/// let one = BigRational::from_integer(1.into());
/// let proof = LpAnswer::Infeasible { multipliers: vec![one.clone(), one.clone()] };
/// assert!(check(rows.rationals(), &p, &proof).is_ok());
/// let wrong = LpAnswer::Feasible { point: vec![one] };
/// assert!(check(rows.rationals(), &p, &wrong).is_err());
/// ```
pub fn check(
    rows: &[Vec<BigRational>],
    pattern: &[Constraint],
    answer: &LpAnswer,
) -> Result<(), CertificateError> {
    if pattern.len() != rows.len() {
        return Err(CertificateError::PatternLength {
            found: pattern.len(),
            expected: rows.len(),
        });
    }
    let d = rows.first().map_or(0, Vec::len);
    if let Some(r) = rows.iter().find(|r| r.len() != d) {
        return Err(CertificateError::Length {
            what: "row",
            found: r.len(),
            expected: d,
        });
    }
    match answer {
        LpAnswer::Feasible { point } => {
            if !rows.is_empty() && point.len() != d {
                return Err(CertificateError::Length {
                    what: "point",
                    found: point.len(),
                    expected: d,
                });
            }
            for (row, (a, &c)) in rows.iter().zip(pattern).enumerate() {
                let s = Sign::of(&dot(a, point));
                if !c.holds(s) {
                    return Err(CertificateError::Violated {
                        row,
                        constraint: c,
                        found: s,
                    });
                }
            }
            Ok(())
        }
        LpAnswer::Infeasible { multipliers } => {
            if multipliers.len() != rows.len() {
                return Err(CertificateError::Length {
                    what: "multipliers",
                    found: multipliers.len(),
                    expected: rows.len(),
                });
            }
            let mut strict = false;
            for (row, (l, &c)) in multipliers.iter().zip(pattern).enumerate() {
                let s = Sign::of(l);
                let ok = match c {
                    Constraint::Positive | Constraint::NonNegative => !s.is_negative(),
                    Constraint::Negative | Constraint::NonPositive => !s.is_positive(),
                    Constraint::Zero => true,
                    Constraint::Free => s.is_zero(),
                };
                if !ok {
                    return Err(CertificateError::WrongSign {
                        row,
                        constraint: c,
                        found: s,
                    });
                }
                strict |= c.is_strict() && !s.is_zero();
            }
            if !strict {
                return Err(CertificateError::NoStrictRow);
            }
            for coordinate in 0..d {
                let sum: BigRational = rows
                    .iter()
                    .zip(multipliers)
                    .map(|(a, l)| &a[coordinate] * l)
                    .sum();
                if !sum.is_zero() {
                    return Err(CertificateError::NotInKernel { coordinate });
                }
            }
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Constraint::*;

    fn q(x: i64) -> BigRational {
        BigRational::from_integer(x.into())
    }

    #[test]
    fn every_defect_is_caught() {
        let rows = vec![vec![q(1), q(0)], vec![q(0), q(1)], vec![q(1), q(1)]];
        let p = [Positive, Positive, Negative];
        let good = LpAnswer::Infeasible {
            multipliers: vec![q(1), q(1), q(-1)],
        };
        assert_eq!(check(&rows, &p, &good), Ok(()));
        let sign = LpAnswer::Infeasible {
            multipliers: vec![q(-1), q(-1), q(1)],
        };
        assert!(matches!(
            check(&rows, &p, &sign),
            Err(CertificateError::WrongSign { row: 0, .. })
        ));
        let kernel = LpAnswer::Infeasible {
            multipliers: vec![q(1), q(2), q(-1)],
        };
        assert_eq!(
            check(&rows, &p, &kernel),
            Err(CertificateError::NotInKernel { coordinate: 1 })
        );
        let zero = LpAnswer::Infeasible {
            multipliers: vec![q(0), q(0), q(0)],
        };
        assert_eq!(check(&rows, &p, &zero), Err(CertificateError::NoStrictRow));
        let weak_only = [NonNegative, NonNegative, NonPositive];
        assert_eq!(
            check(&rows, &weak_only, &good),
            Err(CertificateError::NoStrictRow)
        );
        let free = [Positive, Free, Negative];
        assert!(matches!(
            check(&rows, &free, &good),
            Err(CertificateError::WrongSign { row: 1, .. })
        ));
        let point = LpAnswer::Feasible {
            point: vec![q(1), q(-2)],
        };
        assert_eq!(
            check(&rows, &[Positive, Negative, Negative], &point),
            Ok(())
        );
        assert!(matches!(
            check(&rows, &p, &point),
            Err(CertificateError::Violated { row: 1, .. })
        ));
        assert!(matches!(
            check(&rows, &p, &LpAnswer::Feasible { point: vec![q(1)] }),
            Err(CertificateError::Length { .. })
        ));
    }
}
