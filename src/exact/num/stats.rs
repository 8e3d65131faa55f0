//! Filter statistics: per predicate, how many signs were asked, how many the approximate
//! stage could not decide, and how many reached big integers — CGAL's filter failure
//! counters (`CGAL_PROFILE`), always on.
//!
//! The counters are thread-local cells (no atomics, no locks: one increment per call of a
//! predicate, about a nanosecond); the planners run on one thread, so a caller that reads
//! them with [`take`] after a computation sees exactly that computation's counts.
//!
//! ```
//! use apart::exact::num::stats::{self, Predicate};
//! use apart::exact::{Exact, Kernel3};
//! stats::take();
//! let (x, y) = (Exact::from_ints3([1, 0, 0]), Exact::from_ints3([0, 1, 0]));
//! assert!(Exact::dot3(&x, &y).is_zero());
//! let s = stats::take();
//! let dot = s.get(Predicate::DirDot3).unwrap();
//! assert_eq!(dot.calls, 1);
//! assert_eq!(stats::take().total_calls(), 0);
//! ```

use std::cell::Cell;

/// The predicates that count their calls.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Predicate {
    /// `orient3d` of four grid points (a 3×3 determinant of grid differences).
    Orient3,
    /// The sign of `a · b` of two directions of S² ([`crate::exact::IntVec3`]).
    DirDot3,
    /// The sign of `det(a, b, c)` of three directions of S².
    DirDet3,
    /// Whether two directions of S² are equal (parallel, same sense).
    DirSame,
    /// `a·b` against `c·d` ([`super::vec::cmp_prod`]).
    CmpProd,
    /// The sign of `a·b − c·d − e·f` ([`super::vec::sign_prod3`]).
    SignProd3,
}

impl Predicate {
    /// Every predicate, in the order of the reports.
    pub const ALL: [Predicate; 6] = [
        Predicate::Orient3,
        Predicate::DirDot3,
        Predicate::DirDet3,
        Predicate::DirSame,
        Predicate::CmpProd,
        Predicate::SignProd3,
    ];

    /// Its name in reports (`"dir_det3"`, …).
    pub fn name(self) -> &'static str {
        match self {
            Predicate::Orient3 => "orient3",
            Predicate::DirDot3 => "dir_dot3",
            Predicate::DirDet3 => "dir_det3",
            Predicate::DirSame => "dir_same",
            Predicate::CmpProd => "cmp_prod",
            Predicate::SignProd3 => "sign_prod3",
        }
    }
}

const N: usize = Predicate::ALL.len();

thread_local! {
    static CALLS: [Cell<u64>; N] = const { [const { Cell::new(0) }; N] };
    static FAILURES: [Cell<u64>; N] = const { [const { Cell::new(0) }; N] };
    static BIG: [Cell<u64>; N] = const { [const { Cell::new(0) }; N] };
}

#[inline(always)]
fn bump(cells: &'static std::thread::LocalKey<[Cell<u64>; N]>, p: Predicate) {
    cells.with(|c| {
        let c = &c[p as usize];
        c.set(c.get() + 1);
    });
}

/// One call of predicate `p`.
#[inline(always)]
pub fn call(p: Predicate) {
    bump(&CALLS, p);
}

/// The approximate stage of `p` could not decide: the exact stage runs.
#[inline]
pub fn failure(p: Predicate) {
    bump(&FAILURES, p);
}

/// The exact stage of `p` went beyond the fixed widths, to big integers.
#[inline]
pub fn big(p: Predicate) {
    bump(&BIG, p);
}

/// The counts of one predicate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PredicateStats {
    /// The predicate.
    pub predicate: Predicate,
    /// Signs asked.
    pub calls: u64,
    /// Signs the approximate stage (the `f64` filter, or an overflow-checked machine-integer
    /// evaluation) could not decide.
    pub filter_failures: u64,
    /// Signs that needed big integers (beyond `I256`).
    pub big: u64,
}

impl PredicateStats {
    /// Filter failures per call (0 when never called).
    pub fn failure_rate(&self) -> f64 {
        if self.calls == 0 {
            0.0
        } else {
            self.filter_failures as f64 / self.calls as f64
        }
    }
}

/// The counts of every predicate called at least once.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FilterStats {
    /// Per predicate, in [`Predicate::ALL`] order.
    pub predicates: Vec<PredicateStats>,
}

impl FilterStats {
    /// The counts of one predicate, if it was called.
    pub fn get(&self, p: Predicate) -> Option<&PredicateStats> {
        self.predicates.iter().find(|s| s.predicate == p)
    }

    /// Calls of every predicate.
    pub fn total_calls(&self) -> u64 {
        self.predicates.iter().map(|s| s.calls).sum()
    }
}

/// The counts since the last call (on this thread), and resets them.
pub fn take() -> FilterStats {
    let read = |cells: &'static std::thread::LocalKey<[Cell<u64>; N]>| {
        cells.with(|c| c.each_ref().map(|x| x.replace(0)))
    };
    let (calls, failures, big) = (read(&CALLS), read(&FAILURES), read(&BIG));
    FilterStats {
        predicates: Predicate::ALL
            .iter()
            .filter(|&&p| calls[p as usize] > 0)
            .map(|&p| PredicateStats {
                predicate: p,
                calls: calls[p as usize],
                filter_failures: failures[p as usize],
                big: big[p as usize],
            })
            .collect(),
    }
}
