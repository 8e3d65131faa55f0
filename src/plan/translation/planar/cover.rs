//! The free directions of a split: the cells of S¹ covered by no blocked arc between its
//! two sides, for one split or for a sequence of them.
//!
//! Wilson et al. (`000`, Section 5): `M` translates away from `R` along exactly the
//! directions outside every blocked arc of a part of `M` among a part of `R`. The arcs are
//! read from the side with fewer parts (rows of the moving parts, or columns of the fixed
//! ones); the uncovered cells come from sorting the arcs' cell intervals when they are few,
//! and from a difference array over the `2k` cells otherwise. Splits listed one after the
//! other (all splits of a cell's free subassemblies, the steps of a disassembly) mostly
//! differ by a few parts, and Latombe, Wilson & Cazals (`002`, Section 3) use the same
//! observation for the DBGs of adjacent cells: [`Cover`] keeps the difference array and
//! updates it by the rows and columns of the parts that changed sides.
//!
//! Complexity, for `n` parts of at most `q` convex pieces and `k` critical directions:
//! O(min(|M|, |R|)·n q² + min(a log a, k)) from scratch for `a` arcs between the sides;
//! O(δ·n q² + k) for a split whose sides differ from the previous split's by `δ` parts.

use super::{S1FreeSet, TranslationNdbg2};
use crate::arrangement::IndexArc;
use crate::blocking::PartSet;
use crate::exact::Kernel;

/// The arcs of a part moving among the parts of a set (`row`), or of the parts of a set
/// moving among a part (`column`).
#[derive(Clone, Copy)]
enum Line {
    Row(usize),
    Column(usize),
}

impl<K: Kernel> TranslationNdbg2<K> {
    /// Calls `f` on each arc of the row or column `line` whose other part is in `among`.
    #[inline]
    fn each_arc(&self, line: Line, among: &PartSet, mut f: impl FnMut(&IndexArc)) {
        let n = self.n;
        let arcs = &self.arrangement.arcs;
        match line {
            Line::Row(i) => {
                let base = (i * n) as u32;
                for a in &arcs[self.row_start[i]..self.row_start[i + 1]] {
                    if among.contains((a.label - base) as usize) {
                        f(a);
                    }
                }
            }
            Line::Column(j) => {
                for &(x, i) in &self.column[self.column_start[j]..self.column_start[j + 1]] {
                    if among.contains(i as usize) {
                        f(&arcs[x as usize]);
                    }
                }
            }
        }
    }

    /// Whether some pair of a part of `moving` and a part of `rest` is blocked everywhere.
    fn full_between(&self, moving: &PartSet, rest: &PartSet) -> bool {
        self.full
            .iter()
            .any(|&(i, j)| moving.contains(i as usize) && rest.contains(j as usize))
    }

    /// The free set of `moving` among `rest` from scratch (see the module docs).
    pub(super) fn free_set_from_scratch(&self, moving: &PartSet, rest: &PartSet) -> S1FreeSet {
        if self.full_between(moving, rest) {
            return S1FreeSet::EMPTY;
        }
        let mut arcs: Vec<(u32, u32)> = Vec::new();
        if moving.len() <= rest.len() {
            for i in moving.iter() {
                self.each_arc(Line::Row(i), rest, |a| arcs.push((a.from, a.to)));
            }
        } else {
            for j in rest.iter() {
                self.each_arc(Line::Column(j), moving, |a| arcs.push((a.from, a.to)));
            }
        }
        if arcs.is_empty() {
            return S1FreeSet::CIRCLE;
        }
        let cells = 2 * self.arrangement.directions.len();
        let log = (usize::BITS - arcs.len().leading_zeros()) as usize;
        if arcs.len() * log < cells {
            return free_by_sorting(arcs, cells as u32);
        }
        let mut diff = vec![0i32; cells];
        for (a, b) in arcs {
            cover(&mut diff, a, b, 1);
        }
        free_by_scan(&diff)
    }

