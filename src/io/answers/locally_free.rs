//! The runs of `partition --motion infinitesimal` (Wilson et al. 1995, Section 6): the
//! locally free splits of a contact model's rows found by the exact search over the parts
//! ([`search`]) or by the paper's rays of the arrangement on S⁵ ([`rays`]), on a kernel,
//! each giving the splits with their JSON fields and summary
//! ([`super::infinitesimal`]).

use super::infinitesimal::{self as answers, Header, InfinitesimalAnswer, RaysReport};
use crate::blocking::{Ndbg, PartSet};
use crate::contact::ContactRows;
use crate::contact::simplify;
use crate::exact::{Exact, Kernel, KernelChoice, NaiveF64, RobustF64, RowKernel};
use crate::experiments::Progress;
use crate::io::load::{LoadedContacts, Source};
use crate::io::progress::Bars;
use crate::plan::{
    AllSplits, FirstFree, FreeSplit, Infinitesimal, InfinitesimalError, InfinitesimalNdbg,
    LocallyFree, RaysError, SearchOptions, partition_all, partition_one,
};
use serde_json::Value;
use std::fmt;
use std::path::Path;

/// How the locally free splits are found (the values of `--method`, with their help).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, Default)]
pub enum Method {
    /// Exact branch-and-prune search over the parts (fast; default).
    #[default]
    Search,
    /// The paper's method: one blocking graph per ray of the arrangement on S⁵ (O(m·c⁵)).
    Rays,
}

/// `partition --motion infinitesimal` on a loaded file: the model's rows (a contact model
/// as read, contacts computed from geometry simplified first), the splits found by
/// `method` on the kernel asked for (a progress bar over the search nodes unless `quiet`),
/// and the answer as JSON and text with whether it is yes.
///
/// # Errors
/// [`LocallyFreeError`] when the method gives no answer.
pub fn answer(
    loaded: &LoadedContacts,
    file: &Path,
    (method, kernel): (Method, KernelChoice),
    settings: &MotionSettings,
    quiet: bool,
) -> Result<(Value, String, bool), LocallyFreeError> {
    let model = if loaded.source == Source::ContactModel {
        loaded.model.clone()
    } else {
        simplify(&loaded.model)
    };
    let rows = model.rows();
    let bar = || Bars::with_stage(quiet, "search nodes");
    let (splits, method, summary) = match (method, kernel) {
        (Method::Search, KernelChoice::Exact) => search::<Exact>(&rows, settings, &mut bar()),
        (Method::Search, KernelChoice::Robust) => search::<RobustF64>(&rows, settings, &mut bar()),
        (Method::Search, KernelChoice::Naive) => search::<NaiveF64>(&rows, settings, &mut bar()),
        (Method::Rays, KernelChoice::Exact) => rays::<Exact>(&rows, settings),
        (Method::Rays, KernelChoice::Robust) => rays::<RobustF64>(&rows, settings),
        (Method::Rays, KernelChoice::Naive) => rays::<NaiveF64>(&rows, settings),
    }?;
    let answer = InfinitesimalAnswer {
        rows: &rows,
        header: Header {
            file,
            source: loaded.source,
            input_contacts: loaded.model.contacts.len(),
            kernel: match kernel {
                KernelChoice::Exact => Exact::NAME,
                KernelChoice::Robust => RobustF64::NAME,
                KernelChoice::Naive => NaiveF64::NAME,
            },
            exact: kernel == KernelChoice::Exact,
        },
        splits: &splits,
        method,
        summary,
    };
    let (json, text) = answer.render();
    Ok((json, text, answer.yes()))
}

/// What is asked (`partition --motion infinitesimal`'s flags).
#[derive(Clone, Copy, Debug)]
pub struct MotionSettings {
    /// Every split (`--all`), not just one.
    pub all: bool,
    /// Stop listing after this many splits (`--cap`).
    pub cap: usize,
    /// Beyond the cap, keep counting the splits exactly (`--count`).
    pub count: bool,
    /// Stop the search after this many nodes (`--budget`).
    pub budget: u64,
    /// Refuse arrangements with more lines than this (`--max-rays`).
    pub max_rays: usize,
}

/// The answer of a method: the splits, its JSON fields and its summary.
pub type Found = (Vec<FreeSplit>, Value, String);

/// Why a method gave no answer.
#[derive(Debug)]
pub enum LocallyFreeError {
    /// The planner failed (a kernel that cannot represent the rows, a float LP's failure).
    Planner(InfinitesimalError),
    /// The search ran out of its node budget before deciding.
    Budget {
        /// The budget.
        budget: u64,
    },
    /// The rays' NDBG could not be built.
    Rays(RaysError),
    /// A split free at a ray has no witness (inconsistent float answers).
    NoWitness {
        /// The kernel.
        kernel: &'static str,
    },
}

