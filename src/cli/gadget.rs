//! `apart gadget`: the 3-SAT → planar partitioning reduction of Wilson et al. (`000`,
//! Section 3 and the Appendix).
//!
//! - `apart gadget (--cnf F.cnf | --random N,M,SEED) [-o out.json] [--svg out.svg]`: the
//!   assembly (planar JSON, readable by every planar subcommand) and its picture;
//! - `apart gadget verify (--cnf F.cnf | --random N,M,SEED) [--json]`: the exact checks
//!   (a)–(d) of `proofs/np_hardness.md`; exit 0 when every check passes, 1 otherwise;
//! - `apart gadget sizes`: gadget size versus n and m, with fitted exponents;
//! - `apart gadget experiment`: partitionability by brute force over subsets versus the SAT
//!   solver, with a plot.
//!
//! Timings and fitted exponents are measurements (`f64` seconds, least squares on
//! logarithms) and pictures are pictures; nothing geometric here is computed in floats.
//!
//! Limits ([`FormulaLimits`]), checked before anything is built, each refusal naming the
//! limit and its flag: the variables (`--max-variables`, at the DIMACS header), the
//! clauses (`--max-clauses`), and the gadget's size estimated from the formula
//! (`--max-rectangles`, [`estimated_rectangles`]): building a gadget costs time and memory
//! growing faster than its size, and verifying it much more (the Lemma check alone is
//! `O(n⁴)`), so generation and verification have different defaults.

use super::common::Progress;
use super::{Error, Outcome, print_out, write_output};
use crate::hardness::cnf::{
    Cnf, DimacsErrorKind, DimacsLimit, DimacsLimits, parse_dimacs_bounded, random_ksat,
    solve_with_stats,
};
use crate::hardness::gadget::{
    Gadget, Rect, RegionKind, Role, VerifyOptions, brute_force_partition, verify,
};
use crate::hardness::sidon::SidonKind;
use crate::io::assembly2_to_json;
use crate::io::json::int_json;
use crate::io::svg::escape;
use num_bigint::BigInt;
use num_traits::ToPrimitive;
use serde_json::{Value, json};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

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

/// Defaults of the formula limits, for generation (`apart gadget`, `sizes`, `experiment`)
/// and for verification (`apart gadget verify`): (variables, clauses, rectangles).
/// Generation: 20,000 variables take about 8 s; 100,000 estimated rectangles about 3 s and
/// 300 MB (3 variables and 10,000 clauses, 180,000 rectangles: 5 s, 480 MB).
/// Verification: the Lemma check is `O(n⁴)` (100 variables: 10⁸ steps), and the exact
/// planners on the gadget grow fast with its size: 3,000 estimated rectangles take 3 to 20 s
/// (`--random 60,150,1`, 2,890 rectangles: 11 s, 530 MB; `100,250,1`, 4,800 rectangles:
/// 57 s, 1.4 GB, needs `--max-rectangles 5000`).
pub const GENERATE_LIMITS: (usize, usize, usize) = (20_000, 1_000_000, 100_000);
/// See [`GENERATE_LIMITS`].
pub const VERIFY_LIMITS: (usize, usize, usize) = (100, 1_000_000, 3_000);

