//! The kernel table: which kernel runs a model, given the kernel asked for and the model's
//! bound. Every place that picks a kernel for a model — the command line, the tests, the
//! relational model's planner hook — goes through [`KernelChoice::resolve`] (or the macros
//! [`with_kernel!`](crate::with_kernel) and [`with_exact_kernel!`](crate::with_exact_kernel)
//! built on it); no caller picks [`ExactBig`](super::ExactBig) by hand.
//!
//! The exact kernel is one implementation, [`ExactOn`](super::ExactOn), generic over the
//! coordinate width of the number layer ([`ExactCoord`](super::ExactCoord)); this table is
//! where the width is chosen, from the model's bound ([`fits_exact_i64`](super::fits_exact_i64),
//! the bound of [`crate::exact::num::bounds`]):
//!
//! | asked for | model's grid fits [`EXACT_I64_BITS`](super::EXACT_I64_BITS) | kernel | label |
//! |---|---|---|---|
//! | exact | yes | [`Exact`](super::Exact) = `ExactOn<i64>` (`i64` coordinates, `i128` predicates) | `exact` |
//! | exact | no | [`ExactBig`](super::ExactBig) = `ExactOn<BigInt>` (big integers) | `exact (big integers)` |
//! | robust | either | [`RobustF64`](super::RobustF64) | `robust` |
//! | naive | either | [`NaiveF64`](super::NaiveF64) | `naive` |
//!
//! Rows (the infinitesimal planner, hyperplane arrangements) need no such choice: the exact
//! kernels widen by themselves there, from a bound proven on the input ([`super::num`]).

/// The kernel asked for (the values of the `--kernel` flag, with their help).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum KernelChoice {
    /// Exact integer arithmetic: the oracle.
    #[default]
    #[value(
        help = "Exact integer arithmetic (machine integers, big integers beyond 2^60): the oracle"
    )]
    Exact,
    /// `f64` coordinates with Shewchuk's adaptive predicates.
    #[value(help = "f64 coordinates with adaptive exact predicates (Shewchuk, `robust` crate)")]
    Robust,
    /// Plain `f64` with a relative epsilon.
    #[value(help = "Plain f64 with a relative epsilon of 1e-9")]
    Naive,
}

/// The kernel that runs a model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KernelId {
    /// [`super::Exact`].
    Exact,
    /// [`super::ExactBig`].
    ExactBig,
    /// [`super::RobustF64`].
    RobustF64,
    /// [`super::NaiveF64`].
    NaiveF64,
}

impl KernelChoice {
    /// The kernel that runs a model whose grid fits [`super::Exact`]'s bound (`fits_i64`) or
    /// not.
    ///
    /// ```
    /// use apart::exact::{KernelChoice, KernelId};
    /// assert_eq!(KernelChoice::Exact.resolve(true), KernelId::Exact);
    /// assert_eq!(KernelChoice::Exact.resolve(false), KernelId::ExactBig);
    /// assert_eq!(KernelChoice::Naive.resolve(false), KernelId::NaiveF64);
    /// ```
    pub fn resolve(self, fits_i64: bool) -> KernelId {
        match self {
            KernelChoice::Exact if fits_i64 => KernelId::Exact,
            KernelChoice::Exact => KernelId::ExactBig,
            KernelChoice::Robust => KernelId::RobustF64,
            KernelChoice::Naive => KernelId::NaiveF64,
        }
    }

    /// The name of the kernel that runs such a model, as printed in answers.
    pub fn label(self, fits_i64: bool) -> &'static str {
        match self.resolve(fits_i64) {
            KernelId::Exact => "exact",
            KernelId::ExactBig => "exact (big integers)",
            KernelId::RobustF64 => "robust",
            KernelId::NaiveF64 => "naive",
        }
    }
}

/// Runs a function generic over the kernel on the kernel of the table
/// ([`KernelChoice::resolve`]): `with_kernel!(choice, fits_i64, f, args…)` calls
/// `f::<K>(args…)`. `choice` is anything convertible into a [`KernelChoice`]; `f` is a
/// function name or a path such as `Self::f`.
///
/// ```
/// use apart::exact::{Exact, ExactBig, Kernel, KernelChoice, RobustF64};
/// use std::any::TypeId;
/// fn id<K: Kernel>() -> TypeId { TypeId::of::<K>() }
/// assert_eq!(apart::with_kernel!(KernelChoice::Exact, true, id,), TypeId::of::<Exact>());
/// assert_eq!(apart::with_kernel!(KernelChoice::Exact, false, id,), TypeId::of::<ExactBig>());
/// assert_eq!(apart::with_kernel!(KernelChoice::Robust, true, id,), TypeId::of::<RobustF64>());
/// ```
#[macro_export]
macro_rules! with_kernel {
    ($choice:expr, $fits:expr, $($f:ident)::+, $($arg:expr),*) => {
        match $crate::exact::KernelChoice::from($choice).resolve($fits) {
            $crate::exact::KernelId::Exact => $($f)::+::<$crate::exact::Exact>($($arg),*),
            $crate::exact::KernelId::ExactBig => $($f)::+::<$crate::exact::ExactBig>($($arg),*),
            $crate::exact::KernelId::RobustF64 => $($f)::+::<$crate::exact::RobustF64>($($arg),*),
            $crate::exact::KernelId::NaiveF64 => $($f)::+::<$crate::exact::NaiveF64>($($arg),*),
        }
    };
}

/// [`with_kernel!`](crate::with_kernel) with the exact choice: `f::<Exact>` when the model
/// fits the machine-integer bound, `f::<ExactBig>` otherwise — the oracle of every test
/// and experiment.
#[macro_export]
macro_rules! with_exact_kernel {
    ($fits:expr, $($f:ident)::+, $($arg:expr),*) => {
        if $fits {
            $($f)::+::<$crate::exact::Exact>($($arg),*)
        } else {
            $($f)::+::<$crate::exact::ExactBig>($($arg),*)
        }
    };
}
