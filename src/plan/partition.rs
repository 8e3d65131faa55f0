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
/// # Arguments
///
/// * `ndbg`: the NDBG of the whole assembly, on any motion space (S¹, S², the witness twists
///   or the rays of S⁵).
/// * `sub`: the subassembly to split (its NDBG is `ndbg` restricted to it); a set of fewer
///   than two parts has no split.
///
/// # Returns
///
/// `Ok(Some(split))` with a cell the split moves in (`moving` is the side without the first
/// part of `sub`, see [`CellSplit`]); `Ok(None)` when no split exists: every cell's DBG
/// restricted to `sub` is strongly connected.
///
/// # Errors
///
/// The NDBG's visit failed before a split was found ([`Ndbg::Error`]: for
/// [`crate::plan::Infinitesimal`], [`crate::plan::InfinitesimalError::Budget`] when the search
/// ran out of its node budget, or an arithmetic limit of the kernel), so whether a split
/// exists is not known. The translation NDBGs never fail (their error type is
/// [`std::convert::Infallible`]). A split found in the cells visited before a budget stop is
/// real and is returned.
///
/// # Example
///
/// ```
/// use apart::blocking::PartSet;
/// use apart::exact::Exact;
/// use apart::io::read_assembly2;
/// use apart::plan::{TranslationNdbg2, partition_one};
/// // a box resting on a base: it leaves upwards (and along the free horizontal directions)
/// let asm = read_assembly2(r#"{"parts": [
///   {"name": "base", "polygon": [[0,0],[4,0],[4,1],[0,1]]},
///   {"name": "box", "polygon": [[1,1],[3,1],[3,2],[1,2]]}]}"#).unwrap();
/// let ndbg = TranslationNdbg2::<Exact>::new(&asm).unwrap();
/// let Ok(split) = partition_one(&ndbg, &PartSet::full(2));
/// let split = split.expect("the box lifts off");
/// assert_eq!(split.moving.to_vec(), vec![1]);
/// assert_eq!(split.rest.to_vec(), vec![0]);
/// ```
///
/// Complexity: one visit of the NDBG of `sub`, stopping early.
pub fn partition_one<N: Ndbg>(
    ndbg: &N,
    sub: &PartSet,
) -> Result<Option<CellSplit<N::Cell>>, N::Error> {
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
    })?;
    Ok(found)
}

/// All splits of `sub` (up to `cap` distinct ones), with a cell each.
///
/// # Arguments
///
/// * `ndbg`: the NDBG of the whole assembly, on any motion space.
/// * `sub`: the subassembly to split.
/// * `cap`: list at most this many distinct splits (`usize::MAX`: all of them; there may be
///   exponentially many).
///
/// # Returns
///
/// `Ok(all)` with every split of `sub` (each unordered pair `{moving, rest}` once, with one
/// cell it moves in, in the order found), or the first `cap` of them with
/// [`AllSplits::truncated`] set; `all.splits` is empty when `sub` has no split.
///
/// # Errors
///
/// The NDBG's visit failed ([`Ndbg::Error`]: a budget stop or an arithmetic limit of
/// [`crate::plan::Infinitesimal`]), so the list would be incomplete; the translation NDBGs
/// never fail.
///
/// # Example
///
/// ```
/// use apart::blocking::PartSet;
/// use apart::exact::Exact;
/// use apart::io::read_assembly2;
/// use apart::plan::{TranslationNdbg2, partition_all};
/// // a stack of three boxes: the top leaves upwards, and so do the top two together; the
/// // middle box slides out along exactly +x or -x
/// let asm = read_assembly2(r#"{"parts": [
///   {"name": "base", "polygon": [[0,0],[4,0],[4,1],[0,1]]},
///   {"name": "middle", "polygon": [[0,1],[4,1],[4,2],[0,2]]},
///   {"name": "top", "polygon": [[0,2],[4,2],[4,3],[0,3]]}]}"#).unwrap();
/// let ndbg = TranslationNdbg2::<Exact>::new(&asm).unwrap();
/// let Ok(all) = partition_all(&ndbg, &PartSet::full(3), usize::MAX);
/// let mut moving: Vec<Vec<usize>> = all.splits.iter().map(|s| s.moving.to_vec()).collect();
/// moving.sort();
/// assert_eq!(moving, vec![vec![1], vec![1, 2], vec![2]]);
/// assert!(!all.truncated);
/// ```
///
/// Complexity: one full visit of the NDBG of `sub`, plus the free subassemblies of every
/// visited cell that is not strongly connected.
pub fn partition_all<N: Ndbg>(
    ndbg: &N,
    sub: &PartSet,
    cap: usize,
) -> Result<AllSplits<N::Cell>, N::Error> {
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
    })?;
    Ok(out)
}
