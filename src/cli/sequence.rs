//! `apart sequence FILE [--count] [--kernel K] [--json] [--dot]`: a full disassembly, and the
//! number of assembly trees.

use super::common::{Bars, kernel, kernel_label, ndbg2, ndbg3};
use super::{Error, KernelChoice, Outcome};
use crate::exact::Kernel3;
use crate::geom2::Assembly2;
use crate::geom3::Assembly3;
use crate::io::answers::sequence::SequenceAnswer;
use crate::io::answers::{Describe, Kernel, json_or_text};
use crate::io::load::{Loader, Model};
use crate::plan::AndOrLimits;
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

fn solve2<K: crate::exact::Kernel>(
    asm: &Assembly2,
    args: &SequenceArgs,
) -> Result<(String, bool), Error> {
    let ndbg = ndbg2::<K>(asm, args.quiet, &args.file)?;
    let label = kernel_label(args.kernel, asm.fits_exact_i64());
    answer(&ndbg, &asm.names(), args, kernel::<K>(label))
}

fn solve3<K: Kernel3>(asm: &Assembly3, args: &SequenceArgs) -> Result<(String, bool), Error> {
    let ndbg = ndbg3::<K>(asm, args.quiet, &args.file, None)?;
    let label = kernel_label(args.kernel, asm.fits_exact_i64());
    answer(&ndbg, &asm.names(), args, kernel::<K>(label))
}

fn answer<N: Describe>(
    ndbg: &N,
    names: &[String],
    args: &SequenceArgs,
    kernel: Kernel,
) -> Result<(String, bool), Error> {
    let count = args.count.then_some(AndOrLimits {
        max_nodes: args.max_nodes,
        max_splits_per_node: args.max_splits,
    });
    let answer = SequenceAnswer::find(ndbg, names, count, kernel, &mut Bars::new(args.quiet))
        .map_err(|e| Error::file(&args.file, e))?;
    let printed = if args.dot {
        answer.dot()
    } else {
        json_or_text(args.json, || answer.json(), || answer.text())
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
