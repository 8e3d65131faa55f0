//! Helpers shared by the subcommands: loading models, choosing kernels, formatting.

use super::{Error, KernelChoice};
use crate::blocking::PartSet;
use crate::geom2::Assembly2;
use crate::io::{assembly2_from_json, parse_json};
use crate::plan::FreeDirections;
use num_bigint::BigInt;
use serde_json::{Value, json};
use std::path::Path;

/// Reads and validates a planar assembly file; errors are prefixed with the file name.
pub fn load_assembly2(path: &Path) -> Result<Assembly2, Error> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::file(path, format!("cannot read: {e}")))?;
    let doc = parse_json(&text).map_err(|e| Error::file(path, e))?;
    assembly2_from_json(&doc).map_err(|e| Error::file(path, e))
}

/// Runs a generic function on the kernel chosen (exact picks the machine-integer kernel when
/// the model's grid fits it, big integers otherwise).
#[macro_export]
#[doc(hidden)]
macro_rules! with_kernel {
    ($choice:expr, $fits:expr, $f:ident, $($arg:expr),*) => {
        match $choice {
            $crate::cli::KernelChoice::Exact => {
                if $fits { $f::<$crate::exact::Exact>($($arg),*) } else { $f::<$crate::exact::ExactBig>($($arg),*) }
            }
            $crate::cli::KernelChoice::Robust => $f::<$crate::exact::RobustF64>($($arg),*),
            $crate::cli::KernelChoice::Naive => $f::<$crate::exact::NaiveF64>($($arg),*),
        }
    };
}

/// The name of a kernel choice for a model, as printed.
pub fn kernel_label(choice: KernelChoice, fits_i64: bool) -> &'static str {
    match choice {
        KernelChoice::Exact if fits_i64 => "exact",
        KernelChoice::Exact => "exact (big integers)",
        KernelChoice::Robust => "robust",
        KernelChoice::Naive => "naive",
    }
}

/// Part names of a set.
pub fn names_of(names: &[String], set: &PartSet) -> Vec<String> {
    set.iter().map(|i| names[i].clone()).collect()
}

/// Part names of a set for text output: `a, b, c`, abbreviated beyond 12 names.
pub fn names_text(names: &[String], set: &PartSet) -> String {
    let n = set.len();
    if n <= 12 {
        return names_of(names, set).join(", ");
    }
    let head: Vec<String> = set.iter().take(8).map(|i| names[i].clone()).collect();
    format!("{}, … ({} parts)", head.join(", "), n)
}

/// An integer vector as JSON.
pub fn vec_json(v: &[BigInt]) -> Value {
    crate::io::json::ints_json(v)
}

/// A vector as `(x, y)` text.
pub fn vec_text(v: &[BigInt]) -> String {
    let s: Vec<String> = v.iter().map(|x| x.to_string()).collect();
    format!("({})", s.join(", "))
}

/// Free directions as JSON: `{"at": [x, y]}` or `{"from": [..], "to": [..]}`.
pub fn free_json(d: &FreeDirections) -> Value {
    match d {
        FreeDirections::At(v) => json!({"at": vec_json(v)}),
        FreeDirections::Arc { from, to } => json!({"from": vec_json(from), "to": vec_json(to)}),
        FreeDirections::Circle => json!({"circle": true}),
    }
}

/// Free directions as text.
pub fn free_text(d: &FreeDirections) -> String {
    match d {
        FreeDirections::At(v) => format!("exactly {}", vec_text(v)),
        FreeDirections::Arc { from, to } => format!(
            "closed arc {} → {} (counter-clockwise)",
            vec_text(from),
            vec_text(to)
        ),
        FreeDirections::Circle => "every direction".to_string(),
    }
}

/// A progress bar on stderr (drawn only when stderr is a terminal and not quiet).
pub struct Progress {
    bar: Option<indicatif::ProgressBar>,
}

impl Progress {
    /// A bar with a message; hidden when `quiet`.
    pub fn new(quiet: bool, message: &'static str) -> Progress {
        use std::io::IsTerminal;
        if quiet || !std::io::stderr().is_terminal() {
            return Progress { bar: None };
        }
        let bar = indicatif::ProgressBar::new(0);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({elapsed})")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar.set_message(message);
        Progress { bar: Some(bar) }
    }

    /// Sets the position and length.
    pub fn update(&self, done: usize, total: usize) {
        if let Some(b) = &self.bar {
            b.set_length(total as u64);
            b.set_position(done as u64);
        }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
