//! `apart partition FILE [--all] [--kernel K] [--json]`: one split, or all splits, of an assembly
//! (planar or polyhedral) by a single translation; with `--motion infinitesimal` (also on a
//! contact model) the locally free splits, see [`super::partition_infinitesimal`].

use super::common::{Describe, Progress, kernel_label, names_of, names_text};
use crate::io::load::{Loader, Model};
use super::{Error, KernelChoice, Outcome};
use crate::blocking::PartSet;
use crate::exact::{Kernel, Kernel3};
use crate::plan::{TranslationNdbg2, TranslationNdbg3, partition_all, partition_one};
use serde_json::{Value, json};
use std::path::PathBuf;

/// Arguments of `apart partition`.
#[derive(clap::Args, Debug)]
pub struct PartitionArgs {
    /// The assembly: planar JSON, polyhedral JSON or OBJ.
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
    #[arg(long, default_value_t = 10_000, value_parser = super::common::positive_usize)]
    pub cap: usize,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
    /// The motions: single translations to infinity, or infinitesimal rigid motions (twists;
    /// the file may then also be a contact model).
    #[arg(long, value_enum, default_value_t = Motion::Translation)]
    pub motion: Motion,
    /// With --motion infinitesimal: the exact search over the parts, or the paper's rays of
    /// the arrangement on S⁵.
    #[arg(long, value_enum, default_value_t)]
    pub method: super::partition_infinitesimal::Method,
    /// With --motion infinitesimal: stop the search after this many nodes (the count is then
    /// a lower bound).
    #[arg(long, default_value_t = 5_000_000)]
    pub budget: u64,
    /// With --motion infinitesimal --all: beyond the cap, keep counting the splits exactly
    /// (within --budget).
    #[arg(long)]
    pub count: bool,
    /// With --method rays: refuse arrangements with more lines than this (each line is two
    /// rays; about 1–2 kB of memory per ray).
    #[arg(long, default_value_t = crate::plan::DEFAULT_MAX_LINES)]
    pub max_rays: usize,
}

/// The motion flag.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Motion {
    /// Single translations to infinity.
    Translation,
    /// Infinitesimal rigid motions (translation and rotation).
    Infinitesimal,
}

struct Answer {
    json: Value,
    text: String,
    yes: bool,
}

fn answer<N: Describe>(
    ndbg: &N,
    names: &[String],
    args: &PartitionArgs,
    label: &str,
    kernel: (&str, bool),
) -> Result<Answer, Error> {
    let all = PartSet::full(names.len());
    let failed = |e| Error::file(&args.file, e);
    let (splits, truncated, visited, at_cap) = if args.all {
        let r = partition_all(ndbg, &all, args.cap).map_err(failed)?;
        (r.splits, r.truncated, Some(r.cells_visited), r.count_at_cap)
    } else {
        (
            partition_one(ndbg, &all)
                .map_err(failed)?
                .into_iter()
                .collect(),
            false,
            None,
            None,
        )
    };
    let cells = ndbg.cell_count();
    let mut text = String::new();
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
    let mut js = Vec::new();
    // each split's free directions are an arrangement of its own (in 3D, the blocked
    // regions between its two sides): with --all, many of them
    let progress = Progress::new(
        args.quiet || splits.len() < 2,
        "free directions of each split",
    );
    for (k, s) in splits.iter().enumerate() {
        progress.update(k, splits.len());
        let free = ndbg.free_set(&s.moving, &s.rest);
        text.push_str(&format!(
            "split {}: {{{}}} moves away from {{{}}}\n",
            k + 1,
            names_text(names, &s.moving),
            names_text(names, &s.rest)
        ));
        for line in ndbg.free_lines(&free) {
            text.push_str(&format!("    {line}\n"));
        }
        js.push(
            json!({"moving": names_of(names, &s.moving), "directions": ndbg.free_entries(&free)}),
        );
    }
    progress.finish();
    let mut out = json!({
        "partitionable": !splits.is_empty(),
        "splits": js,
        "cells": cells,
        "kernel": kernel.0,
        "exact": kernel.1,
    });
    for (k, v) in ndbg.stats() {
        out[k] = v;
    }
    if args.all {
        out["truncated"] = json!(truncated);
        out["cells_visited"] = json!(visited);
        if truncated {
            out["free_subassemblies_at_cap"] = json!(at_cap.as_ref().map(|c| c.to_string()));
            text.push_str(&format!(
                "(stopped at --cap {}: the cell where it stopped alone has {} free subassemblies)\n",
                args.cap,
                at_cap.map(|c| c.to_string()).unwrap_or_else(|| "too many to count".into())
            ));
        }
    }
    Ok(Answer {
        json: out,
        text,
        yes: !splits.is_empty(),
    })
}

fn solve2<K: Kernel>(asm: &crate::geom2::Assembly2, args: &PartitionArgs) -> Result<Answer, Error> {
    let progress = Progress::new(args.quiet, "blocked arcs");
    let ndbg = TranslationNdbg2::<K>::with_progress(asm, &mut |d, t| progress.update(d, t))
        .map_err(|e| Error::file(&args.file, e))?;
    progress.finish();
    let label = kernel_label(args.kernel, asm.fits_exact_i64());
    answer(&ndbg, &asm.names(), args, label, (K::NAME, K::EXACT))
}

fn solve3<K: Kernel3>(
    asm: &crate::geom3::Assembly3,
    args: &PartitionArgs,
) -> Result<Answer, Error> {
    let progress = Progress::new(args.quiet, "blocked regions");
    let ndbg = TranslationNdbg3::<K>::with_progress(asm, &mut |d, t| {
        progress.update(d, t);
        if d == t {
            progress.phase("arrangement on S² of the blocked regions");
        }
    })
    .map_err(|e| Error::file(&args.file, e))?;
    progress.finish();
    let label = kernel_label(args.kernel, asm.fits_exact_i64());
    answer(&ndbg, &asm.names(), args, label, (K::NAME, K::EXACT))
}

/// Runs `apart partition`.
pub fn run(args: &PartitionArgs) -> Result<Outcome, Error> {
    if args.motion == Motion::Infinitesimal {
        return super::partition_infinitesimal::run(args);
    }
    // a contact model is refused by `load_model`, after a bounded read
    let model = super::load(&args.file, Loader::model)?;
    let answer = match &model {
        Model::Planar(a) => crate::with_kernel!(args.kernel, a.fits_exact_i64(), solve2, a, args)?,
        Model::Polyhedral(a) => {
            crate::with_kernel!(args.kernel, a.fits_exact_i64(), solve3, a, args)?
        }
    };
    if args.json {
        super::print_out(&(serde_json::to_string_pretty(&answer.json).expect("json") + "\n"))?;
    } else {
        super::print_out(&answer.text)?;
    }
    Ok(Outcome::from_bool(answer.yes))
}
