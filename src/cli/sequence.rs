//! `apart sequence FILE [--count] [--kernel K] [--json] [--dot]`: a full disassembly, and the
//! number of assembly trees.

use super::common::{Describe, Progress, kernel_label, names_of, names_text};
use crate::io::load::{Loader, Model};
use super::{Error, KernelChoice, Outcome};
use crate::blocking::PartSet;
use crate::exact::{Kernel, Kernel3};
use crate::plan::{
    AndOrLimits, TranslationNdbg2, TranslationNdbg3, and_or_graph, disassemble, dot_escape,
};
use serde_json::{Value, json};
use std::fmt::Write;
use std::path::PathBuf;

/// Arguments of `apart sequence`.
#[derive(clap::Args, Debug)]
pub struct SequenceArgs {
    /// The assembly: planar JSON, polyhedral JSON or OBJ.
    pub file: PathBuf,
    /// Also build the AND/OR graph of all disassemblies and count the assembly trees exactly.
    #[arg(long)]
    pub count: bool,
    /// The kernel: exact (default), robust or naive.
    #[arg(long, value_enum, default_value_t = KernelChoice::Exact)]
    pub kernel: KernelChoice,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// Print Graphviz DOT: the disassembly tree, or with --count the AND/OR graph.
    #[arg(long)]
    pub dot: bool,
    /// With --count: give up beyond this many subassemblies in the AND/OR graph.
    #[arg(long, default_value_t = 200_000)]
    pub max_nodes: usize,
    /// With --count: give up when one subassembly has more splits than this.
    #[arg(long, default_value_t = 100_000)]
    pub max_splits: usize,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

fn solve2<K: Kernel>(
    asm: &crate::geom2::Assembly2,
    args: &SequenceArgs,
) -> Result<(String, bool), Error> {
    let progress = Progress::new(args.quiet, "blocked arcs");
    let ndbg = TranslationNdbg2::<K>::with_progress(asm, &mut |d, t| progress.update(d, t))
        .map_err(|e| Error::file(&args.file, e))?;
    progress.finish();
    let label = kernel_label(args.kernel, asm.fits_exact_i64());
    answer(&ndbg, &asm.names(), args, label, (K::NAME, K::EXACT))
}

fn solve3<K: Kernel3>(
    asm: &crate::geom3::Assembly3,
    args: &SequenceArgs,
) -> Result<(String, bool), Error> {
    let progress = Progress::new(args.quiet, "blocked regions");
    let ndbg = TranslationNdbg3::<K>::with_progress(asm, &mut |d, t| progress.update(d, t))
        .map_err(|e| Error::file(&args.file, e))?;
    progress.finish();
    let label = kernel_label(args.kernel, asm.fits_exact_i64());
    answer(&ndbg, &asm.names(), args, label, (K::NAME, K::EXACT))
}

fn answer<N: Describe>(
    ndbg: &N,
    names: &[String],
    args: &SequenceArgs,
    label: &str,
    kernel: (&str, bool),
) -> Result<(String, bool), Error> {
    let root = PartSet::full(names.len());
    let result = disassemble(ndbg, &root).map_err(|e| Error::file(&args.file, e))?;
    let (steps, stuck) = match &result {
        Ok(s) => (s.as_slice(), None),
        Err(e) => (e.steps.as_slice(), Some(e)),
    };
    let step_motion = |s: &crate::plan::CellSplit<N::Cell>| {
        let free = ndbg.free_set(&s.moving, &s.rest);
        ndbg.pick_motion(&free)
            .unwrap_or_else(|| ndbg.cell_motion(s.cell, s.reversed))
    };
    let mut js_steps = Vec::new();
    let mut text = String::new();
    for (k, st) in steps.iter().enumerate() {
        let d = step_motion(&st.split);
        let moving = names_of(names, &st.split.moving);
        let rest = names_of(names, &st.split.rest);
        let _ = writeln!(
            text,
            "{:>4}. {{{}}} leaves {{{}}} along {}",
            k + 1,
            names_text(names, &st.split.moving),
            names_text(names, &st.split.rest),
            ndbg.motion_text(&d)
        );
        js_steps.push(json!({"moving": moving, "rest": rest, "direction": ndbg.motion_json(&d)}));
    }
    let mut out = json!({"sequence": stuck.is_none(), "steps": js_steps, "kernel": kernel.0, "exact": kernel.1});
    if let Some(s) = stuck {
        let _ = writeln!(
            text,
            "no disassembly by single translations: {{{}}} cannot be split ({label} kernel)",
            names_text(names, &s.subassembly)
        );
        out["stuck"] = json!(names_of(names, &s.subassembly));
    } else {
        let _ = writeln!(
            text,
            "full disassembly in {} steps ({label} kernel)",
            steps.len()
        );
    }
    let mut dot = None;
    if args.count {
        let progress = Progress::new(args.quiet, "AND/OR graph");
        let limits = AndOrLimits {
            max_nodes: args.max_nodes,
            max_splits_per_node: args.max_splits,
        };
        let g = and_or_graph(ndbg, &root, limits, &mut |d, t| progress.update(d, t))
            .map_err(|e| Error::file(&args.file, e))?;
        progress.finish();
        let trees = g.count_trees();
        let _ = writeln!(
            text,
            "assembly trees: {trees} (AND/OR graph: {} nodes, {} hyperarcs)",
            g.nodes.len(),
            g.hyperarcs.len()
        );
        out["assembly_trees"] = Value::String(trees.to_string());
        out["and_or_graph"] = json!({"nodes": g.nodes.len(), "hyperarcs": g.hyperarcs.len()});
        if args.dot {
            dot = Some(g.to_dot(&|i| names[i].clone(), &|s| {
                ndbg.motion_text(&ndbg.cell_motion(s.cell, s.reversed))
            }));
        }
    }
    if args.dot && dot.is_none() {
        let mut s =
            String::from("digraph disassembly {\n  node [shape=box, fontname=\"Helvetica\"];\n");
        let mut ids: std::collections::HashMap<PartSet, usize> = std::collections::HashMap::new();
        let mut node = |set: &PartSet, s: &mut String| -> usize {
            let n = ids.len();
            *ids.entry(set.clone()).or_insert_with(|| {
                let _ = writeln!(
                    s,
                    "  n{n} [label=\"{}\"];",
                    dot_escape(&names_of(names, set).join(" "))
                );
                n
            })
        };
        node(&root, &mut s);
        for st in steps {
            let whole = st.split.moving.union(&st.split.rest);
            let p = node(&whole, &mut s);
            let a = node(&st.split.moving, &mut s);
            let b = node(&st.split.rest, &mut s);
            let d = step_motion(&st.split);
            let _ = writeln!(
                s,
                "  n{p} -> n{a} [label=\"{}\"];\n  n{p} -> n{b} [style=dashed];",
                dot_escape(&ndbg.motion_text(&d))
            );
        }
        s.push_str("}\n");
        dot = Some(s);
    }
    let printed = if let Some(d) = dot {
        d
    } else if args.json {
        serde_json::to_string_pretty(&out).expect("json") + "\n"
    } else {
        text
    };
    Ok((printed, stuck.is_none()))
}

/// Runs `apart sequence`.
pub fn run(args: &SequenceArgs) -> Result<Outcome, Error> {
    let model = super::load(&args.file, Loader::model)?;
    let (printed, yes) = match &model {
        Model::Planar(a) => crate::with_kernel!(args.kernel, a.fits_exact_i64(), solve2, a, args)?,
        Model::Polyhedral(a) => {
            crate::with_kernel!(args.kernel, a.fits_exact_i64(), solve3, a, args)?
        }
    };
    super::print_out(&printed)?;
    Ok(Outcome::from_bool(yes))
}
