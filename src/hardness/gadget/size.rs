//! The size of a gadget estimated from its formula, before anything is built, and the
//! limits on formulas that follow from it (building a gadget costs time and memory growing
//! faster than its size, and verifying it much more: the Lemma check alone is `O(n⁴)`).

use crate::hardness::cnf::{Cnf, DimacsLimits};
use std::fmt;

/// The number of rectangles the layout of [`super::Gadget::with_sequence`] places for a
/// formula of `n` variables whose clauses have the given lengths: the open space (the
/// key's crossing and arm, `n + 2` channel pieces and the exit slot of the assignment
/// mechanism; per clause two rooms, a connector and five rectangles per literal; the return
/// path) and the `2n + 1` movable parts. The frame is the bounding box minus these, made of
/// about as many rectangles again. Computed from the formula alone, before anything is built.
///
/// ```
/// use apart::hardness::gadget::estimated_rectangles;
/// assert_eq!(estimated_rectangles(3, [3usize; 10]), 3 + 5 + 1 + 10 * 18 + 3 + 7);
/// ```
pub fn estimated_rectangles(n: usize, clause_lengths: impl IntoIterator<Item = usize>) -> u128 {
    let per_clause: u128 = clause_lengths.into_iter().map(|k| 3 + 5 * k as u128).sum();
    3 + (n as u128 + 2) + 1 + per_clause + 3 + (2 * n as u128 + 1)
}

/// [`estimated_rectangles`] of the gadget of a random 3-SAT formula of `n` variables and
/// `m` clauses ([`crate::families::random_ksat`]: clauses of `min(n, 3)` literals).
pub fn random_rectangles(n: usize, m: usize) -> u128 {
    estimated_rectangles(n, std::iter::repeat_n(n.min(3), m))
}

/// Which bound a formula exceeds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    /// The variables.
    Variables,
    /// The clauses.
    Clauses,
    /// The gadget's estimated rectangles.
    Rectangles,
}

/// Bounds on a formula, checked before its gadget is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FormulaLimits {
    /// Most variables.
    pub variables: usize,
    /// Most clauses.
    pub clauses: usize,
    /// Most estimated rectangles ([`estimated_rectangles`]).
    pub rectangles: usize,
}

impl FormulaLimits {
    /// These limits with each given bound in place of its own.
    pub fn or(
        self,
        variables: Option<usize>,
        clauses: Option<usize>,
        rectangles: Option<usize>,
    ) -> FormulaLimits {
        FormulaLimits {
            variables: variables.unwrap_or(self.variables),
            clauses: clauses.unwrap_or(self.clauses),
            rectangles: rectangles.unwrap_or(self.rectangles),
        }
    }
    /// The defaults for generating gadgets: 20,000 variables take about 8 s; 100,000
    /// estimated rectangles about 3 s and 300 MB (3 variables and 10,000 clauses, 180,000
    /// rectangles: 5 s, 480 MB).
    pub const GENERATE: FormulaLimits = FormulaLimits {
        variables: 20_000,
        clauses: 1_000_000,
        rectangles: 100_000,
    };

    /// The defaults for verifying gadgets: the Lemma check is `O(n⁴)` (100 variables: 10⁸
    /// steps), and the exact planners on the gadget grow fast with its size: 3,000
    /// estimated rectangles take 3 to 20 s (`--random 60,150,1`, 2,890 rectangles: 11 s,
    /// 530 MB; `100,250,1`, 4,800 rectangles: 57 s, 1.4 GB).
    pub const VERIFY: FormulaLimits = FormulaLimits {
        variables: 100,
        clauses: 1_000_000,
        rectangles: 3_000,
    };

    /// The bounds of the DIMACS reader: every literal is at least one rectangle, so the
    /// literal bound follows from the size's.
    pub fn dimacs(&self) -> DimacsLimits {
        DimacsLimits {
            max_variables: self.variables,
            max_clauses: self.clauses,
            max_literals: self.rectangles,
        }
    }

    /// Refuses a formula of `n` variables, `m` clauses and an estimated gadget of
    /// `rectangles` beyond these bounds.
    pub fn check(&self, n: usize, m: usize, rectangles: u128) -> Result<(), FormulaTooLarge> {
        if n > self.variables {
            return Err(FormulaTooLarge::Variables {
                n,
                limit: self.variables,
            });
        }
        if m > self.clauses {
            return Err(FormulaTooLarge::Clauses {
                m,
                limit: self.clauses,
            });
        }
        if rectangles > self.rectangles as u128 {
            return Err(FormulaTooLarge::Rectangles {
                n,
                m,
                rectangles,
                limit: self.rectangles,
            });
        }
        Ok(())
    }

