//! The filter statistics of a run ([`crate::exact::num::stats`]) as JSON and text: per
//! predicate, the signs asked, how many the `f64` (or overflow-checked) stage could not
//! decide, and how many needed big integers. `apart partition --stats` prints them; in
//! `--json` they are the field `"stats"`:
//! `{"predicates": [{"predicate", "calls", "filter_failures", "big", "failure_rate"}]}`.

use crate::exact::num::stats::FilterStats;
use serde_json::{Value, json};

/// The statistics as JSON.
pub fn stats_json(s: &FilterStats) -> Value {
    let rows: Vec<Value> = s
        .predicates
        .iter()
        .map(|p| {
            json!({
                "predicate": p.predicate.name(),
                "calls": p.calls,
                "filter_failures": p.filter_failures,
                "big": p.big,
                "failure_rate": p.failure_rate(),
            })
        })
        .collect();
    json!({ "predicates": rows })
}

/// The statistics as a text table.
pub fn stats_text(s: &FilterStats) -> String {
    let mut out = String::from("filter statistics (whole run):\n");
    out.push_str(&format!(
        "  {:<12} {:>14} {:>16} {:>12} {:>12}\n",
        "predicate", "calls", "filter failures", "rate", "big"
    ));
    if s.predicates.is_empty() {
        out.push_str("  (no filtered predicate was called)\n");
    }
    for p in &s.predicates {
        out.push_str(&format!(
            "  {:<12} {:>14} {:>16} {:>12.3e} {:>12}\n",
            p.predicate.name(),
            p.calls,
            p.filter_failures,
            p.failure_rate(),
            p.big
        ));
    }
    out
}
