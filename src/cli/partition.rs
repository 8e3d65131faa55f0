//! `apart partition FILE [--all] [--kernel K] [--json]`: one split, or all splits, of an assembly
//! (planar or polyhedral) by a single translation; with `--motion infinitesimal` (also on a
//! contact model) the locally free splits, see [`super::partition_infinitesimal`].

use super::common::{Bars, kernel, kernel_label, ndbg2, ndbg3};
use super::{Error, KernelChoice, Outcome};
use crate::exact::Kernel3;
use crate::geom2::Assembly2;
use crate::geom3::Assembly3;
use crate::io::answers::partition::PartitionAnswer;
use crate::io::answers::{Describe, Kernel, json_or_text};
use crate::io::load::{Loader, Model};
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
    #[arg(long, default_value_t = 10_000, value_parser = crate::io::flags::positive_usize)]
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

fn answer<N: Describe>(
    ndbg: &N,
    names: &[String],
    args: &PartitionArgs,
    kernel: Kernel,
) -> Result<(String, bool), Error> {
    let all = args.all.then_some(args.cap);
    let answer = PartitionAnswer::find(ndbg, names, all, kernel, &mut Bars::new(args.quiet))
        .map_err(|e| Error::file(&args.file, e))?;
    let printed = json_or_text(args.json, || answer.json(), || answer.text());
    Ok((printed, answer.yes()))
}

fn solve2<K: crate::exact::Kernel>(
    asm: &Assembly2,
    args: &PartitionArgs,
) -> Result<(String, bool), Error> {
    let ndbg = ndbg2::<K>(asm, args.quiet, &args.file)?;
    let label = kernel_label(args.kernel, asm.fits_exact_i64());
    answer(&ndbg, &asm.names(), args, kernel::<K>(label))
}

fn solve3<K: Kernel3>(asm: &Assembly3, args: &PartitionArgs) -> Result<(String, bool), Error> {
    let phase = Some("arrangement on S² of the blocked regions");
    let ndbg = ndbg3::<K>(asm, args.quiet, &args.file, phase)?;
    let label = kernel_label(args.kernel, asm.fits_exact_i64());
    answer(&ndbg, &asm.names(), args, kernel::<K>(label))
}

/// Runs `apart partition`.
pub fn run(args: &PartitionArgs) -> Result<Outcome, Error> {
    if args.motion == Motion::Infinitesimal {
        return super::partition_infinitesimal::run(args);
    }
    // a contact model is refused by `load_model`, after a bounded read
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