    /// [`FormulaLimits::check`] for a parsed formula.
    pub fn check_cnf(&self, cnf: &Cnf) -> Result<(), FormulaTooLarge> {
        self.check(
            cnf.num_vars,
            cnf.clauses.len(),
            estimated_rectangles(cnf.num_vars, cnf.clauses.iter().map(Vec::len)),
        )
    }
}

/// A formula beyond its [`FormulaLimits`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FormulaTooLarge {
    /// Too many variables.
    Variables {
        /// The variables.
        n: usize,
        /// The bound.
        limit: usize,
    },
    /// Too many clauses.
    Clauses {
        /// The clauses.
        m: usize,
        /// The bound.
        limit: usize,
    },
    /// The gadget would be too large.
    Rectangles {
        /// The variables.
        n: usize,
        /// The clauses.
        m: usize,
        /// The estimated rectangles.
        rectangles: u128,
        /// The bound.
        limit: usize,
    },
}

impl FormulaTooLarge {
    /// The bound exceeded.
    pub fn limit(&self) -> Limit {
        match self {
            FormulaTooLarge::Variables { .. } => Limit::Variables,
            FormulaTooLarge::Clauses { .. } => Limit::Clauses,
            FormulaTooLarge::Rectangles { .. } => Limit::Rectangles,
        }
    }
}

impl fmt::Display for FormulaTooLarge {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FormulaTooLarge::Variables { n, limit } => {
                write!(f, "{n} variables is more than the limit of {limit}")
            }
            FormulaTooLarge::Clauses { m, limit } => {
                write!(f, "{m} clauses is more than the limit of {limit}")
            }
            FormulaTooLarge::Rectangles {
                n,
                m,
                rectangles,
                limit,
            } => write!(
                f,
                "the gadget of {n} variables and {m} clauses would have about {rectangles} rectangles besides its frame, more than the limit of {limit}"
            ),
        }
    }
}

impl std::error::Error for FormulaTooLarge {}

/// A sweep of random formulas whose gadgets would be too large in all.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SweepTooLarge {
    /// The largest `(n, m)` of the sweep.
    pub largest: (usize, usize),
    /// The estimated rectangles of all its gadgets.
    pub total: u128,
    /// The bound.
    pub limit: usize,
}

impl fmt::Display for SweepTooLarge {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the sweep's gadgets (up to {} variables and {} clauses) would have about {} rectangles in all besides their frames, more than the limit of {}",
            self.largest.0, self.largest.1, self.total, self.limit
        )
    }
}

impl std::error::Error for SweepTooLarge {}

/// Refuses a sweep whose gadgets (`(n, m)` for each random formula) would have more than
/// `limit` rectangles in all ([`random_rectangles`]), before anything is generated.
pub fn check_sweep(
    sizes: impl IntoIterator<Item = (usize, usize)>,
    limit: usize,
) -> Result<(), SweepTooLarge> {
    let mut total = 0u128;
    let mut largest = (0, 0);
    for (n, m) in sizes {
        total += random_rectangles(n, m);
        largest = largest.max((n, m));
    }
    if total > limit as u128 {
        return Err(SweepTooLarge {
            largest,
            total,
            limit,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_name_the_bound_exceeded() {
        let l = FormulaLimits::VERIFY;
        assert_eq!(l.check(3, 10, 200), Ok(()));
        let e = l.check(101, 10, 200).unwrap_err();
        assert_eq!(e, FormulaTooLarge::Variables { n: 101, limit: 100 });
        assert_eq!(e.limit(), Limit::Variables);
        let e = l.check(3, 10, 3001).unwrap_err();
        assert_eq!(e.limit(), Limit::Rectangles);
        assert_eq!(l.dimacs().max_literals, 3000);
    }

    #[test]
    fn sweeps_add_up() {
        assert_eq!(random_rectangles(3, 10), estimated_rectangles(3, [3; 10]));
        let sizes = [(1, 4), (2, 9)];
        let total = random_rectangles(1, 4) + random_rectangles(2, 9);
        assert_eq!(check_sweep(sizes, total as usize), Ok(()));
        let e = check_sweep(sizes, total as usize - 1).unwrap_err();
        assert_eq!((e.largest, e.total), ((2, 9), total));
    }
}
