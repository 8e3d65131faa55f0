//! The answers of `apart reproduce` ([`crate::experiments::reproduce`]) as JSON and as text.

use crate::experiments::reproduce::{Fig22Report, TableReport};
use crate::io::cone::cone_json;
use num_bigint::BigUint;
use serde_json::{Value, json};
use std::fmt::Write;

/// Figure 22 as JSON: every iteration, ours beside the paper's, and the final cone.
pub fn fig22_json(r: &Fig22Report) -> Value {
    json!({
        "claim": "Figure 22 / Section I.5",
        "steps": r.steps.iter().map(|s| json!({"iteration": s.iteration, "normal": s.normal, "ours": s.ours, "paper": s.paper, "match": s.matches})).collect::<Vec<_>>(),
        "final": cone_json(&r.cone),
        "match": r.all_match,
    })
}

/// Figure 22 as text, one iteration after the other.
pub fn fig22_text(r: &Fig22Report) -> String {
    let mut s = String::new();
    for st in &r.steps {
        let (i, n) = (st.iteration, st.normal);
        let _ = writeln!(s, "iteration {i}: n{i} = ({} {} {})", n[0], n[1], n[2]);
        let _ = writeln!(s, "  ours:  {}", st.ours);
        let _ = writeln!(
            s,
            "  paper: {}  [{}]",
            st.paper,
            if st.matches { "same" } else { "DIFFERENT" }
        );
    }
    let _ = writeln!(s, "final: {}", r.cone.representations().shape);
    let _ = writeln!(
        s,
        "{}",
        if r.all_match {
            "all seven iterations as in the paper"
        } else {
            "MISMATCH"
        }
    );
    s
}

fn big(x: &Option<BigUint>) -> Value {
    x.as_ref().map_or(Value::Null, |x| json!(x.to_string()))
}

/// Table 2 or 3 as JSON: per N, our counts, the paper's, the closed forms and the matches
/// by shape key (`balanced`, `one_part`, `network`).
pub fn table_json(r: &TableReport) -> Value {
    let rows: Vec<Value> = r
        .rows
        .iter()
        .map(|row| {
            let mut v = json!({"N": row.n});
            let (mut paper, mut closed, mut matches) = (json!({}), json!({}), json!({}));
            for e in &row.entries {
                let key = e.shape.key();
                v[key] = json!(e.analysed);
                paper[key] = big(&e.paper);
                closed[key] = big(&e.closed_form);
                matches[key] = json!(e.matches);
            }
            v["paper"] = paper;
            v["closed_form"] = closed;
            v["match"] = matches;
            v
        })
        .collect();
    json!({"claim": r.name(), "prune": r.settings.prune, "budget": r.settings.budget, "rows": rows, "match": r.all_match})
}

/// Table 2 or 3 as text: `ours / paper`, or `(closed form) / paper` where not run.
pub fn table_text(r: &TableReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{}{}: decompositions analysed, ours / paper (closed form where not run)",
        r.name(),
        if r.settings.prune {
            ", with pruning"
        } else {
            ""
        }
    );
    let _ = writeln!(
        s,
        "{:>3}  {:>28}  {:>28}  {:>36}",
        "N", "balanced", "one-part-at-a-time", "network"
    );
    let or_dash = |x: &Option<BigUint>| x.as_ref().map_or("-".to_string(), |x| x.to_string());
    for row in &r.rows {
        let cells: Vec<String> = row
            .entries
            .iter()
            .map(|e| {
                let p = or_dash(&e.paper);
                match e.analysed {
                    Some(x) => format!("{x} / {p}"),
                    None => format!("({}) / {p}", or_dash(&e.closed_form)),
                }
            })
            .collect();
        // N is not padded (as the table has always been printed)
        let _ = writeln!(
            s,
            "{}  {:>28}  {:>28}  {:>36}",
            row.n, cells[0], cells[1], cells[2]
        );
    }
    let _ = writeln!(
        s,
        "{}",
        if r.all_match {
            "every entry run equals the paper's"
        } else {
            "MISMATCH"
        }
    );
    s
}
