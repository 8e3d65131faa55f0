//! Numbers and exact algebra.
//!
//! Exact parsing of input numbers ([`parse_rational`]), the [`Sign`] every
//! predicate returns, the common integer [`Grid`] of a model, and the
//! [`Kernel`]s the planners are generic over. Depends on nothing else in the crate.
//!
//! Rows of linear forms ([`RowSet`]) and the algorithms on them: the widening chain of
//! exact integers ([`wide`]), fraction-free linear algebra ([`linalg`]), the exact LP with
//! certificates ([`lp`]) and its independent checker ([`certificate`]), all generic over
//! the kernel extension [`RowKernel`] ([`row_kernel`]).

pub mod certificate;
mod grid;
mod intvec;
mod kernel;
mod kernel3;
pub mod linalg;
pub mod lp;
mod parse;
pub mod row_kernel;
mod rows;
mod sign;
pub mod wide;

pub use grid::{Grid, bits};
pub use intvec::IntVec3;
pub use kernel::{
    EXACT_I64_BITS, Exact, ExactBig, F64_MAX_MAGNITUDE, Kernel, KernelError, NAIVE_EPS, NaiveF64,
    RobustF64, primitive,
};
pub use kernel3::{Kernel3, exact_dot_sign};
pub use parse::{MAX_EXPONENT, NumberError, format_rational, parse_rational};
pub use row_kernel::{RowKernel, RowNum, RowTask};
pub use rows::{RowError, RowSet};
pub use sign::Sign;
