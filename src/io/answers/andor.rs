//! The answer of `andor`: the AND/OR graph of a relational model with its counts, listed
//! trees and sequences and a chosen tree, as JSON, text and DOT.

use crate::io::cone::cone_json;
use crate::plan::{AndOrGraph, AssemblyTree};
use crate::relational::{
    Generated, LocalMotion, Model, Origin, fewest_reorientations, hyperarc_motions, reorientations,
};
use num_bigint::BigUint;
use serde_json::{Value, json};
use std::fmt::Write;

/// How an assembly tree is chosen (the values of `apart andor --choose`, with their help).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Criterion {
    /// Fewest operations in sequence (most parallelism): least tree depth.
    Parallel,
    /// Fewest reorientations of the base held in the fixture.
    Reorientations,
}

impl Criterion {
    /// The name printed (`parallel`, `reorientations`).
    pub fn name(self) -> &'static str {
        match self {
            Criterion::Parallel => "parallel",
            Criterion::Reorientations => "reorientations",
        }
    }
}

/// What is asked of the graph beyond its counts (`apart andor`'s flags).
#[derive(Clone, Copy, Debug, Default)]
pub struct Listing {
    /// Counts only (`--count`): no graph listing.
    pub count_only: bool,
    /// Whether decompositions were inferred (`--prune`).
    pub prune: bool,
    /// List up to this many assembly trees (`--trees`).
    pub trees: usize,
    /// List up to this many linear sequences of the first trees (`--sequences`).
    pub sequences: usize,
    /// Choose a tree by this criterion (`--choose`).
    pub choose: Option<Criterion>,
}

/// A tree chosen by a criterion.
pub struct Chosen {
    /// The criterion's name (`parallel`, `reorientations`).
    pub criterion: String,
    /// The tree.
    pub tree: AssemblyTree,
    /// Its depth.
    pub depth: usize,
    /// Its reorientations of the base.
    pub reorientations: u64,
}

/// The AND/OR graph of a relational model and what was asked of it.
pub struct AndorAnswer<'a> {
    /// The model.
    pub model: &'a Model,
    /// The graph and the counts of its generation.
    pub generated: &'a Generated,
    /// Its number of assembly trees.
    pub trees: BigUint,
    /// Counts only (`--count`): no graph listing.
    pub count_only: bool,
    /// Whether decompositions were inferred (`--prune`).
    pub prune: bool,
    /// The trees listed (at most `--trees`; one more may be kept to list sequences).
    pub listed: Vec<AssemblyTree>,
    /// `--trees`.
    pub max_trees: usize,
    /// The linear sequences listed (at most `--sequences`), as hyperarc indices.
    pub sequences: Vec<Vec<usize>>,
    /// `--sequences`.
    pub max_sequences: usize,
    /// The tree chosen by `--choose`.
    pub chosen: Option<Chosen>,
}

fn motion_json(m: &LocalMotion<num_bigint::BigInt>) -> Value {
    match m {
        LocalMotion::Translation(c) => json!({"kind": "translation", "cone": cone_json(c)}),
        LocalMotion::Screw(c) => json!({"kind": "screw", "cone": cone_json(c)}),
        LocalMotion::Jammed(why) => json!({"kind": "none", "reason": why}),
    }
}

impl<'a> AndorAnswer<'a> {
    /// The answer of `listing` on the graph generated from `model`, with `trees` its number of
    /// assembly trees: the trees listed (one at least when sequences are asked for), the
    /// first linear orders of those trees, and the tree chosen.
    pub fn new(
        model: &'a Model,
        generated: &'a Generated,
        trees: BigUint,
        listing: &Listing,
    ) -> AndorAnswer<'a> {
        let g = &generated.graph;
        let listed = g.trees(listing.trees.max(usize::from(listing.sequences > 0)));
        let mut sequences: Vec<Vec<usize>> = Vec::new();
        for t in &listed {
            if sequences.len() >= listing.sequences {
                break;
            }
            sequences.extend(t.linear_orders(listing.sequences - sequences.len()));
        }
        let chosen = listing.choose.and_then(|criterion| {
            let (tree, depth, reorientations) = match criterion {
                Criterion::Parallel => g.min_depth_tree().map(|(t, d)| {
                    let re = reorientations(model, g, &t);
                    (t, d, re)
                })?,
                Criterion::Reorientations => fewest_reorientations(model, g).map(|(t, re)| {
                    let d = t.depth();
                    (t, d, re)
                })?,
            };
            Some(Chosen {
                criterion: criterion.name().to_string(),
                tree,
                depth,
                reorientations,
            })
        });
        AndorAnswer {
            model,
            generated,
            trees,
            count_only: listing.count_only,
            prune: listing.prune,
            listed,
            max_trees: listing.trees,
            sequences,
            max_sequences: listing.sequences,
            chosen,
        }
    }
}

