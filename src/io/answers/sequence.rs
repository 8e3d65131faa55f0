//! The answer of `sequence`: a disassembly by single translations (or where it got stuck)
//! and, with `--count`, the AND/OR graph's number of assembly trees; as JSON (`sequence`,
//! `steps` with `moving`, `rest`, `direction`, `kernel`, `exact`, `stuck`, `assembly_trees`,
//! `and_or_graph`), as text, and as DOT (the disassembly tree, or the AND/OR graph).

use super::{Describe, Kernel, names_of, names_text};
use crate::blocking::PartSet;
use crate::experiments::Progress;
use crate::plan::{AndOrError, AndOrGraph, AndOrLimits, CellSplit, and_or_graph, disassemble};
use serde_json::{Value, json};
use std::fmt::Write;

/// A disassembly sequence, and optionally the AND/OR graph of all of them.
pub struct SequenceAnswer<'a, N: Describe> {
    /// The NDBG the steps were found in.
    pub ndbg: &'a N,
    /// Part names.
    pub names: &'a [String],
    /// The whole assembly.
    pub root: PartSet,
    /// The steps in disassembly order, each with the motion it is printed with.
    pub steps: Vec<(CellSplit<N::Cell>, N::Motion)>,
    /// The subassembly that could not be split, if any.
    pub stuck: Option<PartSet>,
    /// With `--count`: the AND/OR graph.
    pub graph: Option<AndOrGraph<CellSplit<N::Cell>>>,
    /// The kernel the answer was computed on.
    pub kernel: Kernel<'a>,
}

impl<'a, N: Describe> SequenceAnswer<'a, N> {
    /// A disassembly of the whole assembly ([`disassemble`]), each step with the motion it is
    /// printed with, and with `count = Some(limits)` the AND/OR graph of all disassemblies
    /// ([`and_or_graph`], followed by `progress`).
    pub fn find(
        ndbg: &'a N,
        names: &'a [String],
        count: Option<AndOrLimits>,
        kernel: Kernel<'a>,
        progress: &mut dyn Progress,
    ) -> Result<SequenceAnswer<'a, N>, AndOrError<N::Error>> {
        let root = PartSet::full(names.len());
        let (steps, stuck) = match disassemble(ndbg, &root).map_err(AndOrError::Ndbg)? {
            Ok(s) => (s, None),
            Err(e) => (e.steps, Some(e.subassembly)),
        };
        let steps = (steps.into_iter())
            .map(|st| {
                let s = st.split;
                let free = ndbg.free_set(&s.moving, &s.rest);
                let d = (ndbg.pick_motion(&free))
                    .unwrap_or_else(|| ndbg.cell_motion(s.cell, s.reversed));
                (s, d)
            })
            .collect();
        let mut graph = None;
        if let Some(limits) = count {
            progress.stage("AND/OR graph");
            let g = and_or_graph(ndbg, &root, limits, &mut |d, t| progress.update(d, t))?;
            progress.finish();
            graph = Some(g);
        }
        Ok(SequenceAnswer {
            ndbg,
            names,
            root,
            steps,
            stuck,
            graph,
            kernel,
        })
    }
}

impl<N: Describe> SequenceAnswer<'_, N> {
    /// Whether a full disassembly was found.
    pub fn yes(&self) -> bool {
        self.stuck.is_none()
    }

    /// The answer as JSON.
    pub fn json(&self) -> Value {
        let names = self.names;
        let steps: Vec<Value> = self
            .steps
            .iter()
            .map(|(s, d)| {
                json!({"moving": names_of(names, &s.moving), "rest": names_of(names, &s.rest), "direction": self.ndbg.motion_json(d)})
            })
            .collect();
        let mut out = json!({"sequence": self.yes(), "steps": steps, "kernel": self.kernel.name, "exact": self.kernel.exact});
        if let Some(s) = &self.stuck {
            out["stuck"] = json!(names_of(names, s));
        }
        if let Some(g) = &self.graph {
            out["assembly_trees"] = Value::String(g.count_trees().to_string());
            out["and_or_graph"] = json!({"nodes": g.nodes.len(), "hyperarcs": g.hyperarcs.len()});
        }
        out
    }

    /// The answer as text.
    pub fn text(&self) -> String {
        let (names, label) = (self.names, self.kernel.label);
        let mut text = String::new();
        for (k, (s, d)) in self.steps.iter().enumerate() {
            let _ = writeln!(
                text,
                "{:>4}. {{{}}} leaves {{{}}} along {}",
                k + 1,
                names_text(names, &s.moving),
                names_text(names, &s.rest),
                self.ndbg.motion_text(d)
            );
        }
        if let Some(s) = &self.stuck {
            let _ = writeln!(
                text,
                "no disassembly by single translations: {{{}}} cannot be split ({label} kernel)",
                names_text(names, s)
            );
        } else {
            let _ = writeln!(
                text,
                "full disassembly in {} steps ({label} kernel)",
                self.steps.len()
            );
        }
        if let Some(g) = &self.graph {
            let _ = writeln!(
                text,
                "assembly trees: {} (AND/OR graph: {} nodes, {} hyperarcs)",
                g.count_trees(),
                g.nodes.len(),
                g.hyperarcs.len()
            );
        }
        text
    }

    /// The answer as Graphviz DOT: the AND/OR graph when counted, else the disassembly tree.
    pub fn dot(&self) -> String {
        let names = self.names;
        let name = |i: usize| names[i].clone();
        if let Some(g) = &self.graph {
            return crate::io::dot::and_or_graph(g, &name, &|s| {
                self.ndbg
                    .motion_text(&self.ndbg.cell_motion(s.cell, s.reversed))
            });
        }
        let steps: Vec<(PartSet, PartSet, String)> = self
            .steps
            .iter()
            .map(|(s, d)| (s.moving.clone(), s.rest.clone(), self.ndbg.motion_text(d)))
            .collect();
        crate::io::dot::disassembly_tree(&self.root, &steps, &name)
    }
}
