//! The formula of `apart gadget` (Wilson et al., `000`, Section 3): a DIMACS file or a
//! random 3-SAT formula `N,M,SEED`, read within [`FormulaLimits`] before anything is built,
//! each refusal naming the limit's flag ([`limit_flag`]).
//!
//! A DIMACS file beyond the limits is refused at its header or as soon as the count is
//! passed, a random formula before it is generated, and the gadget's estimated size
//! ([`crate::hardness::gadget::estimated_rectangles`]) before it is built.

use crate::families::random_ksat;
use crate::hardness::cnf::{Cnf, DimacsLimit};
use crate::hardness::gadget::{FormulaLimits, FormulaTooLarge, Limit, random_rectangles};
use crate::io::dimacs::{DimacsError, DimacsErrorKind, parse_dimacs_bounded};
use std::fmt;
use std::path::{Path, PathBuf};

/// The flag raising a limit.
pub fn limit_flag(limit: Limit) -> &'static str {
    match limit {
        Limit::Variables => "--max-variables",
        Limit::Clauses => "--max-clauses",
        Limit::Rectangles => "--max-rectangles",
    }
}

/// Why a formula was refused.
#[derive(Debug)]
pub enum FormulaError {
    /// `--random` is not `N,M,SEED` (three non-negative integers, `N ≥ 1`).
    BadRandom {
        /// The value as given.
        spec: String,
    },
    /// The formula is beyond a limit.
    TooLarge {
        /// Where the formula came from (a file name or `--random`).
        label: String,
        /// Which limit, by how much.
        error: FormulaTooLarge,
    },
    /// The DIMACS file is malformed or beyond a limit at its header or its counts.
    Dimacs {
        /// The file.
        path: PathBuf,
        /// The problem.
        error: DimacsError,
    },
}

impl fmt::Display for FormulaError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FormulaError::BadRandom { spec } => write!(
                f,
                "--random: expected N,M,SEED (three non-negative integers, N ≥ 1, e.g. 4,10,1), found {}",
                crate::exact::text::quote(spec)
            ),
            FormulaError::TooLarge { label, error } => write!(
                f,
                "{label}: {error} (raise it with {})",
                limit_flag(error.limit())
            ),
            FormulaError::Dimacs { path, error } => {
                write!(f, "{}: {error}", path.display())?;
                if let DimacsErrorKind::TooLarge { what, .. } = &error.kind {
                    let limit = match what {
                        DimacsLimit::Variables => Limit::Variables,
                        DimacsLimit::Clauses => Limit::Clauses,
                        DimacsLimit::Literals => Limit::Rectangles,
                    };
                    write!(f, " (raise it with {})", limit_flag(limit))?;
                }
                Ok(())
            }
        }
    }
}

impl std::error::Error for FormulaError {}

/// Parses `N,M,SEED` within `limits`: a formula beyond them is refused before it is
/// generated.
pub fn parse_random(
    spec: &str,
    limits: &FormulaLimits,
) -> Result<(usize, usize, u64), FormulaError> {
    let bad = || FormulaError::BadRandom {
        spec: spec.to_string(),
    };
    let t: Vec<&str> = spec.split(',').map(str::trim).collect();
    if t.len() != 3 {
        return Err(bad());
    }
    let n: usize = t[0].parse().map_err(|_| bad())?;
    let m: usize = t[1].parse().map_err(|_| bad())?;
    let seed: u64 = t[2].parse().map_err(|_| bad())?;
    if n == 0 {
        return Err(bad());
    }
    // generation time grows quadratically in n (about 8 s at n = 20000 on 2 cores)
    limits
        .check(n, m, random_rectangles(n, m))
        .map_err(|error| FormulaError::TooLarge {
            label: "--random".into(),
            error,
        })?;
    Ok((n, m, seed))
}

/// The random 3-SAT formula of `N,M,SEED` within `limits`, and its label
/// (`--random N,M,SEED`).
pub fn random_formula(spec: &str, limits: &FormulaLimits) -> Result<(Cnf, String), FormulaError> {
    let (n, m, seed) = parse_random(spec, limits)?;
    Ok((random_ksat(n, m, 3, seed), format!("--random {spec}")))
}

/// The formula of the DIMACS text of `path` within `limits`, and its label (the file name).
pub fn dimacs_formula(
    path: &Path,
    text: &str,
    limits: &FormulaLimits,
) -> Result<(Cnf, String), FormulaError> {
    let cnf =
        parse_dimacs_bounded(text, &limits.dimacs()).map_err(|error| FormulaError::Dimacs {
            path: path.to_path_buf(),
            error,
        })?;
    let label = path.display().to_string();
    match limits.check_cnf(&cnf) {
        Ok(()) => Ok((cnf, label)),
        Err(error) => Err(FormulaError::TooLarge { label, error }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn random_specs() {
        let l = FormulaLimits::GENERATE;
        assert_eq!(parse_random("4, 10,1", &l).unwrap(), (4, 10, 1));
        for bad in ["", "4,10", "0,3,1", "a,1,1", "4,10,1,2", "-1,2,3"] {
            let e = parse_random(bad, &l).unwrap_err();
            assert!(matches!(e, FormulaError::BadRandom { .. }), "{bad}");
            assert!(e.to_string().starts_with("--random: expected N,M,SEED"));
        }
        let e = parse_random("100000,1,1", &l).unwrap_err();
        assert!(e.to_string().starts_with("--random: "), "{e}");
        assert!(
            e.to_string().ends_with("(raise it with --max-variables)"),
            "{e}"
        );
        let (cnf, label) = random_formula("3,4,7", &l).unwrap();
        assert_eq!(
            (cnf.num_vars, cnf.clauses.len(), label.as_str()),
            (3, 4, "--random 3,4,7")
        );
    }

    #[test]
    fn dimacs_limits_name_their_flag() {
        let p = Path::new("f.cnf");
        let (cnf, label) =
            dimacs_formula(p, "p cnf 2 1\n1 -2 0\n", &FormulaLimits::VERIFY).unwrap();
        assert_eq!((cnf.num_vars, label.as_str()), (2, "f.cnf"));
        let few = FormulaLimits {
            variables: 1,
            ..FormulaLimits::VERIFY
        };
        let e = dimacs_formula(p, "p cnf 2 1\n1 -2 0\n", &few).unwrap_err();
        assert!(e.to_string().starts_with("f.cnf: "), "{e}");
        assert!(
            e.to_string().ends_with("(raise it with --max-variables)"),
            "{e}"
        );
        let e = dimacs_formula(p, "1 0\n", &FormulaLimits::VERIFY).unwrap_err();
        assert!(!e.to_string().contains("raise it"), "{e}");
    }
}
