//! `apart partition FILE --motion infinitesimal [--all] [--json] [--method search|rays]`:
//! locally free splits under infinitesimal rigid motions (Wilson et al. 1995, Section 6).
//!
//! FILE is a contact model (`{"dimension": 2|3, "parts": [..], "contacts": [..]}`), a planar
//! assembly or a polyhedral assembly (JSON or OBJ), whose exact contacts are computed first.
//! The JSON answer has at least `partitionable` and `splits`, each split with `moving` (the
//! side without the first part), `twist` (exact integers: `vx vy w` in the plane,
//! `vx vy vz wx wy wz` in space, the motion of `moving` relative to the rest) and `kind`
//! (`separating` or `sliding`); these names are a contract.

use super::common::Bars;
use super::partition::PartitionArgs;
use super::{Error, KernelChoice, Outcome};
use crate::contact::simplify;
use crate::exact::{Exact, Kernel, NaiveF64, RobustF64};
use crate::io::answers::infinitesimal::{Header, InfinitesimalAnswer};
use crate::io::answers::json_or_text;
use crate::io::answers::locally_free::{MotionSettings, rays, search};
use crate::io::load::{Loader, Source};

/// How the locally free splits are found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, Default)]
pub enum Method {
    /// Exact branch-and-prune search over the parts (fast; default).
    #[default]
    Search,
    /// The paper's method: one blocking graph per ray of the arrangement on S⁵ (O(m·c⁵)).
    Rays,
}

fn kernel_name(k: KernelChoice) -> &'static str {
    match k {
        KernelChoice::Exact => Exact::NAME,
        KernelChoice::Robust => RobustF64::NAME,
        KernelChoice::Naive => NaiveF64::NAME,
    }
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
    let settings = MotionSettings {
        all: args.all,
        cap: args.cap,
        count: args.count,
        budget: args.budget,
        max_rays: args.max_rays,
    };
    let bar = || Bars::with_stage(args.quiet, "search nodes");
    let found = match (args.method, args.kernel) {
        (Method::Search, KernelChoice::Exact) => search::<Exact>(&rows, &settings, &mut bar()),
        (Method::Search, KernelChoice::Robust) => search::<RobustF64>(&rows, &settings, &mut bar()),
        (Method::Search, KernelChoice::Naive) => search::<NaiveF64>(&rows, &settings, &mut bar()),
        (Method::Rays, KernelChoice::Exact) => rays::<Exact>(&rows, &settings),
        (Method::Rays, KernelChoice::Robust) => rays::<RobustF64>(&rows, &settings),
        (Method::Rays, KernelChoice::Naive) => rays::<NaiveF64>(&rows, &settings),
    };
    let (splits, method, summary) = found.map_err(|e| Error::file(&args.file, e))?;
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
    super::print_out(&json_or_text(args.json, || json, || text))?;
    Ok(Outcome::from_bool(answer.yes()))
}
