//! The experiments: the library side of `apart compare`, `scaling`, `reproduce` and
//! `gadget sizes` / `gadget experiment`.
//!
//! Each experiment takes a plain settings struct (no flags) and returns a typed report;
//! the JSON, text and SVG forms of the reports are in [`crate::io::experiments`] and
//! [`crate::io::svg`]. Timings and fitted exponents ([`fit`]) are measurements in `f64`;
//! nothing geometric is computed in floats. Nothing here prints: progress goes through a
//! [`Progress`] passed in by the caller, and errors are typed.
//!
//! May depend on every module below `io` (`exact`, `geom*`, `arrangement`, `contact`,
//! `blocking`, `plan`, `motion`, `relational`, `hardness`); not on `io` or `cli`.

pub mod compare;
pub mod fit;
pub mod gadget;
pub mod reproduce;
pub mod scaling;

/// Where an experiment reports how far it has come (the command line draws a progress
/// bar on a terminal; `()` reports nothing).
pub trait Progress {
    /// A new stage begins (a new bar, named `name`).
    fn stage(&mut self, name: &'static str) {
        let _ = name;
    }
    /// `done` of `total` steps of the current stage are done.
    fn update(&mut self, done: usize, total: usize) {
        let _ = (done, total);
    }
    /// The current stage is over (its bar is removed).
    fn finish(&mut self) {}
}

impl Progress for () {}
