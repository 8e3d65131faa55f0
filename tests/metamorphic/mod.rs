//! Metamorphic tests (issue 10, item 2): the answer of every planner must not change when
//! its input is transformed exactly — or must change exactly as the transform says.
//!
//! Transforms ([`transforms`]): rational rigid motions (rotations from Pythagorean triples
//! and from integer quaternions, translations by fractions), uniform rational scalings,
//! reflections (rings and declared faces reversed, twists' rotations negated, a thread's
//! pitch negated), renaming and reordering parts (and pieces, polygons, contacts,
//! alternatives, variables, clauses, literals), rotating and reversing vertex lists,
//! inserting collinear vertices, splitting a polygon or a piece into touching pieces of the
//! same part, JSON ↔ OBJ round trips.
//!
//! How answers map ([`answers`]): translation splits as sets of (side, free direction set),
//! directions through the linear part of the map (arcs reversed by a reflection), compared
//! exactly after reduction to primitive integer vectors; tree counts and AND/OR graphs
//! invariant; infinitesimal splits with their kinds invariant, and every witness twist mapped
//! and re-checked exactly on the transformed model's rows (allowed, and separating iff its
//! kind says so); arrangement f-vectors and sign vectors invariant; gadget verdicts
//! invariant (per assignment, through the renaming).
//!
//! Planners: planar and spatial translation ([`planar`], [`spatial`]), infinitesimal motion
//! from geometry and from contact models ([`infinitesimal`]), relational models
//! ([`relational`]), hyperplane arrangements ([`arrangement`]), gadget verification
//! ([`gadget`]); a few command-line checks of the JSON contract ([`cli`]); the regression
//! fixtures in `fixtures/metamorphic/` ([`regressions`]).
//!
//! With `APART_METAMORPHIC_DUMP=DIR`, every failing check writes its original and
//! transformed input to `DIR` (JSON files the command line reads), to reproduce it with
//! `apart partition FILE …`.
//!
//! Every test counts the metamorphic checks it made (one check = one transformed input whose
//! answer was compared with the original's by one relation) and prints them, with the
//! number of inputs, on stdout (`cargo test --release --test lib metamorphic -- --nocapture`).
//! Fixture-driven tests run every check and then report all failures together; property
//! tests stop at the first failure and shrink it (regressions are kept beside the source).

/// `Err(fail(..))` unless the condition holds (visible in the submodules below).
macro_rules! ensure {
    ($cond:expr, $($fmt:tt)+) => {
        if !$cond {
            return Err($crate::metamorphic::fail(format!($($fmt)+)));
        }
    };
}

pub mod answers;
mod arrangement;
mod cli;
pub mod contact_transforms;
pub mod families;
mod gadget;
mod infinitesimal;
pub mod pegs;
mod planar;
mod regressions;
mod relational;
mod selfcheck;
mod spatial;
pub mod transforms;

use proptest::strategy::Strategy;
use proptest::test_runner::{TestCaseError, TestRunner};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::fmt::Debug;
use std::path::{Path, PathBuf};

/// The result of one metamorphic check.
pub type Check = Result<(), TestCaseError>;

/// A failed check with a message.
pub fn fail(message: impl Into<String>) -> TestCaseError {
    TestCaseError::fail(message.into())
}

thread_local! {
    static DUMP: RefCell<Vec<(String, String)>> = const { RefCell::new(Vec::new()) };
}

static DUMPED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Sets the files that reproduce the checks about to run (`(extension, text)`: the original
/// input and the transformed one), written to the directory `APART_METAMORPHIC_DUMP` names
/// (when set) for every failing check, beside a `.txt` naming the input and the relation.
pub fn reproducers(files: impl FnOnce() -> Vec<(String, String)>) {
    let files = if std::env::var_os("APART_METAMORPHIC_DUMP").is_some() {
        files()
    } else {
        Vec::new()
    };
    DUMP.with(|d| *d.borrow_mut() = files);
}

/// What a failed check does: recorded (fixture-driven tests) or returned (property tests).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Recorded; the test reports every failure at the end.
    Record,
    /// Returned at once.
    Stop,
}

/// Counts of the checks a test made, per relation, the inputs it ran on, and the failures
/// of fixture-driven tests (reported together at the end).
pub struct Tally {
    name: &'static str,
    checks: RefCell<BTreeMap<String, u64>>,
    inputs: RefCell<u64>,
    failures: RefCell<Vec<String>>,
}

impl Tally {
    /// A tally for the test `name`.
    pub fn new(name: &'static str) -> Tally {
        Tally {
            name,
            checks: RefCell::new(BTreeMap::new()),
            inputs: RefCell::new(0),
            failures: RefCell::new(Vec::new()),
        }
    }

    /// Writes the reproducers of the checks being run, when a check failed (see
    /// [`reproducers`]).
    fn dump(&self, input: &str, relation: &str) {
        let Some(dir) = std::env::var_os("APART_METAMORPHIC_DUMP") else {
            return;
        };
        let dir = PathBuf::from(dir);
        let _ = std::fs::create_dir_all(&dir);
        let k = DUMPED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let stem: String = format!("{k:04} {} {input} {relation}", self.name)
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .take(100)
            .collect();
        DUMP.with(|d| {
            for (suffix, text) in d.borrow().iter() {
                let _ = std::fs::write(dir.join(format!("{stem}.{suffix}")), text);
            }
            let _ = std::fs::write(
                dir.join(format!("{stem}.txt")),
                format!("{input}\n{relation}\n"),
            );
        });
    }

