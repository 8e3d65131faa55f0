//! `apart gadget`: the 3-SAT → planar partitioning reduction of Wilson et al. (`000`,
//! Section 3 and the Appendix).
//!
//! - `apart gadget (--cnf F.cnf | --random N,M,SEED) [-o out.json] [--svg out.svg]`: the
//!   assembly (planar JSON, readable by every planar subcommand, [`crate::io::gadget`]) and
//!   its picture ([`crate::io::svg::gadget`]);
//! - `apart gadget verify (--cnf F.cnf | --random N,M,SEED) [--json]`: the exact checks
//!   (a)–(d) of `proofs/np_hardness.md` ([`crate::hardness::gadget::verify()`]); exit 0 when
//!   every check passes, 1 otherwise;
//! - `apart gadget sizes`: gadget size versus n and m, with fitted exponents
//!   ([`crate::experiments::gadget::sizes`]);
//! - `apart gadget experiment`: partitionability by brute force over subsets versus the SAT
//!   solver, with a plot ([`crate::experiments::gadget::experiment`]).
//!
//! Limits ([`LimitArgs`], [`FormulaLimits`]), checked before anything is built
//! ([`crate::io::formula`]), each refusal naming the limit and its flag: the variables (`--max-variables`, at the DIMACS header),
//! the clauses (`--max-clauses`), and the gadget's size estimated from the formula
//! (`--max-rectangles`, [`crate::hardness::gadget::estimated_rectangles`]): generation and
//! verification have different defaults ([`FormulaLimits::GENERATE`],
//! [`FormulaLimits::VERIFY`]).

use super::{Error, Outcome, print_answer, print_out, write_output};
use crate::experiments::Progress as _;
use crate::experiments::gadget::experiment::{ExperimentSettings, experiment};
use crate::experiments::gadget::sizes::{SizesSettings, sizes};
use crate::hardness::cnf::Cnf;
use crate::hardness::gadget::{FormulaLimits, Gadget, VerifyOptions, verify};
use crate::hardness::sidon::SidonKind;
use crate::io::experiments::gadget::{
    experiment_error, experiment_json, experiment_text, sizes_error, sizes_json, sizes_text,
};
use crate::io::formula::{dimacs_formula, random_formula};
use crate::io::gadget::{
    VerifyReport, gadget_document, verification_json, verification_text, written_line,
};
use crate::io::progress::Bars;
use std::path::PathBuf;
use std::time::Instant;

/// The refusal when no formula is given.
const NO_FORMULA: &str = "give the formula: --cnf F.cnf or --random N,M,SEED";

/// Where the formula comes from.
#[derive(clap::Args, Debug, Clone)]
#[group(required = true, multiple = false)]
pub struct Source {
    /// A formula in DIMACS CNF format.
    #[arg(long, value_name = "F.cnf")]
    pub cnf: Option<PathBuf>,
    /// A random 3-SAT formula: N variables, M clauses, the seed (e.g. `4,10,1`).
    #[arg(long, value_name = "N,M,SEED")]
    pub random: Option<String>,
}

/// Bounds on the formula, checked before the gadget is built (defaults:
/// [`FormulaLimits::GENERATE`] when generating, [`FormulaLimits::VERIFY`] when verifying).
#[derive(clap::Args, Debug, Clone, Default)]
pub struct LimitArgs {
    /// Refuse formulas with more variables (checked at the DIMACS header; default 20000,
    /// 100 for verify).
    #[arg(long, value_name = "N")]
    pub max_variables: Option<usize>,
    /// Refuse formulas with more clauses (default 1000000).
    #[arg(long, value_name = "M")]
    pub max_clauses: Option<usize>,
    /// Refuse formulas whose gadget would have more rectangles than this, estimated from
    /// the formula before building (default 100000, 3000 for verify).
    #[arg(long, value_name = "R")]
    pub max_rectangles: Option<usize>,
}

impl LimitArgs {
    /// The limits, the defaults where no flag is given.
    fn resolve(&self, d: FormulaLimits) -> FormulaLimits {
        d.or(self.max_variables, self.max_clauses, self.max_rectangles)
    }
}

