//! The answer of `partition --motion infinitesimal`: the locally free splits of a contact
//! model, each re-checked exactly on the model's rows, as JSON and text.
//!
//! The JSON answer has at least `partitionable` and `splits`, each split with `moving` (the
//! side without the first part), `twist` (exact integers: `vx vy w` in the plane,
//! `vx vy vz wx wy wz` in space, the motion of `moving` relative to the rest) and `kind`
//! (`separating` or `sliding`); these names are a contract.

use super::{names_of, names_text, vec_text};
use crate::contact::{ContactRows, twist_names};
use crate::io::json::ints_json;
use crate::io::load::Source;
use crate::plan::{FreeSplit, LocallyFree, MotionKind};
use serde_json::{Value, json};
use std::path::Path;

/// Where the rows came from and how they were searched (the first line of the text).
pub struct Header<'a> {
    /// The input file.
    pub file: &'a Path,
    /// What the contact model was read or computed from.
    pub source: Source,
    /// Contacts in the model as read or computed (before simplification).
    pub input_contacts: usize,
    /// The kernel's name.
    pub kernel: &'a str,
    /// Whether the kernel is exact.
    pub exact: bool,
}

/// The locally free splits found, with what the method reports about its search.
pub struct InfinitesimalAnswer<'a> {
    /// The model's rows.
    pub rows: &'a ContactRows,
    /// The first line's facts.
    pub header: Header<'a>,
    /// The splits.
    pub splits: &'a [FreeSplit],
    /// The method's own JSON fields (see [`search_all`], [`search_first`], [`rays`]).
    pub method: Value,
    /// The method's summary line(s).
    pub summary: String,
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
        vec_text(&s.twist),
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

impl InfinitesimalAnswer<'_> {
    /// Whether a locally free split was found.
    pub fn yes(&self) -> bool {
        !self.splits.is_empty()
    }

    /// The answer as JSON and as text.
    pub fn render(&self) -> (Value, String) {
        let (rows, h) = (self.rows, &self.header);
        let mut text = format!(
            "{} ({}): {} parts, {} contacts, {} rows in R^{}, kernel {}\n{}",
            h.file.display(),
            h.source.name(),
            rows.part_count(),
            rows.constraints.len(),
            rows.rows.len(),
            rows.twist_dimension(),
            h.kernel,
            self.summary,
        );
        let mut js = Vec::new();
        for (k, s) in self.splits.iter().enumerate() {
            let (j, t) = describe_split(rows, s, k);
            js.push(j);
            text.push_str(&t);
        }
        let mut out = self.method.clone();
        out["partitionable"] = json!(self.yes());
        out["splits"] = Value::Array(js);
        out["motion"] = json!("infinitesimal");
        out["dimension"] = json!(rows.dimension);
        out["twist_coordinates"] = json!(twist_names(rows.dimension));
        out["parts"] = json!(rows.part_count());
        out["contacts"] = json!(rows.constraints.len());
        out["rows"] = json!(rows.rows.len());
        out["input_contacts"] = json!(h.input_contacts);
        out["source"] = json!(h.source.name());
        out["kernel"] = json!(h.kernel);
        out["exact"] = json!(h.exact);
        (out, text)
    }
}

/// The summary of a search that found nothing.
const NONE_FOUND: &str =
    "not partitionable by an infinitesimal rigid motion: no locally free split\n";

/// The JSON fields and summary of the search for every split (`--all`); `count` is
/// whether `--count` was given.
pub fn search_all(r: &LocallyFree, count: bool) -> (Value, String) {
    let count_text = match &r.count {
        Some(c) => format!("{c}"),
        None if count => format!("at least {} (node budget reached)", r.counted),
        None => format!("at least {} (--count counts them all)", r.counted),
    };
    let summary = if r.splits.is_empty() {
        NONE_FOUND.into()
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
    (out, summary)
}

/// The JSON fields and summary of the search for one split.
pub fn search_first(found: bool, nodes: u64) -> (Value, String) {
    let summary = if found {
        "partitionable: a locally free split\n".to_string()
    } else {
        NONE_FOUND.into()
    };
    (json!({"method": "search", "nodes": nodes}), summary)
}

/// What the paper's method over the rays of the arrangement reports.
pub struct RaysReport {
    /// Rays of the arrangement.
    pub rays: usize,
    /// Cells (rays) of the NDBG.
    pub cells: usize,
    /// Distinct blocking graphs.
    pub distinct_graphs: usize,
    /// Dimension of the lineality space.
    pub lineality: usize,
    /// Distinct hyperplanes.
    pub hyperplanes: usize,
    /// With `--all`: whether the cap stopped the enumeration, and the cells visited.
    pub all: Option<(bool, usize)>,
}

/// The JSON fields and summary of the rays method, which found `splits` splits.
pub fn rays(r: &RaysReport, splits: usize) -> (Value, String) {
    let truncated = r.all.is_some_and(|a| a.0);
    let summary = if splits == 0 {
        NONE_FOUND.to_string()
    } else {
        format!(
            "partitionable: {} locally free split{}{} ({} rays, {} distinct blocking graphs)\n",
            splits,
            if splits == 1 { "" } else { "s" },
            if truncated { " (truncated)" } else { "" },
            r.rays,
            r.distinct_graphs
        )
    };
    let mut out = json!({
        "method": "rays",
        "rays": r.rays,
        "cells": r.cells,
        "distinct_graphs": r.distinct_graphs,
        "lineality_dimension": r.lineality,
        "hyperplanes": r.hyperplanes,
    });
    if let Some((truncated, visited)) = r.all {
        out["truncated"] = json!(truncated);
        out["count"] = if truncated {
            Value::Null
        } else {
            Value::String(splits.to_string())
        };
        out["cells_visited"] = json!(visited);
    }
    (out, summary)
}
