//! The hardness experiments on the 3-SAT gadgets of Wilson et al. (`000`, Section 3 and
//! the Appendix; the gadget is [`crate::hardness::gadget`]): how the gadget grows with the
//! formula ([`sizes`]) and partitionability decided by brute force over subsets beside the
//! SAT solver ([`experiment`]).
//!
//! Both sweep random 3-SAT formulas of `m = round(ratio · n)` clauses, the ratio an exact
//! decimal or fraction ([`clauses_for`]), and refuse a sweep whose gadgets would be too
//! large in all before anything is generated ([`crate::hardness::gadget::check_sweep`]).

pub mod experiment;
pub mod sizes;

use crate::exact::NumberError;
use crate::exact::text::quote;
use num_rational::BigRational;
use num_traits::ToPrimitive;
use std::fmt;

/// A ratio of clauses to variables that is not usable.
#[derive(Clone, Debug, PartialEq)]
pub struct RatioError {
    /// The ratio as written.
    pub ratio: String,
    /// What is wrong.
    pub kind: RatioErrorKind,
}

/// What is wrong with a ratio.
#[derive(Clone, Debug, PartialEq)]
pub enum RatioErrorKind {
    /// Not an exact number.
    Number(NumberError),
    /// Negative.
    Negative,
    /// `round(ratio · n)` does not fit a `usize`.
    TooLarge,
}

impl fmt::Display for RatioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let q = quote(&self.ratio);
        match &self.kind {
            RatioErrorKind::Number(e) => write!(f, "{q}: {e}"),
            RatioErrorKind::Negative => write!(f, "{q}: must not be negative"),
            RatioErrorKind::TooLarge => write!(f, "{q}: too large"),
        }
    }
}

impl std::error::Error for RatioError {}

/// `round(ratio · n)` exactly, for a ratio given as an exact decimal or fraction.
///
/// ```
/// use apart::experiments::gadget::clauses_for;
/// assert_eq!(clauses_for("4.26", 10), Ok(43));
/// assert!(clauses_for("-1", 3).is_err());
/// ```
pub fn clauses_for(ratio: &str, n: usize) -> Result<usize, RatioError> {
    let err = |kind| RatioError {
        ratio: ratio.to_string(),
        kind,
    };
    let r = crate::exact::parse_rational(ratio).map_err(|e| err(RatioErrorKind::Number(e)))?;
    if r < BigRational::from_integer(0.into()) {
        return Err(err(RatioErrorKind::Negative));
    }
    let m = (r * BigRational::from_integer(n.into())).round();
    m.to_integer()
        .to_usize()
        .ok_or_else(|| err(RatioErrorKind::TooLarge))
}
