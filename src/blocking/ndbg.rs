//! The non-directional blocking graph, abstracted over motion spaces.
//!
//! Wilson & Latombe; Latombe, Wilson & Cazals (`002`, Section 3): the NDBG is
//! the set of cells of a motion space (directions of S¹, S², twists of S⁵ …)
//! with one DBG per cell. Partitioning and sequencing ([`crate::plan`]) are
//! written once against this trait; each motion space implements it.
//!
//! A visit may fail ([`Ndbg::Error`]): a motion space whose cells are found by a bounded
//! search (the witness twists of [`crate::plan::Infinitesimal`]) reports a budget stop or an
//! arithmetic limit as an error, so that a planner never mistakes "stopped" for "no split".
//! Motion spaces whose cells are all known in advance (the translation NDBGs on S¹ and S²,
//! the rays of [`crate::plan::InfinitesimalNdbg`]) use [`std::convert::Infallible`].

use super::{Dbg, PartSet};
use std::fmt::Debug;
use std::ops::ControlFlow;

/// A motion space with its cells and their blocking graphs.
///
/// The key operation is [`Ndbg::visit`]: for a subassembly `sub`, call the visitor on the
/// DBG (restricted to `sub`) of enough cells that every subassembly free in *some* cell of
/// `sub`'s NDBG is free in a visited one. Because blocked sets are open, the DBG of a cell
/// contains the DBGs of the cells in its closure, so implementations may skip every cell
/// whose DBG contains another's (on S¹: visit only the local minima among the critical
/// directions).
pub trait Ndbg {
    /// A cell of the arrangement (a direction, an arc, a ray of twists …).
    type Cell: Copy + Debug + PartialEq;
    /// The exact set of motions along which one side of a split can leave the other.
    type FreeSet: Clone + Debug;
    /// One motion, e.g. a direction.
    type Motion: Clone + Debug;
    /// Why a visit could not show every cell it must (a budget ran out, an arithmetic
    /// limit was met); [`std::convert::Infallible`] when visits cannot fail.
    type Error: std::error::Error;

    /// Number of parts of the assembly.
    fn part_count(&self) -> usize;

    /// Number of cells of the whole arrangement.
    fn cell_count(&self) -> usize;

    /// Visits sufficient cells of the NDBG restricted to `sub` (see the trait docs). The DBG
    /// passed has one local node per part of `sub`, in increasing global order
    /// ([`Dbg::parts`] maps back). The visitor returns `Break` to stop.
    ///
    /// Errors: the visit could not reach every cell it must ([`Ndbg::Error`]). The cells
    /// visited before the error are real cells, with their true DBGs, so whatever the visitor
    /// found in them holds; only the absence of a finding means nothing. A visit stopped by
    /// the visitor (`Break`) returns `Ok`.
    fn visit(
        &self,
        sub: &PartSet,
        visitor: &mut dyn FnMut(Self::Cell, &Dbg) -> ControlFlow<()>,
    ) -> Result<(), Self::Error>;

    /// The exact set of motions along which `moving` translates away from `rest`
    /// (the other parts of the assembly are ignored).
    fn free_set(&self, moving: &PartSet, rest: &PartSet) -> Self::FreeSet;

    /// The free sets of several splits `(moving, rest)`, in order: element `k` is
    /// `free_set(splits[k].0, splits[k].1)`. `progress(k, splits.len())` is called before
    /// split `k`. Motion spaces may share work between consecutive splits (on S¹: the
    /// coverage of the circle, updated by the parts that changed sides); the default calls
    /// [`Ndbg::free_set`] on each.
    fn free_sets(
        &self,
        splits: &[(&PartSet, &PartSet)],
        progress: &mut dyn FnMut(usize, usize),
    ) -> Vec<Self::FreeSet> {
        (splits.iter().enumerate())
            .map(|(k, (moving, rest))| {
                progress(k, splits.len());
                self.free_set(moving, rest)
            })
            .collect()
    }

    /// Whether a free set is empty.
    fn free_set_is_empty(&self, free: &Self::FreeSet) -> bool;

    /// A representative motion of a nonempty free set (implementations prefer simple ones:
    /// axis directions when free).
    fn pick_motion(&self, free: &Self::FreeSet) -> Option<Self::Motion>;

    /// A motion of a cell, reversed when `reversed` (the other side moves).
    fn cell_motion(&self, cell: Self::Cell, reversed: bool) -> Self::Motion;
}
