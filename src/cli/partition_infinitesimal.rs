//! `apart partition FILE --motion infinitesimal [--all] [--json] [--method search|rays]`:
//! locally free splits under infinitesimal rigid motions (Wilson et al. 1995, Section 6).
//!
//! FILE is a contact model (`{"dimension": 2|3, "parts": [..], "contacts": [..]}`), a planar
//! assembly or a polyhedral assembly (JSON or OBJ), whose exact contacts are computed first.
//! The JSON answer has at least `partitionable` and `splits`, each split with `moving` (the
//! side without the first part), `twist` (exact integers: `vx vy w` in the plane,
//! `vx vy vz wx wy wz` in space, the motion of `moving` relative to the rest) and `kind`
//! (`separating` or `sliding`); these names are a contract.

use super::common::{Progress, names_of, names_text};
use crate::io::load::{LoadedContacts, Loader, Source};
use super::partition::PartitionArgs;
use super::{Error, KernelChoice, Outcome};
use crate::blocking::{Ndbg, PartSet};
use crate::contact::{ContactRows, simplify, twist_names};
use crate::exact::{Exact, Kernel, NaiveF64, RobustF64, RowKernel};
use crate::io::json::ints_json;
use crate::plan::{
    FirstFree, FreeSplit, Infinitesimal, InfinitesimalError, InfinitesimalNdbg, MotionKind,
    SearchOptions, partition_all, partition_one,
};
use num_bigint::BigInt;
use serde_json::{Value, json};

/// How the locally free splits are found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, Default)]
pub enum Method {
    /// Exact branch-and-prune search over the parts (fast; default).
    #[default]
    Search,
    /// The paper's method: one blocking graph per ray of the arrangement on S⁵ (O(m·c⁵)).
    Rays,
}

struct Answer {
    json: Value,
    text: String,
    yes: bool,
}

fn twist_text(t: &[BigInt]) -> String {
    let s: Vec<String> = t.iter().map(|x| x.to_string()).collect();
    format!("({})", s.join(", "))
}

/// One split as JSON and text, with its exact re-check on the model's rows.
fn describe_split(rows: &ContactRows, s: &FreeSplit, k: usize) -> (Value, String) {
    let names = &rows.parts;
    let moving: Vec<bool> = (0..rows.part_count())
        .map(|i| s.moving.contains(i))
        .collect();
    let check = rows.check_twist(&moving, &s.twist);
    let verified = check.allowed && check.separating == (s.kind == MotionKind::Separating);
    let sliding = rows.sliding_dimension(&moving);
    let suggested = rows.suggested_by(&moving, &s.twist);
    let mut js = json!({
        "moving": names_of(names, &s.moving),
        "twist": ints_json(&s.twist),
        "kind": s.kind.name(),
        "verified": verified,
        "sliding_dimension": sliding,
        "contacts_across": check.across,
    });
    let mut text = format!(
        "split {}: {{{}}} moves away from {{{}}}\n    twist {} ({}{}), contacts across {}, sliding motions of dimension {}{}\n",
        k + 1,
        names_text(names, &s.moving),
        names_text(names, &s.rest),
        twist_text(&s.twist),
        s.kind.name(),
        if verified {
            ""
        } else {
            ", NOT verified exactly"
        },
        check.across,
        sliding,
        suggested.map_or_else(String::new, |c| format!(
            ", the motion suggested by contact {c}"
        )),
    );
    if let Some(c) = suggested {
        js["suggested_by"] = json!(c);
    }
    if check.across == 0 {
        text.push_str("    (no contact across: the two sides do not touch)\n");
    }
    (js, text)
}

