//! Helpers shared by the subcommands: choosing kernels, formatting, progress bars, flag values.

use super::KernelChoice;
use crate::blocking::PartSet;
use crate::plan::FreeDirections;
use num_bigint::BigInt;
use serde_json::{Value, json};

/// The name of a kernel choice for a model, as printed.
pub fn kernel_label(choice: KernelChoice, fits_i64: bool) -> &'static str {
    crate::exact::KernelChoice::from(choice).label(fits_i64)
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

    /// A new stage whose length is unknown (e.g. the arrangement built once every pair is
    /// done): the message changes and the elapsed time keeps ticking.
    pub fn phase(&self, message: &'static str) {
        if let Some(b) = &self.bar {
            b.set_message(message);
            b.enable_steady_tick(std::time::Duration::from_millis(250));
        }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

/// The progress of an experiment ([`crate::experiments::Progress`]) as progress bars on
/// stderr: one [`Progress`] bar per stage, none when quiet or not on a terminal.
pub struct Bars {
    quiet: bool,
    bar: Option<(&'static str, Progress)>,
}

impl Bars {
    /// No bar yet (the first stage draws one).
    pub fn new(quiet: bool) -> Bars {
        Bars { quiet, bar: None }
    }
    /// A bar for the stage `name` from the start.
    pub fn with_stage(quiet: bool, name: &'static str) -> Bars {
        Bars {
            quiet,
            bar: Some((name, Progress::new(quiet, name))),
        }
    }
    /// The name of the current stage.
    pub fn current(&self) -> Option<&'static str> {
        self.bar.as_ref().map(|b| b.0)
    }
}

impl crate::experiments::Progress for Bars {
    fn stage(&mut self, name: &'static str) {
        if let Some((_, b)) = &self.bar {
            b.finish();
        }
        self.bar = Some((name, Progress::new(self.quiet, name)));
    }
    fn update(&mut self, done: usize, total: usize) {
        if let Some((_, b)) = &self.bar {
            b.update(done, total);
        }
    }
    fn finish(&mut self) {
        if let Some((_, b)) = &self.bar {
            b.finish();
        }
    }
}

/// What the subcommands need to print an NDBG's answers, in either dimension.
pub trait Describe: crate::blocking::Ndbg {
    /// Free cells as JSON entries.
    fn free_entries(&self, free: &Self::FreeSet) -> Vec<Value>;
    /// Free cells as text lines.
    fn free_lines(&self, free: &Self::FreeSet) -> Vec<String>;
    /// A motion as JSON.
    fn motion_json(&self, m: &Self::Motion) -> Value;
    /// A motion as text.
    fn motion_text(&self, m: &Self::Motion) -> String;
    /// Extra JSON fields describing the arrangement.
    fn stats(&self) -> serde_json::Map<String, Value>;
}

impl<K: crate::exact::Kernel> Describe for crate::plan::TranslationNdbg2<K> {
    fn free_entries(&self, free: &Self::FreeSet) -> Vec<Value> {
        self.describe(free).iter().map(free_json).collect()
    }
    fn free_lines(&self, free: &Self::FreeSet) -> Vec<String> {
        self.describe(free).iter().map(free_text).collect()
    }
    fn motion_json(&self, m: &[BigInt; 2]) -> Value {
        vec_json(m)
    }
    fn motion_text(&self, m: &[BigInt; 2]) -> String {
        vec_text(m)
    }
    fn stats(&self) -> serde_json::Map<String, Value> {
        let mut o = serde_json::Map::new();
        o.insert("dimension".into(), json!(2));
        o.insert("critical_directions".into(), json!(self.directions().len()));
        o.insert("piece_pairs".into(), json!(self.piece_pairs));
        o
    }
}

/// A free cell of S² as JSON.
pub fn free3_json(c: &crate::plan::FreeCell3) -> Value {
    use crate::plan::FreeCell3;
    match c {
        FreeCell3::At(v) => json!({"kind": "vertex", "at": vec_json(v)}),
        FreeCell3::Arc { from, to, normal } => {
            json!({"kind": "arc", "from": vec_json(from), "to": vec_json(to), "normal": vec_json(normal)})
        }
        FreeCell3::Circle { normal } => json!({"kind": "circle", "normal": vec_json(normal)}),
        FreeCell3::Face { interior } => json!({"kind": "face", "interior": vec_json(interior)}),
    }
}

/// A free cell of S² as text.
pub fn free3_text(c: &crate::plan::FreeCell3) -> String {
    use crate::plan::FreeCell3;
    match c {
        FreeCell3::At(v) => format!("exactly {}", vec_text(v)),
        FreeCell3::Arc { from, to, normal } => {
            format!(
                "arc {} → {} of the great circle ⟂ {} (counter-clockwise about it)",
                vec_text(from),
                vec_text(to),
                vec_text(normal)
            )
        }
        FreeCell3::Circle { normal } => format!("the whole great circle ⟂ {}", vec_text(normal)),
        FreeCell3::Face { interior } => format!(
            "a face (region) of directions around {}",
            vec_text(interior)
        ),
    }
}

impl<K: crate::exact::Kernel3> Describe for crate::plan::TranslationNdbg3<K> {
    fn free_entries(&self, free: &Self::FreeSet) -> Vec<Value> {
        self.describe(free).iter().map(free3_json).collect()
    }
    fn free_lines(&self, free: &Self::FreeSet) -> Vec<String> {
        self.describe(free).iter().map(free3_text).collect()
    }
    fn motion_json(&self, m: &[BigInt; 3]) -> Value {
        vec_json(m)
    }
    fn motion_text(&self, m: &[BigInt; 3]) -> String {
        vec_text(m)
    }
    fn stats(&self) -> serde_json::Map<String, Value> {
        let (v, e, f) = self.arrangement.cell_counts();
        let mut o = serde_json::Map::new();
        o.insert("dimension".into(), json!(3));
        o.insert("arrangement".into(), json!({"vertices": v, "edges": e, "faces": f, "circles": self.arrangement.circles.len()}));
        o.insert("piece_pairs".into(), json!(self.piece_pairs));
        o
    }
}

/// Why a flag value was refused (clap prints it after the flag and the value).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FlagError {
    /// Zero where a positive integer is needed.
    Zero,
    /// Not an integer of the flag's type.
    NotAnInteger(std::num::ParseIntError),
    /// Not an exact number of seconds.
    NotSeconds {
        /// The value as given.
        text: String,
    },
    /// Seconds below 1 ns or beyond a year.
    SecondsOutOfRange,
}