/// Arguments of `apart gadget` (generation).
#[derive(clap::Args, Debug)]
pub struct GenerateArgs {
    #[command(flatten)]
    pub source: Option<Source>,
    /// The assembly JSON to write (`-` or absent: stdout).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Also write an SVG picture with the roles labelled.
    #[arg(long, value_name = "out.svg")]
    pub svg: Option<PathBuf>,
    /// The Sidon sequence of the positions x_i = 8·a_i.
    #[arg(long, value_enum, default_value_t = SidonKind::ErdosTuran)]
    pub sequence: SidonKind,
    #[command(flatten)]
    pub limits: LimitArgs,
}

/// Arguments of `apart gadget verify`.
#[derive(clap::Args, Debug)]
pub struct VerifyArgs {
    #[command(flatten)]
    pub source: Source,
    #[command(flatten)]
    pub limits: LimitArgs,
    /// The Sidon sequence of the positions.
    #[arg(long, value_enum, default_value_t = SidonKind::ErdosTuran)]
    pub sequence: SidonKind,
    /// Check all 2^n assignments when n is at most this (0 to 30).
    #[arg(long, default_value_t = 5, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(0..=30))]
    pub exhaustive_up_to: usize,
    /// Branching decisions allowed to the SAT solver before giving up (exit 2).
    #[arg(long, default_value_t = crate::hardness::gadget::DEFAULT_SOLVE_BUDGET, value_parser = crate::io::flags::positive_u64)]
    pub max_decisions: u64,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

/// Arguments of `apart gadget sizes`.
#[derive(clap::Args, Debug)]
pub struct SizesArgs {
    /// Largest number of variables.
    #[arg(long, default_value_t = 32)]
    pub n_max: usize,
    /// Clauses per variable (m = round(ratio·n)), an exact decimal or fraction.
    #[arg(long, default_value = "4.26")]
    pub ratio: String,
    /// Number of variables of the sweep over m.
    #[arg(long, default_value_t = 8)]
    pub fixed_n: usize,
    /// Seed of the random formulas.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// Refuse sweeps whose largest gadget would have more rectangles than this (estimated
    /// before building).
    #[arg(long, default_value_t = FormulaLimits::GENERATE.rectangles)]
    pub max_rectangles: usize,
}

/// Arguments of `apart gadget experiment`.
#[derive(clap::Args, Debug)]
pub struct ExperimentArgs {
    /// Smallest number of variables.
    #[arg(long, default_value_t = 1)]
    pub n_min: usize,
    /// Largest number of variables.
    #[arg(long, default_value_t = 4)]
    pub n_max: usize,
    /// Clauses per variable (m = round(ratio·n)), an exact decimal or fraction.
    #[arg(long, default_value = "4.26")]
    pub ratio: String,
    /// Formulas per n (seeds seed..seed+seeds).
    #[arg(long, default_value_t = 3)]
    pub seeds: u64,
    /// First seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Try every subset (count the removable ones) instead of stopping at the first.
    #[arg(long)]
    pub all: bool,
    /// Give up on an instance after this many seconds of brute force.
    #[arg(long, default_value_t = 600)]
    pub budget_seconds: u64,
    /// Write the plot (SVG).
    #[arg(long, value_name = "plot.svg")]
    pub svg: Option<PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
    /// Refuse experiments whose largest gadget would have more rectangles than this
    /// (estimated before building).
    #[arg(long, default_value_t = FormulaLimits::GENERATE.rectangles)]
    pub max_rectangles: usize,
}

/// The sub-subcommands.
#[derive(clap::Subcommand, Debug)]
pub enum GadgetCommand {
    /// Verify a gadget exactly: valid assembly, the Appendix's Lemma, a certified removal
    /// for a satisfying assignment, and AND/OR passage iff satisfied for every assignment.
    Verify(VerifyArgs),
    /// Gadget size (parts, vertices, largest coordinate) versus n and m, fitted exponents.
    Sizes(SizesArgs),
    /// Brute-force partitioning over subsets versus the SAT solver, per n; a plot.
    Experiment(ExperimentArgs),
}

/// Arguments of `apart gadget`.
#[derive(clap::Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct GadgetArgs {
    /// verify | sizes | experiment (none: generate the gadget).
    #[command(subcommand)]
    pub command: Option<GadgetCommand>,
    #[command(flatten)]
    pub generate: GenerateArgs,
}

/// The formula of a source, within `limits` ([`crate::io::formula`]).
fn load_source(src: &Source, limits: &FormulaLimits) -> Result<(Cnf, String), Error> {
    let loaded = match (&src.cnf, &src.random) {
        (Some(path), _) => dimacs_formula(path, &super::read_input(path)?, limits),
        (None, Some(spec)) => random_formula(spec, limits),
        (None, None) => return Err(Error::new(NO_FORMULA)),
    };
    loaded.map_err(|e| Error::new(e.to_string()))
}

