//! Partitioning: one split, or all splits, of a (sub)assembly.
//!
//! Latombe, Wilson & Cazals (`002`, Section 3, procedure `partition`): scan the
//! cells of the NDBG of `S`; a cell whose DBG is not strongly connected gives
//! a split. All splits are the free subassemblies of every cell's DBG (every
//! successor-closed union of strong components, not only the sinks), each
//! split listed once whatever the cells it moves in.
//!
//! A split `{M, S ∖ M}` is reported with `moving` the side that does not
//! contain the first (lowest-index) part of `S`; when the free side found in a
//! cell is the other one, the motion is reversed.

use crate::blocking::{FreeSubassemblies, Ndbg, PartSet};
use std::collections::HashSet;
use std::ops::ControlFlow;

/// A split found in a cell.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CellSplit<C> {
    /// The side that moves (never contains the subassembly's first part).
    pub moving: PartSet,
    /// The other side.
    pub rest: PartSet,
    /// A cell in which the free side moves.
    pub cell: C,
    /// Whether `moving` moves by the reverse of the cell's motion (the free side was `rest`).
    pub reversed: bool,
}

/// All splits of a subassembly.
#[derive(Clone, Debug)]
pub struct AllSplits<C> {
    /// Distinct splits, in the order found.
    pub splits: Vec<CellSplit<C>>,
    /// Whether the cap stopped the enumeration (more splits exist).
    pub truncated: bool,
    /// Cells visited.
    pub cells_visited: usize,
    /// Visited cells whose DBG is not strongly connected.
    pub free_cells: usize,
    /// When truncated: the exact number of free subassemblies of the cell where the cap was
    /// hit (the splits number at least half of it, a free side and its complement being
    /// possibly both free in one cell); `None` if counting ran out of its budget (counting
    /// down-sets of a DAG is #P-complete in general).
    pub count_at_cap: Option<num_bigint::BigUint>,
}

/// The split of `sub` whose free side is `free_side`, with the moving convention of every
/// planner: `moving` is the side without the first part of `sub` (`reversed` when that is
/// the complement of the free side).
pub(super) fn normalise<C: Copy>(sub: &PartSet, free_side: PartSet, cell: C) -> CellSplit<C> {
    let first = sub.first().expect("nonempty subassembly");
    let other = sub.difference(&free_side);
    if free_side.contains(first) {
        CellSplit {
            moving: other,
            rest: free_side,
            cell,
            reversed: true,
        }
    } else {
        CellSplit {
            moving: free_side,
            rest: other,
            cell,
            reversed: false,
        }
    }
}

/// One split of `sub`, if any: the first visited cell whose DBG is not strongly connected,
/// and a sink component of it.
///
/// Complexity: one visit of the NDBG of `sub`, stopping early.
pub fn partition_one<N: Ndbg>(ndbg: &N, sub: &PartSet) -> Option<CellSplit<N::Cell>> {
    let mut found = None;
    ndbg.visit(sub, &mut |cell, dbg| {
        if dbg.is_strongly_connected() {
            return ControlFlow::Continue(());
        }
        let comps = dbg.components();
        let parts = dbg.parts();
        let free = PartSet::from_indices(
            ndbg.part_count(),
            comps.members[0].iter().map(|&k| parts[k]),
        );
        found = Some(normalise(sub, free, cell));
        ControlFlow::Break(())
    });
    found
}

/// All splits of `sub` (up to `cap` distinct ones), with a cell each.
///
/// Complexity: one full visit of the NDBG of `sub`, plus the free subassemblies of every
/// visited cell that is not strongly connected.
pub fn partition_all<N: Ndbg>(ndbg: &N, sub: &PartSet, cap: usize) -> AllSplits<N::Cell> {
    let mut seen: HashSet<PartSet> = HashSet::new();
    let mut out = AllSplits {
        splits: Vec::new(),
        truncated: false,
        cells_visited: 0,
        free_cells: 0,
        count_at_cap: None,
    };
    let universe = ndbg.part_count();
    ndbg.visit(sub, &mut |cell, dbg| {
        out.cells_visited += 1;
        if dbg.is_strongly_connected() {
            return ControlFlow::Continue(());
        }
        out.free_cells += 1;
        let parts = dbg.parts();
        let comps = dbg.components();
        for set in FreeSubassemblies::new(&comps) {
            let free = PartSet::from_indices(universe, set.iter().map(|&k| parts[k]));
            let split = normalise(sub, free, cell);
            if seen.contains(&split.moving) {
                continue;
            }
            if out.splits.len() == cap {
                out.truncated = true;
                out.count_at_cap = crate::blocking::count_free_subassemblies(&comps, 1 << 20);
                return ControlFlow::Break(());
            }
            seen.insert(split.moving.clone());
            out.splits.push(split);
        }
        ControlFlow::Continue(())
    });
    out
}
