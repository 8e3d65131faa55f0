//! CNF formulas: the [`Cnf`] type, the bounds a reader of one keeps to ([`DimacsLimits`];
//! DIMACS input and output are `io::dimacs`), a seeded random k-SAT generator (in [`crate::families`]) and a complete
//! SAT solver with an exact model counter ([`solve`], [`count_models`]).
//!
//! Depends on nothing else in the crate but `exact::text` (quoting in messages).

mod dpll;

pub use dpll::{
    SolveStats, brute_force_count, count_models, count_models_bounded, evaluate, solve,
    solve_bounded, solve_with_stats,
};

/// A formula in conjunctive normal form over variables `1..=num_vars`.
///
/// A literal is a nonzero `i32`: `v` is the variable `v`, `-v` its negation (DIMACS
/// convention). Clauses may have any length (an empty clause is unsatisfiable) and may
/// repeat literals.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Cnf {
    /// Number of variables (`n`).
    pub num_vars: usize,
    /// The clauses (`m` of them).
    pub clauses: Vec<Vec<i32>>,
}

impl Cnf {
    /// Whether an assignment (`assignment[v - 1]` is the value of variable `v`) satisfies
    /// every clause.
    pub fn satisfied_by(&self, assignment: &[bool]) -> bool {
        evaluate(self, assignment)
    }
}

/// What a [`DimacsLimits`] bound is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DimacsLimit {
    /// The number of variables (the header's `N`).
    Variables,
    /// The number of clauses (the header's `M`, or the clauses read).
    Clauses,
    /// The number of literals read (all clauses together).
    Literals,
}

impl DimacsLimit {
    /// `"variables"`, `"clauses"` or `"literals"`.
    pub fn name(self) -> &'static str {
        match self {
            DimacsLimit::Variables => "variables",
            DimacsLimit::Clauses => "clauses",
            DimacsLimit::Literals => "literals",
        }
    }
}

/// Bounds for a DIMACS reader (`io::dimacs::parse_dimacs_bounded`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DimacsLimits {
    /// Most variables (`N` of the header).
    pub max_variables: usize,
    /// Most clauses (`M` of the header).
    pub max_clauses: usize,
    /// Most literals in all clauses together.
    pub max_literals: usize,
}

impl DimacsLimits {
    /// No bound beyond the format's (`N ≤ i32::MAX`).
    pub fn unbounded() -> DimacsLimits {
        DimacsLimits {
            max_variables: i32::MAX as usize,
            max_clauses: usize::MAX,
            max_literals: usize::MAX,
        }
    }

    /// The bound of one kind.
    pub fn get(&self, what: DimacsLimit) -> usize {
        match what {
            DimacsLimit::Variables => self.max_variables,
            DimacsLimit::Clauses => self.max_clauses,
            DimacsLimit::Literals => self.max_literals,
        }
    }
}
