//! The answers of `apart gadget sizes` and `apart gadget experiment`
//! ([`crate::experiments::gadget`]) as JSON and as text, and their refusals naming the flag
//! to change; the experiment's plot is [`crate::io::svg::plot::experiment_plot`].

use crate::experiments::gadget::experiment::{ExperimentError, ExperimentReport};
use crate::experiments::gadget::sizes::{Exponents, GadgetSize, SizesError, SizesReport, Sweep};
use crate::hardness::gadget::SweepTooLarge;
use serde_json::{Value, json};
use std::fmt::Write;

fn size_json(s: &GadgetSize) -> Value {
    json!({"parts": s.parts, "vertices": s.vertices, "max_coordinate": s.max_coordinate})
}

fn exponents_json(e: &Exponents) -> Value {
    json!({"parts": e.parts, "vertices": e.vertices, "max_coordinate": e.max_coordinate})
}

/// The sizes as JSON: both sweeps and the fitted exponents.
pub fn sizes_json(r: &SizesReport) -> Value {
    let mut p2 = exponents_json(&r.powers_of_two);
    p2["log2_max_coordinate_per_variable"] = json!(r.log2_max_coordinate_per_variable);
    json!({
        "versus_n": r.versus_n.iter().map(|v| json!({
            "n": v.n, "m": v.m,
            "erdos_turan": size_json(&v.erdos_turan),
            "powers_of_two": v.powers_of_two.as_ref().map(size_json),
        })).collect::<Vec<_>>(),
        "exponents_n": {"erdos_turan": exponents_json(&r.erdos_turan), "powers_of_two": p2},
        "exponents_n_upper_half": {"from_n": r.upper_half_from,
                        "erdos_turan": exponents_json(&r.erdos_turan_upper),
                        "powers_of_two": exponents_json(&r.powers_of_two_upper)},
        "versus_m": r.versus_m.iter().map(|v| json!({"n": v.n, "m": v.m, "parts": v.size.parts, "vertices": v.size.vertices, "max_coordinate": v.size.max_coordinate})).collect::<Vec<_>>(),
        "exponents_m": exponents_json(&r.exponents_m),
    })
}

fn two(x: Option<f64>) -> String {
    x.map(|v| format!("{v:.2}")).unwrap_or("-".into())
}

/// The sizes as text: a table per sweep, each followed by its fitted exponents.
pub fn sizes_text(r: &SizesReport) -> String {
    let mut text = String::new();
    let _ = writeln!(
        text,
        "gadget size versus n (m = round({} n), seed {}):",
        r.settings.ratio, r.settings.seed
    );
    let _ = writeln!(
        text,
        "{:>4} {:>5} | {:>6} {:>9} {:>12} | {:>6} {:>9} {:>14}",
        "n", "m", "parts", "vertices", "largest", "parts", "vertices", "largest (2^i)"
    );
    for v in &r.versus_n {
        let (et, p2) = (&v.erdos_turan, &v.powers_of_two);
        let _ = writeln!(
            text,
            "{:>4} {:>5} | {:>6} {:>9} {:>12} | {:>6} {:>9} {:>14}",
            v.n,
            v.m,
            et.parts,
            et.vertices,
            et.max_coordinate,
            p2.map(|g| g.parts.to_string()).unwrap_or_default(),
            p2.map(|g| g.vertices.to_string()).unwrap_or_default(),
            p2.map(|g| g.max_coordinate.to_string())
                .unwrap_or("> 2^63".into()),
        );
    }
    let (e, eu) = (&r.erdos_turan, &r.erdos_turan_upper);
    let _ = writeln!(
        text,
        "fitted exponents in n (m ∝ n), Erdős–Turán, n ≥ 2 | n ≥ {}: parts {} | {}, vertices {} | {}, largest coordinate {} | {} (construction: 1, 1, 3)",
        r.upper_half_from,
        two(e.parts),
        two(eu.parts),
        two(e.vertices),
        two(eu.vertices),
        two(e.max_coordinate),
        two(eu.max_coordinate)
    );
    let (e, eu) = (&r.powers_of_two, &r.powers_of_two_upper);
    let _ = writeln!(
        text,
        "powers of two: parts {} | {}, vertices {} | {}, largest coordinate: log-log slope {} | {} (growing: not polynomial), log2 per variable {} (exponential: 2^n)",
        two(e.parts),
        two(eu.parts),
        two(e.vertices),
        two(eu.vertices),
        two(e.max_coordinate),
        two(eu.max_coordinate),
        two(r.log2_max_coordinate_per_variable)
    );
    let _ = writeln!(
        text,
        "gadget size versus m (n = {}, Erdős–Turán):",
        r.fixed_n
    );
    let _ = writeln!(
        text,
        "{:>5} | {:>6} {:>9} {:>12}",
        "m", "parts", "vertices", "largest"
    );
    for v in &r.versus_m {
        let _ = writeln!(
            text,
            "{:>5} | {:>6} {:>9} {:>12}",
            v.m, v.size.parts, v.size.vertices, v.size.max_coordinate
        );
    }
    let em = &r.exponents_m;
    let _ = writeln!(
        text,
        "fitted exponents in m (n fixed): parts {}, vertices {}, largest coordinate {} (construction: 0, 1, 1)",
        two(em.parts),
        two(em.vertices),
        two(em.max_coordinate)
    );
    text
}

