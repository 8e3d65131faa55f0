//! The NDBG of a planar assembly for single translations to infinity.
//!
//! Wilson et al. (`000`, Section 5) and Latombe, Wilson & Cazals (`002`,
//! Section 3): for every ordered pair of parts `(i, j)` and every pair of their
//! convex pieces, the blocked arc of `i`'s piece among `j`'s
//! ([`crate::geom2::blocked_arc`] of the Minkowski difference); the arcs of
//! `(j, i)` are the antipodal ones. All arc endpoints are sorted exactly on S¹, once
//! ([`S1Arrangement::symmetric`]: the antipodes' order follows from the arcs' own);
//! the arcs are then kept by row (the moving part) and by column (the fixed part),
//! both counting sorts on the labels.
//!
//! Only some cells are handed to the planners: the DBG of a critical direction
//! is contained in the DBGs of the two open arcs beside it (blocked arcs are
//! open), so every free subassembly of a cell is free at a direction where the
//! DBG is a local minimum. The sweep (`sweep.rs`) carries one DBG around the circle,
//! updated by O(1) bit flips per arc endpoint (`002` §3: adjacent cells' DBGs differ by
//! a few arcs), and visits a direction only when the DBG has shrunk since the last
//! growth and is about to grow (each minimal plateau once). Subassemblies are handled by
//! restriction: only arcs between their own parts take part. The free directions of a
//! split (`cover.rs`) are the cells no arc between its sides covers.
//!
//! Complexity: O(N² q²) blocked arcs for N parts of at most q convex pieces,
//! sorted once in O(A log A); each visit of a subassembly with `a` relevant arcs
//! costs O(a + k) for `k` critical directions (O(a log a) when `a` is small) plus
//! O(m²/64) per strong-connectivity test of an m-part DBG.

mod cover;
mod sweep;

use crate::arrangement::{IndexArc, S1Arrangement, in_closed_arc};
use crate::blocking::{Dbg, Ndbg, PartSet};
use crate::exact::{Kernel, KernelError};
use crate::geom2::{Assembly2, Blocked, OpenArc, blocked_arc, minkowski_difference};
use num_bigint::BigInt;
use num_rational::BigRational;
use std::convert::Infallible;
use std::ops::ControlFlow;

/// A cell visited on S¹.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum S1Cell {
    /// The critical direction of this index.
    Direction(u32),
    /// The whole circle (a subassembly without critical directions: every pair blocked everywhere).
    Circle,
}

/// The exact set of directions along which a split separates: closed arcs and isolated
/// directions, as indices of critical directions, counter-clockwise.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct S1FreeSet {
    /// Closed arcs `(from, to)` running counter-clockwise; `from == to` is a single direction.
    pub runs: Vec<(u32, u32)>,
    /// Every direction is free (only when no arc lies between the two sides).
    pub circle: bool,
}

impl S1FreeSet {
    /// No direction.
    pub const EMPTY: S1FreeSet = S1FreeSet {
        runs: Vec::new(),
        circle: false,
    };
    /// Every direction.
    pub const CIRCLE: S1FreeSet = S1FreeSet {
        runs: Vec::new(),
        circle: true,
    };
}

/// One exact direction of the output: a free point or a closed free arc.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FreeDirections {
    /// A single free direction (e.g. a tight slot).
    At([BigInt; 2]),
    /// A closed arc, counter-clockwise from `from` to `to`.
    Arc {
        /// Start direction (included).
        from: [BigInt; 2],
        /// End direction (included).
        to: [BigInt; 2],
    },
    /// Every direction.
    Circle,
}

/// The translational NDBG of a planar assembly in kernel `K`.
#[derive(Clone, Debug)]
pub struct TranslationNdbg2<K: Kernel> {
    n: usize,
    /// The arrangement of all blocked arcs; arc labels are ordered pairs `i·n + j`
    /// (`i` moving, `j` fixed), and arcs are sorted by label.
    pub arrangement: S1Arrangement<K>,
    /// The arcs of part `i` moving are `arrangement.arcs[row_start[i]..row_start[i + 1]]`.
    row_start: Vec<usize>,
    /// The arcs by fixed part, then moving part, as (index into `arrangement.arcs`, moving
    /// part): those of part `j` fixed are `column[column_start[j]..column_start[j + 1]]`.
    column: Vec<(u32, u32)>,
    column_start: Vec<usize>,
    full: Vec<(u32, u32)>,
    /// Number of convex-piece pairs examined.
    pub piece_pairs: usize,
}

impl<K: Kernel> TranslationNdbg2<K> {
    /// Builds the NDBG of an assembly.
    pub fn new(asm: &Assembly2) -> Result<TranslationNdbg2<K>, KernelError> {
        Self::with_progress(asm, &mut |_, _| {})
    }