fn finish(
    rows: &ContactRows,
    loaded: &LoadedContacts,
    args: &PartitionArgs,
    splits: &[FreeSplit],
    mut out: Value,
    summary: String,
) -> Answer {
    let mut text = format!(
        "{} ({}): {} parts, {} contacts, {} rows in R^{}, kernel {}\n{summary}",
        args.file.display(),
        loaded.source.name(),
        rows.part_count(),
        rows.constraints.len(),
        rows.rows.len(),
        rows.twist_dimension(),
        kernel_name(args.kernel),
    );
    let mut js = Vec::new();
    for (k, s) in splits.iter().enumerate() {
        let (j, t) = describe_split(rows, s, k);
        js.push(j);
        text.push_str(&t);
    }
    out["partitionable"] = json!(!splits.is_empty());
    out["splits"] = Value::Array(js);
    out["motion"] = json!("infinitesimal");
    out["dimension"] = json!(rows.dimension);
    out["twist_coordinates"] = json!(twist_names(rows.dimension));
    out["parts"] = json!(rows.part_count());
    out["contacts"] = json!(rows.constraints.len());
    out["rows"] = json!(rows.rows.len());
    out["input_contacts"] = json!(loaded.model.contacts.len());
    out["source"] = json!(loaded.source.name());
    out["kernel"] = json!(kernel_name(args.kernel));
    out["exact"] = json!(args.kernel == KernelChoice::Exact);
    Answer {
        json: out,
        text,
        yes: !splits.is_empty(),
    }
}

fn kernel_name(k: KernelChoice) -> &'static str {
    match k {
        KernelChoice::Exact => Exact::NAME,
        KernelChoice::Robust => RobustF64::NAME,
        KernelChoice::Naive => NaiveF64::NAME,
    }
}

fn search<K: RowKernel>(
    rows: ContactRows,
    loaded: &LoadedContacts,
    args: &PartitionArgs,
) -> Result<Answer, Error> {
    let planner = Infinitesimal::<K>::new(rows.clone()).map_err(|e| Error::file(&args.file, e))?;
    let all = PartSet::full(rows.part_count());
    let opts = SearchOptions {
        cap: args.cap,
        count: args.count,
        node_budget: args.budget,
        verify_certificates: false,
    };
    let progress = Progress::new(args.quiet, "search nodes");
    let mut tick =
        |nodes: u64, _found: usize| progress.update(nodes as usize, args.budget as usize);
    let budget_error = || {
        Error::file(
            &args.file,
            format!(
                "the search ran out of its node budget ({} nodes) before deciding; raise --budget",
                args.budget
            ),
        )
    };
    // a kernel's failure is reported at once; a budget stop after the progress bar is done
    let failed = |e: InfinitesimalError, progress: &Progress| match e {
        InfinitesimalError::Budget { .. } => {
            progress.finish();
            budget_error()
        }
        e => Error::file(&args.file, e),
    };
    if args.all {
        let r = planner
            .locally_free(&all, &opts, &mut tick)
            .map_err(|e| failed(e, &progress))?;
        progress.finish();
        // listing stopped at the cap without counting: the split found past the cap is known
        let counted = if r.truncated && !args.count {
            r.splits.len() + 1
        } else {
            0
        };
        let r = crate::plan::LocallyFree {
            counted: r.counted.clone().max(counted.into()),
            ..r
        };
        let count_text = match &r.count {
            Some(c) => format!("{c}"),
            None if args.count => format!("at least {} (node budget reached)", r.counted),
            None => format!("at least {} (--count counts them all)", r.counted),
        };
        let summary = if r.splits.is_empty() {
            "not partitionable by an infinitesimal rigid motion: no locally free split\n".into()
        } else {
            format!(
                "partitionable: {count_text} locally free split{}{}\n",
                if r.count.as_ref().is_some_and(|c| *c == 1u32.into()) {
                    ""
                } else {
                    "s"
                },
                if r.truncated {
                    format!(", the first {} listed", r.splits.len())
                } else {
                    String::new()
                }
            )
        };
        let out = json!({
            "method": "search",
            "count": r.count.as_ref().map(|c| Value::String(c.to_string())),
            "count_at_least": r.counted.to_string(),
            "truncated": r.truncated,
            "complete": r.count.is_some(),
            "nodes": r.nodes,
            "lps": r.stats.lps,
            "pivots": r.stats.pivots,
            "number_type": r.number_type,
        });
        Ok(finish(&rows, loaded, args, &r.splits, out, summary))
    } else {
        let FirstFree { split, nodes } = planner
            .first_free(&all, &opts, &mut tick)
            .map_err(|e| failed(e, &progress))?;
        progress.finish();
        let summary = if split.is_some() {
            "partitionable: a locally free split\n".to_string()
        } else {
            "not partitionable by an infinitesimal rigid motion: no locally free split\n".into()
        };
        let splits: Vec<FreeSplit> = split.into_iter().collect();
        let out = json!({"method": "search", "nodes": nodes});
        Ok(finish(&rows, loaded, args, &splits, out, summary))
    }
}

