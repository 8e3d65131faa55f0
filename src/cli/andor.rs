//! `apart andor MODEL.json [--json|--dot] [--count] [--prune] …`: the AND/OR
//! graph of all assembly sequences of a relational model (Homem de Mello &
//! Sanderson, GENERATE-AND-OR-GRAPH), its exact number of assembly trees and
//! sequences, trees and their linear orders, and a sequence chosen by a
//! stated criterion. Exit 0 when the product has an assembly tree, 1 when not.

use super::{Error, Outcome, read_input};
use crate::io::answers::andor::{self, AndorAnswer};
use crate::io::answers::pretty;
use crate::io::relational::{parse_model, parse_oracle_file};
use crate::relational::{
    FeasibilitySpec, GenerateOptions, GeometricSpec, MechanicalSpec, Model, StabilitySpec,
    WholeSpec, fewest_reorientations, generate_and_or_graph, reorientations,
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

/// A selection criterion.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Criterion {
    /// Fewest operations in sequence (most parallelism): least tree depth.
    Parallel,
    /// Fewest reorientations of the base held in the fixture.
    Reorientations,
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
    pub choose: Option<Criterion>,
}

fn spec_of(args: &AndorArgs, model: &Model) -> Result<FeasibilitySpec, Error> {
    let mut spec = FeasibilitySpec {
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
    if let Some(path) = &args.oracle {
        let text = read_input(path)?;
        let f = parse_oracle_file(model, &text).map_err(|e| Error::file(path, e))?;
        // the inference of --prune carries verdicts over to larger or smaller sides, which
        // holds for the geometric and mechanical predicates (monotone) and for a constant
        // table, not for a table that lists individual decompositions
        let listed = [&f.geometric, &f.mechanical, &f.feasibility]
            .iter()
            .any(|t| t.as_ref().is_some_and(|t| !t.entries.is_empty()));
        if args.prune && listed {
            return Err(Error::file(
                path,
                "--prune infers verdicts from decompositions already analysed, which assumes monotone predicates; a table listing individual decompositions need not be: drop --prune or the table's entries",
            ));
        }
        if let Some(t) = f.geometric {
            spec.geometric = GeometricSpec::Table(t);
        }
        if let Some(t) = f.mechanical {
            spec.mechanical = MechanicalSpec::Table(t);
        }
        if let Some(t) = f.stability {
            spec.stability = StabilitySpec::Table(t);
        }
        if let Some(t) = f.feasibility {
            spec.whole = Some(WholeSpec::Table(t));
        }
    }
    Ok(spec)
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
    let g = &r.graph;
    let trees = g.count_trees();
    let outcome = Outcome::from_bool(trees > num_bigint::BigUint::from(0u32));
    if args.dot {
        out!("{}", andor::dot(&model, g));
        return Ok(outcome);
    }
    let listed = g.trees(args.trees.max(if args.sequences > 0 { 1 } else { 0 }));
    let mut sequences: Vec<Vec<usize>> = Vec::new();
    for t in &listed {
        if sequences.len() >= args.sequences {
            break;
        }
        sequences.extend(t.linear_orders(args.sequences - sequences.len()));
    }
    let chosen = match args.choose {
        None => None,
        Some(Criterion::Parallel) => g.min_depth_tree().map(|(t, d)| {
            let re = reorientations(&model, g, &t);
            (t, d, re)
        }),
        Some(Criterion::Reorientations) => fewest_reorientations(&model, g).map(|(t, re)| {
            let d = t.depth();
            (t, d, re)
        }),
    };
    let answer = AndorAnswer {
        model: &model,
        generated: &r,
        trees,
        count_only: args.count,
        prune: args.prune,
        listed,
        max_trees: args.trees,
        sequences,
        max_sequences: args.sequences,
        chosen: chosen.map(|(tree, depth, reorientations)| andor::Chosen {
            criterion: format!("{:?}", args.choose.expect("set")).to_lowercase(),
            tree,
            depth,
            reorientations,
        }),
    };
    super::print_out(&if args.json {
        pretty(&answer.json())
    } else {
        answer.text()
    })?;
    Ok(outcome)
}
