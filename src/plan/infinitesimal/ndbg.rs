//! The infinitesimal planner as a motion space of the generic planner core
//! ([`Ndbg`]): its cells are the witness twists of a covering set found by the search, one
//! per distinct blocking graph (Wilson et al. 1995, Section 6, with the NDBG of Section 3).

use super::search::Mode;
use super::{Cover, CutCone, Infinitesimal, InfinitesimalError, TwistCell};
use crate::blocking::{Dbg, Ndbg, PartSet};
use crate::contact::model::{primitive_bigints, primitive_ints};
use crate::exact::RowKernel;
use num_bigint::BigInt;
use std::collections::HashSet;
use std::ops::ControlFlow;

impl<K: RowKernel> Infinitesimal<K> {
    /// Twists whose blocking graphs (restricted to `sub`) show every locally free
    /// subassembly of `sub`, with those graphs' arcs `(i, j)` (`i` blocked by `j`); `false`
    /// when the node budget ran out (the list is then incomplete). The cells of
    /// [`Ndbg::visit`].
    fn covering_twists(&self, sub: &PartSet) -> Result<(Vec<Cover>, bool), InfinitesimalError> {
        let raw = self.search(sub, Mode::Cover, &self.ndbg_options, &mut |_, _| {})?;
        let mut seen = HashSet::new();
        let mut out = Vec::new();
        for (w, arcs) in raw.witnesses.iter().zip(raw.blocked) {
            if seen.insert(arcs.clone()) {
                out.push((primitive_ints(&self.frame.twist_out(w)), arcs));
            }
        }
        Ok((out, raw.finished))
    }
}

impl<K: RowKernel> Ndbg for Infinitesimal<K> {
    type Cell = TwistCell;
    type FreeSet = CutCone;
    type Motion = Vec<BigInt>;
    /// A budget stop ([`InfinitesimalError::Budget`], within [`Infinitesimal::ndbg_options`])
    /// or an arithmetic limit of the kernel.
    type Error = InfinitesimalError;

    fn part_count(&self) -> usize {
        self.rows.part_count()
    }

    /// The twists collected by the visits so far.
    fn cell_count(&self) -> usize {
        self.covers.borrow().len()
    }

    /// Visits one twist per distinct blocking graph of a covering set found by the search
    /// (`Mode::Cover`). When the search ran out of its node budget the twists it found are
    /// visited, then the visit fails with [`InfinitesimalError::Budget`] unless the visitor
    /// stopped it: a split found in them is real, the absence of one means nothing.
    fn visit(
        &self,
        sub: &PartSet,
        visitor: &mut dyn FnMut(TwistCell, &Dbg) -> ControlFlow<()>,
    ) -> Result<(), InfinitesimalError> {
        if sub.len() < 2 {
            return Ok(());
        }
        let (twists, complete) = self.covering_twists(sub)?;
        let parts = sub.to_vec();
        let mut local = vec![usize::MAX; self.rows.part_count()];
        for (k, &p) in parts.iter().enumerate() {
            local[p] = k;
        }
        for (twist, arcs) in twists {
            let id = {
                let mut c = self.covers.borrow_mut();
                c.push(twist);
                c.len() - 1
            };
            let mut dbg = Dbg::new(parts.clone());
            for (i, j) in arcs {
                dbg.add_arc(local[i], local[j]);
            }
            if visitor(TwistCell(id as u32), &dbg).is_break() {
                return Ok(());
            }
        }
        if complete {
            Ok(())
        } else {
            Err(InfinitesimalError::Budget {
                budget: self.ndbg_options.node_budget,
            })
        }
    }

    fn free_set(&self, moving: &PartSet, rest: &PartSet) -> CutCone {
        let across = self.cut_groups(moving, rest).len();
        match self.witness(moving, rest) {
            Ok(w) => CutCone {
                witness: w,
                across,
                error: None,
            },
            Err(e) => CutCone {
                witness: None,
                across,
                error: Some(e),
            },
        }
    }

    fn free_set_is_empty(&self, free: &CutCone) -> bool {
        free.witness.is_none()
    }

    fn pick_motion(&self, free: &CutCone) -> Option<Vec<BigInt>> {
        free.witness.as_ref().map(|w| w.0.clone())
    }

    fn cell_motion(&self, cell: TwistCell, reversed: bool) -> Vec<BigInt> {
        let t = self
            .covers
            .borrow()
            .get(cell.0 as usize)
            .cloned()
            .unwrap_or_default();
        let t = primitive_bigints(&t);
        if reversed {
            t.iter().map(|x| -x).collect()
        } else {
            t
        }
    }
}