    /// One more input.
    pub fn input(&self) {
        *self.inputs.borrow_mut() += 1;
    }

    /// One more check of `relation`.
    pub fn count(&self, relation: &str) {
        *self
            .checks
            .borrow_mut()
            .entry(relation.to_string())
            .or_default() += 1;
    }

    /// Runs a check of `relation` on `input`, counts it, and records its failure (for tests
    /// that report every failure at the end).
    pub fn record(&self, input: &str, relation: &str, check: Check) {
        self.count(relation);
        if let Err(e) = check {
            self.dump(input, relation);
            self.failures
                .borrow_mut()
                .push(format!("{input} — {relation}: {e}"));
        }
    }

    /// Runs a check: with [`Mode::Record`] its failure is recorded and `Ok` returned (the
    /// test goes on and reports every failure at the end); with [`Mode::Stop`] it is returned
    /// (a property test then shrinks it).
    pub fn run(&self, mode: Mode, input: &str, relation: &str, check: Check) -> Check {
        match mode {
            Mode::Record => {
                self.record(input, relation, check);
                Ok(())
            }
            Mode::Stop => {
                self.count(relation);
                if check.is_err() {
                    self.dump(input, relation);
                }
                check.map_err(|e| fail(format!("{input} — {relation}: {e}")))
            }
        }
    }

    /// Total checks so far.
    pub fn total(&self) -> u64 {
        self.checks.borrow().values().sum()
    }

    /// Prints the counts; panics listing the recorded failures, if any.
    pub fn finish(&self) {
        let checks = self.checks.borrow();
        let per: Vec<String> = checks.iter().map(|(k, v)| format!("{k}: {v}")).collect();
        println!(
            "metamorphic {}: {} checks, {} relations, {} inputs [{}]",
            self.name,
            self.total(),
            checks.len(),
            self.inputs.borrow(),
            per.join("; ")
        );
        let failures = self.failures.borrow();
        if !failures.is_empty() {
            let shown: Vec<&String> = failures.iter().take(25).collect();
            // failures per input (the text before the transform's "[…]" or the relation)
            let mut per_input: BTreeMap<&str, usize> = BTreeMap::new();
            for f in failures.iter() {
                let end = [f.find(" ["), f.find(" — ")]
                    .into_iter()
                    .flatten()
                    .min()
                    .unwrap_or(f.len());
                *per_input.entry(&f[..end]).or_default() += 1;
            }
            let inputs: Vec<String> = per_input.iter().map(|(k, v)| format!("{k}: {v}")).collect();
            panic!(
                "{}: {} of {} metamorphic checks failed (per input: {}):\n{}{}",
                self.name,
                failures.len(),
                self.total(),
                inputs.join("; "),
                shown
                    .iter()
                    .map(|s| format!("  - {s}"))
                    .collect::<Vec<_>>()
                    .join("\n"),
                if failures.len() > shown.len() {
                    format!("\n  … and {} more", failures.len() - shown.len())
                } else {
                    String::new()
                }
            );
        }
    }
}

/// Runs a property test by hand (so the tally can be printed at the end): `cases` cases
/// (`PROPTEST_CASES` overrides), failures persisted beside `source` as for every property
/// test of the crate, the minimal failing input in the panic message.
pub fn run_prop<S>(
    tally: &Tally,
    cases: u32,
    source: &'static str,
    strategy: S,
    test: impl Fn(S::Value, &Tally) -> Check,
) where
    S: Strategy,
    S::Value: Debug,
{
    let mut config = crate::prop_config(cases);
    config.source_file = Some(source);
    let mut runner = TestRunner::new(config);
    let result = runner.run(&strategy, |v| {
        tally.input();
        test(v, tally)
    });
    if let Err(e) = result {
        println!(
            "metamorphic {}: FAILED after {} checks",
            tally.name,
            tally.total()
        );
        panic!("{}: {e}", tally.name);
    }
    tally.finish();
}

/// Whether the heavy inputs run too (`APART_METAMORPHIC_HEAVY` set): the finer split-star
/// decompositions and the 40-part assemblies of boxes, seconds per variant each.
pub fn heavy() -> bool {
    std::env::var_os("APART_METAMORPHIC_HEAVY").is_some()
}

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The files of a fixture directory with extension `ext`, sorted, without the
/// `*.expected.json` answer files.
pub fn fixture_files(dir: &str, ext: &str) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
        .unwrap_or_else(|e| panic!("{dir}: {e}"))
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.extension().is_some_and(|x| x == ext)
                && !p
                    .file_name()
                    .unwrap()
                    .to_string_lossy()
                    .ends_with(".expected.json")
        })
        .collect();
    out.sort();
    out
}

/// A path relative to the repository root, for messages.
pub fn short(p: &Path) -> String {
    p.strip_prefix(root()).unwrap_or(p).display().to_string()
}
