//! Why the infinitesimal planner could not answer: [`InfinitesimalError`].

use super::cone::EngineError;
use crate::exact::{KernelError, RowKernel};
use std::fmt;

/// Why the planner could not answer.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum InfinitesimalError {
    /// The kernel cannot represent the rows.
    Kernel(KernelError),
    /// A float kernel's LP failed.
    Numerical {
        /// The kernel.
        kernel: &'static str,
        /// What happened.
        message: String,
    },
    /// An LP answer did not verify (checked runs only).
    Certificate(String),
    /// The search ran out of its node budget before it could answer (no split found yet, or,
    /// for an [`Ndbg`](crate::blocking::Ndbg) visit, the covering twists incomplete).
    Budget {
        /// The node budget ([`SearchOptions::node_budget`](super::SearchOptions::node_budget)).
        budget: u64,
    },
}

impl fmt::Display for InfinitesimalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InfinitesimalError::Kernel(e) => write!(f, "{e}"),
            InfinitesimalError::Numerical { kernel, message } => {
                write!(f, "kernel {kernel}: {message}")
            }
            InfinitesimalError::Certificate(m) => write!(f, "an LP certificate failed: {m}"),
            InfinitesimalError::Budget { budget } => {
                write!(f, "the search ran out of its node budget ({budget} nodes)")
            }
        }
    }
}

impl std::error::Error for InfinitesimalError {}

impl From<KernelError> for InfinitesimalError {
    fn from(e: KernelError) -> InfinitesimalError {
        InfinitesimalError::Kernel(e)
    }
}

pub(super) fn engine_error<K: RowKernel>(e: EngineError) -> InfinitesimalError {
    match e {
        EngineError::Lp(l) => InfinitesimalError::Numerical {
            kernel: K::NAME,
            message: l.to_string(),
        },
        EngineError::Certificate(m) => InfinitesimalError::Certificate(m),
    }
}
