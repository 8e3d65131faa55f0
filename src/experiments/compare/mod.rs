//! How often floating-point planners give wrong answers on degenerate contacts (the
//! library side of `apart compare`).
//!
//! On random degenerate assemblies ([`crate::families::random_assembly`], reproducible from
//! the seed) or on given files, runs `partition --all` on the exact kernel (the oracle)
//! and on the `robust` and `naive` float kernels, and tallies per float kernel:
//! - the inputs whose **set of splits** differs from the exact one, with the splits it
//!   misses, the splits it invents, and the inputs where it sees two parts overlapping
//!   (blocked in every direction) although they only touch;
//! - the inputs whose splits agree but where the **free directions** of some split differ,
//!   with the free sets that claim blocked directions free (unsafe: a motion picked there
//!   collides) and those that lose free directions (a tight slot vanishes).
//!
//! Free sets are compared exactly, as subsets of S¹ ([`free_sets::inclusions`]): the float
//! kernel reports its directions as the exact values of its `f64` vectors, so a free
//! direction rounded away from the true one counts as a difference. See
//! `proofs/float_kernels_wrong_answers.md`.

pub mod free_sets;

pub use free_sets::{Diff, Tally};

use super::Progress;
use crate::blocking::{Ndbg, PartSet};
use crate::exact::{Kernel, KernelError, NaiveF64, NumberError, RobustF64, parse_rational};
use crate::families::{Family, Placement, SplitMix64, random_assembly, series_seed};
use crate::geom2::{Assembly2, AssemblyError};
use crate::plan::{FreeDirections, TranslationNdbg2, partition_all};
use num_rational::BigRational;
use std::collections::BTreeMap;
use std::fmt;
use std::ops::RangeInclusive;
use std::path::{Path, PathBuf};

/// The parts a generated assembly may have.
pub const SIZES: RangeInclusive<usize> = 2..=2000;

/// The float kernels compared with the exact one, in the order of the report.
pub const FLOAT_KERNELS: [&str; 2] = [RobustF64::NAME, NaiveF64::NAME];

/// The generated inputs of a comparison.
#[derive(Clone, Debug)]
pub struct Generation {
    /// Number of assemblies.
    pub count: usize,
    /// Seed of the series (input `i` is generated from a hash of the seed and `i`).
    pub seed: u64,
    /// Parts per assembly (in [`SIZES`]).
    pub size: usize,
    /// Rotate every assembly by an exact Pythagorean rotation and translate it by fractions.
    pub rotate: bool,
    /// Decimal coordinates (scale 1/10 or 1/100, decimal translation).
    pub decimal: bool,
    /// A further translation by `(X, X)`, as written (an exact number such as `1e7`).
    pub offset: Option<String>,
    /// The families to cycle through (empty: all four).
    pub families: Vec<Family>,
}

/// The inputs of a comparison.
#[derive(Clone, Debug)]
pub enum Inputs {
    /// Generated assemblies.
    Generated(Generation),
    /// Planar assembly files, read by [`Hooks::load`].
    Files(Vec<PathBuf>),
}

/// What `apart compare` compares.
#[derive(Clone, Debug)]
pub struct CompareSettings {
    /// The inputs.
    pub inputs: Inputs,
    /// Stop listing the splits of one input after this many (an input that reaches it in
    /// any kernel is counted as truncated and left out of the tallies).
    pub cap: usize,
    /// Whether generated inputs on which a float kernel is wrong go to [`Hooks::save`].
    pub save_failures: bool,
}

/// Why a comparison cannot run.
#[derive(Debug)]
pub enum CompareError {
    /// The parts per generated assembly are outside [`SIZES`].
    Size {
        /// The size asked for.
        size: usize,
    },
    /// No assemblies to generate.
    NoInputs,
    /// The offset is not an exact number.
    Offset(NumberError),
    /// A generated assembly is not valid (a bug of the generator).
    InvalidGenerated {
        /// Its index in the series.
        index: usize,
        /// Its generator's name.
        name: String,
        /// What is wrong.
        error: AssemblyError,
    },
    /// The exact kernel refused an input.
    Kernel {
        /// The input's label.
        input: String,
        /// What the kernel said.
        error: KernelError,
    },
}