impl fmt::Display for LocallyFreeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LocallyFreeError::Planner(e) => e.fmt(f),
            LocallyFreeError::Budget { budget } => write!(
                f,
                "the search ran out of its node budget ({budget} nodes) before deciding; raise --budget"
            ),
            LocallyFreeError::Rays(e) => e.fmt(f),
            LocallyFreeError::NoWitness { kernel } => write!(
                f,
                "kernel {kernel}: a split free at a ray has no witness (inconsistent float answers)"
            ),
        }
    }
}

impl std::error::Error for LocallyFreeError {}

/// The exact branch-and-prune search over the parts on kernel `K`; `progress` follows the
/// search nodes against the budget (a kernel's failure is reported at once, a budget stop
/// after the progress is finished).
pub fn search<K: RowKernel>(
    rows: &ContactRows,
    settings: &MotionSettings,
    progress: &mut dyn Progress,
) -> Result<Found, LocallyFreeError> {
    let planner = Infinitesimal::<K>::new(rows.clone()).map_err(LocallyFreeError::Planner)?;
    let all = PartSet::full(rows.part_count());
    let opts = SearchOptions {
        cap: settings.cap,
        count: settings.count,
        node_budget: settings.budget,
        verify_certificates: false,
    };
    let budget = settings.budget;
    let failed = |e: InfinitesimalError, progress: &mut dyn Progress| match e {
        InfinitesimalError::Budget { .. } => {
            progress.finish();
            LocallyFreeError::Budget { budget }
        }
        e => LocallyFreeError::Planner(e),
    };
    if settings.all {
        let r = planner.locally_free(&all, &opts, &mut |nodes, _| {
            progress.update(nodes as usize, budget as usize)
        });
        let r = r.map_err(|e| failed(e, progress))?;
        progress.finish();
        // listing stopped at the cap without counting: the split found past the cap is known
        let counted = if r.truncated && !settings.count {
            r.splits.len() + 1
        } else {
            0
        };
        let r = LocallyFree {
            counted: r.counted.clone().max(counted.into()),
            ..r
        };
        let (out, summary) = answers::search_all(&r, settings.count);
        Ok((r.splits, out, summary))
    } else {
        let r = planner.first_free(&all, &opts, &mut |nodes, _| {
            progress.update(nodes as usize, budget as usize)
        });
        let FirstFree { split, nodes } = r.map_err(|e| failed(e, progress))?;
        progress.finish();
        let (out, summary) = answers::search_first(split.is_some(), nodes);
        Ok((split.into_iter().collect(), out, summary))
    }
}

/// The paper's method on kernel `K`: one blocking graph per ray of the arrangement on S⁵,
/// each split with the witness of its cut.
pub fn rays<K: RowKernel>(
    rows: &ContactRows,
    settings: &MotionSettings,
) -> Result<Found, LocallyFreeError> {
    let ndbg = InfinitesimalNdbg::<K>::with_limit(rows.clone(), settings.max_rays)
        .map_err(LocallyFreeError::Rays)?;
    let all = PartSet::full(rows.part_count());
    let Ok(found) = if settings.all {
        partition_all(&ndbg, &all, settings.cap)
    } else {
        partition_one(&ndbg, &all).map(|one| AllSplits {
            truncated: false,
            cells_visited: 0,
            free_cells: usize::from(one.is_some()),
            splits: one.into_iter().collect(),
            count_at_cap: None,
        })
    };
    let mut splits = Vec::new();
    for s in &found.splits {
        let free = ndbg.free_set(&s.moving, &s.rest);
        if let Some(e) = free.error {
            return Err(LocallyFreeError::Planner(e));
        }
        let Some((twist, kind)) = free.witness else {
            return Err(LocallyFreeError::NoWitness { kernel: K::NAME });
        };
        splits.push(FreeSplit {
            moving: s.moving.clone(),
            rest: s.rest.clone(),
            twist,
            kind,
        });
    }
    let report = RaysReport {
        rays: ndbg.rays,
        cells: ndbg.cell_count(),
        distinct_graphs: ndbg.distinct_graphs(),
        lineality: ndbg.lineality,
        hyperplanes: ndbg.hyperplanes,
        all: settings
            .all
            .then_some((found.truncated, found.cells_visited)),
    };
    let (out, summary) = answers::rays(&report, splits.len());
    Ok((splits, out, summary))
}
