//! `apart reproduce table2|table3|fig22 [--json] [--prune] [--budget D]`:
//! our numbers beside the paper's (Homem de Mello & Sanderson, Section 6.5
//! Tables 2 and 3; Appendix I.5 Figure 22).
//!
//! For the tables, GENERATE-AND-OR-GRAPH itself runs on the chain (Table 2)
//! or the complete graph (Table 3) of N parts with the oracles that make the
//! AND/OR graph a balanced tree, a one-part-at-a-time tree or a network, and
//! the decompositions it analysed are reported. An entry is run when its
//! number of cut-sets (the closed form without pruning, which bounds the work
//! and the graph's size) is at most the budget; the closed form is printed
//! beside every entry.

use super::cone::cone_json;
use super::{Error, Outcome};
use crate::cone::solve;
use crate::relational::TreeShape;
use crate::relational::complexity::{
    Connectivity, PAPER_N, closed_form, closed_form_pruned, paper_table, run as run_table,
};
use clap::ValueEnum;
use num_bigint::{BigInt, BigUint};
use serde_json::{Value, json};
use std::io::IsTerminal;

/// What to reproduce.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Claim {
    /// Table 2: weakly connected (chain) assemblies.
    Table2,
    /// Table 3: strongly connected (complete graph) assemblies.
    Table3,
    /// Figure 22 / Section I.5: SOLVE on seven normals, step by step.
    Fig22,
}

/// Arguments of `apart reproduce`.
#[derive(clap::Args, Debug)]
pub struct ReproduceArgs {
    /// table2, table3 or fig22.
    #[arg(value_enum)]
    pub what: Claim,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// With the pruning test of Sections 5 and 6.5.
    #[arg(long)]
    pub prune: bool,
    /// Run an entry only if it has at most this many cut-sets.
    #[arg(long, default_value_t = 40_000_000)]
    pub budget: u64,
    /// No progress on stderr.
    #[arg(long)]
    pub quiet: bool,
}

/// The normals of Figure 22 and the paper's cone after each iteration (Section I.5).
pub const FIG22: [([i64; 3], &str); 7] = [
    ([1, 0, 0], "(HALFSPACE (1 0 0))"),
    ([0, 0, 1], "(QUADRANT (1 0 0) (0 0 1))"),
    (
        [0, 2, 1],
        "(POLYGONAL ((1 0 0) (0 0 1) (0 2 1)) ((0 1 0) (1 0 0) (0 -1 2)))",
    ),
    (
        [0, -2, 1],
        "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
    ),
    (
        [0, 1, 1],
        "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
    ),
    (
        [0, -1, 1],
        "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
    ),
    (
        [0, 0, 1],
        "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
    ),
];

fn fig22(args: &ReproduceArgs) -> Result<Outcome, Error> {
    let normals: Vec<[BigInt; 3]> = FIG22.iter().map(|(n, _)| n.map(BigInt::from)).collect();
    let sol = solve(&normals);
    let mut all = sol.steps.len() == FIG22.len();
    let mut steps = Vec::new();
    for (i, (n, paper)) in FIG22.iter().enumerate() {
        let ours = sol.steps.get(i).map(|c| c.paper_form()).unwrap_or_default();
        let ok = ours == *paper;
        all &= ok;
        steps.push((i + 1, *n, ours, *paper, ok));
    }
    if args.json {
        let v = json!({
            "claim": "Figure 22 / Section I.5",
            "steps": steps.iter().map(|(i, n, o, p, ok)| json!({"iteration": i, "normal": n, "ours": o, "paper": p, "match": ok})).collect::<Vec<_>>(),
            "final": cone_json(&sol.cone),
            "match": all,
        });
        outln!("{}", serde_json::to_string_pretty(&v).expect("JSON"));
    } else {
        for (i, n, o, p, ok) in &steps {
            outln!("iteration {i}: n{i} = ({} {} {})", n[0], n[1], n[2]);
            outln!("  ours:  {o}");
            outln!("  paper: {p}  [{}]", if *ok { "same" } else { "DIFFERENT" });
        }
        let r = sol.cone.representations();
        outln!("final: {}", r.shape);
        outln!(
            "{}",
            if all {
                "all seven iterations as in the paper"
            } else {
                "MISMATCH"
            }
        );
    }
    Ok(Outcome::from_bool(all))
}

