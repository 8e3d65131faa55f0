//! The answer of `apart compare` ([`crate::experiments::compare`]) as JSON and as text, and
//! its refusals ([`compare_error`]).

use crate::exact::format_rational;
use crate::experiments::compare::{CompareError, CompareReport, FLOAT_KERNELS, Inputs, Tally};
use serde_json::{Value, json};
use std::fmt::Write;

/// Why `apart compare` refused or failed, naming the flag to change.
pub fn compare_error(e: &CompareError) -> String {
    match e {
        CompareError::Size { size } => format!("--size {size} is out of range (2 to 2000 parts)"),
        CompareError::NoInputs => "--count 0: nothing to compare".into(),
        CompareError::Offset(e) => format!("--offset: {e}"),
        e => e.to_string(),
    }
}

/// `x / n` as a percentage with one decimal, computed exactly and rounded half up (`–`
/// when `n` is 0).
///
/// ```
/// use apart::io::experiments::compare::percent;
/// assert_eq!(percent(1, 3), "33.3%");
/// assert_eq!(percent(0, 0), "–");
/// ```
pub fn percent(x: usize, n: usize) -> String {
    if n == 0 {
        return "–".to_string();
    }
    let tenths = (x as u128 * 1000 + n as u128 / 2) / n as u128;
    format!("{}.{}%", tenths / 10, tenths % 10)
}

fn kernel_json(t: &Tally, name: &str) -> Value {
    let share = |x: usize, n: usize| json!({"count": x, "of": n, "percent": percent(x, n)});
    json!({
        "kernel": name,
        "compared": t.compared,
        "refused": t.refused,
        "wrong": share(t.wrong(), t.compared),
        "splits_differ": share(t.splits_differ, t.compared),
        "free_directions_differ": share(t.free_differ_only, t.compared),
        "free_directions_differ_in_shape": share(t.shape_differ_only, t.compared),
        "missed_splits": t.missed,
        "inputs_with_missed_splits": t.inputs_missed,
        "spurious_splits": t.spurious,
        "inputs_with_spurious_splits": t.inputs_spurious,
        "inputs_with_overlap_reported": t.overlap,
        "common_splits": t.free_sets,
        "unsafe_free_sets": t.unsafe_free,
        "lost_free_sets": t.lost_free,
        "free_sets_differing_in_shape": t.shape_free,
    })
}

/// The report as JSON: the oracle, the source of the inputs, the tallies per float kernel
/// and every input on which one is wrong.
pub fn report_json(r: &CompareReport) -> Value {
    let source = match &r.settings.inputs {
        Inputs::Generated(g) => {
            let fams: Vec<&str> = g.families.iter().map(|f| f.name()).collect();
            json!({
                "generated": g.count, "seed": g.seed, "size": g.size,
                "rotate": g.rotate, "decimal": g.decimal, "families": fams,
                "offset": r.offset.as_ref().map(format_rational),
            })
        }
        Inputs::Files(files) => {
            json!({"files": files.iter().map(|p| p.display().to_string()).collect::<Vec<_>>()})
        }
    };
    let kernels: Vec<Value> = r
        .kernels
        .iter()
        .zip(FLOAT_KERNELS)
        .map(|(t, name)| kernel_json(t, name))
        .collect();
    let failures: Vec<Value> = r
        .wrong_inputs
        .iter()
        .map(|w| {
            let kernels: Vec<Value> = w
                .kernels
                .iter()
                .map(|(name, d)| {
                    json!({
                        "kernel": name,
                        "missed_splits": d.missed,
                        "spurious_splits": d.spurious,
                        "overlap": d.overlap,
                        "free_sets_differ": d.free_differ,
                        "unsafe_free_sets": d.unsafe_free,
                        "lost_free_sets": d.lost_free,
                    })
                })
                .collect();
            let mut rec =
                json!({"input": w.input, "exact_splits": w.exact_splits, "kernels": kernels});
            if let Some(file) = &w.file {
                rec["file"] = json!(file);
            }
            rec
        })
        .collect();
    json!({
        "oracle": "exact",
        "inputs": r.inputs,
        "truncated_inputs": r.truncated,
        "source": source,
        "kernels": kernels,
        "wrong_inputs": failures,
    })
}

/// The report as text: the inputs, then per float kernel its wrong answers by kind.
pub fn report_text(r: &CompareReport) -> String {
    let (total, truncated) = (r.inputs, r.truncated);
    let mut s = String::new();
    match &r.settings.inputs {
        Inputs::Generated(g) => {
            let fams: Vec<&str> = g.families.iter().map(|f| f.name()).collect();
            let coords = match (g.rotate, g.decimal) {
                (false, false) => "integer coordinates, axis-aligned",
                (true, false) => "rotated by Pythagorean rotations, fractional coordinates",
                (false, true) => "decimal coordinates, axis-aligned",
                (true, true) => "rotated, decimal coordinates",
            };
            let off = match &g.offset {
                Some(o) => format!(", offset by ({o}, {o})"),
                None => String::new(),
            };
            let _ = writeln!(
                s,
                "{total} generated assemblies of {} parts (seed {}, {}; {coords}{off}); oracle: exact kernel",
                g.size,
                g.seed,
                fams.join("/")
            );
        }
        Inputs::Files(_) => {
            let _ = writeln!(s, "{total} files; oracle: exact kernel");
        }
    }
    if truncated > 0 {
        let _ = writeln!(
            s,
            "{truncated} inputs left out: more than {} splits (--cap)",
            r.settings.cap
        );
    }
    for (t, name) in r.kernels.iter().zip(FLOAT_KERNELS) {
        let n = t.compared;
        let wrong = t.wrong();
        let _ = writeln!(
            s,
            "\n{name}: wrong on {wrong} of {n} inputs ({})",
            percent(wrong, n)
        );
        let _ = writeln!(
            s,
            "  splits differ:                  {:>6} ({}): {} splits missed (in {} inputs), {} spurious (in {}); \
             overlap reported in {} inputs",
            t.splits_differ,
            percent(t.splits_differ, n),
            t.missed,
            t.inputs_missed,
            t.spurious,
            t.inputs_spurious,
            t.overlap
        );
        let _ = writeln!(
            s,
            "  splits agree, free sets differ: {:>6} ({}), in shape for {} ({})",
            t.free_differ_only,
            percent(t.free_differ_only, n),
            t.shape_differ_only,
            percent(t.shape_differ_only, n)
        );
        let _ = writeln!(
            s,
            "  free sets of the {} splits both found: {} claim blocked directions free, {} lose free \
             directions, {} differ in shape",
            t.free_sets, t.unsafe_free, t.lost_free, t.shape_free
        );
        if t.refused > 0 {
            let _ = writeln!(
                s,
                "  {} inputs refused (coordinates beyond the f64 range)",
                t.refused
            );
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentages_are_exact() {
        assert_eq!(percent(1, 3), "33.3%");
        assert_eq!(percent(2, 3), "66.7%");
        assert_eq!(percent(200, 200), "100.0%");
        assert_eq!(percent(0, 0), "–");
    }
}
