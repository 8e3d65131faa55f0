//! `apart partition FILE [--all] [--kernel K] [--json]`: one split, or all splits, of an assembly
//! (planar or polyhedral) by a single translation; with `--motion infinitesimal` (also on a
//! contact model) the locally free splits, see [`super::partition_infinitesimal`].

use super::{Error, KernelChoice, Outcome};
use crate::exact::num::stats;
use crate::io::answers::partition::PartitionAnswer;
use crate::io::answers::stats::{stats_json, stats_text};
use crate::io::answers::translation::{Build, Describing, ask};
use crate::io::answers::{Describe, Kernel, json_or_text};
use crate::io::load::Loader;
use crate::io::progress::Bars;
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
    /// Also print the filter statistics of the run: per exact predicate, the signs asked,
    /// how many the floating-point filter could not decide, and how many needed big
    /// integers (in --json: the field "stats").
    #[arg(long)]
    pub stats: bool,
    /// The motions: single translations to infinity, or infinitesimal rigid motions (twists;
    /// the file may then also be a contact model).
    #[arg(long, value_enum, default_value_t = Motion::Translation)]
    pub motion: Motion,
    /// With --motion infinitesimal: the exact search over the parts, or the paper's rays of
    /// the arrangement on S⁵.
    #[arg(long, value_enum, default_value_t)]
    pub method: crate::io::answers::locally_free::Method,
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

/// The printed answer and whether it is yes.
type Answer = Result<(String, bool), Error>;

impl Describing for PartitionArgs {
    type Answer = Answer;
    fn describe<N: Describe>(&self, ndbg: &N, names: &[String], kernel: Kernel) -> Answer {
        let all = self.all.then_some(self.cap);
        let answer = PartitionAnswer::find(ndbg, names, all, kernel, &mut Bars::new(self.quiet))
            .map_err(|e| Error::file(&self.file, e))?;
        let filter = self.stats.then(stats::take);
        let printed = json_or_text(
            self.json,
            || {
                let mut v = answer.json();
                if let Some(f) = &filter {
                    v["stats"] = stats_json(f);
                }
                v
            },
            || {
                let mut t = answer.text();
                if let Some(f) = &filter {
                    t.push_str(&stats_text(f));
                }
                t
            },
        );
        Ok((printed, answer.yes()))
    }
}

/// Runs `apart partition`.
pub fn run(args: &PartitionArgs) -> Result<Outcome, Error> {
    if args.motion == Motion::Infinitesimal {
        return super::partition_infinitesimal::run(args);
    }
    stats::take(); // the statistics count from here
    // a contact model is refused by `load_model`, after a bounded read
    let model = super::load(&args.file, Loader::model)?;
    let build = Build {
        kernel: args.kernel,
        quiet: args.quiet,
        phase: Some("arrangement on S² of the blocked regions"),
    };
    let (printed, yes) = ask(&model, build, args).map_err(|e| Error::file(&args.file, e))??;
    super::print_out(&printed)?;
    Ok(Outcome::from_bool(yes))
}