fn table(args: &ReproduceArgs, c: Connectivity) -> Result<Outcome, Error> {
    let paper = paper_table(c);
    let progress = !args.quiet && std::io::stderr().is_terminal();
    let mut rows = Vec::new();
    let mut all = true;
    for (k, &n) in PAPER_N.iter().enumerate() {
        let (pb, po, pn) = paper[k];
        let printed = [pb, po, pn];
        let mut row = json!({"N": n});
        let mut paper_v = json!({});
        let mut closed = json!({});
        let mut matches = json!({});
        for (j, shape) in TreeShape::ALL.into_iter().enumerate() {
            let key = shape.key();
            let work = closed_form(c, shape, n);
            let expected = if args.prune {
                closed_form_pruned(c, shape, n)
            } else {
                Some(work.clone())
            };
            let paper_entry: Option<BigUint> = if args.prune {
                // The paper states the pruned count only for the complete network, and
                // its Tables 2/3 for the trees (pruning infers nothing there).
                match (c, shape) {
                    (Connectivity::Complete, TreeShape::Network) => expected.clone(),
                    (_, TreeShape::Network) => None,
                    _ => Some(BigUint::from(printed[j])),
                }
            } else {
                Some(BigUint::from(printed[j]))
            };
            paper_v[key] = paper_entry
                .as_ref()
                .map_or(Value::Null, |x| json!(x.to_string()));
            closed[key] = expected
                .as_ref()
                .map_or(Value::Null, |x| json!(x.to_string()));
            if work <= BigUint::from(args.budget) {
                if progress {
                    eprintln!("running N = {n}, {key} …");
                }
                let r = run_table(c, shape, n, args.prune);
                row[key] = json!(r.analysed);
                let ok = paper_entry
                    .as_ref()
                    .is_none_or(|p| *p == BigUint::from(r.analysed));
                all &= ok;
                matches[key] = json!(ok);
            } else {
                row[key] = Value::Null;
                matches[key] = Value::Null;
            }
        }
        row["paper"] = paper_v;
        row["closed_form"] = closed;
        row["match"] = matches;
        rows.push(row);
    }
    let name = match c {
        Connectivity::Chain => "Table 2 (weakly connected: chain)",
        Connectivity::Complete => "Table 3 (strongly connected: complete graph)",
    };
    if args.json {
        let v = json!({"claim": name, "prune": args.prune, "budget": args.budget, "rows": rows, "match": all});
        outln!("{}", serde_json::to_string_pretty(&v).expect("JSON"));
    } else {
        outln!(
            "{name}{}: decompositions analysed, ours / paper (closed form where not run)",
            if args.prune { ", with pruning" } else { "" }
        );
        outln!(
            "{:>3}  {:>28}  {:>28}  {:>36}",
            "N",
            "balanced",
            "one-part-at-a-time",
            "network"
        );
        for r in &rows {
            let cell = |k: &str| {
                let p = r["paper"][k].as_str().unwrap_or("-");
                match r[k].as_u64() {
                    Some(x) => format!("{x} / {p}"),
                    None => format!("({}) / {p}", r["closed_form"][k].as_str().unwrap_or("-")),
                }
            };
            outln!(
                "{:>3}  {:>28}  {:>28}  {:>36}",
                r["N"],
                cell("balanced"),
                cell("one_part"),
                cell("network")
            );
        }
        outln!(
            "{}",
            if all {
                "every entry run equals the paper's"
            } else {
                "MISMATCH"
            }
        );
    }
    Ok(Outcome::from_bool(all))
}

/// Runs `apart reproduce`.
pub fn run(args: ReproduceArgs) -> Result<Outcome, Error> {
    match args.what {
        Claim::Fig22 => fig22(&args),
        Claim::Table2 => table(&args, Connectivity::Chain),
        Claim::Table3 => table(&args, Connectivity::Complete),
    }
}
