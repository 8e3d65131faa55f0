//! `apart partition FILE [--all] [--kernel K] [--json]`: one split, or all splits, of an assembly
//! (planar or polyhedral) by a single translation; with `--motion infinitesimal` (also on a
//! contact model) the locally free splits, see [`super::partition_infinitesimal`].

use super::common::{Progress, kernel_label, ndbg2, ndbg3};
use super::{Error, KernelChoice, Outcome};
use crate::blocking::PartSet;
use crate::exact::{Kernel, Kernel3};
use crate::geom2::Assembly2;
use crate::geom3::Assembly3;
use crate::io::answers::partition::{AllStats, PartitionAnswer};
use crate::io::answers::{Describe, pretty};
use crate::io::load::{Loader, Model};
use crate::plan::{partition_all, partition_one};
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

fn answer<N: Describe>(
    ndbg: &N,
    names: &[String],
    args: &PartitionArgs,
    label: &str,
    kernel: (&str, bool),
) -> Result<(String, bool), Error> {
    let whole = PartSet::full(names.len());
    let failed = |e| Error::file(&args.file, e);
    let (splits, all) = if args.all {
        let r = partition_all(ndbg, &whole, args.cap).map_err(failed)?;
        let all = AllStats {
            truncated: r.truncated,
            cells_visited: r.cells_visited,
            count_at_cap: r.count_at_cap,
            cap: args.cap,
        };
        (r.splits, Some(all))
    } else {
        let one = partition_one(ndbg, &whole).map_err(failed)?;
        (one.into_iter().collect(), None)
    };
    // each split's free directions are an arrangement of its own (in 3D, the blocked
    // regions between its two sides): with --all, many of them
    let progress = Progress::new(
        args.quiet || splits.len() < 2,
        "free directions of each split",
    );
    let total = splits.len();
    let splits = (splits.into_iter().enumerate())
        .map(|(k, s)| {
            progress.update(k, total);
            let free = ndbg.free_set(&s.moving, &s.rest);
            (s, free)
        })
        .collect();
    progress.finish();
    let answer = PartitionAnswer {
        ndbg,
        names,
        splits,
        all,
        label,
        kernel: kernel.0,
        exact: kernel.1,
    };
    let printed = if args.json {
        pretty(&answer.json())
    } else {
        answer.text()
    };
    Ok((printed, answer.yes()))
}

fn solve2<K: Kernel>(asm: &Assembly2, args: &PartitionArgs) -> Result<(String, bool), Error> {
    let ndbg = ndbg2::<K>(asm, args.quiet, &args.file)?;
    let label = kernel_label(args.kernel, asm.fits_exact_i64());
    answer(&ndbg, &asm.names(), args, label, (K::NAME, K::EXACT))
}

fn solve3<K: Kernel3>(asm: &Assembly3, args: &PartitionArgs) -> Result<(String, bool), Error> {
    let phase = Some("arrangement on S² of the blocked regions");
    let ndbg = ndbg3::<K>(asm, args.quiet, &args.file, phase)?;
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
    let (printed, yes) = match &model {
        Model::Planar(a) => crate::with_kernel!(args.kernel, a.fits_exact_i64(), solve2, a, args)?,
        Model::Polyhedral(a) => {
            crate::with_kernel!(args.kernel, a.fits_exact_i64(), solve3, a, args)?
        }
    };
    super::print_out(&printed)?;
    Ok(Outcome::from_bool(yes))
}
