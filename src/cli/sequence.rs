//! `apart sequence FILE [--count] [--kernel K] [--json] [--dot]`: a full disassembly, and the
//! number of assembly trees.

use super::{Error, KernelChoice, Outcome};
use crate::io::answers::sequence::SequenceAnswer;
use crate::io::answers::translation::{Build, Describing, ask};
use crate::io::answers::{Describe, Kernel, json_or_text};
use crate::io::load::Loader;
use crate::io::progress::Bars;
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

/// The printed answer and whether it is yes.
type Answer = Result<(String, bool), Error>;

impl Describing for SequenceArgs {
    type Answer = Answer;
    fn describe<N: Describe>(&self, ndbg: &N, names: &[String], kernel: Kernel) -> Answer {
        let count = self.count.then_some(AndOrLimits {
            max_nodes: self.max_nodes,
            max_splits_per_node: self.max_splits,
        });
        let answer = SequenceAnswer::find(ndbg, names, count, kernel, &mut Bars::new(self.quiet))
            .map_err(|e| Error::file(&self.file, e))?;
        let printed = if self.dot {
            answer.dot()
        } else {
            json_or_text(self.json, || answer.json(), || answer.text())
        };
        Ok((printed, answer.yes()))
    }
}

/// Runs `apart sequence`.
pub fn run(args: &SequenceArgs) -> Result<Outcome, Error> {
    let model = super::load(&args.file, Loader::model)?;
    let build = Build {
        kernel: args.kernel,
        quiet: args.quiet,
        phase: None,
    };
    let (printed, yes) = ask(&model, build, args).map_err(|e| Error::file(&args.file, e))??;
    super::print_out(&printed)?;
    Ok(Outcome::from_bool(yes))
}
