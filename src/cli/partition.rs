//! `apart partition FILE [--all] [--kernel K] [--json]`: one split, or all splits, of an assembly.

use super::common::{
    Progress, free_json, free_text, kernel_label, load_assembly2, names_of, names_text,
};
use super::{Error, KernelChoice, Outcome};
use crate::blocking::{Ndbg, PartSet};
use crate::exact::Kernel;
use crate::geom2::Assembly2;
use crate::plan::{TranslationNdbg2, partition_all, partition_one};
use serde_json::{Value, json};
use std::path::PathBuf;

/// Arguments of `apart partition`.
#[derive(clap::Args, Debug)]
pub struct PartitionArgs {
    /// The assembly (planar JSON).
    pub file: PathBuf,
    /// List every split (each once, with all the directions it moves in), not just one.
    #[arg(long)]
    pub all: bool,
    /// The kernel: exact (default), robust or naive.
    #[arg(long, value_enum, default_value_t = KernelChoice::Exact)]
    pub kernel: KernelChoice,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// With --all: stop after this many splits (the output then says "truncated": true).
    #[arg(long, default_value_t = 10_000)]
    pub cap: usize,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

struct Answer {
    json: Value,
    text: String,
    yes: bool,
}

fn solve<K: Kernel>(asm: &Assembly2, args: &PartitionArgs) -> Result<Answer, Error> {
    let progress = Progress::new(args.quiet, "blocked arcs");
    let ndbg = TranslationNdbg2::<K>::with_progress(asm, &mut |d, t| progress.update(d, t))
        .map_err(|e| Error::file(&args.file, e))?;
    progress.finish();
    let names = asm.names();
    let all = PartSet::full(asm.parts.len());
    let (splits, truncated, visited) = if args.all {
        let r = partition_all(&ndbg, &all, args.cap);
        (r.splits, r.truncated, Some(r.cells_visited))
    } else {
        (
            partition_one(&ndbg, &all).into_iter().collect(),
            false,
            None,
        )
    };
    let mut js = Vec::new();
    let mut text = String::new();
    let label = kernel_label(args.kernel, asm.fits_exact_i64());
    let cells = ndbg.cell_count();
    if splits.is_empty() {
        text.push_str(&format!(
            "not partitionable by a single translation ({cells} cells, {label} kernel)\n"
        ));
    } else {
        text.push_str(&format!(
            "partitionable: {} split{}{} ({cells} cells, {label} kernel)\n",
            splits.len(),
            if splits.len() == 1 { "" } else { "s" },
            if truncated { " (truncated)" } else { "" }
        ));
    }
    for (k, s) in splits.iter().enumerate() {
        let free = ndbg.free_set(&s.moving, &s.rest);
        let dirs = ndbg.describe(&free);
        let moving = names_of(&names, &s.moving);
        text.push_str(&format!(
            "split {}: {{{}}} moves away from {{{}}}\n",
            k + 1,
            names_text(&names, &s.moving),
            names_text(&names, &s.rest)
        ));
        for d in &dirs {
            text.push_str(&format!("    {}\n", free_text(d)));
        }
        js.push(json!({
            "moving": moving,
            "directions": dirs.iter().map(free_json).collect::<Vec<_>>(),
        }));
    }
    let mut out = json!({
        "partitionable": !splits.is_empty(),
        "splits": js,
        "cells": cells,
        "kernel": K::NAME,
        "exact": K::EXACT,
        "critical_directions": ndbg.directions().len(),
        "piece_pairs": ndbg.piece_pairs,
    });
    if args.all {
        out["truncated"] = json!(truncated);
        out["cells_visited"] = json!(visited);
    }
    Ok(Answer {
        json: out,
        text,
        yes: !splits.is_empty(),
    })
}

/// Runs `apart partition`.
pub fn run(args: &PartitionArgs) -> Result<Outcome, Error> {
    let asm = load_assembly2(&args.file)?;
    let answer = crate::with_kernel!(args.kernel, asm.fits_exact_i64(), solve, &asm, args)?;
    if args.json {
        super::print_out(&(serde_json::to_string_pretty(&answer.json).expect("json") + "\n"))?;
    } else {
        super::print_out(&answer.text)?;
    }
    Ok(Outcome::from_bool(answer.yes))
}
