//! The AND/OR graph of all single-translation disassemblies.
//!
//! Every split of every subassembly reachable from the assembly by splits
//! (Homem de Mello & Sanderson's AND/OR graph, `001` Section 2, built from the
//! NDBG as in `002` Section 3: "partition and disassemble can easily be
//! modified to generate all feasible assembly sequences"). A hyperarc carries
//! a cell its moving side moves in.

use super::graph::AndOrGraph;
use crate::blocking::{Ndbg, PartSet};
use crate::plan::partition::{CellSplit, partition_all};

/// Bounds on the size of a generated AND/OR graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AndOrLimits {
    /// Largest number of nodes (subassemblies) to generate.
    pub max_nodes: usize,
    /// Largest number of splits to enumerate for one subassembly.
    pub max_splits_per_node: usize,
}

impl Default for AndOrLimits {
    fn default() -> AndOrLimits {
        AndOrLimits {
            max_nodes: 200_000,
            max_splits_per_node: 100_000,
        }
    }
}

/// The graph grew beyond its limits.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LimitExceeded {
    /// More than `max_nodes` subassemblies.
    Nodes(usize),
    /// A subassembly with more than `max_splits_per_node` splits.
    Splits(usize),
}

impl std::fmt::Display for LimitExceeded {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LimitExceeded::Nodes(n) => write!(
                f,
                "the AND/OR graph has more than {n} subassemblies (raise --max-nodes)"
            ),
            LimitExceeded::Splits(n) => write!(
                f,
                "a subassembly has more than {n} splits (raise --max-splits)"
            ),
        }
    }
}

/// Builds the AND/OR graph of all disassemblies of `root`; `progress` is told
/// `(nodes expanded, nodes known)`.
///
/// Complexity: one full NDBG visit per subassembly reached.
pub fn and_or_graph<N: Ndbg>(
    ndbg: &N,
    root: &PartSet,
    limits: AndOrLimits,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<AndOrGraph<CellSplit<N::Cell>>, LimitExceeded> {
    let mut g: AndOrGraph<CellSplit<N::Cell>> = AndOrGraph::new(root.clone());
    let mut next = 0usize;
    while next < g.nodes.len() {
        let sub = g.nodes[next].clone();
        if sub.len() >= 2 {
            let all = partition_all(ndbg, &sub, limits.max_splits_per_node);
            if all.truncated {
                return Err(LimitExceeded::Splits(limits.max_splits_per_node));
            }
            for split in all.splits {
                let (a, _) = g.node(split.moving.clone());
                let (b, _) = g.node(split.rest.clone());
                g.add_hyperarc(next, [a, b], split);
                if g.nodes.len() > limits.max_nodes {
                    return Err(LimitExceeded::Nodes(limits.max_nodes));
                }
            }
        }
        next += 1;
        if next.is_multiple_of(64) {
            progress(next, g.nodes.len());
        }
    }
    progress(next, g.nodes.len());
    debug_assert_eq!(g.sanity_check(), Ok(()));
    Ok(g)
}
