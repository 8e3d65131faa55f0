//! The sweep of a subassembly's DBG around S¹: one DBG, updated from cell to cell.
//!
//! Latombe, Wilson & Cazals (`002`, Section 3): the DBGs of two adjacent cells of the
//! NDBG differ only by the arcs whose blocked sets start or end between them, so all the
//! DBGs along the circle cost one scan. The events of the arcs between parts of the
//! subassembly are grouped by critical direction once (a counting sort on the direction
//! indices when there are many, a comparison sort of the few otherwise: never the
//! directions themselves, which the arrangement sorted once); the sweep then keeps, per
//! ordered pair of parts, how many of its arcs cover the current cell and flips the DBG's
//! arc when that count leaves or reaches zero.
//!
//! Complexity: O(a + k) for the `a` arcs between parts of a subassembly of `m` parts and
//! the `k` critical directions when `a log a ≥ 2k`, O(a log a) otherwise; O(m²) for the
//! first cell's DBG; O(1) per event.

use super::TranslationNdbg2;
use crate::blocking::{Dbg, PartSet};
use crate::exact::Kernel;

/// The state of a sweep of a subassembly: the DBG of the current cell and the coverage
/// counts it is read from, with the events still to come.
pub(super) struct Sweep {
    /// The DBG of the current cell (local nodes: the parts of the subassembly in order).
    pub dbg: Dbg,
    /// Per ordered pair `(li, lj)` of local nodes, at `li << shift | lj`: how many of its
    /// blocked arcs cover the current cell.
    counts: Vec<u32>,
    shift: u32,
    /// Events `(key, pair)` grouped by key, increasing: key `2t` is an arc ending at
    /// direction `t` (it stops covering the cells after `t`), `2t + 1` an arc starting there;
    /// `pair` indexes `counts`.
    pub events: Vec<(u32, u32)>,
}

impl Sweep {
    /// The pair of local nodes of a `pair` index.
    #[inline]
    fn nodes(&self, pair: u32) -> (usize, usize) {
        (
            (pair >> self.shift) as usize,
            (pair & ((1 << self.shift) - 1)) as usize,
        )
    }

    /// An arc of the pair stops covering the cell; returns whether the DBG lost the arc.
    #[inline]
    pub fn leave(&mut self, pair: u32) -> bool {
        let c = &mut self.counts[pair as usize];
        *c -= 1;
        if *c == 0 {
            let (i, j) = self.nodes(pair);
            self.dbg.remove_arc(i, j);
            true
        } else {
            false
        }
    }

    /// An arc of the pair starts covering the cell; returns whether the DBG gained the arc.
    #[inline]
    pub fn enter(&mut self, pair: u32) -> bool {
        let c = &mut self.counts[pair as usize];
        *c += 1;
        if *c == 1 {
            let (i, j) = self.nodes(pair);
            self.dbg.add_arc(i, j);
            true
        } else {
            false
        }
    }

    /// Whether the pair has no arc covering the current cell (an arc starting now adds it).
    #[inline]
    pub fn absent(&self, pair: u32) -> bool {
        self.counts[pair as usize] == 0
    }
}

impl<K: Kernel> TranslationNdbg2<K> {
    /// The sweep of `sub` positioned on the open cell before direction 0 (the cell after the
    /// last direction), with its events grouped by direction.
    pub(super) fn sweep(&self, sub: &PartSet) -> Sweep {
        let n = self.n;
        let parts = sub.to_vec();
        let m = parts.len();
        let shift = usize::BITS - m.saturating_sub(1).leading_zeros();
        let mut local = vec![u32::MAX; n];
        for (k, &p) in parts.iter().enumerate() {
            local[p] = k as u32;
        }
        let mut sweep = Sweep {
            dbg: Dbg::new(parts),
            counts: vec![0u32; m << shift],
            shift,
            events: Vec::new(),
        };
        let mut events = Vec::new();
        for i in sub.iter() {
            let li = local[i] << shift;
            let base = (i * n) as u32;
            for arc in &self.arrangement.arcs[self.row_start[i]..self.row_start[i + 1]] {
                let lj = local[(arc.label - base) as usize];
                if lj == u32::MAX {
                    continue;
                }
                let pair = li | lj;
                events.push((2 * arc.to, pair));
                events.push((2 * arc.from + 1, pair));
                if arc.from > arc.to {
                    sweep.enter(pair);
                }
            }
        }
        for &(i, j) in &self.full {
            let (li, lj) = (local[i as usize], local[j as usize]);
            if li != u32::MAX && lj != u32::MAX {
                sweep.enter(li << shift | lj);
            }
        }
        let keys = 2 * self.arrangement.directions.len();
        sweep.events = group_by_key(events, keys);
        sweep
    }
}

/// The events in increasing key order (the order within a key is unspecified): a counting
/// sort on the `keys` possible keys when the events are many, a comparison sort otherwise.
fn group_by_key(events: Vec<(u32, u32)>, keys: usize) -> Vec<(u32, u32)> {
    let a = events.len();
    let log = (usize::BITS - a.leading_zeros()) as usize;
    if a * log < 2 * keys {
        let mut events = events;
        events.sort_unstable_by_key(|e| e.0);
        return events;
    }
    let mut start = vec![0u32; keys + 1];
    for e in &events {
        start[e.0 as usize + 1] += 1;
    }
    for k in 0..keys {
        start[k + 1] += start[k];
    }
    let mut out = vec![(0u32, 0u32); a];
    for e in events {
        let slot = &mut start[e.0 as usize];
        out[*slot as usize] = e;
        *slot += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::group_by_key;

    #[test]
    fn both_groupings_order_the_keys() {
        let mut seed = 7u64;
        for a in [0usize, 1, 5, 40, 3000] {
            let keys = 64;
            let events: Vec<(u32, u32)> = (0..a)
                .map(|k| {
                    seed = seed
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    ((seed >> 33) as u32 % keys as u32, k as u32)
                })
                .collect();
            let grouped = group_by_key(events.clone(), keys);
            assert!(grouped.windows(2).all(|w| w[0].0 <= w[1].0));
            let (mut x, mut y) = (events, grouped);
            x.sort_unstable();
            y.sort_unstable();
            assert_eq!(x, y, "{a} events");
        }
    }
}
