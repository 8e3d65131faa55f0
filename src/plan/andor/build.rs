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

/// Why [`and_or_graph`] gave up: a limit, or the NDBG.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AndOrError<E> {
    /// The graph grew beyond its limits.
    Limit(LimitExceeded),
    /// The NDBG's visit of a subassembly failed (a budget stop or an arithmetic limit).
    Ndbg(E),
}

impl<E: std::fmt::Display> std::fmt::Display for AndOrError<E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AndOrError::Limit(l) => write!(f, "{l}"),
            AndOrError::Ndbg(e) => write!(f, "{e}"),
        }
    }
}

impl<E: std::error::Error + 'static> std::error::Error for AndOrError<E> {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            AndOrError::Limit(_) => None,
            AndOrError::Ndbg(e) => Some(e),
        }
    }
}

impl std::error::Error for LimitExceeded {}

impl<E> From<LimitExceeded> for AndOrError<E> {
    fn from(l: LimitExceeded) -> AndOrError<E> {
        AndOrError::Limit(l)
    }
}

/// Builds the AND/OR graph of all disassemblies of `root`.
///
/// # Arguments
///
/// * `ndbg`: the NDBG of the whole assembly, on any motion space.
/// * `root`: the (sub)assembly whose disassemblies are wanted (node 0 of the graph).
/// * `limits`: the largest graph to build ([`AndOrLimits`]).
/// * `progress`: told `(nodes expanded, nodes known)` now and then, and at the end.
///
/// # Returns
///
/// The graph: every subassembly reachable from `root` by splits, each split a hyperarc
/// carrying a cell its moving side moves in ([`CellSplit`]). Its assembly trees
/// ([`AndOrGraph::count_trees`]) are the disassemblies of `root`; none when `root` (or every
/// way down from it) gets stuck.
///
/// # Errors
///
/// [`AndOrError::Limit`] when the graph would exceed `limits`;
/// [`AndOrError::Ndbg`] when the NDBG's visit of a subassembly failed ([`Ndbg::Error`]: a
/// budget stop or an arithmetic limit of [`crate::plan::Infinitesimal`]; the translation
/// NDBGs never fail).
///
/// # Example
///
/// ```
/// use apart::blocking::PartSet;
/// use apart::exact::Exact;
/// use apart::io::read_assembly2;
/// use apart::plan::{AndOrLimits, TranslationNdbg2, and_or_graph};
/// let stack = read_assembly2(r#"{"parts": [
///   {"name": "base", "polygon": [[0,0],[4,0],[4,1],[0,1]]},
///   {"name": "middle", "polygon": [[0,1],[4,1],[4,2],[0,2]]},
///   {"name": "top", "polygon": [[0,2],[4,2],[4,3],[0,3]]}]}"#).unwrap();
/// let ndbg = TranslationNdbg2::<Exact>::new(&stack).unwrap();
/// let g = and_or_graph(&ndbg, &PartSet::full(3), AndOrLimits::default(), &mut |_, _| {})
///     .unwrap();
/// // three splits of the whole stack, each leaving two boxes that separate
/// assert_eq!(g.count_trees(), 3u32.into());
/// ```
///
/// Complexity: one full NDBG visit per subassembly reached.
pub fn and_or_graph<N: Ndbg>(
    ndbg: &N,
    root: &PartSet,
    limits: AndOrLimits,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<AndOrGraph<CellSplit<N::Cell>>, AndOrError<N::Error>> {
    let mut g: AndOrGraph<CellSplit<N::Cell>> = AndOrGraph::new(root.clone());
    let mut next = 0usize;
    while next < g.nodes.len() {
        let sub = g.nodes[next].clone();
        if sub.len() >= 2 {
            let all =
                partition_all(ndbg, &sub, limits.max_splits_per_node).map_err(AndOrError::Ndbg)?;
            if all.truncated {
                return Err(LimitExceeded::Splits(limits.max_splits_per_node).into());
            }
            for split in all.splits {
                let (a, _) = g.node(split.moving.clone());
                let (b, _) = g.node(split.rest.clone());
                g.add_hyperarc(next, [a, b], split);
                if g.nodes.len() > limits.max_nodes {
                    return Err(LimitExceeded::Nodes(limits.max_nodes).into());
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