impl std::fmt::Display for FlagError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FlagError::Zero => f.write_str("must be at least 1"),
            FlagError::NotAnInteger(e) => e.fmt(f),
            FlagError::NotSeconds { text } => write!(
                f,
                "{} is not a number of seconds",
                crate::exact::text::quote(text)
            ),
            FlagError::SecondsOutOfRange => {
                f.write_str("must be at least 1 ns and at most a year (31622400 s)")
            }
        }
    }
}

impl std::error::Error for FlagError {}

/// A flag value that must be a positive integer (a cap of 0 would report "none found").
pub fn positive_usize(s: &str) -> Result<usize, FlagError> {
    match s.parse::<usize>() {
        Ok(0) => Err(FlagError::Zero),
        Ok(n) => Ok(n),
        Err(e) => Err(FlagError::NotAnInteger(e)),
    }
}

/// A duration in seconds, a positive exact decimal or fraction (`--time-limit 2.5`), at most
/// a year; read exactly (no float) and rounded down to whole nanoseconds.
pub fn positive_seconds(s: &str) -> Result<std::time::Duration, FlagError> {
    use num_traits::{Signed, ToPrimitive};
    let x = crate::exact::parse_rational(s.trim()).map_err(|_| FlagError::NotSeconds {
        text: s.to_string(),
    })?;
    let nanos = (x * num_bigint::BigInt::from(1_000_000_000u32)).floor();
    let year = 366u64 * 86_400 * 1_000_000_000;
    match nanos.to_integer().to_u64() {
        Some(n) if nanos.is_positive() && n <= year => Ok(std::time::Duration::from_nanos(n)),
        _ => Err(FlagError::SecondsOutOfRange),
    }
}

/// A flag value that must be a positive integer (a budget of 0 would decide nothing).
pub fn positive_u64(s: &str) -> Result<u64, FlagError> {
    match s.parse::<u64>() {
        Ok(0) => Err(FlagError::Zero),
        Ok(n) => Ok(n),
        Err(e) => Err(FlagError::NotAnInteger(e)),
    }
}
