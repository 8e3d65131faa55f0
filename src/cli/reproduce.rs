//! `apart reproduce table2|table3|fig22 [--json] [--prune] [--budget D]`:
//! our numbers beside the paper's (Homem de Mello & Sanderson, Section 6.5
//! Tables 2 and 3; Appendix I.5 Figure 22): [`crate::experiments::reproduce`], printed by
//! [`crate::io::experiments::reproduce`].

use super::{Error, Outcome, print_answer};
use crate::experiments::reproduce::{TableSettings, fig22, table};
use crate::io::experiments::reproduce::{fig22_json, fig22_text, table_json, table_text};
use crate::relational::complexity::Connectivity;
use clap::ValueEnum;
use std::io::IsTerminal;

/// What to reproduce.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Claim {
    /// Table 2: weakly connected (chain) assemblies.
    Table2,
    /// Table 3: strongly connected (complete graph) assemblies.
    Table3,
    /// Figure 22 / Section I.5: SOLVE on seven normals, step by step.
    Fig22,
}

/// Arguments of `apart reproduce`.
#[derive(clap::Args, Debug)]
pub struct ReproduceArgs {
    /// table2, table3 or fig22.
    #[arg(value_enum)]
    pub what: Claim,
    /// JSON output.
    #[arg(long)]
    pub json: bool,
    /// With the pruning test of Sections 5 and 6.5.
    #[arg(long)]
    pub prune: bool,
    /// Run an entry only if it has at most this many cut-sets.
    #[arg(long, default_value_t = 40_000_000)]
    pub budget: u64,
    /// No progress on stderr.
    #[arg(long)]
    pub quiet: bool,
}

/// Runs `apart reproduce`.
pub fn run(args: ReproduceArgs) -> Result<Outcome, Error> {
    let connectivity = match args.what {
        Claim::Fig22 => {
            let r = fig22();
            print_answer(args.json, || fig22_json(&r), || fig22_text(&r))?;
            return Ok(Outcome::from_bool(r.all_match));
        }
        Claim::Table2 => Connectivity::Chain,
        Claim::Table3 => Connectivity::Complete,
    };
    let settings = TableSettings {
        connectivity,
        prune: args.prune,
        budget: args.budget,
    };
    let progress = !args.quiet && std::io::stderr().is_terminal();
    let r = table(settings, &mut |n, shape| {
        if progress {
            eprintln!("running N = {n}, {} …", shape.key());
        }
    });
    print_answer(args.json, || table_json(&r), || table_text(&r))?;
    Ok(Outcome::from_bool(r.all_match))
}
