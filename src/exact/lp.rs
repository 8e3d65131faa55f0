//! Exact feasibility of sign patterns, with certificates: a fraction-free simplex.
//!
//! Given rows `a_i ∈ Q^d` and a pattern of [`Constraint`]s (`a_i·x > 0`, `< 0`, `= 0`,
//! `≥ 0`, `≤ 0` or free), decide whether some `x ∈ R^d` satisfies all of them, and prove
//! the answer: either a point `x` ([`LpAnswer::Feasible`]) or Motzkin multipliers `λ`
//! ([`LpAnswer::Infeasible`]) with `Σ λ_i a_i = 0`, `λ_i ≥ 0` on `>`/`≥` rows, `λ_i ≤ 0` on
//! `<`/`≤` rows, `λ_i = 0` on free rows and `λ_i ≠ 0` on some strict row. Either is checked
//! by [`crate::exact::certificate::check`], independently of this code.
//!
//! # Method
//!
//! The system is homogeneous, so it is feasible iff `a_i·x ≥ 1` (strict rows, negated
//! when `<`), `a_i·x ≥ 0` (weak rows), `a_i·x = 0` (equal rows) is. By Motzkin's
//! transposition theorem it is infeasible iff the dual system
//! `Σ_j y_j (a_j, s_j) = (0, 1)`, `y ≥ 0` (one column per strict or weak row, `s_j = 1` on
//! strict rows; equal rows give two columns `±a_i`) is feasible. We run phase 1 of the
//! simplex method on that dual system: `d + 1` equations, artificial variables, Bland's rule
//! (smallest index enters; among tied ratios the smallest basic index leaves), which cannot
//! cycle. At the optimum either the artificial variables are zero — the basic `y` are the
//! multipliers — or the optimal dual vector `w = c_B B⁻¹ = (u, u_0)` has `u_0 > 0` and
//! `a_j·(−u) ≥ u_0` on strict rows, `≥ 0` on weak rows, `= 0` on equal rows: `x = −u`.
//!
//! The simplex is revised and fraction-free on integer rings: it keeps `D · B⁻¹` and
//! `D · x_B` as integers, `D > 0` the last pivot, updated by Edmonds' integer pivot
//! `(α_r·t − α_i·t_r) / D`, exact by Sylvester's identity. Every entry is then a minor of
//! size at most `d + 1` of the constraint matrix, so Hadamard's inequality on the column
//! norms bounds every intermediate value before the run ([`Lp::required_bits`]); the exact
//! kernels pick `i64`, `i128`, `I256` or `BigInt` from it. No `BigRational` is used
//! except to report the answer. On `f64` ([`crate::exact::NaiveF64`]) the same code is the
//! textbook revised simplex with the relative epsilon.
//!
//! Complexity: each pivot costs `O((d+1)²)` for the update and up to `O(n·d)` for
//! pricing over the `n` columns (stopping at the first improving column, Bland);
//! the number of pivots is small in practice (phase 1 on `d + 1` rows) but exponential
//! in the worst case, as for every simplex rule.
//!
//! Paper: Wilson et al. 1995, Section 6 — the motions allowed by point-plane contacts
//! are the solutions of such systems `n·(J_V dX) ≥ 0`.

use crate::exact::num::{minor_bits, norms_sq};
use crate::exact::row_kernel::{RowKernel, RowNum, RowTask};
use crate::exact::{KernelError, RowSet, Sign};
use num_bigint::BigInt;
use num_rational::BigRational;
use std::fmt;

/// What a sign pattern asks of one row `a_i`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Constraint {
    /// `a_i·x > 0`.
    Positive,
    /// `a_i·x < 0`.
    Negative,
    /// `a_i·x = 0`.
    Zero,
    /// `a_i·x ≥ 0`.
    NonNegative,
    /// `a_i·x ≤ 0`.
    NonPositive,
    /// No constraint.
    Free,
}

