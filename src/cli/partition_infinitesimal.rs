//! `apart partition FILE --motion infinitesimal [--all] [--json] [--method search|rays]`:
//! locally free splits under infinitesimal rigid motions (Wilson et al. 1995, Section 6).
//!
//! FILE is a contact model (`{"dimension": 2|3, "parts": [..], "contacts": [..]}`), a planar
//! assembly or a polyhedral assembly (JSON or OBJ), whose exact contacts are computed first.
//! The JSON answer has at least `partitionable` and `splits`, each split with `moving` (the
//! side without the first part), `twist` (exact integers: `vx vy w` in the plane,
//! `vx vy vz wx wy wz` in space, the motion of `moving` relative to the rest) and `kind`
//! (`separating` or `sliding`); these names are a contract.

use super::partition::PartitionArgs;
use super::{Error, Outcome};
use crate::io::answers::json_or_text;
use crate::io::answers::locally_free::{MotionSettings, answer};
use crate::io::load::Loader;

/// Runs `apart partition --motion infinitesimal`.
pub fn run(args: &PartitionArgs) -> Result<Outcome, Error> {
    let loaded = super::load(&args.file, Loader::contacts)?;
    let settings = MotionSettings {
        all: args.all,
        cap: args.cap,
        count: args.count,
        budget: args.budget,
        max_rays: args.max_rays,
    };
    let how = (args.method, args.kernel);
    let (json, text, yes) = answer(&loaded, &args.file, how, &settings, args.quiet)
        .map_err(|e| Error::file(&args.file, e))?;
    super::print_out(&json_or_text(args.json, || json, || text))?;
    Ok(Outcome::from_bool(yes))
}