    /// Builds the NDBG, reporting `(pairs done, pairs)` of parts as it goes.
    pub fn with_progress(
        asm: &Assembly2,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<TranslationNdbg2<K>, KernelError> {
        let pieces = asm.pieces_in::<K>()?;
        let n = pieces.len();
        let total = n * (n - 1) / 2;
        assert!(
            n <= 1 << 16,
            "arc labels i·n + j are u32: at most 65,536 parts"
        );
        let mut arcs: Vec<(u32, u32, OpenArc<K::Coord>)> = Vec::with_capacity(total);
        let mut full = Vec::new();
        let mut piece_pairs = 0usize;
        let mut done = 0usize;
        for i in 0..n {
            for j in i + 1..n {
                let mut is_full = false;
                for pa in &pieces[i] {
                    for pb in &pieces[j] {
                        piece_pairs += 1;
                        match blocked_arc::<K>(&minkowski_difference::<K>(pb, pa)).1 {
                            Blocked::Arc(a) => {
                                arcs.push(((i * n + j) as u32, (j * n + i) as u32, a))
                            }
                            Blocked::Full => is_full = true,
                        }
                    }
                }
                if is_full {
                    full.push((i as u32, j as u32));
                    full.push((j as u32, i as u32));
                }
                done += 1;
                if done.is_multiple_of(4096) {
                    progress(done, total);
                }
            }
        }
        progress(total, total);
        let mut arrangement = S1Arrangement::<K>::symmetric(arcs);
        // by row, stably: the pairs are listed by (i, j), so within row i the arcs of the
        // pairs (i, j < i) (antipodes) come before those of (i, j > i), each by j
        let (order, row_start) = counting_order(&arrangement.arcs, n, |a| a.label as usize / n);
        arrangement.arcs = order
            .iter()
            .map(|&x| arrangement.arcs[x as usize])
            .collect();
        debug_assert!(
            arrangement
                .arcs
                .windows(2)
                .all(|w| w[0].label <= w[1].label)
        );
        let (column, column_start) = counting_order(&arrangement.arcs, n, |a| a.label as usize % n);
        let column = (column.into_iter())
            .map(|x| (x, arrangement.arcs[x as usize].label / n as u32))
            .collect();
        Ok(TranslationNdbg2 {
            n,
            arrangement,
            row_start,
            column,
            column_start,
            full,
            piece_pairs,
        })
    }

    /// The critical directions, counter-clockwise.
    pub fn directions(&self) -> &[[K::Coord; 2]] {
        &self.arrangement.directions
    }

    /// Ordered pairs `(i, j)` blocked in every direction (never for a valid assembly in an
    /// exact kernel; a float kernel may see overlaps that are not there).
    pub fn full_pairs(&self) -> &[(u32, u32)] {
        &self.full
    }

    /// The exact free directions of a free set, as primitive integer vectors.
    pub fn describe(&self, free: &S1FreeSet) -> Vec<FreeDirections> {
        if free.circle {
            return vec![FreeDirections::Circle];
        }
        let d = |t: u32| K::primitive_direction(&self.arrangement.directions[t as usize]);
        free.runs
            .iter()
            .map(|&(a, b)| {
                if a == b {
                    FreeDirections::At(d(a))
                } else {
                    FreeDirections::Arc {
                        from: d(a),
                        to: d(b),
                    }
                }
            })
            .collect()
    }

    /// Whether the DBG of the whole assembly is strongly connected on each cell
    /// `0..cell_count()` (cell `2t` = direction `t`, `2t + 1` = the open arc after it).
    pub fn cell_blocked(&self) -> Vec<bool> {
        let k = self.arrangement.directions.len();
        let mut sweep = self.sweep(&PartSet::full(self.n));
        if k == 0 {
            return vec![sweep.dbg.is_strongly_connected()];
        }
        let events = std::mem::take(&mut sweep.events);
        let mut result = vec![true; 2 * k];
        let mut e = 0usize;
        for t in 0..k as u32 {
            while e < events.len() && events[e].0 == 2 * t {
                sweep.leave(events[e].1);
                e += 1;
            }
            result[2 * t as usize] = sweep.dbg.is_strongly_connected();
            while e < events.len() && events[e].0 == 2 * t + 1 {
                sweep.enter(events[e].1);
                e += 1;
            }
            result[2 * t as usize + 1] = sweep.dbg.is_strongly_connected();
        }
        result
    }
}

/// The indices of `arcs` in increasing `key` (`0..keys`), stable, and where each key starts.
fn counting_order(
    arcs: &[IndexArc],
    keys: usize,
    key: impl Fn(&IndexArc) -> usize,
) -> (Vec<u32>, Vec<usize>) {
    let mut start = vec![0usize; keys + 1];
    for a in arcs {
        start[key(a) + 1] += 1;
    }
    for k in 0..keys {
        start[k + 1] += start[k];
    }
    let mut next = start.clone();
    let mut order = vec![0u32; arcs.len()];
    for (x, a) in arcs.iter().enumerate() {
        let slot = &mut next[key(a)];
        order[*slot] = x as u32;
        *slot += 1;
    }
    (order, start)
}

impl<K: Kernel> Ndbg for TranslationNdbg2<K> {
    type Cell = S1Cell;
    type FreeSet = S1FreeSet;
    type Motion = [BigInt; 2];
    type Error = Infallible;

