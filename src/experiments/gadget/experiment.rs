//! Partitionability of the gadgets decided by brute force over subsets beside the SAT
//! solver (`apart gadget experiment`; the hardness experiment of `proofs/np_hardness.md`,
//! Wilson et al. `000`, Section 3): per formula, the time of the DPLL solver and of trying
//! the subsets of movable parts with the exact planner
//! ([`crate::hardness::gadget::brute_force_partition`]), and whether they agree.

use super::{RatioError, clauses_for};
use crate::experiments::Progress;
use crate::experiments::fit::slope;
use crate::families::random_ksat;
use crate::hardness::cnf::{count_models, solve_with_stats};
use crate::hardness::gadget::{
    Gadget, GadgetError, SweepTooLarge, brute_force_partition, check_sweep,
};
use num_bigint::BigInt;
use std::fmt;
use std::time::Instant;

/// The largest number of variables (2^41 subsets).
pub const MAX_VARIABLES: usize = 20;

/// What `apart gadget experiment` runs.
#[derive(Clone, Debug)]
pub struct ExperimentSettings {
    /// Smallest number of variables.
    pub n_min: usize,
    /// Largest number of variables.
    pub n_max: usize,
    /// Clauses per variable, an exact decimal or fraction (m = round(ratio·n)).
    pub ratio: String,
    /// Formulas per n (seeds `seed..seed + seeds`).
    pub seeds: u64,
    /// First seed.
    pub seed: u64,
    /// Try every subset (count the removable ones) instead of stopping at the first.
    pub all: bool,
    /// Give up on an instance after this many seconds of brute force.
    pub budget_seconds: u64,
    /// Refuse experiments whose gadgets would have more rectangles than this in all.
    pub max_rectangles: usize,
}

/// Why the experiment could not run.
#[derive(Debug)]
pub enum ExperimentError {
    /// Not `1 ≤ n_min ≤ n_max ≤ 20`.
    Range {
        /// The smallest n asked for.
        n_min: usize,
        /// The largest n asked for.
        n_max: usize,
    },
    /// The ratio is not usable.
    Ratio(RatioError),
    /// The gadgets would be too large.
    TooLarge(SweepTooLarge),
    /// A gadget could not be built.
    Gadget {
        /// Its variables.
        n: usize,
        /// Why.
        error: GadgetError,
    },
}

impl fmt::Display for ExperimentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExperimentError::Range { n_min, n_max } => write!(
                f,
                "n from {n_min} to {n_max}: need 1 ≤ n_min ≤ n_max ≤ {MAX_VARIABLES} (2^41 subsets)"
            ),
            ExperimentError::Ratio(e) => write!(f, "ratio {e}"),
            ExperimentError::TooLarge(e) => e.fmt(f),
            ExperimentError::Gadget { n, error } => write!(f, "n = {n}: {error}"),
        }
    }
}

impl std::error::Error for ExperimentError {}

/// One formula of the experiment.
#[derive(Clone, Debug)]
pub struct Instance {
    /// Variables.
    pub n: usize,
    /// Clauses.
    pub m: usize,
    /// The seed of the formula.
    pub seed: u64,
    /// Whether it is satisfiable.
    pub satisfiable: bool,
    /// Seconds of one run of the SAT solver (repeated to 10 ms at least).
    pub sat_seconds: f64,
    /// The solver's branching decisions.
    pub sat_decisions: u64,
    /// Seconds of brute force.
    pub brute_seconds: f64,
    /// Whether brute force found the gadget partitionable (`None`: budget hit).
    pub decided: Option<bool>,
    /// Subsets tried.
    pub tried: u64,
    /// Subsets there are.
    pub total: u64,
    /// Removable subsets found.
    pub removable: usize,
    /// Whether brute force agrees with the solver (and, trying every subset, the removable
    /// subsets with the models); `None`: budget hit.
    pub agrees: Option<bool>,
}

/// The medians of one n.
#[derive(Clone, Copy, Debug)]
pub struct PerN {
    /// Variables.
    pub n: usize,
    /// Median seconds of brute force.
    pub brute_seconds: f64,
    /// Median seconds of the solver.
    pub sat_seconds: f64,
    /// Whether brute force decided every formula of this n.
    pub complete: bool,
}

/// The answer of `apart gadget experiment`.
#[derive(Clone, Debug)]
pub struct ExperimentReport {
    /// The settings run.
    pub settings: ExperimentSettings,
    /// Every formula.
    pub instances: Vec<Instance>,
    /// The medians per n.
    pub per_n: Vec<PerN>,
    /// Growth of brute force: slope of `log2` of its median seconds against n (over the
    /// complete n).
    pub brute_force_log2_seconds_per_variable: Option<f64>,
    /// Whether brute force agrees with the solver wherever it decided.
    pub all_agree: bool,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() { 0.0 } else { v[v.len() / 2] }
}

/// Runs the experiment; each brute force is a stage `subsets` of `progress`.
pub fn experiment(
    settings: &ExperimentSettings,
    progress: &mut dyn Progress,
) -> Result<ExperimentReport, ExperimentError> {
    let s = settings;
    if s.n_min == 0 || s.n_min > s.n_max || s.n_max > MAX_VARIABLES {
        return Err(ExperimentError::Range {
            n_min: s.n_min,
            n_max: s.n_max,
        });
    }
    let clauses = |n| clauses_for(&s.ratio, n).map_err(ExperimentError::Ratio);
    let mut sweep = Vec::new();
    for n in s.n_min..=s.n_max {
        let m = clauses(n)?;
        sweep.extend(std::iter::repeat_n((n, m), s.seeds.min(1 << 20) as usize));
    }
    check_sweep(sweep, s.max_rectangles).map_err(ExperimentError::TooLarge)?;
    let mut inst: Vec<Instance> = Vec::new();
    for n in s.n_min..=s.n_max {
        let m = clauses(n)?;
        for seed in s.seed..s.seed + s.seeds {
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
            let gadget_error = |error| ExperimentError::Gadget { n, error };
            let g = Gadget::new(&cnf).map_err(gadget_error)?;
            let asm = g.assembly().map_err(gadget_error)?;
            progress.stage("subsets");
            let t1 = Instant::now();
            let budget = s.budget_seconds as f64;
            let bf = brute_force_partition(&g, &asm, s.all, &mut |d, t| {
                progress.update(d as usize, t as usize);
                t1.elapsed().as_secs_f64() < budget
            });
            progress.finish();
            let count = count_models(&cnf);
            let agrees = bf.partitionable.map(|p| {
                p == model.is_some()
                    && (!s.all || BigInt::from(count.clone()) == BigInt::from(bf.removable.len()))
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
    let per_n: Vec<PerN> = (s.n_min..=s.n_max)
        .map(|n| {
            let of_n = || inst.iter().filter(move |i| i.n == n);
            PerN {
                n,
                brute_seconds: median(of_n().map(|i| i.brute_seconds).collect()),
                sat_seconds: median(of_n().map(|i| i.sat_seconds).collect()),
                complete: of_n().all(|i| i.decided.is_some()),
            }
        })
        .collect();
    let fit = slope(
        &per_n
            .iter()
            .filter(|p| p.complete && p.brute_seconds > 0.0)
            .map(|p| (p.n as f64, p.brute_seconds.log2()))
            .collect::<Vec<_>>(),
    );
    let all_agree = inst.iter().all(|i| i.agrees != Some(false));
    Ok(ExperimentReport {
        settings: s.clone(),
        instances: inst,
        per_n,
        brute_force_log2_seconds_per_variable: fit,
        all_agree,
    })
}