impl Constraint {
    /// The strict or equal constraint asking for sign `s`.
    pub fn of_sign(s: Sign) -> Constraint {
        match s {
            Sign::Positive => Constraint::Positive,
            Sign::Negative => Constraint::Negative,
            Sign::Zero => Constraint::Zero,
        }
    }

    /// Whether a value of sign `s` satisfies the constraint.
    pub fn holds(self, s: Sign) -> bool {
        match self {
            Constraint::Positive => s.is_positive(),
            Constraint::Negative => s.is_negative(),
            Constraint::Zero => s.is_zero(),
            Constraint::NonNegative => !s.is_negative(),
            Constraint::NonPositive => !s.is_positive(),
            Constraint::Free => true,
        }
    }

    /// Whether the constraint is strict (`>` or `<`).
    pub fn is_strict(self) -> bool {
        matches!(self, Constraint::Positive | Constraint::Negative)
    }

    /// The symbol used in messages.
    pub fn symbol(self) -> &'static str {
        match self {
            Constraint::Positive => "> 0",
            Constraint::Negative => "< 0",
            Constraint::Zero => "= 0",
            Constraint::NonNegative => ">= 0",
            Constraint::NonPositive => "<= 0",
            Constraint::Free => "free",
        }
    }
}

/// The answer of the LP, with its proof.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LpAnswer {
    /// A point satisfying every constraint (integer for the exact kernels).
    Feasible {
        /// The point `x ∈ Q^d`.
        point: Vec<BigRational>,
    },
    /// Motzkin multipliers proving that no point exists (see the module documentation).
    Infeasible {
        /// One multiplier per row.
        multipliers: Vec<BigRational>,
    },
}

impl LpAnswer {
    /// Whether the pattern is feasible.
    pub fn is_feasible(&self) -> bool {
        matches!(self, LpAnswer::Feasible { .. })
    }
}

/// The answer with what it cost.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LpReport {
    /// The answer.
    pub answer: LpAnswer,
    /// Number of simplex pivots.
    pub pivots: usize,
    /// The number type the kernel ran on.
    pub number_type: &'static str,
}

/// Why the LP could not be answered.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LpError {
    /// The pattern does not have one constraint per row.
    PatternLength {
        /// Constraints given.
        found: usize,
        /// Rows.
        expected: usize,
    },
    /// The kernel cannot represent the rows.
    Kernel(KernelError),
    /// The float kernel did not terminate within the pivot limit (`50·columns·rows + 1000`
    /// pivots, proportional to the size of the dual system; each pivot costs
    /// `O(columns·d)`) or met an unbounded phase 1: float kernels only in practice (in exact
    /// arithmetic Bland's rule does not cycle and phase 1 is bounded).
    Numerical {
        /// The kernel's number type.
        number_type: &'static str,
        /// What happened.
        problem: NumericalProblem,
    },
}

/// What went wrong in a float kernel's simplex ([`LpError::Numerical`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NumericalProblem {
    /// Phase 1 reported an unbounded objective.
    Unbounded,
    /// No optimum within the pivot limit.
    PivotLimit {
        /// The limit (`50·columns·rows + 1000`).
        limit: usize,
        /// Columns of the dual system.
        columns: usize,
        /// Rows of the dual system.
        rows: usize,
    },
}

impl fmt::Display for NumericalProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NumericalProblem::Unbounded => f.write_str("phase 1 reported unbounded"),
            NumericalProblem::PivotLimit {
                limit,
                columns,
                rows,
            } => write!(
                f,
                "no optimum within the pivot limit of {limit} (50·columns·rows + 1000 for \
                 {columns} columns and {rows} rows; Bland's rule cannot cycle in exact arithmetic, \
                 but can on rounded ties)"
            ),
        }
    }
}

impl fmt::Display for LpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LpError::PatternLength { found, expected } => write!(
                f,
                "the sign pattern has {found} constraints for {expected} rows"
            ),
            LpError::Kernel(e) => write!(f, "{e}"),
            LpError::Numerical {
                number_type,
                problem,
            } => write!(f, "LP on {number_type}: {problem}"),
        }
    }
}

impl std::error::Error for LpError {}