/// Bounds on the formula, checked before the gadget is built (defaults: [`GENERATE_LIMITS`]
/// when generating, [`VERIFY_LIMITS`] when verifying).
#[derive(clap::Args, Debug, Clone, Default)]
pub struct FormulaLimits {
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

impl FormulaLimits {
    /// The limits with the defaults `(variables, clauses, rectangles)` filled in.
    fn resolve(&self, defaults: (usize, usize, usize)) -> (usize, usize, usize) {
        (
            self.max_variables.unwrap_or(defaults.0),
            self.max_clauses.unwrap_or(defaults.1),
            self.max_rectangles.unwrap_or(defaults.2),
        )
    }
}

/// The number of rectangles the layout of [`Gadget::with_sequence`] places for a formula of
/// `n` variables whose clauses have the given lengths: the open space (the key's crossing
/// and arm, `n + 2` channel pieces and the exit slot of the assignment mechanism; per
/// clause two rooms, a connector and five rectangles per literal; the return path) and the
/// `2n + 1` movable parts. The frame is the bounding box minus these, made of about as many
/// rectangles again. Computed from the formula alone, before anything is built.
///
/// ```
/// use apart::cli::gadget::estimated_rectangles;
/// assert_eq!(estimated_rectangles(3, [3usize; 10]), 3 + 5 + 1 + 10 * 18 + 3 + 7);
/// ```
pub fn estimated_rectangles(n: usize, clause_lengths: impl IntoIterator<Item = usize>) -> u128 {
    let per_clause: u128 = clause_lengths.into_iter().map(|k| 3 + 5 * k as u128).sum();
    3 + (n as u128 + 2) + 1 + per_clause + 3 + (2 * n as u128 + 1)
}

/// Refuses a formula beyond `limits` (variables, clauses, rectangles), naming the limit and
/// its flag.
fn check_formula(
    label: &str,
    n: usize,
    m: usize,
    rectangles: u128,
    limits: (usize, usize, usize),
) -> Result<(), Error> {
    if n > limits.0 {
        return Err(Error::new(format!(
            "{label}: {n} variables is more than the limit of {} (raise it with --max-variables)",
            limits.0
        )));
    }
    if m > limits.1 {
        return Err(Error::new(format!(
            "{label}: {m} clauses is more than the limit of {} (raise it with --max-clauses)",
            limits.1
        )));
    }
    if rectangles > limits.2 as u128 {
        return Err(Error::new(format!(
            "{label}: the gadget of {n} variables and {m} clauses would have about {rectangles} rectangles besides its frame, more than the limit of {} (raise it with --max-rectangles)",
            limits.2
        )));
    }
    Ok(())
}

/// The Sidon construction of the positions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, Default)]
pub enum SequenceChoice {
    /// Erdős–Turán: a_k = 2pk + (k² mod p), maximum O(n²).
    #[default]
    ErdosTuran,
    /// a_k = 2^k − 1: exponential.
    PowersOfTwo,
}

impl SequenceChoice {
    fn kind(self) -> SidonKind {
        match self {
            SequenceChoice::ErdosTuran => SidonKind::ErdosTuran,
            SequenceChoice::PowersOfTwo => SidonKind::PowersOfTwo,
        }
    }
    fn name(self) -> &'static str {
        match self {
            SequenceChoice::ErdosTuran => "erdos-turan",
            SequenceChoice::PowersOfTwo => "powers-of-two",
        }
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
    #[arg(long, value_enum, default_value_t = SequenceChoice::ErdosTuran)]
    pub sequence: SequenceChoice,
    #[command(flatten)]
    pub limits: FormulaLimits,
}

/// Arguments of `apart gadget verify`.
#[derive(clap::Args, Debug)]
pub struct VerifyArgs {
    #[command(flatten)]
    pub source: Source,
    #[command(flatten)]
    pub limits: FormulaLimits,
    /// The Sidon sequence of the positions.
    #[arg(long, value_enum, default_value_t = SequenceChoice::ErdosTuran)]
    pub sequence: SequenceChoice,
    /// Check all 2^n assignments when n is at most this (0 to 30).
    #[arg(long, default_value_t = 5, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(0..=30))]
    pub exhaustive_up_to: usize,
    /// Branching decisions allowed to the SAT solver before giving up (exit 2).
    #[arg(long, default_value_t = crate::hardness::gadget::DEFAULT_SOLVE_BUDGET, value_parser = super::common::positive_u64)]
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
    #[arg(long, default_value_t = GENERATE_LIMITS.2)]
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
    #[arg(long, default_value_t = GENERATE_LIMITS.2)]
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

/// Parses `N,M,SEED` (at most 20,000 variables and 1,000,000 clauses).
pub fn parse_random(spec: &str) -> Result<(usize, usize, u64), Error> {
    parse_random_within(spec, GENERATE_LIMITS)
}

/// Parses `N,M,SEED` within `limits` (variables, clauses, rectangles): a formula beyond them
/// is refused before it is generated.
fn parse_random_within(
    spec: &str,
    limits: (usize, usize, usize),
) -> Result<(usize, usize, u64), Error> {
    let bad = || {
        Error::new(format!(
            "--random: expected N,M,SEED (three non-negative integers, N ≥ 1, e.g. 4,10,1), found {}",
            crate::exact::text::quote(spec)
        ))
    };
    let t: Vec<&str> = spec.split(',').map(str::trim).collect();
    if t.len() != 3 {
        return Err(bad());
    }
    let n: usize = t[0].parse().map_err(|_| bad())?;
    let m: usize = t[1].parse().map_err(|_| bad())?;
    let seed: u64 = t[2].parse().map_err(|_| bad())?;
    if n == 0 {
        return Err(bad());
    }
    // generation time grows quadratically in n (about 8 s at n = 20000 on 2 cores)
    check_formula("--random", n, m, random_rectangles(n, m), limits)?;
    Ok((n, m, seed))
}

/// The formula of a source, within `limits` (variables, clauses, rectangles): a DIMACS file
/// beyond them is refused at its header or as soon as the count is passed, a random formula
/// before it is generated, and the gadget's estimated size before it is built.
fn load_source(src: &Source, limits: (usize, usize, usize)) -> Result<(Cnf, String), Error> {
    if let Some(path) = &src.cnf {
        let text = super::read_input(path)?;
        // every literal is at least one rectangle: the literal bound follows from the size's
        let dimacs = DimacsLimits {
            max_variables: limits.0,
            max_clauses: limits.1,
            max_literals: limits.2,
        };
        let cnf = parse_dimacs_bounded(&text, &dimacs).map_err(|e| match e.kind {
            DimacsErrorKind::TooLarge { what, .. } => Error::file(
                path,
                format!(
                    "{e} (raise it with {})",
                    match what {
                        DimacsLimit::Variables => "--max-variables",
                        DimacsLimit::Clauses => "--max-clauses",
                        DimacsLimit::Literals => "--max-rectangles",
                    }
                ),
            ),
            _ => Error::file(path, e),
        })?;
        let label = path.display().to_string();
        check_formula(
            &label,
            cnf.num_vars,
            cnf.clauses.len(),
            estimated_rectangles(cnf.num_vars, cnf.clauses.iter().map(Vec::len)),
            limits,
        )?;
        Ok((cnf, label))
    } else if let Some(spec) = &src.random {
        let (n, m, seed) = parse_random_within(spec, limits)?;
        Ok((random_ksat(n, m, 3, seed), format!("--random {spec}")))
    } else {
        Err(Error::new(
            "give the formula: --cnf F.cnf or --random N,M,SEED",
        ))
    }
}

fn build(cnf: &Cnf, label: &str, seq: SequenceChoice) -> Result<Gadget, Error> {
    Gadget::with_sequence(cnf, seq.kind()).map_err(|e| Error::new(format!("{label}: {e}")))
}

fn rect_json(r: &Rect) -> Value {
    json!([[r.x0, r.y0], [r.x1, r.y1]])
}

/// The gadget's metadata, stored next to the parts (unknown keys are ignored by readers).
fn gadget_json(g: &Gadget, seq: SequenceChoice) -> Value {
    json!({
        "variables": g.cnf.num_vars,
        "clauses": g.cnf.clauses,
        "sequence": {"kind": seq.name(), "prime": g.sequence.prime, "a": g.sequence.terms},
        "x": g.x,
        "subassembly_length": g.length,
        "bounding_box": rect_json(&g.bounding_box),
        "cavity": rect_json(&g.cavity),
        "rotation_center": g.rotation_center,
        "rotation_translation": g.rotation_translation,
        "exit_translation_after_turn": g.exit_translation,
        "and_or_start_translation": g.room_a_translation(0),
        "and_or_goal_translation": g.room_a_translation(g.or_gates.len()),
        "or_gates": g.or_gates.iter().map(|o| json!({
            "clause": o.clause,
            "room_a": rect_json(&o.room_a),
            "room_b": rect_json(&o.room_b),
            "branch_levels": o.branch_levels,
            "gate_a_x": o.gate_a_x,
        })).collect::<Vec<_>>(),
        "regions": g.regions.iter().map(|r| json!({
            "label": r.label,
            "kind": match r.kind { RegionKind::Space => "space", RegionKind::Gate => "gate" },
            "rect": rect_json(&r.rect),
        })).collect::<Vec<_>>(),
    })
}

fn role_text(r: Role) -> String {
    match r {
        Role::Frame => "outside box and every wall (one rigid part)".into(),
        Role::Key => "key: blocks the exit corridor".into(),
        Role::Tile { var, value } => {
            format!("assignment rectangle: u{var} = {value}")
        }
    }
}

fn generate(args: &GenerateArgs) -> Result<Outcome, Error> {
    let src = args
        .source
        .as_ref()
        .ok_or_else(|| Error::new("give the formula: --cnf F.cnf or --random N,M,SEED"))?;
    let (cnf, label) = load_source(src, args.limits.resolve(GENERATE_LIMITS))?;
    let g = build(&cnf, &label, args.sequence)?;
    let asm = g
        .assembly()
        .map_err(|e| Error::new(format!("{label}: {e}")))?;
    let mut doc = assembly2_to_json(&asm);
    if let Some(parts) = doc["parts"].as_array_mut() {
        for (p, gp) in parts.iter_mut().zip(&g.parts) {
            p["role"] = json!(role_text(gp.role));
        }
    }
    doc["gadget"] = gadget_json(&g, args.sequence);
    let text = serde_json::to_string(&doc).expect("json") + "\n";
    if let Some(svg) = &args.svg {
        write_output(svg, &picture(&g))?;
    }
    match &args.output {
        Some(p) if p.as_os_str() != "-" => {
            write_output(p, &text)?;
            print_out(&format!(
                "{}: {} parts, {} vertices, largest coordinate {} → {}\n",
                g.title(),
                g.parts.len(),
                g.vertex_count(),
                g.max_coordinate(),
                p.display()
            ))?;
        }
        _ => print_out(&text)?,
    }
    Ok(Outcome::Yes)
}

fn run_verify(args: &VerifyArgs) -> Result<Outcome, Error> {
    let (cnf, label) = load_source(&args.source, args.limits.resolve(VERIFY_LIMITS))?;
    let g = build(&cnf, &label, args.sequence)?;
    let opts = VerifyOptions {
        exhaustive_up_to: args.exhaustive_up_to,
        solve_budget: args.max_decisions,
        ..Default::default()
    };
    let mut bars: Vec<(&'static str, Progress)> = Vec::new();
    let start = Instant::now();
    let v = verify(&g, &opts, &mut |stage, d, t| {
        if bars.last().map(|b| b.0) != Some(stage) {
            if let Some((_, b)) = bars.last() {
                b.finish();
            }
            bars.push((stage, Progress::new(args.quiet, stage)));
        }
        if let Some((_, b)) = bars.last() {
            b.update(d, t);
        }
    })
    .map_err(|e| Error::new(format!("{label}: {e} (--max-decisions raises the limit)")))?;
    if let Some((_, b)) = bars.last() {
        b.finish();
    }
    let secs = start.elapsed().as_secs_f64();
    let checked = v.assignments.len();
    let passing = v.assignments_passing();
    let cert = v.certificate.as_ref();
    let js = json!({
        "valid": v.valid,
        "lemma": v.lemma,
        "satisfiable": v.satisfiable,
        "certificate_verified": v.certificate_verified(),
        "assignments_checked": checked,
        "assignments_passing": passing,
        "satisfying_assignments": v.satisfying_assignments.as_ref().map(|c| int_json(&BigInt::from(c.clone()))),
        "ok": v.all_ok(),
        "exhaustive": v.exhaustive,
        "sidon": v.sidon,
        "lemma_violation": v.lemma_violation,
        "single_translation_split": v.single_translation_split,
        "invalid": v.invalid,
        "variables": g.cnf.num_vars,
        "clauses": g.cnf.clauses.len(),
        "sequence": {"kind": args.sequence.name(), "a": g.sequence.terms},
        "gadget": {"parts": g.parts.len(), "vertices": g.vertex_count(), "max_coordinate": g.max_coordinate()},
        "certificate": cert.map(|c| json!({
            "assignment": c.assignment,
            "to_cavity_points": c.to_cavity.len(),
            "exit_points": c.exit.len(),
            "rotation_center": c.rotation_center,
            "rotation_radius2": int_json(&c.rotation_radius2),
            "failure": c.failure,
            "free_space": c.free_space.iter().map(stats_json).collect::<Vec<_>>(),
        })),
        "assignments": v.assignments.iter().map(|a| json!({
            "assignment": a.assignment,
            "satisfies": a.satisfies,
            "leaves_assignment_mechanism": a.leaves_assignment,
            "passes_and_or": a.passes,
            "first_blocked_gate": a.first_blocked_gate.map(|j| j + 1),
            "first_false_clause": a.first_false_clause.map(|j| j + 1),
            "free_space": stats_json(&a.free_space),
        })).collect::<Vec<_>>(),
        "seconds": secs,
    });
    if args.json {
        print_out(&(serde_json::to_string_pretty(&js).expect("json") + "\n"))?;
    } else {
        let mark = |b: bool| if b { "ok  " } else { "FAIL" };
        let mut t = String::new();
        let _ = writeln!(t, "{} ({label})", g.title());
        let _ = writeln!(
            t,
            "{} (a) valid assembly, parts at x_i = 8·a_i: {} parts, {} vertices, largest coordinate {}",
            mark(v.valid),
            g.parts.len(),
            g.vertex_count(),
            g.max_coordinate()
        );
        let _ = writeln!(
            t,
            "{} (b) distinct differences and the Appendix's Lemma for x = {:?}",
            mark(v.sidon && v.lemma),
            g.x
        );
        if let Some(split) = v.single_translation_split {
            let _ = writeln!(
                t,
                "{} no split by a single translation (every part enclosed)",
                mark(!split)
            );
        }
        match cert {
            Some(c) => {
                let _ = writeln!(
                    t,
                    "{} (c) satisfiable; removal of the selected subassembly certified: {} + {} path points, turn of radius² {} about {:?}{}",
                    mark(c.failure.is_none()),
                    c.to_cavity.len(),
                    c.exit.len(),
                    c.rotation_radius2,
                    c.rotation_center,
                    c.failure
                        .as_ref()
                        .map(|f| format!(" — {f}"))
                        .unwrap_or_default()
                );
            }
            None => {
                let _ = writeln!(t, "     (c) unsatisfiable: no certificate to check");
            }
        }
        if v.exhaustive {
            let consistent = v.assignments.iter().all(|a| a.consistent());
            let _ = writeln!(
                t,
                "{} (d) {checked} assignments: {passing} pass the AND/OR mechanism, {} satisfy the formula; each blocked at its first false clause",
                mark(consistent && v.satisfying_assignments == Some(passing.into())),
                v.satisfying_assignments
                    .as_ref()
                    .map(|c| c.to_string())
                    .unwrap_or("? (count budget exceeded)".into())
            );
        } else {
            let _ = writeln!(
                t,
                "     (d) skipped: {} variables > --exhaustive-up-to {}",
                g.cnf.num_vars, args.exhaustive_up_to
            );
        }
        let _ = writeln!(
            t,
            "{} in {secs:.2} s",
            if v.all_ok() {
                "verified"
            } else {
                "NOT verified"
            }
        );
        print_out(&t)?;
    }
    Ok(Outcome::from_bool(v.all_ok()))
}

fn stats_json(s: &crate::motion::FreeSpaceStats) -> Value {
    json!({
        "obstacles": s.obstacles,
        "obstacle_bits": s.obstacle_bits,
        "machine_integers": s.machine_integers,
        "obstacle_edges": s.obstacle_edges,
        "vertices": s.vertices,
        "edges": s.edges,
        "trapezoids": s.trapezoids,
        "free_trapezoids": s.free_trapezoids,
        "components": s.components,
    })
}

/// `round(ratio · n)` exactly, for a ratio given as an exact decimal or fraction.
fn clauses_for(ratio: &str, n: usize) -> Result<usize, Error> {
    let q = crate::exact::text::quote(ratio);
    let r =
        crate::exact::parse_rational(ratio).map_err(|e| Error::new(format!("--ratio {q}: {e}")))?;
    if r < num_rational::BigRational::from_integer(0.into()) {
        return Err(Error::new(format!("--ratio {q}: must not be negative")));
    }
    let m = (r * num_rational::BigRational::from_integer(n.into())).round();
    m.to_integer()
        .to_usize()
        .ok_or_else(|| Error::new(format!("--ratio {q}: too large")))
}

/// Least-squares slope of `ln y` against `ln x`.
fn loglog_slope(points: &[(f64, f64)]) -> Option<f64> {
    let p: Vec<(f64, f64)> = points
        .iter()
        .filter(|(x, y)| *x > 0.0 && *y > 0.0)
        .map(|(x, y)| (x.ln(), y.ln()))
        .collect();
    slope(&p)
}

fn slope(p: &[(f64, f64)]) -> Option<f64> {
    if p.len() < 2 {
        return None;
    }
    let k = p.len() as f64;
    let mx = p.iter().map(|q| q.0).sum::<f64>() / k;
    let my = p.iter().map(|q| q.1).sum::<f64>() / k;
    let sxx: f64 = p.iter().map(|q| (q.0 - mx) * (q.0 - mx)).sum();
    let sxy: f64 = p.iter().map(|q| (q.0 - mx) * (q.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// The estimated rectangles of the gadget of a random 3-SAT formula (`n` variables, `m`
/// clauses).
fn random_rectangles(n: usize, m: usize) -> u128 {
    estimated_rectangles(n, std::iter::repeat_n(n.min(3), m))
}

/// Refuses a sweep whose gadgets (`(n, m)` for each random formula, `m` clauses of three
/// literals) would have more than `max_rectangles` rectangles in all, before anything is
/// generated.
fn check_sweep(
    what: &str,
    sizes: impl IntoIterator<Item = (usize, usize)>,
    max_rectangles: usize,
) -> Result<(), Error> {
    let mut total = 0u128;
    let mut largest = (0, 0);
    for (n, m) in sizes {
        total += random_rectangles(n, m);
        largest = largest.max((n, m));
    }
    if total > max_rectangles as u128 {
        return Err(Error::new(format!(
            "{what}: the sweep's gadgets (up to {} variables and {} clauses) would have about {total} rectangles in all besides their frames, more than the limit of {max_rectangles} (raise it with --max-rectangles)",
            largest.0, largest.1
        )));
    }
    Ok(())
}

fn run_sizes(args: &SizesArgs) -> Result<Outcome, Error> {
    let versus_n = (1..=args.n_max)
        .map(|n| Ok((n, clauses_for(&args.ratio, n)?)))
        .collect::<Result<Vec<_>, Error>>()?;
    // both constructions are built for every n
    check_sweep(
        "gadget sizes --n-max",
        versus_n.iter().flat_map(|&p| [p, p]),
        args.max_rectangles,
    )?;
    check_sweep(
        "gadget sizes --fixed-n",
        (0..8u32).map(|k| (args.fixed_n.max(1), 4usize << k)),
        args.max_rectangles,
    )?;
    let mut rows = Vec::new();
    let mut text = String::new();
    let _ = writeln!(
        text,
        "gadget size versus n (m = round({} n), seed {}):",
        args.ratio, args.seed
    );
    let _ = writeln!(
        text,
        "{:>4} {:>5} | {:>6} {:>9} {:>12} | {:>6} {:>9} {:>14}",
        "n", "m", "parts", "vertices", "largest", "parts", "vertices", "largest (2^i)"
    );
    let mut fits: Vec<[Vec<(f64, f64)>; 6]> = vec![Default::default()];
    for n in 1..=args.n_max {
        let m = clauses_for(&args.ratio, n)?;
        let cnf = random_ksat(n, m, 3, args.seed);
        let et = Gadget::with_sequence(&cnf, SidonKind::ErdosTuran)
            .map_err(|e| Error::new(format!("n = {n}: {e}")))?;
        let p2 = Gadget::with_sequence(&cnf, SidonKind::PowersOfTwo).ok();
        let row = json!({
            "n": n, "m": m,
            "erdos_turan": {"parts": et.parts.len(), "vertices": et.vertex_count(), "max_coordinate": et.max_coordinate()},
            "powers_of_two": p2.as_ref().map(|g| json!({"parts": g.parts.len(), "vertices": g.vertex_count(), "max_coordinate": g.max_coordinate()})),
        });
        let _ = writeln!(
            text,
            "{:>4} {:>5} | {:>6} {:>9} {:>12} | {:>6} {:>9} {:>14}",
            n,
            m,
            et.parts.len(),
            et.vertex_count(),
            et.max_coordinate(),
            p2.as_ref()
                .map(|g| g.parts.len().to_string())
                .unwrap_or_default(),
            p2.as_ref()
                .map(|g| g.vertex_count().to_string())
                .unwrap_or_default(),
            p2.as_ref()
                .map(|g| g.max_coordinate().to_string())
                .unwrap_or("> 2^63".into()),
        );
        let f = &mut fits[0];
        if n >= 2 {
            let nf = n as f64;
            f[0].push((nf, et.parts.len() as f64));
            f[1].push((nf, et.vertex_count() as f64));
            f[2].push((nf, et.max_coordinate() as f64));
            if let Some(g) = &p2 {
                f[3].push((nf, g.parts.len() as f64));
                f[4].push((nf, g.vertex_count() as f64));
                f[5].push((nf, g.max_coordinate() as f64));
            }
        }
        rows.push(row);
    }
    let f = &fits[0];
    let e: Vec<Option<f64>> = f.iter().map(|s| loglog_slope(s)).collect();
    // the upper half of the range: closer to the asymptotic exponent (offsets like the +2
    // of 2n + 2 parts pull the whole-range slope below it)
    let half = (args.n_max / 2).max(2) as f64;
    let upper = |s: &Vec<(f64, f64)>| -> Option<f64> {
        loglog_slope(
            &s.iter()
                .copied()
                .filter(|p| p.0 >= half)
                .collect::<Vec<_>>(),
        )
    };
    let eu: Vec<Option<f64>> = f.iter().map(upper).collect();
    // growth rate of the largest coordinate with 2^i: slope of log2(y) against n
    let base2 = slope(&f[5].iter().map(|(x, y)| (*x, y.log2())).collect::<Vec<_>>());
    let fmt = |x: Option<f64>| x.map(|v| format!("{v:.2}")).unwrap_or("-".into());
    let _ = writeln!(
        text,
        "fitted exponents in n (m ∝ n), Erdős–Turán, n ≥ 2 | n ≥ {half}: parts {} | {}, vertices {} | {}, largest coordinate {} | {} (construction: 1, 1, 3)",
        fmt(e[0]),
        fmt(eu[0]),
        fmt(e[1]),
        fmt(eu[1]),
        fmt(e[2]),
        fmt(eu[2])
    );
    let _ = writeln!(
        text,
        "powers of two: parts {} | {}, vertices {} | {}, largest coordinate: log-log slope {} | {} (growing: not polynomial), log2 per variable {} (exponential: 2^n)",
        fmt(e[3]),
        fmt(eu[3]),
        fmt(e[4]),
        fmt(eu[4]),
        fmt(e[5]),
        fmt(eu[5]),
        fmt(base2)
    );
    // sweep over m at fixed n
    let n = args.fixed_n.max(1);
    let mut mrows = Vec::new();
    let mut mf: [Vec<(f64, f64)>; 3] = Default::default();
    let _ = writeln!(text, "gadget size versus m (n = {n}, Erdős–Turán):");
    let _ = writeln!(
        text,
        "{:>5} | {:>6} {:>9} {:>12}",
        "m", "parts", "vertices", "largest"
    );
    for k in 0..8u32 {
        let m = 4usize << k;
        let cnf = random_ksat(n, m, 3, args.seed);
        let g = Gadget::new(&cnf).map_err(|e| Error::new(format!("m = {m}: {e}")))?;
        let _ = writeln!(
            text,
            "{:>5} | {:>6} {:>9} {:>12}",
            m,
            g.parts.len(),
            g.vertex_count(),
            g.max_coordinate()
        );
        mf[0].push((m as f64, g.parts.len() as f64));
        mf[1].push((m as f64, g.vertex_count() as f64));
        mf[2].push((m as f64, g.max_coordinate() as f64));
        mrows.push(json!({"n": n, "m": m, "parts": g.parts.len(), "vertices": g.vertex_count(), "max_coordinate": g.max_coordinate()}));
    }
    let em: Vec<Option<f64>> = mf.iter().map(|s| loglog_slope(s)).collect();
    let _ = writeln!(
        text,
        "fitted exponents in m (n fixed): parts {}, vertices {}, largest coordinate {} (construction: 0, 1, 1)",
        fmt(em[0]),
        fmt(em[1]),
        fmt(em[2])
    );
    if args.json {
        let js = json!({
            "versus_n": rows,
            "exponents_n": {"erdos_turan": {"parts": e[0], "vertices": e[1], "max_coordinate": e[2]},
                            "powers_of_two": {"parts": e[3], "vertices": e[4], "max_coordinate": e[5], "log2_max_coordinate_per_variable": base2}},
            "exponents_n_upper_half": {"from_n": half,
                            "erdos_turan": {"parts": eu[0], "vertices": eu[1], "max_coordinate": eu[2]},
                            "powers_of_two": {"parts": eu[3], "vertices": eu[4], "max_coordinate": eu[5]}},
            "versus_m": mrows,
            "exponents_m": {"parts": em[0], "vertices": em[1], "max_coordinate": em[2]},
        });
        print_out(&(serde_json::to_string_pretty(&js).expect("json") + "\n"))?;
    } else {
        print_out(&text)?;
    }
    Ok(Outcome::Yes)
}

struct Instance {
    n: usize,
    m: usize,
    seed: u64,
    satisfiable: bool,
    sat_seconds: f64,
    sat_decisions: u64,
    brute_seconds: f64,
    decided: Option<bool>,
    tried: u64,
    total: u64,
    removable: usize,
    agrees: Option<bool>,
}

fn run_experiment(args: &ExperimentArgs) -> Result<Outcome, Error> {
    if args.n_min == 0 || args.n_min > args.n_max || args.n_max > 20 {
        return Err(Error::new(format!(
            "--n-min {} --n-max {}: need 1 ≤ n-min ≤ n-max ≤ 20 (2^41 subsets)",
            args.n_min, args.n_max
        )));
    }
    let mut sweep = Vec::new();
    for n in args.n_min..=args.n_max {
        let m = clauses_for(&args.ratio, n)?;
        sweep.extend(std::iter::repeat_n(
            (n, m),
            args.seeds.min(1 << 20) as usize,
        ));
    }
    check_sweep("gadget experiment", sweep, args.max_rectangles)?;
    let mut inst: Vec<Instance> = Vec::new();
    for n in args.n_min..=args.n_max {
        let m = clauses_for(&args.ratio, n)?;
        for seed in args.seed..args.seed + args.seeds {
            let cnf = random_ksat(n, m, 3, seed);
            // the solver is fast: repeat it to 10 ms at least for a stable time
            let t0 = Instant::now();
            let mut reps = 0u32;
            let (model, stats) = loop {
                let r = solve_with_stats(&cnf);
                reps += 1;
                if t0.elapsed().as_secs_f64() > 0.01 {
                    break r;
                }
            };
            let sat_seconds = t0.elapsed().as_secs_f64() / reps as f64;
            let g = Gadget::new(&cnf).map_err(|e| Error::new(format!("n = {n}: {e}")))?;
            let asm = g
                .assembly()
                .map_err(|e| Error::new(format!("n = {n}: {e}")))?;
            let progress = Progress::new(args.quiet, "subsets");
            let t1 = Instant::now();
            let budget = args.budget_seconds as f64;
            let bf = brute_force_partition(&g, &asm, args.all, &mut |d, t| {
                progress.update(d as usize, t as usize);
                t1.elapsed().as_secs_f64() < budget
            });
            progress.finish();
            let count = crate::hardness::cnf::count_models(&cnf);
            let agrees = bf.partitionable.map(|p| {
                p == model.is_some()
                    && (!args.all
                        || BigInt::from(count.clone()) == BigInt::from(bf.removable.len()))
            });
            inst.push(Instance {
                n,
                m,
                seed,
                satisfiable: model.is_some(),
                sat_seconds,
                sat_decisions: stats.decisions,
                brute_seconds: t1.elapsed().as_secs_f64(),
                decided: bf.partitionable,
                tried: bf.tried,
                total: bf.total,
                removable: bf.removable.len(),
                agrees,
            });
        }
    }
    let median = |v: &mut Vec<f64>| -> f64 {
        v.sort_by(f64::total_cmp);
        if v.is_empty() { 0.0 } else { v[v.len() / 2] }
    };
    let mut per_n = Vec::new();
    for n in args.n_min..=args.n_max {
        let mut b: Vec<f64> = inst
            .iter()
            .filter(|i| i.n == n)
            .map(|i| i.brute_seconds)
            .collect();
        let mut s: Vec<f64> = inst
            .iter()
            .filter(|i| i.n == n)
            .map(|i| i.sat_seconds)
            .collect();
        let complete = inst
            .iter()
            .filter(|i| i.n == n)
            .all(|i| i.decided.is_some());
        per_n.push((n, median(&mut b), median(&mut s), complete));
    }
    let fit_b = slope(
        &per_n
            .iter()
            .filter(|p| p.3 && p.1 > 0.0)
            .map(|p| (p.0 as f64, p.1.log2()))
            .collect::<Vec<_>>(),
    );
    if let Some(path) = &args.svg {
        write_output(path, &plot(&per_n, &inst, &args.ratio, args.all))?;
    }
    let all_agree = inst.iter().all(|i| i.agrees != Some(false));
    if args.json {
        let js = json!({
            "ratio": args.ratio,
            "all_subsets": args.all,
            "instances": inst.iter().map(|i| json!({
                "n": i.n, "m": i.m, "seed": i.seed, "satisfiable": i.satisfiable,
                "sat_seconds": i.sat_seconds, "sat_decisions": i.sat_decisions,
                "brute_force_seconds": i.brute_seconds, "partitionable": i.decided,
                "subsets_tried": i.tried, "subsets": i.total, "removable_subsets": i.removable,
                "agrees_with_sat": i.agrees,
            })).collect::<Vec<_>>(),
            "median_per_n": per_n.iter().map(|p| json!({"n": p.0, "brute_force_seconds": p.1, "sat_seconds": p.2, "complete": p.3})).collect::<Vec<_>>(),
            "brute_force_log2_seconds_per_variable": fit_b,
            "all_agree": all_agree,
        });
        print_out(&(serde_json::to_string_pretty(&js).expect("json") + "\n"))?;
    } else {
        let mut t = String::new();
        let _ = writeln!(
            t,
            "{:>3} {:>4} {:>5} {:>5} | {:>12} {:>9} | {:>12} {:>10} {:>9} {:>6}",
            "n", "m", "seed", "sat", "SAT s", "decisions", "brute s", "tried", "of", "agree"
        );
        for i in &inst {
            let _ = writeln!(
                t,
                "{:>3} {:>4} {:>5} {:>5} | {:>12.3e} {:>9} | {:>12.3e} {:>10} {:>9} {:>6}",
                i.n,
                i.m,
                i.seed,
                i.satisfiable,
                i.sat_seconds,
                i.sat_decisions,
                i.brute_seconds,
                i.tried,
                i.total,
                match i.agrees {
                    Some(true) => "yes",
                    Some(false) => "NO",
                    None => "budget",
                }
            );
        }
        let _ = writeln!(t, "medians per n:");
        for p in &per_n {
            let _ = writeln!(
                t,
                "  n = {:>2}: brute force {:.3e} s{}, SAT {:.3e} s",
                p.0,
                p.1,
                if p.3 { "" } else { " (budget hit)" },
                p.2
            );
        }
        if let Some(f) = fit_b {
            let _ = writeln!(
                t,
                "brute force grows by 2^{f:.2} per variable (subsets: 2^2 = 4 per variable)"
            );
        }
        print_out(&t)?;
    }
    Ok(Outcome::from_bool(all_agree))
}

/// The experiment's plot: median seconds per n, log scale.
fn plot(per_n: &[(usize, f64, f64, bool)], inst: &[Instance], ratio: &str, all: bool) -> String {
    let (w, h) = (720.0, 460.0);
    let (l, r, t, b) = (80.0, 30.0, 50.0, 60.0);
    let ys: Vec<f64> = inst
        .iter()
        .flat_map(|i| [i.brute_seconds, i.sat_seconds])
        .filter(|v| *v > 0.0)
        .collect();
    let lo = ys.iter().cloned().fold(f64::MAX, f64::min).log10().floor();
    let hi = ys
        .iter()
        .cloned()
        .fold(f64::MIN, f64::max)
        .log10()
        .ceil()
        .max(lo + 1.0);
    let n0 = per_n.first().map(|p| p.0).unwrap_or(1) as f64;
    let n1 = (per_n.last().map(|p| p.0).unwrap_or(1) as f64).max(n0 + 1.0);
    let px = |n: f64| l + (n - n0) / (n1 - n0) * (w - l - r);
    let py = |s: f64| t + (hi - s.max(1e-300).log10()) / (hi - lo) * (h - t - b);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="Helvetica, Arial, sans-serif">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="24" font-size="15" text-anchor="middle">{} of the 3-SAT gadgets (m = round({} n))</text>"#,
        w / 2.0,
        if all {
            "Partitionability by trying all subsets"
        } else {
            "Deciding partitionability"
        },
        escape(ratio)
    );
    for e in lo as i64..=hi as i64 {
        let y = py(10f64.powi(e as i32));
        let _ = writeln!(
            s,
            r##"<line x1="{l}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/><text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">1e{e} s</text>"##,
            w - r,
            l - 6.0,
            y + 4.0
        );
    }
    for p in per_n {
        let x = px(p.0 as f64);
        let _ = writeln!(
            s,
            r#"<text x="{x:.1}" y="{:.1}" font-size="11" text-anchor="middle">{}</text>"#,
            h - b + 18.0,
            p.0
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle">n (variables)</text>"#,
        (l + w - r) / 2.0,
        h - 18.0
    );
    let series = [
        (
            "#d62728",
            "brute force over subsets (exact planner)",
            1usize,
        ),
        ("#1f77b4", "SAT solver (DPLL) on the same formulas", 2usize),
    ];
    for (k, (col, name, idx)) in series.iter().enumerate() {
        for i in inst {
            let v = if *idx == 1 {
                i.brute_seconds
            } else {
                i.sat_seconds
            };
            let _ = writeln!(
                s,
                r#"<circle cx="{:.1}" cy="{:.1}" r="2.5" fill="{col}" fill-opacity="0.35"/>"#,
                px(i.n as f64),
                py(v)
            );
        }
        let pts: Vec<String> = per_n
            .iter()
            .map(|p| {
                let v = if *idx == 1 { p.1 } else { p.2 };
                format!("{:.1},{:.1}", px(p.0 as f64), py(v))
            })
            .collect();
        let _ = writeln!(
            s,
            r#"<polyline points="{}" fill="none" stroke="{col}" stroke-width="2"/>"#,
            pts.join(" ")
        );
        let ly = t + 14.0 + 18.0 * k as f64;
        let _ = writeln!(
            s,
            r#"<line x1="{:.1}" y1="{ly:.1}" x2="{:.1}" y2="{ly:.1}" stroke="{col}" stroke-width="2"/><text x="{:.1}" y="{:.1}" font-size="12">{} (median; dots: instances)</text>"#,
            l + 12.0,
            l + 40.0,
            l + 46.0,
            ly + 4.0,
            escape(name)
        );
    }
    s.push_str("</svg>\n");
    s
}

/// The SVG picture of a gadget: the whole assembly, and enlargements of the assignment
/// mechanism and of the first OR gate; roles labelled.
pub fn picture(g: &Gadget) -> String {
    let bb = g.bounding_box;
    // the content, in gadget units with y flipped (svg y = −y)
    let mut c = String::new();
    let rect = |s: &mut String, r: &Rect, fill: &str, stroke: &str, sw: f64, extra: &str| {
        let _ = writeln!(
            s,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{fill}" stroke="{stroke}" stroke-width="{sw}"{extra}/>"#,
            r.x0,
            -r.y1,
            r.width(),
            r.height()
        );
    };
    for part in &g.parts {
        for r in &part.rects {
            match part.role {
                Role::Frame => rect(&mut c, r, "#a9a9a9", "#a9a9a9", 0.04, ""),
                Role::Key => rect(&mut c, r, "#111", "#111", 0.04, ""),
                Role::Tile { value, .. } => rect(
                    &mut c,
                    r,
                    if value { "#fff8e1" } else { "#e3f2fd" },
                    "#333",
                    0.06,
                    "",
                ),
            }
        }
    }
    for reg in &g.regions {
        let (stroke, dash) = match reg.kind {
            RegionKind::Gate => ("#e65100", ""),
            RegionKind::Space => ("#2e7d32", r#" stroke-dasharray="0.6 0.4""#),
        };
        rect(&mut c, &reg.rect, "none", stroke, 0.12, dash);
    }
    let text = |s: &mut String, x: f64, y: f64, size: f64, anchor: &str, fill: &str, t: &str| {
        let _ = writeln!(
            s,
            r#"<text x="{x:.2}" y="{:.2}" font-size="{size}" text-anchor="{anchor}" fill="{fill}">{}</text>"#,
            -y,
            escape(t)
        );
    };
    for part in &g.parts {
        let r = part.rects[0];
        let (cx, cy) = ((r.x0 + r.x1) as f64 / 2.0, (r.y0 + r.y1) as f64 / 2.0);
        match part.role {
            Role::Frame => {}
            Role::Key => text(&mut c, cx, cy - 0.3, 0.75, "middle", "#fff", "key"),
            Role::Tile { var, value } => text(
                &mut c,
                cx,
                cy - 0.3,
                0.75,
                "middle",
                "#000",
                &if value {
                    format!("U{var}")
                } else {
                    format!("¬U{var}")
                },
            ),
        }
    }
    for reg in &g.regions {
        let r = reg.rect;
        let small = r.width() < 12 || r.height() < 3;
        let (size, y) = if small {
            (0.7, r.y1 as f64 + 0.3)
        } else {
            (
                (r.height() as f64 / 6.0).clamp(1.0, 12.0),
                r.y1 as f64 - (r.height() as f64 / 6.0).clamp(1.0, 12.0) * 1.1,
            )
        };
        let fill = match reg.kind {
            RegionKind::Gate => "#e65100",
            RegionKind::Space => "#1b5e20",
        };
        text(
            &mut c,
            r.x0 as f64 + 0.3,
            y,
            size,
            "start",
            fill,
            &reg.label,
        );
    }
    let panel = |out: &mut String, y_off: f64, view: Rect, scale: f64, title: &str| -> f64 {
        let (pw, ph) = (view.width() as f64 * scale, view.height() as f64 * scale);
        let _ = writeln!(
            out,
            r#"<text x="10" y="{:.1}" font-size="14">{}</text>"#,
            y_off + 16.0,
            escape(title)
        );
        let _ = writeln!(
            out,
            "<svg x=\"10\" y=\"{:.1}\" width=\"{pw:.1}\" height=\"{ph:.1}\" viewBox=\"{} {} {} {}\"><use href=\"#gadget\"/></svg>",
            y_off + 24.0,
            view.x0,
            -view.y1,
            view.width(),
            view.height()
        );
        y_off + 24.0 + ph + 20.0
    };
    let full_scale = (6000.0 / bb.width() as f64).min(8.0);
    let x0 = g
        .or_gates
        .first()
        .map(|o| o.room_a.x0)
        .unwrap_or(g.shaft.x0);
    let assign = Rect::new(-4, -6, (x0 + 4).min(-4 + 1200), 7);
    let mut body = String::new();
    let mut y = 10.0;
    y = panel(
        &mut body,
        y,
        bb,
        full_scale,
        &format!(
            "{} — the whole assembly (frame grey, key black, U_i yellow, ¬U_i blue; gates orange, spaces green)",
            g.title()
        ),
    );
    y = panel(
        &mut body,
        y,
        assign,
        (6000.0 / assign.width() as f64).min(24.0),
        "the key, the exit corridor and the assignment mechanism (pinches at x_i = 8·a_i, exit gate of height 1)",
    );
    if let Some(o) = g.or_gates.first() {
        let v = Rect::new(o.room_a.x0 - 4, o.room_a.y0 - 3, o.room_b.x1 + 4, 7);
        y = panel(
            &mut body,
            y,
            v,
            (6000.0 / v.width() as f64).min(16.0),
            "the first OR gate: room A, one branch per literal (gate A for the key at x_0, gate B at x_i), room B",
        );
    }
    let width = 20.0
        + [bb.width() as f64 * full_scale, 6000.0]
            .iter()
            .cloned()
            .fold(0.0, f64::max)
            .min(6000.0);
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{y:.0}\" viewBox=\"0 0 {width:.0} {y:.0}\" font-family=\"Helvetica, Arial, sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<defs><g id=\"gadget\" font-family=\"Helvetica, Arial, sans-serif\">\n{c}</g></defs>\n{body}</svg>\n"
    )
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
