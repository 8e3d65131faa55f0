//! Numbers and exact algebra.
//!
//! Exact parsing of input numbers ([`parse_rational`]), the [`Sign`] every
//! predicate returns, the common integer [`Grid`] of a model, and the
//! [`Kernel`]s the planners are generic over. Depends on nothing else in the crate.

mod grid;
mod intvec;
mod kernel;
mod kernel3;
mod parse;
mod sign;

pub use grid::{Grid, bits};
pub use intvec::IntVec3;
pub use kernel::{
    EXACT_I64_BITS, Exact, ExactBig, F64_MAX_MAGNITUDE, Kernel, KernelError, NAIVE_EPS, NaiveF64,
    RobustF64, primitive,
};
pub use kernel3::{Kernel3, exact_dot_sign};
pub use parse::{MAX_EXPONENT, NumberError, format_rational, parse_rational};
pub use sign::Sign;