impl fmt::Display for CompareError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CompareError::Size { size } => write!(
                f,
                "{size} parts is out of range ({} to {} parts)",
                SIZES.start(),
                SIZES.end()
            ),
            CompareError::NoInputs => f.write_str("no inputs to compare"),
            CompareError::Offset(e) => write!(f, "offset: {e}"),
            CompareError::InvalidGenerated { index, name, error } => {
                write!(f, "generated input {index} ({name}) is invalid: {error}")
            }
            CompareError::Kernel { input, error } => write!(f, "{input}: {error}"),
        }
    }
}

impl std::error::Error for CompareError {}

/// What the caller provides to a comparison: progress, reading input files, saving the
/// generated inputs on which a float kernel is wrong.
pub trait Hooks: Progress {
    /// The error of [`Hooks::load`] and [`Hooks::save`], and of the whole comparison.
    type Error: From<CompareError>;
    /// Reads and validates the planar assembly file `path`.
    fn load(&mut self, path: &Path) -> Result<Assembly2, Self::Error>;
    /// Saves generated input `index`, on which a float kernel is wrong; returns the name of
    /// the file written, if any.
    fn save(&mut self, index: usize, asm: &Assembly2) -> Result<Option<String>, Self::Error>;
}

/// One input on which a float kernel is wrong.
#[derive(Clone, Debug)]
pub struct WrongInput {
    /// The input's label (`#i family` or the file name).
    pub input: String,
    /// Its number of exact splits.
    pub exact_splits: usize,
    /// The float kernels that are wrong on it, with how.
    pub kernels: Vec<(&'static str, Diff)>,
    /// The file it was saved to ([`Hooks::save`]).
    pub file: Option<String>,
}

/// The answer of a comparison.
#[derive(Clone, Debug)]
pub struct CompareReport {
    /// The settings compared with (families resolved: never empty when generated).
    pub settings: CompareSettings,
    /// The offset, exactly.
    pub offset: Option<BigRational>,
    /// The number of inputs.
    pub inputs: usize,
    /// Inputs left out: more than `cap` splits in some kernel.
    pub truncated: usize,
    /// The tallies of [`FLOAT_KERNELS`], in order.
    pub kernels: [Tally; 2],
    /// Every input on which a float kernel is wrong.
    pub wrong_inputs: Vec<WrongInput>,
}

/// The answer of one kernel: every split (by its moving side) with its free directions.
pub(crate) struct Answer {
    pub(crate) splits: BTreeMap<PartSet, Vec<FreeDirections>>,
    pub(crate) overlap: bool,
    truncated: bool,
}

fn answer<K: Kernel>(asm: &Assembly2, cap: usize) -> Result<Answer, KernelError> {
    let ndbg = TranslationNdbg2::<K>::new(asm)?;
    let Ok(all) = partition_all(&ndbg, &PartSet::full(asm.parts.len()), cap);
    let splits = all
        .splits
        .iter()
        .map(|s| {
            let free = ndbg.describe(&ndbg.free_set(&s.moving, &s.rest));
            (s.moving.clone(), free)
        })
        .collect();
    Ok(Answer {
        splits,
        overlap: !ndbg.full_pairs().is_empty(),
        truncated: all.truncated,
    })
}

/// A comparison whose settings are checked, ready to run.
#[derive(Debug)]
pub struct Comparison {
    settings: CompareSettings,
    offset: Option<BigRational>,
}

impl Comparison {
    /// Checks the settings: a generated size in [`SIZES`], at least one input, an exact
    /// offset.
    pub fn new(mut settings: CompareSettings) -> Result<Comparison, CompareError> {
        let mut offset = None;
        if let Inputs::Generated(g) = &mut settings.inputs {
            if !SIZES.contains(&g.size) {
                return Err(CompareError::Size { size: g.size });
            }
            if g.count == 0 {
                return Err(CompareError::NoInputs);
            }
            offset = g
                .offset
                .as_deref()
                .map(parse_rational)
                .transpose()
                .map_err(CompareError::Offset)?;
            if g.families.is_empty() {
                g.families = Family::ALL.to_vec();
            }
        }
        Ok(Comparison { settings, offset })
    }