impl From<KernelError> for LpError {
    fn from(e: KernelError) -> LpError {
        LpError::Kernel(e)
    }
}

/// Decides a sign pattern on kernel `K`, with a certificate.
///
/// Arguments: the rows and one [`Constraint`] per row. Returns a point or Motzkin
/// multipliers, with respect to the rows the kernel sees ([`RowKernel::seen_rows`]: the
/// input for the exact kernels, the rounded input for the float kernels).
/// Complexity: see the module documentation.
///
/// ```
/// use apart::exact::{Exact, RowSet, lp::{Constraint, feasible}, certificate::check};
/// // x > 0, y > 0 and x + y < 0 cannot hold together
/// let rows = RowSet::from_i64(2, &[vec![1, 0], vec![0, 1], vec![1, 1]]).unwrap();
/// let p = [Constraint::Positive, Constraint::Positive, Constraint::Negative];
/// let answer = feasible::<Exact>(&rows, &p).unwrap();
/// assert!(!answer.is_feasible());
/// check(rows.rationals(), &p, &answer).unwrap();
/// ```
pub fn feasible<K: RowKernel>(rows: &RowSet, pattern: &[Constraint]) -> Result<LpAnswer, LpError> {
    Ok(solve::<K>(rows, pattern)?.answer)
}

/// As [`feasible`], with the number of pivots and the number type.
pub fn solve<K: RowKernel>(rows: &RowSet, pattern: &[Constraint]) -> Result<LpReport, LpError> {
    if pattern.len() != rows.len() {
        return Err(LpError::PatternLength {
            found: pattern.len(),
            expected: rows.len(),
        });
    }
    K::run_rows(
        rows,
        Lp {
            dimension: rows.dimension(),
            pattern,
        },
    )?
}

/// As [`solve`], and the answer checked by [`crate::exact::certificate::check`] against the
/// rows the kernel sees: the result carries a verified proof, or the checker's complaint.
///
/// The check is rational arithmetic (an oracle, `O(m·d)` big-number operations, often
/// slower than the LP itself). For the exact kernels and [`crate::exact::RobustF64`] it
/// always passes (property-tested); for [`crate::exact::NaiveF64`] it reports when the
/// float answer is not a proof.
///
/// ```
/// use apart::exact::{Exact, RowSet, lp::{Constraint, solve_checked}};
/// let rows = RowSet::from_i64(2, &[vec![1, 0], vec![-1, 1]]).unwrap();
/// let r = solve_checked::<Exact>(&rows, &[Constraint::Positive, Constraint::Zero]).unwrap();
/// assert!(r.answer.is_feasible());
/// ```
pub fn solve_checked<K: RowKernel>(
    rows: &RowSet,
    pattern: &[Constraint],
) -> Result<LpReport, CheckedLpError> {
    let report = solve::<K>(rows, pattern).map_err(CheckedLpError::Lp)?;
    let seen = K::seen_rows(rows).map_err(|e| CheckedLpError::Lp(LpError::Kernel(e)))?;
    crate::exact::certificate::check(&seen, pattern, &report.answer)
        .map_err(CheckedLpError::NotAProof)?;
    Ok(report)
}

/// Why [`solve_checked`] has no verified answer.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CheckedLpError {
    /// The LP could not be answered.
    Lp(LpError),
    /// The answer does not prove itself (only possible on a float kernel).
    NotAProof(crate::exact::certificate::CertificateError),
}

impl fmt::Display for CheckedLpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CheckedLpError::Lp(e) => write!(f, "{e}"),
            CheckedLpError::NotAProof(e) => write!(f, "the LP answer is not a proof: {e}"),
        }
    }
}

impl std::error::Error for CheckedLpError {}

/// The LP as a [`RowTask`] (public for benches and the arrangement code).
pub struct Lp<'a> {
    /// The dimension `d`.
    pub dimension: usize,
    /// One constraint per row.
    pub pattern: &'a [Constraint],
}

