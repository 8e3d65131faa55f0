//! `apart partition FILE --motion infinitesimal [--all] [--json] [--method search|rays]`:
//! locally free splits under infinitesimal rigid motions (Wilson et al. 1995, Section 6).
//!
//! FILE is a contact model (`{"dimension": 2|3, "parts": [..], "contacts": [..]}`), a planar
//! assembly or a polyhedral assembly (JSON or OBJ), whose exact contacts are computed first.
//! The JSON answer has at least `partitionable` and `splits`, each split with `moving` (the
//! side without the first part), `twist` (exact integers: `vx vy w` in the plane,
//! `vx vy vz wx wy wz` in space, the motion of `moving` relative to the rest) and `kind`
//! (`separating` or `sliding`); these names are a contract.

use super::common::Progress;
use super::partition::PartitionArgs;
use super::{Error, KernelChoice, Outcome};
use crate::blocking::{Ndbg, PartSet};
use crate::contact::{ContactRows, simplify};
use crate::exact::{Exact, Kernel, NaiveF64, RobustF64, RowKernel};
use crate::io::answers::infinitesimal::{self as answers, Header, InfinitesimalAnswer};
use crate::io::answers::pretty;
use crate::io::load::{Loader, Source};
use crate::plan::{
    FirstFree, FreeSplit, Infinitesimal, InfinitesimalError, InfinitesimalNdbg, SearchOptions,
    partition_all, partition_one,
};
use serde_json::Value;

/// How the locally free splits are found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, Default)]
pub enum Method {
    /// Exact branch-and-prune search over the parts (fast; default).
    #[default]
    Search,
    /// The paper's method: one blocking graph per ray of the arrangement on S⁵ (O(m·c⁵)).
    Rays,
}

/// The answer of a method: the splits, its JSON fields and its summary.
type Found = (Vec<FreeSplit>, Value, String);

fn kernel_name(k: KernelChoice) -> &'static str {
    match k {
        KernelChoice::Exact => Exact::NAME,
        KernelChoice::Robust => RobustF64::NAME,
        KernelChoice::Naive => NaiveF64::NAME,
    }
}

fn search<K: RowKernel>(rows: &ContactRows, args: &PartitionArgs) -> Result<Found, Error> {
    let planner = Infinitesimal::<K>::new(rows.clone()).map_err(|e| Error::file(&args.file, e))?;
    let all = PartSet::full(rows.part_count());
    let opts = SearchOptions {
        cap: args.cap,
        count: args.count,
        node_budget: args.budget,
        verify_certificates: false,
    };
    let progress = Progress::new(args.quiet, "search nodes");
    let mut tick =
        |nodes: u64, _found: usize| progress.update(nodes as usize, args.budget as usize);
    let budget_error = || {
        Error::file(
            &args.file,
            format!(
                "the search ran out of its node budget ({} nodes) before deciding; raise --budget",
                args.budget
            ),
        )
    };
    // a kernel's failure is reported at once; a budget stop after the progress bar is done
    let failed = |e: InfinitesimalError, progress: &Progress| match e {
        InfinitesimalError::Budget { .. } => {
            progress.finish();
            budget_error()
        }
        e => Error::file(&args.file, e),
    };
    if args.all {
        let r = planner
            .locally_free(&all, &opts, &mut tick)
            .map_err(|e| failed(e, &progress))?;
        progress.finish();
        // listing stopped at the cap without counting: the split found past the cap is known
        let counted = if r.truncated && !args.count {
            r.splits.len() + 1
        } else {
            0
        };
        let r = crate::plan::LocallyFree {
            counted: r.counted.clone().max(counted.into()),
            ..r
        };
        let (out, summary) = answers::search_all(&r, args.count);
        Ok((r.splits, out, summary))
    } else {
        let FirstFree { split, nodes } = planner
            .first_free(&all, &opts, &mut tick)
            .map_err(|e| failed(e, &progress))?;
        progress.finish();
        let (out, summary) = answers::search_first(split.is_some(), nodes);
        Ok((split.into_iter().collect(), out, summary))
    }
}

fn rays<K: RowKernel>(rows: &ContactRows, args: &PartitionArgs) -> Result<Found, Error> {
    let ndbg = InfinitesimalNdbg::<K>::with_limit(rows.clone(), args.max_rays)
        .map_err(|e| Error::file(&args.file, e))?;
    let all = PartSet::full(rows.part_count());
    let Ok(found) = if args.all {
        partition_all(&ndbg, &all, args.cap)
    } else {
        partition_one(&ndbg, &all).map(|one| crate::plan::AllSplits {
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
            return Err(Error::file(&args.file, e));
        }
        let Some((twist, kind)) = free.witness else {
            return Err(Error::file(
                &args.file,
                format!(
                    "kernel {}: a split free at a ray has no witness (inconsistent float answers)",
                    K::NAME
                ),
            ));
        };
        splits.push(FreeSplit {
            moving: s.moving.clone(),
            rest: s.rest.clone(),
            twist,
            kind,
        });
    }
    let report = answers::RaysReport {
        rays: ndbg.rays,
        cells: ndbg.cell_count(),
        distinct_graphs: ndbg.distinct_graphs(),
        lineality: ndbg.lineality,
        hyperplanes: ndbg.hyperplanes,
        all: args.all.then_some((found.truncated, found.cells_visited)),
    };
    let (out, summary) = answers::rays(&report, splits.len());
    Ok((splits, out, summary))
}

/// Runs `apart partition --motion infinitesimal`.
pub fn run(args: &PartitionArgs) -> Result<Outcome, Error> {
    let loaded = super::load(&args.file, Loader::contacts)?;
    let model = if loaded.source == Source::ContactModel {
        loaded.model.clone()
    } else {
        simplify(&loaded.model)
    };
    let rows = model.rows();
    let (splits, method, summary) = match (args.method, args.kernel) {
        (Method::Search, KernelChoice::Exact) => search::<Exact>(&rows, args)?,
        (Method::Search, KernelChoice::Robust) => search::<RobustF64>(&rows, args)?,
        (Method::Search, KernelChoice::Naive) => search::<NaiveF64>(&rows, args)?,
        (Method::Rays, KernelChoice::Exact) => rays::<Exact>(&rows, args)?,
        (Method::Rays, KernelChoice::Robust) => rays::<RobustF64>(&rows, args)?,
        (Method::Rays, KernelChoice::Naive) => rays::<NaiveF64>(&rows, args)?,
    };
    let answer = InfinitesimalAnswer {
        rows: &rows,
        header: Header {
            file: &args.file,
            source: loaded.source,
            input_contacts: loaded.model.contacts.len(),
            kernel: kernel_name(args.kernel),
            exact: args.kernel == KernelChoice::Exact,
        },
        splits: &splits,
        method,
        summary,
    };
    let (json, text) = answer.render();
    super::print_out(&if args.json { pretty(&json) } else { text })?;
    Ok(Outcome::from_bool(answer.yes()))
}
