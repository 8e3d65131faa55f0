//! CNF formulas: the [`Cnf`] type, DIMACS input and output ([`parse_dimacs`],
//! [`Cnf::to_dimacs`]), a seeded random k-SAT generator (in [`crate::families`]) and a complete
//! SAT solver with an exact model counter ([`solve`], [`count_models`]).
//!
//! Depends on nothing else in the crate but `exact::text` (quoting in messages).

mod dimacs;
mod dpll;

pub use dimacs::{
    DimacsError, DimacsErrorKind, DimacsLimit, DimacsLimits, parse_dimacs, parse_dimacs_bounded,
};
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
    /// The formula in DIMACS CNF format, with optional comment lines first.
    ///
    /// ```
    /// use apart::hardness::cnf::{Cnf, parse_dimacs};
    /// let f = Cnf { num_vars: 3, clauses: vec![vec![1, -2, 3], vec![-1, 2]] };
    /// let text = f.to_dimacs(&["example"]);
    /// assert_eq!(text, "c example\np cnf 3 2\n1 -2 3 0\n-1 2 0\n");
    /// assert_eq!(parse_dimacs(&text).unwrap(), f);
    /// ```
    pub fn to_dimacs(&self, comments: &[&str]) -> String {
        let mut s = String::new();
        for c in comments {
            for line in c.lines() {
                s.push_str("c ");
                s.push_str(line);
                s.push('\n');
            }
        }
        s.push_str(&format!("p cnf {} {}\n", self.num_vars, self.clauses.len()));
        for c in &self.clauses {
            for l in c {
                s.push_str(&l.to_string());
                s.push(' ');
            }
            s.push_str("0\n");
        }
        s
    }

    /// Whether an assignment (`assignment[v - 1]` is the value of variable `v`) satisfies
    /// every clause.
    pub fn satisfied_by(&self, assignment: &[bool]) -> bool {
        evaluate(self, assignment)
    }
}