    /// The free sets of `splits` (`moving`, `rest`) in order, each equal to
    /// [`TranslationNdbg2::free_set_from_scratch`]: one [`Cover`] carried from split to split,
    /// rebuilt when fewer parts are on its smaller side than have changed sides.
    pub(super) fn free_sets_in_order(
        &self,
        splits: &[(&PartSet, &PartSet)],
        progress: &mut dyn FnMut(usize, usize),
    ) -> Vec<S1FreeSet> {
        let mut out = Vec::with_capacity(splits.len());
        let mut cover: Option<Cover> = None;
        for (k, &(moving, rest)) in splits.iter().enumerate() {
            progress(k, splits.len());
            let smaller = moving.len().min(rest.len());
            let cover = match cover.as_mut() {
                Some(c) if c.changes(moving, rest) <= smaller => {
                    c.update(self, moving, rest);
                    c
                }
                _ => cover.insert(Cover::new(self, moving, rest)),
            };
            out.push(if self.full_between(moving, rest) {
                S1FreeSet::EMPTY
            } else if cover.arcs == 0 {
                S1FreeSet::CIRCLE
            } else {
                free_by_scan(&cover.diff)
            });
        }
        out
    }
}

/// The coverage of the cells of S¹ by the arcs of the parts of `moving` among those of
/// `rest`, as a difference array: the number of arcs covering cell `c` is
/// `diff[0] + … + diff[c]`.
struct Cover {
    moving: PartSet,
    rest: PartSet,
    diff: Vec<i32>,
    /// Arcs counted.
    arcs: usize,
}

impl Cover {
    /// The coverage of one split, read from its smaller side.
    fn new<K: Kernel>(ndbg: &TranslationNdbg2<K>, moving: &PartSet, rest: &PartSet) -> Cover {
        let mut c = Cover {
            moving: moving.clone(),
            rest: rest.clone(),
            diff: vec![0; 2 * ndbg.arrangement.directions.len()],
            arcs: 0,
        };
        if moving.len() <= rest.len() {
            for i in moving.iter() {
                count(ndbg, (&mut c.diff, &mut c.arcs), Line::Row(i), rest, 1);
            }
        } else {
            for j in rest.iter() {
                count(ndbg, (&mut c.diff, &mut c.arcs), Line::Column(j), moving, 1);
            }
        }
        c
    }

    /// Number of parts that are not on the same side (or outside both) in `moving`, `rest`
    /// as in the current split.
    fn changes(&self, moving: &PartSet, rest: &PartSet) -> usize {
        self.moving.symmetric_difference_count(moving) + self.rest.symmetric_difference_count(rest)
    }

    /// Moves the coverage to the split `moving`, `rest`: parts leave their side (their arcs
    /// among the other side are removed), then join their new side (their arcs among the
    /// other side are added).
    fn update<K: Kernel>(&mut self, ndbg: &TranslationNdbg2<K>, moving: &PartSet, rest: &PartSet) {
        for p in self.moving.difference(moving).iter() {
            self.moving.remove(p);
            count(
                ndbg,
                (&mut self.diff, &mut self.arcs),
                Line::Row(p),
                &self.rest,
                -1,
            );
        }
        for p in self.rest.difference(rest).iter() {
            self.rest.remove(p);
            count(
                ndbg,
                (&mut self.diff, &mut self.arcs),
                Line::Column(p),
                &self.moving,
                -1,
            );
        }
        for p in moving.difference(&self.moving).iter() {
            self.moving.insert(p);
            count(
                ndbg,
                (&mut self.diff, &mut self.arcs),
                Line::Row(p),
                &self.rest,
                1,
            );
        }
        for p in rest.difference(&self.rest).iter() {
            self.rest.insert(p);
            count(
                ndbg,
                (&mut self.diff, &mut self.arcs),
                Line::Column(p),
                &self.moving,
                1,
            );
        }
        debug_assert!(&self.moving == moving && &self.rest == rest);
    }
}