fn build(cnf: &Cnf, label: &str, seq: SidonKind) -> Result<Gadget, Error> {
    Gadget::with_sequence(cnf, seq).map_err(|e| Error::new(format!("{label}: {e}")))
}

fn generate(args: &GenerateArgs) -> Result<Outcome, Error> {
    let src = args.source.as_ref().ok_or_else(|| Error::new(NO_FORMULA))?;
    let (cnf, label) = load_source(src, &args.limits.resolve(FormulaLimits::GENERATE))?;
    let g = build(&cnf, &label, args.sequence)?;
    let asm = g
        .assembly()
        .map_err(|e| Error::new(format!("{label}: {e}")))?;
    let doc = gadget_document(&g, &asm, args.sequence);
    let text = serde_json::to_string(&doc).expect("json") + "\n";
    if let Some(svg) = &args.svg {
        write_output(svg, &crate::io::svg::gadget::picture(&g))?;
    }
    match &args.output {
        Some(p) if p.as_os_str() != "-" => {
            write_output(p, &text)?;
            print_out(&written_line(&g, p))?;
        }
        _ => print_out(&text)?,
    }
    Ok(Outcome::Yes)
}

fn run_verify(args: &VerifyArgs) -> Result<Outcome, Error> {
    let (cnf, label) = load_source(&args.source, &args.limits.resolve(FormulaLimits::VERIFY))?;
    let g = build(&cnf, &label, args.sequence)?;
    let opts = VerifyOptions {
        exhaustive_up_to: args.exhaustive_up_to,
        solve_budget: args.max_decisions,
        ..Default::default()
    };
    let mut bars = Bars::new(args.quiet);
    let start = Instant::now();
    let v = verify(&g, &opts, &mut |stage, d, t| {
        if bars.current() != Some(stage) {
            bars.stage(stage);
        }
        bars.update(d, t);
    })
    .map_err(|e| Error::new(format!("{label}: {e} (--max-decisions raises the limit)")))?;
    bars.finish();
    let report = VerifyReport {
        gadget: &g,
        verification: &v,
        label: &label,
        sequence: args.sequence,
        exhaustive_up_to: args.exhaustive_up_to,
        seconds: start.elapsed().as_secs_f64(),
    };
    print_answer(
        args.json,
        || verification_json(&report),
        || verification_text(&report),
    )?;
    Ok(Outcome::from_bool(v.all_ok()))
}

fn run_sizes(args: &SizesArgs) -> Result<Outcome, Error> {
    let settings = SizesSettings {
        n_max: args.n_max,
        ratio: args.ratio.clone(),
        fixed_n: args.fixed_n,
        seed: args.seed,
        max_rectangles: args.max_rectangles,
    };
    let report = sizes(&settings).map_err(|e| Error::new(sizes_error(&e)))?;
    print_answer(args.json, || sizes_json(&report), || sizes_text(&report))?;
    Ok(Outcome::Yes)
}

fn run_experiment(args: &ExperimentArgs) -> Result<Outcome, Error> {
    let settings = ExperimentSettings {
        n_min: args.n_min,
        n_max: args.n_max,
        ratio: args.ratio.clone(),
        seeds: args.seeds,
        seed: args.seed,
        all: args.all,
        budget_seconds: args.budget_seconds,
        max_rectangles: args.max_rectangles,
    };
    let report = experiment(&settings, &mut Bars::new(args.quiet))
        .map_err(|e| Error::new(experiment_error(&e)))?;
    if let Some(path) = &args.svg {
        write_output(path, &crate::io::svg::plot::experiment_plot(&report))?;
    }
    print_answer(
        args.json,
        || experiment_json(&report),
        || experiment_text(&report),
    )?;
    Ok(Outcome::from_bool(report.all_agree))
}

/// Runs `apart gadget …`.
pub fn run(args: &GadgetArgs) -> Result<Outcome, Error> {
    match &args.command {
        None => generate(&args.generate),
        Some(GadgetCommand::Verify(a)) => run_verify(a),
        Some(GadgetCommand::Sizes(a)) => run_sizes(a),
        Some(GadgetCommand::Experiment(a)) => run_experiment(a),
    }
}
