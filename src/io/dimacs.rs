//! DIMACS CNF: the reader ([`parse_dimacs`], [`parse_dimacs_bounded`]) with its typed
//! errors naming the line, and the writer ([`ToDimacs`]) of a [`Cnf`].
//!
//! The format: comment lines starting with `c`, one header `p cnf N M`, then clauses as
//! whitespace-separated nonzero literals each terminated by `0` (a clause may span lines,
//! a line may hold several clauses). A line `%` ends the formula (SATLIB files end with
//! `%` and `0`). Every deviation is an error naming the line: a missing or malformed
//! header, a literal that is not an integer or names a variable beyond `N`, a clause count
//! different from `M`, a last clause without its `0`. A leading UTF-8 byte-order mark is
//! skipped.
//!
//! [`parse_dimacs_bounded`] also refuses, at the header (before anything is allocated for
//! them) or as soon as the count is passed, formulas beyond [`DimacsLimits`]: what a caller
//! allocates per variable or per clause is then bounded by its limits, not by a number
//! written in a 19-byte file.

use crate::exact::text::quote;
use crate::hardness::cnf::{Cnf, DimacsLimit, DimacsLimits};
use std::fmt;

/// What is wrong with a DIMACS text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DimacsErrorKind {
    /// No `p cnf` header before the end of the text.
    NoHeader,
    /// The header line is not `p cnf N M` with two non-negative integers.
    BadHeader(String),
    /// A second header.
    DuplicateHeader,
    /// A clause literal before the header.
    ClauseBeforeHeader,
    /// A token that is not an integer literal.
    BadLiteral(String),
    /// A literal whose variable exceeds the header's `N`.
    VariableOutOfRange {
        /// The literal.
        literal: i64,
        /// The header's number of variables.
        num_vars: usize,
    },
    /// The number of clauses differs from the header's `M`.
    ClauseCount {
        /// The header's `M`.
        expected: usize,
        /// Clauses found.
        found: usize,
    },
    /// The last clause is not terminated by `0`.
    Unterminated,
    /// Beyond a bound of [`DimacsLimits`].
    TooLarge {
        /// Which bound.
        what: DimacsLimit,
        /// The number declared (or read so far).
        found: u64,
        /// The bound.
        limit: u64,
    },
}

/// A DIMACS error with the (1-based) line where it was found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DimacsError {
    /// 1-based line number (the last line for end-of-text errors).
    pub line: usize,
    /// The problem.
    pub kind: DimacsErrorKind,
}

impl fmt::Display for DimacsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: ", self.line)?;
        match &self.kind {
            DimacsErrorKind::NoHeader => write!(f, "no \"p cnf N M\" header"),
            DimacsErrorKind::BadHeader(h) => {
                write!(f, "malformed header {} (expected \"p cnf N M\")", quote(h))
            }
            DimacsErrorKind::DuplicateHeader => write!(f, "a second \"p\" header"),
            DimacsErrorKind::ClauseBeforeHeader => write!(f, "a clause before the header"),
            DimacsErrorKind::BadLiteral(t) => write!(f, "{} is not an integer literal", quote(t)),
            DimacsErrorKind::VariableOutOfRange { literal, num_vars } => write!(
                f,
                "literal {literal} names a variable beyond the {num_vars} of the header"
            ),
            DimacsErrorKind::ClauseCount { expected, found } => write!(
                f,
                "the header announces {expected} clauses, the file has {found}"
            ),
            DimacsErrorKind::Unterminated => write!(f, "the last clause is not terminated by 0"),
            DimacsErrorKind::TooLarge { what, found, limit } => write!(
                f,
                "{found} {} is more than the limit of {limit}",
                what.name()
            ),
        }
    }
}

impl std::error::Error for DimacsError {}

/// Reads a DIMACS CNF text.
///
/// Complexity: linear in the text.
///
/// ```
/// use apart::io::dimacs::{parse_dimacs, DimacsErrorKind};
/// let f = parse_dimacs("c a comment\np cnf 2 2\n1 -2 0 2\n 0\n").unwrap();
/// assert_eq!(f.clauses, vec![vec![1, -2], vec![2]]);
/// let e = parse_dimacs("p cnf 2 1\n1 3 0\n").unwrap_err();
/// assert_eq!(e.line, 2);
/// assert!(matches!(e.kind, DimacsErrorKind::VariableOutOfRange { literal: 3, num_vars: 2 }));
/// ```
pub fn parse_dimacs(text: &str) -> Result<Cnf, DimacsError> {
    parse_dimacs_bounded(text, &DimacsLimits::unbounded())
}

