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

/// What [`disassemble`] found: the steps of a full disassembly, or where it got stuck.
pub type Disassembly<C> = Result<Vec<Step<C>>, Stuck<C>>;

/// A full disassembly of `root`: steps in disassembly order (each splits a subassembly that
/// an earlier step produced, or `root`), or the subassembly that cannot be split.
///
/// # Arguments
///
/// * `ndbg`: the NDBG of the whole assembly, on any motion space.
/// * `root`: the (sub)assembly to take apart.
///
/// # Returns
///
/// `Ok(Ok(steps))`: a full disassembly, in order (the multi-part subassemblies a step
/// produces are taken apart in the order they left); `Ok(Err(stuck))`: a subassembly with no
/// split, [`Stuck::subassembly`], with the valid steps found before. For translations
/// `Ok(Err(_))` means that `root` has no disassembly tree at all (see the module docs).
///
/// # Errors
///
/// The NDBG's visit of some subassembly failed before a split of it was found
/// ([`Ndbg::Error`]: a budget stop or an arithmetic limit of
/// [`crate::plan::Infinitesimal`]): neither a disassembly nor a stuck subassembly is known.
/// The translation NDBGs never fail.
///
/// # Example
///
/// ```
/// use apart::blocking::PartSet;
/// use apart::exact::Exact;
/// use apart::io::read_assembly2;
/// use apart::plan::{TranslationNdbg2, disassemble};
/// let stack = read_assembly2(r#"{"parts": [
///   {"name": "base", "polygon": [[0,0],[4,0],[4,1],[0,1]]},
///   {"name": "middle", "polygon": [[0,1],[4,1],[4,2],[0,2]]},
///   {"name": "top", "polygon": [[0,2],[4,2],[4,3],[0,3]]}]}"#).unwrap();
/// let ndbg = TranslationNdbg2::<Exact>::new(&stack).unwrap();
/// let Ok(found) = disassemble(&ndbg, &PartSet::full(3));
/// let steps = found.expect("a stack comes apart");
/// assert_eq!(steps.len(), 2);
/// // a tee caught in a cage: no split at all
/// let cage = read_assembly2(r#"{"parts": [
///   {"name": "cage", "polygon": [[0,0],[6,0],[6,6],[4,6],[4,5],[5,5],[5,1],[1,1],[1,5],[2,5],[2,6],[0,6]]},
///   {"name": "tee", "polygon": [[1,1],[5,1],[5,2],[4,2],[4,7],[2,7],[2,2],[1,2]]}]}"#).unwrap();
/// let ndbg = TranslationNdbg2::<Exact>::new(&cage).unwrap();
/// let Ok(found) = disassemble(&ndbg, &PartSet::full(2));
/// assert_eq!(found.unwrap_err().subassembly, PartSet::full(2));
/// ```
///
/// Complexity: one NDBG visit per strong component of several parts met along the way,
/// plus O(parts) steps.
pub fn disassemble<N: Ndbg>(ndbg: &N, root: &PartSet) -> Result<Disassembly<N::Cell>, N::Error> {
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
        })?;
        let Some((cell, comps)) = chain else {
            return Ok(Err(Stuck {
                subassembly: sub,
                steps,
            }));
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
    Ok(Ok(steps))
}