fn rays<K: RowKernel>(
    rows: ContactRows,
    loaded: &LoadedContacts,
    args: &PartitionArgs,
) -> Result<Answer, Error> {
    let ndbg = InfinitesimalNdbg::<K>::with_limit(rows.clone(), args.max_rays)
        .map_err(|e| Error::file(&args.file, e))?;
    let all = PartSet::full(rows.part_count());
    let Ok(found) = if args.all {
        partition_all(&ndbg, &all, args.cap)
    } else {
        partition_one(&ndbg, &all).map(|one| crate::plan::AllSplits {
            truncated: false,
            cells_visited: 0,
            free_cells: usize::from(one.is_some()),
            splits: one.into_iter().collect(),
            count_at_cap: None,
        })
    };
    let mut splits = Vec::new();
    for s in &found.splits {
        let free = ndbg.free_set(&s.moving, &s.rest);
        if let Some(e) = free.error {
            return Err(Error::file(&args.file, e));
        }
        let Some((twist, kind)) = free.witness else {
            return Err(Error::file(
                &args.file,
                format!(
                    "kernel {}: a split free at a ray has no witness (inconsistent float answers)",
                    K::NAME
                ),
            ));
        };
        splits.push(FreeSplit {
            moving: s.moving.clone(),
            rest: s.rest.clone(),
            twist,
            kind,
        });
    }
    let summary = if splits.is_empty() {
        "not partitionable by an infinitesimal rigid motion: no locally free split\n".to_string()
    } else {
        format!(
            "partitionable: {} locally free split{}{} ({} rays, {} distinct blocking graphs)\n",
            splits.len(),
            if splits.len() == 1 { "" } else { "s" },
            if found.truncated { " (truncated)" } else { "" },
            ndbg.rays,
            ndbg.distinct_graphs()
        )
    };
    let mut out = json!({
        "method": "rays",
        "rays": ndbg.rays,
        "cells": ndbg.cell_count(),
        "distinct_graphs": ndbg.distinct_graphs(),
        "lineality_dimension": ndbg.lineality,
        "hyperplanes": ndbg.hyperplanes,
    });
    if args.all {
        out["truncated"] = json!(found.truncated);
        out["count"] = if found.truncated {
            Value::Null
        } else {
            Value::String(splits.len().to_string())
        };
        out["cells_visited"] = json!(found.cells_visited);
    }
    Ok(finish(&rows, loaded, args, &splits, out, summary))
}

/// Runs `apart partition --motion infinitesimal`.
pub fn run(args: &PartitionArgs) -> Result<Outcome, Error> {
    let loaded = super::load(&args.file, Loader::contacts)?;
    let model = if loaded.source == Source::ContactModel {
        loaded.model.clone()
    } else {
        simplify(&loaded.model)
    };
    let rows = model.rows();
    let answer = match (args.method, args.kernel) {
        (Method::Search, KernelChoice::Exact) => search::<Exact>(rows, &loaded, args)?,
        (Method::Search, KernelChoice::Robust) => search::<RobustF64>(rows, &loaded, args)?,
        (Method::Search, KernelChoice::Naive) => search::<NaiveF64>(rows, &loaded, args)?,
        (Method::Rays, KernelChoice::Exact) => rays::<Exact>(rows, &loaded, args)?,
        (Method::Rays, KernelChoice::Robust) => rays::<RobustF64>(rows, &loaded, args)?,
        (Method::Rays, KernelChoice::Naive) => rays::<NaiveF64>(rows, &loaded, args)?,
    };
    if args.json {
        super::print_out(&(serde_json::to_string_pretty(&answer.json).expect("json") + "\n"))?;
    } else {
        super::print_out(&answer.text)?;
    }
    Ok(Outcome::from_bool(answer.yes))
}