/// [`parse_dimacs`] within `limits`: a header declaring more variables or clauses than
/// allowed is refused at its line, before any clause is read; more literals than allowed
/// are refused as soon as they are read.
///
/// ```
/// use apart::hardness::cnf::{DimacsLimit, DimacsLimits};
/// use apart::io::dimacs::{parse_dimacs_bounded, DimacsErrorKind};
/// let limits = DimacsLimits { max_variables: 100, max_clauses: 10, max_literals: 30 };
/// let e = parse_dimacs_bounded("p cnf 1000000000 0\n", &limits).unwrap_err();
/// assert_eq!(e.line, 1);
/// assert!(matches!(e.kind, DimacsErrorKind::TooLarge { what: DimacsLimit::Variables, .. }));
/// assert!(parse_dimacs_bounded("p cnf 3 1\n1 -2 3 0\n", &limits).is_ok());
/// ```
pub fn parse_dimacs_bounded(text: &str, limits: &DimacsLimits) -> Result<Cnf, DimacsError> {
    let text = crate::exact::text::strip_bom(text);
    let mut header: Option<(usize, usize)> = None;
    let mut literals = 0usize;
    let mut clauses: Vec<Vec<i32>> = Vec::new();
    let mut current: Vec<i32> = Vec::new();
    let mut last_line = 1usize;
    for (k, raw) in text.lines().enumerate() {
        let line_no = k + 1;
        last_line = line_no;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('c') {
            continue;
        }
        if line.starts_with('%') {
            break;
        }
        let err = |kind| DimacsError {
            line: line_no,
            kind,
        };
        if line.starts_with('p') {
            if header.is_some() {
                return Err(err(DimacsErrorKind::DuplicateHeader));
            }
            let t: Vec<&str> = line.split_whitespace().collect();
            let bad = || err(DimacsErrorKind::BadHeader(line.to_string()));
            if t.len() != 4 || t[0] != "p" || t[1] != "cnf" {
                return Err(bad());
            }
            let n: usize = t[2].parse().map_err(|_| bad())?;
            let m: usize = t[3].parse().map_err(|_| bad())?;
            if n > i32::MAX as usize {
                return Err(bad());
            }
            for (what, found) in [(DimacsLimit::Variables, n), (DimacsLimit::Clauses, m)] {
                if found > limits.get(what) {
                    return Err(err(DimacsErrorKind::TooLarge {
                        what,
                        found: found as u64,
                        limit: limits.get(what) as u64,
                    }));
                }
            }
            header = Some((n, m));
            continue;
        }
        let Some((n, _)) = header else {
            return Err(err(DimacsErrorKind::ClauseBeforeHeader));
        };
        for tok in line.split_whitespace() {
            let lit: i64 = tok
                .parse()
                .map_err(|_| err(DimacsErrorKind::BadLiteral(tok.to_string())))?;
            if lit == 0 {
                clauses.push(std::mem::take(&mut current));
                continue;
            }
            if lit.unsigned_abs() > n as u64 {
                return Err(err(DimacsErrorKind::VariableOutOfRange {
                    literal: lit,
                    num_vars: n,
                }));
            }
            literals += 1;
            if literals > limits.max_literals {
                return Err(err(DimacsErrorKind::TooLarge {
                    what: DimacsLimit::Literals,
                    found: literals as u64,
                    limit: limits.max_literals as u64,
                }));
            }
            current.push(lit as i32);
        }
    }
    let Some((n, m)) = header else {
        return Err(DimacsError {
            line: last_line,
            kind: DimacsErrorKind::NoHeader,
        });
    };
    if !current.is_empty() {
        return Err(DimacsError {
            line: last_line,
            kind: DimacsErrorKind::Unterminated,
        });
    }
    if clauses.len() != m {
        return Err(DimacsError {
            line: last_line,
            kind: DimacsErrorKind::ClauseCount {
                expected: m,
                found: clauses.len(),
            },
        });
    }
    Ok(Cnf {
        num_vars: n,
        clauses,
    })
}