    fn part_count(&self) -> usize {
        self.n
    }

    fn cell_count(&self) -> usize {
        self.arrangement.cell_count()
    }

    fn visit(
        &self,
        sub: &PartSet,
        visitor: &mut dyn FnMut(S1Cell, &Dbg) -> ControlFlow<()>,
    ) -> Result<(), Infallible> {
        if sub.len() < 2 {
            return Ok(());
        }
        let mut sweep = self.sweep(sub);
        let events = std::mem::take(&mut sweep.events);
        if events.is_empty() {
            let _ = visitor(S1Cell::Circle, &sweep.dbg);
            return Ok(());
        }
        let mut pending = false;
        let mut visited_any = false;
        // whether the first pass visited its first growth
        let mut first_growth: Option<bool> = None;
        // two passes: the second only until the first growth, to close the circle
        for pass in 0..2 {
            let mut e = 0usize;
            while e < events.len() {
                let t = events[e].0 / 2;
                let mut dropped = false;
                while e < events.len() && events[e].0 == 2 * t {
                    dropped |= sweep.leave(events[e].1);
                    e += 1;
                }
                pending |= dropped;
                let starts = e;
                let mut grows = false;
                while e < events.len() && events[e].0 == 2 * t + 1 {
                    grows |= sweep.absent(events[e].1);
                    e += 1;
                }
                let visit = grows && pending;
                if visit {
                    pending = false;
                    visited_any = true;
                    if visitor(S1Cell::Direction(t), &sweep.dbg).is_break() {
                        return Ok(());
                    }
                }
                if grows && first_growth.is_none() {
                    first_growth = Some(visit);
                }
                for &(_, pair) in &events[starts..e] {
                    sweep.enter(pair);
                }
                if pass == 1 && grows {
                    return Ok(());
                }
            }
            if pass == 0 && !visited_any && !pending {
                // no pair of `sub` ever changes: one DBG everywhere
                let _ = visitor(S1Cell::Direction(events[0].0 / 2), &sweep.dbg);
                return Ok(());
            }
            if first_growth == Some(true) {
                // the second pass would end by visiting that direction again, with the
                // same DBG (a whole turn restores every count)
                return Ok(());
            }
        }
        Ok(())
    }

    fn free_set(&self, moving: &PartSet, rest: &PartSet) -> S1FreeSet {
        self.free_set_from_scratch(moving, rest)
    }

    fn free_sets(
        &self,
        splits: &[(&PartSet, &PartSet)],
        progress: &mut dyn FnMut(usize, usize),
    ) -> Vec<S1FreeSet> {
        self.free_sets_in_order(splits, progress)
    }

    fn free_set_is_empty(&self, free: &S1FreeSet) -> bool {
        !free.circle && free.runs.is_empty()
    }

    fn pick_motion(&self, free: &S1FreeSet) -> Option<[BigInt; 2]> {
        if free.circle {
            return Some([BigInt::from(0), BigInt::from(1)]);
        }
        let one = K::coord(&BigInt::from(1), &BigRational::from_integer(1.into())).ok()?;
        let zero = K::sub(&one, &one);
        let axes = [
            [zero.clone(), one.clone()],
            [one.clone(), zero.clone()],
            [K::neg(&one), zero.clone()],
            [zero.clone(), K::neg(&one)],
        ];
        let dirs = &self.arrangement.directions;
        for axis in &axes {
            for &(a, b) in &free.runs {
                let (da, db) = (&dirs[a as usize], &dirs[b as usize]);
                if (a == b && K::dir_same(da, axis)) || (a != b && in_closed_arc::<K>(da, db, axis))
                {
                    return Some(K::primitive_direction(axis));
                }
            }
        }
        let &(a, b) = free.runs.first()?;
        let (da, db) = (&dirs[a as usize], &dirs[b as usize]);
        if a == b {
            return Some(K::primitive_direction(da));
        }
        let inside = match K::cross_sign(da, db) {
            crate::exact::Sign::Positive => K::add2(da, db),
            crate::exact::Sign::Zero => [K::neg(&da[1]), da[0].clone()],
            crate::exact::Sign::Negative => K::neg2(&K::add2(da, db)),
        };
        Some(K::primitive_direction(&inside))
    }

    fn cell_motion(&self, cell: S1Cell, reversed: bool) -> [BigInt; 2] {
        match cell {
            S1Cell::Circle => [BigInt::from(0), BigInt::from(1)],
            S1Cell::Direction(t) => {
                let [x, y] = K::primitive_direction(&self.arrangement.directions[t as usize]);
                if reversed { [-x, -y] } else { [x, y] }
            }
        }
    }
}