impl Lp<'_> {
    /// A proven bound: every value of the fraction-free simplex is below `2^b` (see the
    /// module documentation; `h` bounds the `(d+1)`-minors of the constraint matrix by the
    /// product of its `d + 1` largest column norms, and `b = 2h + 2⌈log₂(d+2)⌉ + 2`).
    pub fn required_bits(&self, rows: &[Vec<BigInt>]) -> u64 {
        let used: Vec<Vec<BigInt>> = rows
            .iter()
            .zip(self.pattern)
            .filter(|(_, c)| **c != Constraint::Free)
            .map(|(r, _)| r.clone())
            .collect();
        let mut norms: Vec<BigInt> = norms_sq(&used).into_iter().map(|n| n + 1).collect();
        norms.extend(std::iter::repeat_n(BigInt::from(1), self.dimension + 1));
        let h = minor_bits(&norms, self.dimension + 1);
        let log = (self.dimension as u64 + 2)
            .next_power_of_two()
            .trailing_zeros() as u64;
        2 * h + 2 * log + 2
    }
}

impl RowTask for Lp<'_> {
    type Output = Result<LpReport, LpError>;
    fn required_bits(&self, rows: &[Vec<BigInt>]) -> u64 {
        Lp::required_bits(self, rows)
    }
    fn run<N: RowNum>(self, rows: Vec<Vec<N>>, scales: &[BigRational]) -> Self::Output {
        let (raw, pivots) = simplex(&rows, self.dimension, self.pattern)?;
        let answer = match raw {
            RawAnswer::Feasible(x) => LpAnswer::Feasible {
                point: x.iter().map(RowNum::to_rational).collect(),
            },
            RawAnswer::Infeasible(l) => LpAnswer::Infeasible {
                multipliers: l
                    .iter()
                    .zip(scales)
                    .map(|(v, s)| v.to_rational() * s)
                    .collect(),
            },
        };
        Ok(LpReport {
            answer,
            pivots,
            number_type: N::NAME,
        })
    }
}

/// The answer in the number type of the run.
#[derive(Clone, Debug, PartialEq)]
pub enum RawAnswer<N> {
    /// A point (a positive multiple of `x`).
    Feasible(Vec<N>),
    /// Multipliers, one per row (a positive multiple of `λ`).
    Infeasible(Vec<N>),
}

#[derive(Clone, Copy)]
struct Column {
    row: usize,
    negate: bool,
    strict: bool,
}

