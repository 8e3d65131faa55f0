//! `apart andor MODEL.json [--json|--dot] [--count] [--prune] …`: the AND/OR
//! graph of all assembly sequences of a relational model (Homem de Mello &
//! Sanderson, GENERATE-AND-OR-GRAPH), its exact number of assembly trees and
//! sequences, trees and their linear orders, and a sequence chosen by a
//! stated criterion. Exit 0 when the product has an assembly tree, 1 when not.

use super::cone::cone_json;
use super::{Error, Outcome, read_input};
use crate::plan::{AndOrGraph, AssemblyTree};
use crate::relational::{
    FeasibilitySpec, GenerateOptions, GeometricSpec, LocalMotion, MechanicalSpec, Model, Origin,
    StabilitySpec, WholeSpec, fewest_reorientations, generate_and_or_graph, hyperarc_motions,
    parse_model, parse_oracle_file, reorientations,
};
use clap::ValueEnum;
use serde_json::{Value, json};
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

fn names(model: &Model, g: &AndOrGraph<Origin>, node: usize) -> Vec<String> {
    model.part_names(g.nodes[node].iter())
}

fn tree_json(model: &Model, g: &AndOrGraph<Origin>, t: &AssemblyTree) -> Value {
    json!({
        "parts": names(model, g, t.node),
        "hyperarc": t.hyperarc,
        "children": t.children.iter().map(|c| tree_json(model, g, c)).collect::<Vec<_>>(),
    })
}

fn tree_text(model: &Model, g: &AndOrGraph<Origin>, t: &AssemblyTree) -> String {
    if t.children.is_empty() {
        return names(model, g, t.node).join(" ");
    }
    format!(
        "[{} + {}]",
        tree_text(model, g, &t.children[0]),
        tree_text(model, g, &t.children[1])
    )
}

fn op_text(model: &Model, g: &AndOrGraph<Origin>, h: usize) -> String {
    let a = &g.hyperarcs[h];
    format!(
        "join {{{}}} to {{{}}}",
        names(model, g, a.children[0]).join(" "),
        names(model, g, a.children[1]).join(" ")
    )
}

fn motion_json(m: &LocalMotion<num_bigint::BigInt>) -> Value {
    match m {
        LocalMotion::Translation(c) => json!({"kind": "translation", "cone": cone_json(c)}),
        LocalMotion::Screw(c) => json!({"kind": "screw", "cone": cone_json(c)}),
        LocalMotion::Jammed(why) => json!({"kind": "none", "reason": why}),
    }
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
        let label = |o: &Origin| match o {
            Origin::Analysed => String::new(),
            Origin::Inferred => "inferred".to_string(),
        };
        let name = |i: usize| model.parts[i].name.clone();
        out!("{}", g.to_dot(&name, &label));
        return Ok(outcome);
    }
    let listed = g.trees(args.trees.max(if args.sequences > 0 { 1 } else { 0 }));
    let mut seqs: Vec<Vec<usize>> = Vec::new();
    for t in &listed {
        if seqs.len() >= args.sequences {
            break;
        }
        seqs.extend(t.linear_orders(args.sequences - seqs.len()));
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
    if args.json {
        let mut v = json!({
            "nodes": g.nodes.len(),
            "hyperarcs": g.hyperarcs.len(),
            "decompositions_analysed": r.analysed,
            "decompositions_inferred_feasible": r.inferred_feasible,
            "decompositions_inferred_infeasible": r.inferred_infeasible,
            "cut_sets": r.cut_sets(),
            "assembly_trees": trees.to_string(),
            "assembly_sequences": g.count_sequences().to_string(),
            "parts": model.parts.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
        });
        if !args.count {
            let motions = hyperarc_motions(&model, g);
            v["graph"] = json!({
                "nodes": (0..g.nodes.len()).map(|i| json!({"id": i, "parts": names(&model, g, i)})).collect::<Vec<_>>(),
                "hyperarcs": g.hyperarcs.iter().enumerate().map(|(k, h)| {
                    let cut: Vec<String> = {
                        let d = crate::relational::Decomposition {
                            model: &model, assembly: &g.nodes[h.parent],
                            moving: &g.nodes[h.children[0]], fixed: &g.nodes[h.children[1]],
                        };
                        d.cut_contacts().iter().map(|&c| model.contacts[c].name.clone()).collect()
                    };
                    json!({
                        "id": k, "parent": h.parent, "children": h.children,
                        "moving": names(&model, g, h.children[0]),
                        "fixed": names(&model, g, h.children[1]),
                        "contacts": cut,
                        "origin": match h.label { Origin::Analysed => "analysed", Origin::Inferred => "inferred" },
                        "motion": motion_json(&motions[k]),
                    })
                }).collect::<Vec<_>>(),
            });
        }
        if args.trees > 0 {
            v["trees"] = Value::Array(
                listed
                    .iter()
                    .take(args.trees)
                    .map(|t| tree_json(&model, g, t))
                    .collect(),
            );
        }
        if args.sequences > 0 {
            v["sequences"] = json!(seqs);
        }
        if let Some((t, d, re)) = &chosen {
            v["chosen"] = json!({
                "criterion": format!("{:?}", args.choose.expect("set")).to_lowercase(),
                "tree": tree_json(&model, g, t), "depth": d, "reorientations": re,
                "sequence": t.linear_orders(1).swap_remove(0),
            });
        }
        outln!("{}", serde_json::to_string_pretty(&v).expect("JSON"));
        return Ok(outcome);
    }
    outln!("model: {}", model.name.as_deref().unwrap_or("(unnamed)"));
    outln!("nodes: {}", g.nodes.len());
    outln!("hyperarcs: {}", g.hyperarcs.len());
    outln!("decompositions analysed: {}", r.analysed);
    if args.prune {
        outln!(
            "decompositions inferred: {} feasible, {} infeasible",
            r.inferred_feasible,
            r.inferred_infeasible
        );
    }
    outln!("assembly trees: {trees}");
    outln!("assembly sequences: {}", g.count_sequences());
    if !args.count {
        for (k, h) in g.hyperarcs.iter().enumerate() {
            outln!(
                "  h{k}: {{{}}} -> {{{}}} + {{{}}}{}",
                names(&model, g, h.parent).join(" "),
                names(&model, g, h.children[0]).join(" "),
                names(&model, g, h.children[1]).join(" "),
                if h.label == Origin::Inferred {
                    "  (inferred)"
                } else {
                    ""
                }
            );
        }
    }
    for (i, t) in listed.iter().take(args.trees).enumerate() {
        outln!("tree {}: {}", i + 1, tree_text(&model, g, t));
    }
    for (i, s) in seqs.iter().enumerate() {
        let ops: Vec<String> = s.iter().map(|&h| op_text(&model, g, h)).collect();
        outln!("sequence {}: {}", i + 1, ops.join("; "));
    }
    if let Some((t, d, re)) = &chosen {
        outln!(
            "chosen ({}): {}  depth {d}, reorientations {re}",
            format!("{:?}", args.choose.expect("set")).to_lowercase(),
            tree_text(&model, g, t)
        );
    }
    Ok(outcome)
}
