//! The relational modules' own errors: [`FeasibilityError`] (a predicate that could not
//! answer) and [`SeparationError`] (a [`super::SeparationPlanner`] that could not answer).
//! The format's errors (a model or an oracle file refused) are in `io::relational`.
//!
//! Names are quoted, escaped and truncated when shown (`q`).

use crate::exact::KernelError;
use crate::exact::text::quote_with;
use crate::geom2::AssemblyError;
use std::error::Error;
use std::fmt;

/// User text in the relational modules' messages: single-quoted, escaped and truncated
/// ([`quote_with`]).
pub(crate) fn q(text: &str) -> String {
    quote_with(text, '\'')
}

/// Why a [`super::SeparationPlanner`] could not answer.
#[derive(Clone, Debug, PartialEq)]
pub enum SeparationError {
    /// The two sides' polygons are not a valid planar assembly (they overlap, …).
    Assembly(AssemblyError),
    /// The kernel cannot represent the sides' coordinates.
    Kernel(KernelError),
}

impl fmt::Display for SeparationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SeparationError::Assembly(e) => {
                write!(f, "the planar geometry is not a valid assembly: {e}")
            }
            SeparationError::Kernel(e) => e.fmt(f),
        }
    }
}

impl Error for SeparationError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            SeparationError::Assembly(e) => Some(e),
            // transparent: the kernel's message is this one's
            SeparationError::Kernel(e) => e.source(),
        }
    }
}

impl From<KernelError> for SeparationError {
    fn from(e: KernelError) -> SeparationError {
        SeparationError::Kernel(e)
    }
}

/// A predicate failed to answer.
#[derive(Clone, Debug, PartialEq)]
pub enum FeasibilityError {
    /// The global geometric check on a model without planar geometry.
    NoPlanarGeometry,
    /// The planner of the global geometric check could not answer.
    Separation(SeparationError),
    /// The AND/OR graph generation met more decompositions than its limit.
    TooManyDecompositions {
        /// The limit (`--max-decompositions`).
        limit: u64,
    },
}

impl fmt::Display for FeasibilityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FeasibilityError::NoPlanarGeometry => f.write_str(
                "the global geometric check needs planar geometry: every part needs a \"shape\": {\"polygon\": …}",
            ),
            FeasibilityError::Separation(e) => e.fmt(f),
            FeasibilityError::TooManyDecompositions { limit } => write!(
                f,
                "more than {limit} decompositions: stopped (raise --max-decompositions)"
            ),
        }
    }
}

impl Error for FeasibilityError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            // transparent: the planner's message is this one's
            FeasibilityError::Separation(e) => e.source(),
            _ => None,
        }
    }
}

impl From<SeparationError> for FeasibilityError {
    fn from(e: SeparationError) -> FeasibilityError {
        FeasibilityError::Separation(e)
    }
}
