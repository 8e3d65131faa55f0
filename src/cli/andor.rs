//! `apart andor MODEL.json [--json|--dot] [--count] [--prune] …`: the AND/OR
//! graph of all assembly sequences of a relational model (Homem de Mello &
//! Sanderson, GENERATE-AND-OR-GRAPH), its exact number of assembly trees and
//! sequences, trees and their linear orders, and a sequence chosen by a
//! stated criterion. Exit 0 when the product has an assembly tree, 1 when not.

use super::{Error, Outcome, read_input};
use crate::io::answers::andor::{self, AndorAnswer, Listing};
use crate::io::relational::{parse_model, parse_oracle_file};
use crate::relational::{
    FeasibilitySpec, GenerateOptions, GeometricSpec, MechanicalSpec, Model, StabilitySpec,
    generate_and_or_graph,
};
use clap::ValueEnum;
use std::path::PathBuf;

/// The geometric predicate flag.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum GeometricChoice {
    /// Local analysis: cones of incremental translation, screw motions (Section 4).
    Local,
    /// Switched off (always feasible).
    Off,
    /// Local analysis, then the exact single-translation planner on the model's planar
    /// geometry (every part needs a `"shape": {"polygon": …}`).
    Global,
}

/// On or off.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Switch {
    /// Evaluated.
    On,
    /// Switched off (always true).
    Off,
}

/// Arguments of `apart andor`.
#[derive(clap::Args, Debug)]
pub struct AndorArgs {
    /// The relational model (JSON).
    pub model: PathBuf,
    /// JSON output.
    #[arg(long, conflicts_with = "dot")]
    pub json: bool,
    /// Graphviz DOT output of the AND/OR graph.
    #[arg(long)]
    pub dot: bool,
    /// Counts only (no graph listing).
    #[arg(long)]
    pub count: bool,
    /// Infer feasibility from decompositions already analysed (Sections 5, 6.5).
    #[arg(long)]
    pub prune: bool,
    /// Stop (exit 2) beyond this many decompositions, analysed or inferred (about 10⁷ per
    /// second; the graph's memory grows with them).
    #[arg(long, default_value_t = 20_000_000)]
    pub max_decompositions: u64,
    /// GEOMETRIC-FEASIBILITY.
    #[arg(long, value_enum, default_value_t = GeometricChoice::Local)]
    pub geometric: GeometricChoice,
    /// MECHANICAL-FEASIBILITY.
    #[arg(long, value_enum, default_value_t = Switch::On)]
    pub mechanical: Switch,
    /// STABILITY: at most this many degrees of freedom of relative motion
    /// (default: every subassembly stable with fixtures, as in the paper).
    #[arg(long)]
    pub max_dof: Option<usize>,
    /// An oracle file: tables replacing predicates (geometric, mechanical, stability, feasibility).
    #[arg(long)]
    pub oracle: Option<PathBuf>,
    /// List up to this many assembly trees.
    #[arg(long, default_value_t = 0)]
    pub trees: usize,
    /// List up to this many linear assembly sequences (of the first trees).
    #[arg(long, default_value_t = 0)]
    pub sequences: usize,
    /// Choose an assembly tree by a criterion.
    #[arg(long, value_enum)]
    pub choose: Option<andor::Criterion>,
}

fn spec_of(args: &AndorArgs, model: &Model) -> Result<FeasibilitySpec, Error> {
    let spec = FeasibilitySpec {
        geometric: match args.geometric {
            GeometricChoice::Local => GeometricSpec::Local,
            GeometricChoice::Off => GeometricSpec::Off,
            GeometricChoice::Global => GeometricSpec::LocalThenGlobal(std::sync::Arc::new(
                crate::relational::SingleTranslation,
            )),
        },
        mechanical: match args.mechanical {
            Switch::On => MechanicalSpec::Inspection,
            Switch::Off => MechanicalSpec::Off,
        },
        stability: match args.max_dof {
            None => StabilitySpec::Fixtures,
            Some(k) => StabilitySpec::MaxDof(k),
        },
        whole: None,
    };
    let Some(path) = &args.oracle else {
        return Ok(spec);
    };
    let f = parse_oracle_file(model, &read_input(path)?).map_err(|e| Error::file(path, e))?;
    spec.with_oracle(f, args.prune)
        .map_err(|e| Error::file(path, e))
}

/// Runs `apart andor`.
pub fn run(args: AndorArgs) -> Result<Outcome, Error> {
    let text = read_input(&args.model)?;
    let model = parse_model(&text).map_err(|e| Error::file(&args.model, e))?;
    let spec = spec_of(&args, &model)?;
    let r = generate_and_or_graph(
        &model,
        &spec,
        GenerateOptions {
            prune: args.prune,
            max_decompositions: args.max_decompositions,
        },
    )
    .map_err(|e| Error::file(&args.model, e))?;
    let trees = r.graph.count_trees();
    let outcome = Outcome::from_bool(trees > num_bigint::BigUint::from(0u32));
    if args.dot {
        super::print_out(&andor::dot(&model, &r.graph))?;
        return Ok(outcome);
    }
    let listing = Listing {
        count_only: args.count,
        prune: args.prune,
        trees: args.trees,
        sequences: args.sequences,
        choose: args.choose,
    };
    let answer = AndorAnswer::new(&model, &r, trees, &listing);
    super::print_answer(args.json, || answer.json(), || answer.text())?;
    Ok(outcome)
}