    /// Generated input `i`.
    fn generated(&self, g: &Generation, i: usize) -> Result<(String, Assembly2), CompareError> {
        let seed = series_seed(g.seed, i as u64);
        let family = g.families[i % g.families.len()];
        let generated = random_assembly(family, g.size, seed);
        let mut m = Placement::random(
            &mut SplitMix64::new(seed.rotate_left(17)),
            g.rotate,
            g.decimal,
        );
        if let Some(o) = &self.offset {
            m.translation = [&m.translation[0] + o, &m.translation[1] + o];
        }
        let generated = generated.placed(&m);
        let asm = generated
            .assembly()
            .map_err(|error| CompareError::InvalidGenerated {
                index: i,
                name: generated.name.clone(),
                error,
            })?;
        Ok((format!("#{i} {}", generated.name), asm))
    }

    /// Runs the comparison, input after input.
    pub fn run<H: Hooks>(self, hooks: &mut H) -> Result<CompareReport, H::Error> {
        let cap = self.settings.cap;
        let total = match &self.settings.inputs {
            Inputs::Generated(g) => g.count,
            Inputs::Files(f) => f.len(),
        };
        let mut kernels = [Tally::default(), Tally::default()];
        let mut truncated = 0usize;
        let mut wrong_inputs = Vec::new();
        for i in 0..total {
            hooks.update(i, total);
            let (label, asm) = match &self.settings.inputs {
                Inputs::Generated(g) => self.generated(g, i)?,
                Inputs::Files(files) => (files[i].display().to_string(), hooks.load(&files[i])?),
            };
            let exact = crate::with_exact_kernel!(asm.fits_exact_i64(), answer, &asm, cap)
                .map_err(|error| CompareError::Kernel {
                    input: label.clone(),
                    error,
                })?;
            let floats = [
                answer::<RobustF64>(&asm, cap),
                answer::<NaiveF64>(&asm, cap),
            ];
            if exact.truncated || floats.iter().any(|f| f.as_ref().is_ok_and(|a| a.truncated)) {
                truncated += 1;
                continue;
            }
            let mut wrong = Vec::new();
            for (k, f) in floats.iter().enumerate() {
                match f {
                    Err(_) => kernels[k].refused += 1,
                    Ok(a) => {
                        let d = Diff::new(&exact, a);
                        kernels[k].add(&d);
                        if d.any() {
                            wrong.push((FLOAT_KERNELS[k], d));
                        }
                    }
                }
            }
            if !wrong.is_empty() {
                let generated = matches!(self.settings.inputs, Inputs::Generated(_));
                let file = if self.settings.save_failures && generated {
                    hooks.save(i, &asm)?
                } else {
                    None
                };
                wrong_inputs.push(WrongInput {
                    input: label,
                    exact_splits: exact.splits.len(),
                    kernels: wrong,
                    file,
                });
            }
        }
        hooks.finish();
        Ok(CompareReport {
            settings: self.settings,
            offset: self.offset,
            inputs: total,
            truncated,
            kernels,
            wrong_inputs,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct NoFiles;
    impl Progress for NoFiles {}
    impl Hooks for NoFiles {
        type Error = CompareError;
        fn load(&mut self, _: &Path) -> Result<Assembly2, CompareError> {
            unreachable!("no files")
        }
        fn save(&mut self, _: usize, _: &Assembly2) -> Result<Option<String>, CompareError> {
            Ok(None)
        }
    }

    fn generated(count: usize, size: usize, offset: Option<&str>) -> CompareSettings {
        CompareSettings {
            inputs: Inputs::Generated(Generation {
                count,
                seed: 1,
                size,
                rotate: false,
                decimal: false,
                offset: offset.map(String::from),
                families: Vec::new(),
            }),
            cap: 100,
            save_failures: false,
        }
    }

    #[test]
    fn settings_are_checked() {
        let e = Comparison::new(generated(3, 1, None)).unwrap_err();
        assert!(matches!(e, CompareError::Size { size: 1 }));
        let e = Comparison::new(generated(0, 4, None)).unwrap_err();
        assert!(matches!(e, CompareError::NoInputs));
        let e = Comparison::new(generated(3, 4, Some("x"))).unwrap_err();
        assert!(matches!(e, CompareError::Offset(_)));
    }

    #[test]
    fn every_generated_input_is_compared() {
        let r = Comparison::new(generated(4, 3, Some("1/3")))
            .unwrap()
            .run(&mut NoFiles)
            .unwrap();
        assert_eq!(r.inputs, 4);
        for t in &r.kernels {
            assert_eq!(t.compared + t.refused + r.truncated, 4);
        }
        let Inputs::Generated(g) = &r.settings.inputs else {
            panic!("generated")
        };
        assert_eq!(g.families, Family::ALL);
    }
}
