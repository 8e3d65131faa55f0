//! `apart compare [--count N] [--seed S] [--size K] [--rotate] [--decimal] [--json] [FILES...]`:
//! how often floating-point planners give wrong answers on degenerate contacts
//! ([`crate::experiments::compare`]; the report's forms: [`crate::io::experiments::compare`]).

use super::{Error, Outcome};
use crate::experiments::compare::{
    CompareError, CompareSettings, Comparison, Generation, Hooks, Inputs,
};
use crate::families::Family;
use crate::geom2::Assembly2;
use crate::io::experiments::compare::{compare_error, report_json, report_text};
use crate::io::progress::Bars;
use std::path::{Path, PathBuf};

/// Arguments of `apart compare`.
#[derive(clap::Args, Debug)]
pub struct CompareArgs {
    /// Assembly files (planar JSON) to compare on, instead of generated assemblies.
    pub files: Vec<PathBuf>,
    /// Number of generated assemblies.
    #[arg(long, default_value_t = 200, conflicts_with = "files")]
    pub count: usize,
    /// Seed of the series (input `i` is generated from a hash of the seed and `i`).
    #[arg(long, default_value_t = 1, conflicts_with = "files")]
    pub seed: u64,
    /// Parts per generated assembly (2 to 2000).
    #[arg(long, default_value_t = 8, conflicts_with = "files")]
    pub size: usize,
    /// Rotate every generated assembly by an exact Pythagorean rotation (a/c, b/c) and
    /// translate it by fractions, so no contact is axis-aligned.
    #[arg(long, conflicts_with = "files")]
    pub rotate: bool,
    /// Give generated assemblies decimal coordinates (scale 1/10 or 1/100, decimal
    /// translation; with --rotate only rotations with c = 5 or 25).
    #[arg(long, conflicts_with = "files")]
    pub decimal: bool,
    /// Translate every generated assembly further by (X, X), an exact number such as `1e7` or
    /// `123456.789` (far from the origin, an `f64` has fewer bits left for the fraction).
    #[arg(long, conflicts_with = "files", allow_hyphen_values = true)]
    pub offset: Option<String>,
    /// Generator families to cycle through (default: all four).
    #[arg(long, value_enum, conflicts_with = "files")]
    pub family: Vec<Family>,
    /// Stop listing splits of one input after this many (inputs that reach it in any kernel
    /// are reported as truncated and left out of the rates).
    #[arg(long, default_value_t = 10_000, value_parser = crate::io::flags::positive_usize)]
    pub cap: usize,
    /// Write every generated input on which a float kernel is wrong into this directory
    /// (`compare-<index>.json`), to rerun with `apart partition`.
    #[arg(long, conflicts_with = "files")]
    pub save_failures: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

impl CompareArgs {
    fn settings(&self) -> CompareSettings {
        let inputs = if self.files.is_empty() {
            Inputs::Generated(Generation {
                count: self.count,
                seed: self.seed,
                size: self.size,
                rotate: self.rotate,
                decimal: self.decimal,
                offset: self.offset.clone(),
                families: self.family.clone(),
            })
        } else {
            Inputs::Files(self.files.clone())
        };
        CompareSettings {
            inputs,
            cap: self.cap,
            save_failures: self.save_failures.is_some(),
        }
    }
}

impl From<CompareError> for Error {
    fn from(e: CompareError) -> Error {
        Error::new(compare_error(&e))
    }
}

/// Progress bar, input files, the directory of `--save-failures`.
struct CliHooks<'a> {
    bars: Bars,
    save_to: Option<&'a Path>,
}

impl crate::experiments::Progress for CliHooks<'_> {
    fn update(&mut self, done: usize, total: usize) {
        self.bars.update(done, total);
    }
    fn finish(&mut self) {
        self.bars.finish();
    }
}

impl Hooks for CliHooks<'_> {
    type Error = Error;
    fn load(&mut self, path: &Path) -> Result<Assembly2, Error> {
        super::load(path, crate::io::load::Loader::planar)
    }
    fn save(&mut self, index: usize, asm: &Assembly2) -> Result<Option<String>, Error> {
        let Some(dir) = self.save_to else {
            return Ok(None);
        };
        let path = dir.join(format!("compare-{index:04}.json"));
        std::fs::write(&path, crate::io::assembly2_text(asm))
            .map_err(|e| Error::file(&path, format!("cannot write: {e}")))?;
        Ok(Some(path.display().to_string()))
    }
}

/// Runs `apart compare`.
pub fn run(args: &CompareArgs) -> Result<Outcome, Error> {
    let comparison = Comparison::new(args.settings())?;
    if let Some(dir) = &args.save_failures {
        std::fs::create_dir_all(dir)
            .map_err(|e| Error::file(dir, format!("cannot create directory: {e}")))?;
    }
    let mut hooks = CliHooks {
        bars: Bars::with_stage(args.quiet, "comparing kernels"),
        save_to: args.save_failures.as_deref(),
    };
    let report = comparison.run(&mut hooks)?;
    super::print_answer(args.json, || report_json(&report), || report_text(&report))?;
    Ok(Outcome::Yes)
}