/// Adds (`sign = 1`) or removes (`sign = -1`) the arcs of `line` among `among` to the
/// difference array and the number of arcs counted.
fn count<K: Kernel>(
    ndbg: &TranslationNdbg2<K>,
    (diff, arcs): (&mut [i32], &mut usize),
    line: Line,
    among: &PartSet,
    sign: i32,
) {
    ndbg.each_arc(line, among, |a| {
        cover(diff, a.from, a.to, sign);
        *arcs = arcs.wrapping_add_signed(sign as isize);
    });
}

/// Adds `sign` to the coverage of the cells of the open arc from direction `a` to
/// direction `b`: cells `2a + 1 ..= 2b − 1`, cyclically.
#[inline]
fn cover(diff: &mut [i32], a: u32, b: u32, sign: i32) {
    let (s, t) = (2 * a as usize + 1, 2 * b as usize);
    diff[s] += sign;
    diff[t] -= sign;
    if s > t {
        diff[0] += sign;
    }
}

/// The free set of the uncovered cells of a difference array.
fn free_by_scan(diff: &[i32]) -> S1FreeSet {
    let mut runs = Vec::new();
    let mut depth = 0i32;
    let mut start = None;
    for (c, &d) in diff.iter().enumerate() {
        depth += d;
        match (depth == 0, start) {
            (true, None) => start = Some(c as u32),
            (false, Some(s)) => {
                runs.push((s, c as u32 - 1));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        runs.push((s, diff.len() as u32 - 1));
    }
    free_from_runs(runs, diff.len() as u32)
}

/// The free set of the cells covered by none of the `arcs` (as direction indices), by
/// sorting their cell intervals.
fn free_by_sorting(arcs: Vec<(u32, u32)>, len: u32) -> S1FreeSet {
    // covered cell intervals [s, e] (inclusive, no wrap)
    let mut iv: Vec<(u32, u32)> = Vec::with_capacity(arcs.len() + 4);
    for (a, b) in arcs {
        let s = 2 * a + 1;
        let e = (2 * b + len - 1) % len;
        if s <= e {
            iv.push((s, e));
        } else {
            iv.push((s, len - 1));
            iv.push((0, e));
        }
    }
    iv.sort_unstable();
    // uncovered runs of cells
    let mut runs: Vec<(u32, u32)> = Vec::new();
    let mut next = 0u32; // first cell not yet known covered
    for (s, e) in iv {
        if s > next {
            runs.push((next, s - 1));
        }
        next = next.max(e + 1);
    }
    if next < len {
        runs.push((next, len - 1));
    }
    free_from_runs(runs, len)
}

/// The free set of maximal uncovered runs of cells `[s, e]` in increasing order, out of
/// `len` cells: a run ending at the last cell and one starting at cell 0 are one run.
fn free_from_runs(mut runs: Vec<(u32, u32)>, len: u32) -> S1FreeSet {
    if runs.len() >= 2 && runs[0].0 == 0 && runs[runs.len() - 1].1 == len - 1 {
        let last = runs.pop().expect("two runs");
        runs[0].0 = last.0;
    }
    let runs = runs
        .into_iter()
        .map(|(s, e)| {
            debug_assert!(
                s % 2 == 0 && e % 2 == 0,
                "free runs start and end at directions"
            );
            (s / 2, e / 2)
        })
        .collect();
    S1FreeSet {
        runs,
        circle: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both ways of finding the uncovered cells agree, on random arcs of a small circle.
    #[test]
    fn scan_and_sort_agree() {
        let mut seed = 99u64;
        let mut next = |m: u32| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) as u32 % m
        };
        for trial in 0..2000 {
            let k = 2 + next(12);
            let count = 1 + next(6);
            let mut arcs = Vec::new();
            for _ in 0..count {
                let a = next(k);
                let mut b = next(k);
                if a == b {
                    b = (a + 1) % k;
                }
                arcs.push((a, b));
            }
            let mut diff = vec![0i32; 2 * k as usize];
            for &(a, b) in &arcs {
                cover(&mut diff, a, b, 1);
            }
            assert_eq!(
                free_by_scan(&diff),
                free_by_sorting(arcs.clone(), 2 * k),
                "trial {trial}: {arcs:?} on {k} directions"
            );
        }
    }
}