impl AndorAnswer<'_> {
    fn graph(&self) -> &AndOrGraph<Origin> {
        &self.generated.graph
    }

    fn names(&self, node: usize) -> Vec<String> {
        self.model.part_names(self.graph().nodes[node].iter())
    }

    fn tree_json(&self, t: &AssemblyTree) -> Value {
        json!({
            "parts": self.names(t.node),
            "hyperarc": t.hyperarc,
            "children": t.children.iter().map(|c| self.tree_json(c)).collect::<Vec<_>>(),
        })
    }

    fn tree_text(&self, t: &AssemblyTree) -> String {
        if t.children.is_empty() {
            return self.names(t.node).join(" ");
        }
        format!(
            "[{} + {}]",
            self.tree_text(&t.children[0]),
            self.tree_text(&t.children[1])
        )
    }

    fn op_text(&self, h: usize) -> String {
        let a = &self.graph().hyperarcs[h];
        format!(
            "join {{{}}} to {{{}}}",
            self.names(a.children[0]).join(" "),
            self.names(a.children[1]).join(" ")
        )
    }

    /// The answer as JSON.
    pub fn json(&self) -> Value {
        let (model, g, r) = (self.model, self.graph(), self.generated);
        let mut v = json!({
            "nodes": g.nodes.len(),
            "hyperarcs": g.hyperarcs.len(),
            "decompositions_analysed": r.analysed,
            "decompositions_inferred_feasible": r.inferred_feasible,
            "decompositions_inferred_infeasible": r.inferred_infeasible,
            "cut_sets": r.cut_sets(),
            "assembly_trees": self.trees.to_string(),
            "assembly_sequences": g.count_sequences().to_string(),
            "parts": model.parts.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
        });
        if !self.count_only {
            let motions = hyperarc_motions(model, g);
            v["graph"] = json!({
                "nodes": (0..g.nodes.len()).map(|i| json!({"id": i, "parts": self.names(i)})).collect::<Vec<_>>(),
                "hyperarcs": g.hyperarcs.iter().enumerate().map(|(k, h)| {
                    let cut: Vec<String> = {
                        let d = crate::relational::Decomposition {
                            model, assembly: &g.nodes[h.parent],
                            moving: &g.nodes[h.children[0]], fixed: &g.nodes[h.children[1]],
                        };
                        d.cut_contacts().iter().map(|&c| model.contacts[c].name.clone()).collect()
                    };
                    json!({
                        "id": k, "parent": h.parent, "children": h.children,
                        "moving": self.names(h.children[0]),
                        "fixed": self.names(h.children[1]),
                        "contacts": cut,
                        "origin": match h.label { Origin::Analysed => "analysed", Origin::Inferred => "inferred" },
                        "motion": motion_json(&motions[k]),
                    })
                }).collect::<Vec<_>>(),
            });
        }
        if self.max_trees > 0 {
            v["trees"] = Value::Array(
                self.listed
                    .iter()
                    .take(self.max_trees)
                    .map(|t| self.tree_json(t))
                    .collect(),
            );
        }
        if self.max_sequences > 0 {
            v["sequences"] = json!(self.sequences);
        }
        if let Some(c) = &self.chosen {
            v["chosen"] = json!({
                "criterion": c.criterion,
                "tree": self.tree_json(&c.tree), "depth": c.depth, "reorientations": c.reorientations,
                "sequence": c.tree.linear_orders(1).swap_remove(0),
            });
        }
        v
    }

    /// The answer as text.
    pub fn text(&self) -> String {
        let (g, r) = (self.graph(), self.generated);
        let mut s = String::new();
        let _ = writeln!(
            s,
            "model: {}",
            self.model.name.as_deref().unwrap_or("(unnamed)")
        );
        let _ = writeln!(s, "nodes: {}", g.nodes.len());
        let _ = writeln!(s, "hyperarcs: {}", g.hyperarcs.len());
        let _ = writeln!(s, "decompositions analysed: {}", r.analysed);
        if self.prune {
            let _ = writeln!(
                s,
                "decompositions inferred: {} feasible, {} infeasible",
                r.inferred_feasible, r.inferred_infeasible
            );
        }
        let _ = writeln!(s, "assembly trees: {}", self.trees);
        let _ = writeln!(s, "assembly sequences: {}", g.count_sequences());
        if !self.count_only {
            for (k, h) in g.hyperarcs.iter().enumerate() {
                let _ = writeln!(
                    s,
                    "  h{k}: {{{}}} -> {{{}}} + {{{}}}{}",
                    self.names(h.parent).join(" "),
                    self.names(h.children[0]).join(" "),
                    self.names(h.children[1]).join(" "),
                    if h.label == Origin::Inferred {
                        "  (inferred)"
                    } else {
                        ""
                    }
                );
            }
        }
        for (i, t) in self.listed.iter().take(self.max_trees).enumerate() {
            let _ = writeln!(s, "tree {}: {}", i + 1, self.tree_text(t));
        }
        for (i, q) in self.sequences.iter().enumerate() {
            let ops: Vec<String> = q.iter().map(|&h| self.op_text(h)).collect();
            let _ = writeln!(s, "sequence {}: {}", i + 1, ops.join("; "));
        }
        if let Some(c) = &self.chosen {
            let _ = writeln!(
                s,
                "chosen ({}): {}  depth {}, reorientations {}",
                c.criterion,
                self.tree_text(&c.tree),
                c.depth,
                c.reorientations
            );
        }
        s
    }
}

/// The AND/OR graph of a relational model as DOT (hyperarcs inferred by `--prune` labelled
/// `inferred`).
pub fn dot(model: &Model, g: &AndOrGraph<Origin>) -> String {
    let label = |o: &Origin| match o {
        Origin::Analysed => String::new(),
        Origin::Inferred => "inferred".to_string(),
    };
    let name = |i: usize| model.parts[i].name.clone();
    crate::io::dot::and_or_graph(g, &name, &label)
}
