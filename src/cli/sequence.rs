//! `apart sequence FILE [--count] [--kernel K] [--json] [--dot]`: a full disassembly, and the
//! number of assembly trees.

use super::common::{Progress, kernel_label, ndbg2, ndbg3};
use super::{Error, KernelChoice, Outcome};
use crate::blocking::PartSet;
use crate::exact::{Kernel, Kernel3};
use crate::geom2::Assembly2;
use crate::geom3::Assembly3;
use crate::io::answers::sequence::SequenceAnswer;
use crate::io::answers::{Describe, pretty};
use crate::io::load::{Loader, Model};
use crate::plan::{AndOrLimits, and_or_graph, disassemble};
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

fn solve2<K: Kernel>(asm: &Assembly2, args: &SequenceArgs) -> Result<(String, bool), Error> {
    let ndbg = ndbg2::<K>(asm, args.quiet, &args.file)?;
    let label = kernel_label(args.kernel, asm.fits_exact_i64());
    answer(&ndbg, &asm.names(), args, label, (K::NAME, K::EXACT))
}

fn solve3<K: Kernel3>(asm: &Assembly3, args: &SequenceArgs) -> Result<(String, bool), Error> {
    let ndbg = ndbg3::<K>(asm, args.quiet, &args.file, None)?;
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
    let (steps, stuck) = match result {
        Ok(s) => (s, None),
        Err(e) => (e.steps, Some(e.subassembly)),
    };
    let steps = (steps.into_iter())
        .map(|st| {
            let s = st.split;
            let free = ndbg.free_set(&s.moving, &s.rest);
            let d =
                (ndbg.pick_motion(&free)).unwrap_or_else(|| ndbg.cell_motion(s.cell, s.reversed));
            (s, d)
        })
        .collect();
    let mut graph = None;
    if args.count {
        let progress = Progress::new(args.quiet, "AND/OR graph");
        let limits = AndOrLimits {
            max_nodes: args.max_nodes,
            max_splits_per_node: args.max_splits,
        };
        let g = and_or_graph(ndbg, &root, limits, &mut |d, t| progress.update(d, t))
            .map_err(|e| Error::file(&args.file, e))?;
        progress.finish();
        graph = Some(g);
    }
    let answer = SequenceAnswer {
        ndbg,
        names,
        root,
        steps,
        stuck,
        graph,
        label,
        kernel: kernel.0,
        exact: kernel.1,
    };
    let printed = if args.dot {
        answer.dot()
    } else if args.json {
        pretty(&answer.json())
    } else {
        answer.text()
    };
    Ok((printed, answer.yes()))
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