/// The experiment as JSON: every instance, the medians per n, the fitted growth.
pub fn experiment_json(r: &ExperimentReport) -> Value {
    json!({
        "ratio": r.settings.ratio,
        "all_subsets": r.settings.all,
        "instances": r.instances.iter().map(|i| json!({
            "n": i.n, "m": i.m, "seed": i.seed, "satisfiable": i.satisfiable,
            "sat_seconds": i.sat_seconds, "sat_decisions": i.sat_decisions,
            "brute_force_seconds": i.brute_seconds, "partitionable": i.decided,
            "subsets_tried": i.tried, "subsets": i.total, "removable_subsets": i.removable,
            "agrees_with_sat": i.agrees,
        })).collect::<Vec<_>>(),
        "median_per_n": r.per_n.iter().map(|p| json!({"n": p.n, "brute_force_seconds": p.brute_seconds, "sat_seconds": p.sat_seconds, "complete": p.complete})).collect::<Vec<_>>(),
        "brute_force_log2_seconds_per_variable": r.brute_force_log2_seconds_per_variable,
        "all_agree": r.all_agree,
    })
}

/// The experiment as text: a table of the instances, the medians per n, the growth.
pub fn experiment_text(r: &ExperimentReport) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "{:>3} {:>4} {:>5} {:>5} | {:>12} {:>9} | {:>12} {:>10} {:>9} {:>6}",
        "n", "m", "seed", "sat", "SAT s", "decisions", "brute s", "tried", "of", "agree"
    );
    for i in &r.instances {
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
    for p in &r.per_n {
        let _ = writeln!(
            t,
            "  n = {:>2}: brute force {:.3e} s{}, SAT {:.3e} s",
            p.n,
            p.brute_seconds,
            if p.complete { "" } else { " (budget hit)" },
            p.sat_seconds
        );
    }
    if let Some(f) = r.brute_force_log2_seconds_per_variable {
        let _ = writeln!(
            t,
            "brute force grows by 2^{f:.2} per variable (subsets: 2^2 = 4 per variable)"
        );
    }
    t
}

/// A sweep beyond `--max-rectangles`, after the flags that chose it.
fn sweep_too_large(what: &str, e: &SweepTooLarge) -> String {
    format!("{what}: {e} (raise it with --max-rectangles)")
}

/// Why `apart gadget sizes` refused, naming the flag to change.
pub fn sizes_error(e: &SizesError) -> String {
    match e {
        SizesError::Ratio(e) => format!("--ratio {e}"),
        SizesError::TooLarge { sweep, error } => sweep_too_large(
            match sweep {
                Sweep::VersusN => "gadget sizes --n-max",
                Sweep::VersusM => "gadget sizes --fixed-n",
            },
            error,
        ),
        e => e.to_string(),
    }
}

/// Why `apart gadget experiment` refused, naming the flag to change.
pub fn experiment_error(e: &ExperimentError) -> String {
    match e {
        ExperimentError::Range { n_min, n_max } => {
            format!("--n-min {n_min} --n-max {n_max}: need 1 ≤ n-min ≤ n-max ≤ 20 (2^41 subsets)")
        }
        ExperimentError::Ratio(e) => format!("--ratio {e}"),
        ExperimentError::TooLarge(e) => sweep_too_large("gadget experiment", e),
        e => e.to_string(),
    }
}