/// Phase 1 of the fraction-free revised simplex on the dual system (module documentation).
///
/// Arguments: rows of length `d`, one constraint each. Returns the answer and the number of
/// pivots. Errors only on `f64` (pivot limit, unbounded phase 1).
pub fn simplex<N: RowNum>(
    rows: &[Vec<N>],
    d: usize,
    pattern: &[Constraint],
) -> Result<(RawAnswer<N>, usize), LpError> {
    let mut columns = Vec::new();
    for (i, c) in pattern.iter().enumerate() {
        let col = |negate, strict| Column {
            row: i,
            negate,
            strict,
        };
        match c {
            Constraint::Positive => columns.push(col(false, true)),
            Constraint::Negative => columns.push(col(true, true)),
            Constraint::NonNegative => columns.push(col(false, false)),
            Constraint::NonPositive => columns.push(col(true, false)),
            Constraint::Zero => {
                columns.push(col(false, false));
                columns.push(col(true, false));
            }
            Constraint::Free => {}
        }
    }
    if !columns.iter().any(|c| c.strict) {
        return Ok((RawAnswer::Feasible(vec![N::zero(); d]), 0));
    }
    let nc = columns.len();
    let nr = d + 1;
    let nv = nc + nr;
    // entry q of column j (q < d: ±a_q, q = d: 1 on strict columns)
    let entry = |c: &Column, q: usize| -> N {
        if q == d {
            if c.strict { N::one() } else { N::zero() }
        } else if c.negate {
            rows[c.row][q].neg()
        } else {
            rows[c.row][q].clone()
        }
    };
    let mut binv: Vec<Vec<N>> = (0..nr)
        .map(|k| {
            (0..nr)
                .map(|q| if q == k { N::one() } else { N::zero() })
                .collect()
        })
        .collect();
    let mut beta: Vec<N> = (0..nr)
        .map(|k| if k == d { N::one() } else { N::zero() })
        .collect();
    let mut basic: Vec<usize> = (nc..nv).collect();
    let mut is_basic = vec![false; nv];
    for &b in &basic {
        is_basic[b] = true;
    }
    let mut den = N::one();
    let mut pi = vec![N::zero(); nr];
    let mut alpha = vec![N::zero(); nr];
    let limit = 50 * nv * nr + 1000;
    let mut pivots = 0;
    loop {
        for (q, p) in pi.iter_mut().enumerate() {
            let mut s = N::zero();
            for k in 0..nr {
                if basic[k] >= nc {
                    s = s.add(&binv[k][q]);
                }
            }
            *p = s;
        }
        // Bland: the smallest index with a negative reduced cost enters
        let mut entering = None;
        for j in 0..nv {
            if is_basic[j] {
                continue;
            }
            let rc = if j < nc {
                let c = &columns[j];
                let mut s = N::zero();
                for (q, p) in pi.iter().enumerate().take(d) {
                    if !rows[c.row][q].sign().is_zero() {
                        s = s.add(&p.mul(&rows[c.row][q]));
                    }
                }
                if c.negate {
                    s = s.neg();
                }
                if c.strict {
                    s = s.add(&pi[d]);
                }
                s.neg()
            } else {
                den.sub(&pi[j - nc])
            };
            if rc.sign().is_negative() {
                entering = Some(j);
                break;
            }
        }
        let Some(s) = entering else { break };
        for (k, a) in alpha.iter_mut().enumerate() {
            *a = if s < nc {
                let c = &columns[s];
                let mut acc = N::zero();
                for (q, b) in binv[k].iter().enumerate() {
                    let e = entry(c, q);
                    if !e.sign().is_zero() {
                        acc = acc.add(&b.mul(&e));
                    }
                }
                acc
            } else {
                binv[k][s - nc].clone()
            };
        }
        // ratio test; ties broken by the smallest basic index (Bland)
        let mut leave: Option<usize> = None;
        for k in 0..nr {
            if !alpha[k].sign().is_positive() {
                continue;
            }
            leave = match leave {
                None => Some(k),
                Some(l) => match N::ratio_cmp(&beta[k], &alpha[k], &beta[l], &alpha[l]) {
                    std::cmp::Ordering::Less => Some(k),
                    std::cmp::Ordering::Equal if basic[k] < basic[l] => Some(k),
                    _ => Some(l),
                },
            };
        }
        let Some(r) = leave else {
            return Err(LpError::Numerical {
                number_type: N::NAME,
                problem: NumericalProblem::Unbounded,
            });
        };
        let ar = alpha[r].clone();
        let pivot_row = binv[r].clone();
        let beta_r = beta[r].clone();
        for k in 0..nr {
            if k == r {
                continue;
            }
            for (x, xr) in binv[k].iter_mut().zip(&pivot_row) {
                *x = N::pivot_update(x, xr, &alpha[k], &ar, &den);
            }
            beta[k] = N::pivot_update(&beta[k], &beta_r, &alpha[k], &ar, &den);
        }
        for x in binv[r].iter_mut() {
            *x = N::pivot_row(x, &ar);
        }
        beta[r] = N::pivot_row(&beta_r, &ar);
        den = N::pivot_denominator(&ar);
        is_basic[basic[r]] = false;
        is_basic[s] = true;
        basic[r] = s;
        pivots += 1;
        if !N::EXACT {
            for b in beta.iter_mut() {
                if b.sign().is_zero() {
                    *b = N::zero();
                }
            }
        }
        if pivots > limit {
            return Err(LpError::Numerical {
                number_type: N::NAME,
                problem: NumericalProblem::PivotLimit {
                    limit,
                    columns: nv,
                    rows: nr,
                },
            });
        }
    }
    let mut objective = N::zero();
    for k in 0..nr {
        if basic[k] >= nc {
            objective = objective.add(&beta[k]);
        }
    }
    if objective.sign().is_positive() {
        // x = −u: a positive multiple (D > 0) of the point
        Ok((
            RawAnswer::Feasible(pi[..d].iter().map(RowNum::neg).collect()),
            pivots,
        ))
    } else {
        let mut lambda = vec![N::zero(); rows.len()];
        for k in 0..nr {
            if basic[k] < nc {
                let c = &columns[basic[k]];
                let v = if c.negate {
                    beta[k].neg()
                } else {
                    beta[k].clone()
                };
                lambda[c.row] = lambda[c.row].add(&v);
            }
        }
        Ok((RawAnswer::Infeasible(lambda), pivots))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::certificate::check;
    use crate::exact::{Exact, ExactBig, NaiveF64, RobustF64};
    use Constraint::*;

    fn run_all(rows: &RowSet, p: &[Constraint], expect: bool) {
        let answers = [
            feasible::<Exact>(rows, p).unwrap(),
            feasible::<ExactBig>(rows, p).unwrap(),
            feasible::<RobustF64>(rows, p).unwrap(),
        ];
        for a in &answers {
            assert_eq!(a.is_feasible(), expect, "{p:?} {a:?}");
            check(rows.rationals(), p, a).unwrap();
        }
        assert_eq!(feasible::<NaiveF64>(rows, p).unwrap().is_feasible(), expect);
    }

    #[test]
    fn small_patterns() {
        let rows = RowSet::from_i64(2, &[vec![1, 0], vec![0, 1], vec![1, 1]]).unwrap();
        run_all(&rows, &[Positive, Positive, Negative], false);
        run_all(&rows, &[Positive, Negative, Positive], true);
        run_all(&rows, &[Positive, Positive, Zero], false);
        run_all(&rows, &[Positive, Negative, Zero], true);
        run_all(&rows, &[Zero, Zero, Positive], false);
        run_all(&rows, &[NonNegative, NonNegative, Negative], false);
        run_all(&rows, &[NonNegative, Free, Negative], true);
        run_all(&rows, &[Zero, Zero, Zero], true);
        run_all(&rows, &[Free, Free, Free], true);
    }

    #[test]
    fn degenerate_rows() {
        // repeated, opposite and zero rows
        let rows = RowSet::from_i64(
            3,
            &[
                vec![1, 2, 3],
                vec![1, 2, 3],
                vec![-2, -4, -6],
                vec![0, 0, 0],
                vec![0, 1, 0],
            ],
        )
        .unwrap();
        run_all(&rows, &[Positive, Positive, Negative, Free, Positive], true);
        run_all(&rows, &[Positive, Positive, Positive, Free, Free], false);
        run_all(&rows, &[Positive, Zero, Free, Free, Free], false);
        run_all(&rows, &[Free, Free, Free, Positive, Free], false);
        run_all(&rows, &[Zero, Free, Free, Zero, Negative], true);
    }

    #[test]
    fn wide_entries_use_a_wide_type() {
        let big = 1i64 << 50;
        let rows = RowSet::from_i64(
            3,
            &[
                vec![big, 1, 0],
                vec![1, big, 1],
                vec![0, 1, big],
                vec![-1, -1, -1],
            ],
        )
        .unwrap();
        let p = [Positive, Positive, Positive, Positive];
        let r = solve::<Exact>(&rows, &p).unwrap();
        assert_eq!(r.number_type, "bigint");
        check(rows.rationals(), &p, &r.answer).unwrap();
        let small = RowSet::from_i64(2, &[vec![1, 0], vec![0, 1]]).unwrap();
        let r = solve::<Exact>(&small, &[Positive, Positive]).unwrap();
        assert_eq!(r.number_type, "i64");
        assert_eq!(
            solve::<Exact>(&small, &[Positive]).unwrap_err(),
            LpError::PatternLength {
                found: 1,
                expected: 2
            }
        );
    }
}
