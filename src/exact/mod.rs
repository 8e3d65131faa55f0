//! Numbers and exact algebra.
//!
//! Exact parsing of input numbers ([`parse_rational`]), the [`Sign`] every
//! predicate returns, the common integer [`Grid`] of a model, and the
//! [`Kernel`]s the planners are generic over. Depends on nothing else in the crate.
//!
//! Rows of linear forms ([`RowSet`]) and the algorithms on them: the widening chain of
//! exact integers ([`num`]), fraction-free linear algebra ([`linalg`]), the exact LP with
//! certificates ([`lp`]) and its independent checker ([`certificate`]), all generic over
//! the kernel extension [`RowKernel`] ([`row_kernel`]).
//!
//! [`text`]: user text in messages, quoted, escaped and truncated (every error that echoes
//! input text uses it), and the byte-order mark every reader strips.

pub mod certificate;
mod dispatch;
mod grid;
mod intvec;
mod kernel;
mod kernel3;
pub mod linalg;
pub mod lp;
pub mod num;
mod parse;
pub mod row_kernel;
mod rows;
mod sign;
pub mod text;
/// The number layer under its former name, for `parse.rs` (kept until its owner moves it to
/// [`num`]).
pub use dispatch::{KernelChoice, KernelId};
pub use grid::{
    DEFAULT_MAX_GRID_BITS, Grid, GridTooLarge, ModelGrid, RatPoint, bits, fits_exact_i64,
    max_grid_bits, set_max_grid_bits,
};
pub use intvec::IntVec3;
pub use kernel::{
    Exact, ExactBig, ExactCoord, ExactOn, F64_MAX_MAGNITUDE, Kernel, KernelError, NAIVE_EPS,
    NaiveF64, RobustF64,
};
pub use kernel3::{Kernel3, exact_dot_sign};
pub use num::bounds::EXACT_I64_BITS;
pub use parse::{
    DEFAULT_MAX_DIGITS, MAX_EXPONENT, NumberError, format_rational, max_digits, parse_rational,
    set_max_digits,
};
pub use row_kernel::{RowKernel, RowNum, RowTask};
pub use rows::{RowError, RowSet};
pub use sign::Sign;
