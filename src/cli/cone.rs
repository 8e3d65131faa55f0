//! `apart cone "1 0 0" "0 0 1" … [--json] [--steps]`: procedure SOLVE on the
//! given inner normals (Appendix I): the shape of the cone `{x : x·nᵢ ≥ 0}`
//! with its minimal tangential and point representations. Exit 0 when the cone
//! holds a nonzero translation, 1 when it is POINT.

use super::{Error, Outcome};
use crate::cone::solve;
use crate::io::cone::{parse_normals, solution_json, solution_text};

/// Arguments of `apart cone`.
#[derive(clap::Args, Debug)]
pub struct ConeArgs {
    /// Inner normals, each "x y z" (exact: integers, p/q, decimals; commas allowed).
    #[arg(allow_hyphen_values = true)]
    pub normals: Vec<String>,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// Also show the cone after each iteration of SOLVE.
    #[arg(long)]
    pub steps: bool,
}

/// Runs `apart cone`.
pub fn run(mut args: ConeArgs) -> Result<Outcome, Error> {
    // Normals may start with '-', so the positional list takes hyphenated values;
    // the flags written after the normals are picked out of it here.
    args.normals.retain(|s| match s.as_str() {
        "--json" => {
            args.json = true;
            false
        }
        "--steps" => {
            args.steps = true;
            false
        }
        _ => true,
    });
    let normals = parse_normals(&args.normals).map_err(|e| Error::new(e.to_string()))?;
    let sol = solve(&normals);
    super::print_answer(
        args.json,
        || solution_json(&sol, args.steps),
        || solution_text(&sol, args.steps),
    )?;
    Ok(Outcome::from_bool(sol.cone.is_nonzero()))
}