/// The DIMACS text of a formula (read back by [`parse_dimacs`] to the same formula).
pub trait ToDimacs {
    /// The formula in DIMACS CNF format, with optional comment lines first.
    fn to_dimacs(&self, comments: &[&str]) -> String;
}

impl ToDimacs for Cnf {
    ///
    /// ```
    /// use apart::hardness::cnf::Cnf;
    /// use apart::io::dimacs::{ToDimacs, parse_dimacs};
    /// let f = Cnf { num_vars: 3, clauses: vec![vec![1, -2, 3], vec![-1, 2]] };
    /// let text = f.to_dimacs(&["example"]);
    /// assert_eq!(text, "c example\np cnf 3 2\n1 -2 3 0\n-1 2 0\n");
    /// assert_eq!(parse_dimacs(&text).unwrap(), f);
    /// ```
    fn to_dimacs(&self, comments: &[&str]) -> String {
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
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kind(text: &str) -> DimacsErrorKind {
        parse_dimacs(text).unwrap_err().kind
    }

    #[test]
    fn errors_name_the_problem() {
        assert_eq!(kind("c only\n"), DimacsErrorKind::NoHeader);
        assert!(matches!(kind("p cnf x 2\n"), DimacsErrorKind::BadHeader(_)));
        assert!(matches!(
            kind("p dnf 1 1\n1 0\n"),
            DimacsErrorKind::BadHeader(_)
        ));
        assert_eq!(
            kind("p cnf 1 1\np cnf 1 1\n"),
            DimacsErrorKind::DuplicateHeader
        );
        assert_eq!(
            kind("1 0\np cnf 1 1\n"),
            DimacsErrorKind::ClauseBeforeHeader
        );
        assert_eq!(
            kind("p cnf 2 1\n1 y 0\n"),
            DimacsErrorKind::BadLiteral("y".into())
        );
        assert_eq!(
            kind("p cnf 2 2\n1 2 0\n"),
            DimacsErrorKind::ClauseCount {
                expected: 2,
                found: 1
            }
        );
        assert_eq!(kind("p cnf 2 1\n1 2\n"), DimacsErrorKind::Unterminated);
        let e = parse_dimacs("p cnf 2 1\n\n1 -5 0\n").unwrap_err();
        assert_eq!(e.line, 3);
        assert_eq!(
            e.to_string(),
            "line 3: literal -5 names a variable beyond the 2 of the header"
        );
    }

    #[test]
    fn limits_are_checked_at_the_header() {
        let small = DimacsLimits {
            max_variables: 10,
            max_clauses: 2,
            max_literals: 4,
        };
        for (text, what, line) in [
            ("c x\np cnf 11 1\n1 0\n", DimacsLimit::Variables, 2),
            ("p cnf 2 3\n1 0\n", DimacsLimit::Clauses, 1),
            ("p cnf 3 2\n1 2 3\n-1 -2 0\n", DimacsLimit::Literals, 3),
        ] {
            let e = parse_dimacs_bounded(text, &small).unwrap_err();
            assert_eq!(e.line, line, "{text:?}");
            assert!(matches!(e.kind, DimacsErrorKind::TooLarge { what: w, .. } if w == what));
        }
        let e = parse_dimacs_bounded("p cnf 1000000000 0\n", &small).unwrap_err();
        assert_eq!(
            e.to_string(),
            "line 1: 1000000000 variables is more than the limit of 10"
        );
        // a byte-order mark is skipped; the unbounded parser still reads large headers
        assert_eq!(
            parse_dimacs("\u{feff}p cnf 1 1\n1 0\n").unwrap().num_vars,
            1
        );
        assert_eq!(
            parse_dimacs("p cnf 1000000 0\n").unwrap().num_vars,
            1_000_000
        );
        // messages quote and truncate what they echo
        let e = parse_dimacs(&format!("p cnf 1 1\n{}\n", "x".repeat(10_000))).unwrap_err();
        assert!(e.to_string().len() < 150, "{e}");
    }

    #[test]
    fn satlib_ending_and_empty_clause() {
        let f = parse_dimacs("p cnf 3 2\n1 2 3 0\n0\n%\n0\n").unwrap();
        assert_eq!(f.clauses, vec![vec![1, 2, 3], vec![]]);
        let f = parse_dimacs("p cnf 0 0\n").unwrap();
        assert_eq!(f.num_vars, 0);
    }
}
