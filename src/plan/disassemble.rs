//! Recursive disassembly: a full disassembly tree from repeated partitioning.
//!
//! Latombe, Wilson & Cazals (`002`, Section 3, procedure `disassemble`): apply
//! `partition` to the assembly and, recursively, to the subassemblies it
//! produces, using the NDBG of a subassembly by restriction.
//!
//! Two facts make this greedy procedure complete for translations:
//! - if an assembly has a disassembly tree, so has every subassembly (restrict
//!   each split of the tree to it: removing parts only removes blockings), so
//!   whichever split is taken, the recursion cannot get stuck unless no tree
//!   exists at all;
//! - the DBG of a subassembly at a cell is the induced subgraph: when a cell's
//!   strong components are `C₀, C₁, …` sinks first, `C₀` leaves `S`, then `C₁`
//!   leaves `S ∖ C₀`, and so on, all along the same motion. One visit thus
//!   peels a whole chain of splits; only components of several parts need a
//!   visit of their own.

use super::partition::CellSplit;
use crate::blocking::{Ndbg, PartSet};
use std::ops::ControlFlow;

/// One operation of a disassembly: `moving` leaves `moving ∪ rest`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Step<C> {
    /// The split, with the cell it was found in.
    pub split: CellSplit<C>,
}

/// No split of this subassembly exists: the assembly has no disassembly tree.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Stuck<C> {
    /// The subassembly that cannot be partitioned.
    pub subassembly: PartSet,
    /// The steps found before getting stuck (each valid; they split off what can be split).
    pub steps: Vec<Step<C>>,
}

/// A full disassembly of `root`: steps in disassembly order (each splits a subassembly that
/// an earlier step produced, or `root`), or the subassembly that cannot be split.
///
/// Complexity: one NDBG visit per strong component of several parts met along the way,
/// plus O(parts) steps.
pub fn disassemble<N: Ndbg>(
    ndbg: &N,
    root: &PartSet,
) -> Result<Vec<Step<N::Cell>>, Stuck<N::Cell>> {
    let universe = ndbg.part_count();
    let mut steps = Vec::new();
    let mut stack = vec![root.clone()];
    while let Some(sub) = stack.pop() {
        if sub.len() < 2 {
            continue;
        }
        let mut chain: Option<(N::Cell, Vec<PartSet>)> = None;
        ndbg.visit(&sub, &mut |cell, dbg| {
            if dbg.is_strongly_connected() {
                return ControlFlow::Continue(());
            }
            let parts = dbg.parts();
            let comps = dbg.components();
            let sets = comps
                .members
                .iter()
                .map(|m| PartSet::from_indices(universe, m.iter().map(|&k| parts[k])))
                .collect();
            chain = Some((cell, sets));
            ControlFlow::Break(())
        });
        let Some((cell, comps)) = chain else {
            return Err(Stuck {
                subassembly: sub,
                steps,
            });
        };
        let mut remaining = sub;
        let last = comps.len() - 1;
        let mut later = Vec::new();
        for (k, comp) in comps.into_iter().enumerate() {
            if k < last {
                let split = super::partition::normalise(&remaining, comp.clone(), cell);
                remaining = remaining.difference(&comp);
                steps.push(Step { split });
            }
            if comp.len() > 1 {
                later.push(comp);
            }
        }
        // disassemble the multi-part components in the order they left
        stack.extend(later.into_iter().rev());
    }
    Ok(steps)
}
