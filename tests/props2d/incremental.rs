//! The planar NDBG's incremental state against the same state rebuilt from scratch, on
//! random degenerate assemblies (`apart::families::random_assembly`, every placement).
//!
//! Latombe, Wilson & Cazals (`002`, Section 3): adjacent cells' DBGs differ by a few arcs,
//! so [`TranslationNdbg2`] carries one DBG around S¹ and updates it at each critical
//! direction, and carries the coverage of S¹ from one split's free set to the next. Here
//! every DBG a visit hands out is compared with the DBG built from the arrangement's arcs at
//! that direction alone (arc `i → j` iff an arc of `(i, j)` contains the direction, or the
//! pair is blocked everywhere); every cell of the circle must contain the DBG of some visited
//! cell (the visit may skip only cells whose DBG contains another's); `cell_blocked` is
//! compared with strong connectivity cell by cell; and the free sets of sequences of splits
//! (sides changing by a part or two, parts leaving both sides, fresh random splits) from
//! [`Ndbg::free_sets`] are compared with [`Ndbg::free_set`] on each and with the uncovered
//! cells counted one by one. On all four kernels: the state is the same whatever the
//! kernel's arithmetic, since both sides read one arrangement.

use super::planner::{arb_assembly, cases};
use apart::arrangement::{covers_open, covers_point};
use apart::blocking::{Dbg, Ndbg, PartSet};
use apart::exact::{Exact, ExactBig, Kernel, NaiveF64, RobustF64};
use apart::families::{Family, Generated, SplitMix64, random_assembly, wall};
use apart::geom2::Assembly2;
use apart::plan::{S1Cell, S1FreeSet, TranslationNdbg2};
use proptest::prelude::*;
use std::ops::ControlFlow;

/// The DBG of `sub` from scratch on the cell `cell` (`2t`: direction `t`; `2t + 1`: the open
/// arc after it; `None`: no critical direction at all).
fn dbg_from_scratch<K: Kernel>(
    ndbg: &TranslationNdbg2<K>,
    sub: &PartSet,
    cell: Option<u32>,
) -> Dbg {
    let n = ndbg.part_count();
    let parts = sub.to_vec();
    let mut g = Dbg::new(parts.clone());
    for (li, &i) in parts.iter().enumerate() {
        for (lj, &j) in parts.iter().enumerate() {
            if i == j {
                continue;
            }
            let full = ndbg.full_pairs().contains(&(i as u32, j as u32));
            let covered = cell.is_some_and(|c| {
                ndbg.arrangement.arcs.iter().any(|a| {
                    a.label as usize == i * n + j
                        && if c % 2 == 0 {
                            covers_point(a.from, a.to, c / 2)
                        } else {
                            covers_open(a.from, a.to, c / 2)
                        }
                })
            });
            if full || covered {
                g.add_arc(li, lj);
            }
        }
    }
    g
}

/// Whether every arc of `a` is an arc of `b` (same nodes).
fn arcs_within(a: &Dbg, b: &Dbg) -> bool {
    (0..a.len()).all(|i| a.successors(i).all(|j| b.has_arc(i, j)))
}

/// The visit of `sub`: every DBG handed out equals the one from scratch, no direction twice,
/// and every cell's DBG contains a visited one.
fn check_visit<K: Kernel>(ndbg: &TranslationNdbg2<K>, sub: &PartSet) -> Result<(), TestCaseError> {
    let mut visited: Vec<(Option<u32>, Dbg)> = Vec::new();
    let mut failure = None;
    let Ok(()) = ndbg.visit(sub, &mut |cell, dbg| {
        let t = match cell {
            S1Cell::Direction(t) => Some(2 * t),
            S1Cell::Circle => None,
        };
        let scratch = dbg_from_scratch(ndbg, sub, t);
        if &scratch != dbg && failure.is_none() {
            failure = Some(format!("{cell:?}: swept {dbg:?}, from scratch {scratch:?}"));
        }
        visited.push((t, dbg.clone()));
        ControlFlow::Continue(())
    });
    if let Some(f) = failure {
        return Err(TestCaseError::fail(format!("{} on {sub:?}: {f}", K::NAME)));
    }
    if sub.len() < 2 {
        prop_assert!(visited.is_empty());
        return Ok(());
    }
    prop_assert!(!visited.is_empty(), "{}: nothing visited", K::NAME);
    let mut directions: Vec<Option<u32>> = visited.iter().map(|v| v.0).collect();
    directions.sort_unstable();
    directions.dedup();
    prop_assert_eq!(directions.len(), visited.len(), "a cell visited twice");
    let cells = ndbg.cell_count() as u32;
    let k = ndbg.directions().len();
    for c in 0..cells {
        let here = dbg_from_scratch(ndbg, sub, (k > 0).then_some(c));
        prop_assert!(
            visited.iter().any(|(_, v)| arcs_within(v, &here)),
            "{}: no visited DBG within the DBG of cell {} of {:?}",
            K::NAME,
            c,
            sub
        );
    }
    Ok(())
}

/// The free set of `moving` among `rest` from the cells one by one.
fn free_from_cells<K: Kernel>(
    ndbg: &TranslationNdbg2<K>,
    moving: &PartSet,
    rest: &PartSet,
) -> S1FreeSet {
    let n = ndbg.part_count();
    let between = |i: usize, j: usize| moving.contains(i) && rest.contains(j);
    if ndbg
        .full_pairs()
        .iter()
        .any(|&(i, j)| between(i as usize, j as usize))
    {
        return S1FreeSet::EMPTY;
    }
    let arcs: Vec<_> = (ndbg.arrangement.arcs.iter())
        .filter(|a| between(a.label as usize / n, a.label as usize % n))
        .collect();
    if arcs.is_empty() {
        return S1FreeSet::CIRCLE;
    }
    let len = 2 * ndbg.directions().len() as u32;
    let free: Vec<bool> = (0..len)
        .map(|c| {
            !arcs.iter().any(|a| {
                if c % 2 == 0 {
                    covers_point(a.from, a.to, c / 2)
                } else {
                    covers_open(a.from, a.to, c / 2)
                }
            })
        })
        .collect();
    // maximal cyclic runs of free cells, from a covered cell on
    let start = free.iter().position(|f| !f).expect("an arc covers a cell") as u32;
    let mut runs: Vec<(u32, u32)> = Vec::new();
    let mut open: Option<u32> = None;
    for step in 1..=len {
        let c = (start + step) % len;
        match (free[c as usize], open) {
            (true, None) => open = Some(c),
            (false, Some(s)) => {
                runs.push((s, (c + len - 1) % len));
                open = None;
            }
            _ => {}
        }
    }
    // the run through cell 0 first, then by start
    runs.sort_by_key(|&(s, e)| (!(s > e || s == 0), s));
    S1FreeSet {
        runs: runs.into_iter().map(|(s, e)| (s / 2, e / 2)).collect(),
        circle: false,
    }
}

/// A random subset of `sub` (each part with probability ½).
fn subset(rng: &mut SplitMix64, sub: &[usize], universe: usize) -> PartSet {
    PartSet::from_indices(universe, sub.iter().copied().filter(|_| rng.below(2) == 1))
}

/// A sequence of splits of `sub` as `apart` lists them and worse: a random split, then moves
/// of one or two parts between the sides or out of both, and now and then a fresh split.
fn split_sequence(rng: &mut SplitMix64, sub: &PartSet, len: usize) -> Vec<(PartSet, PartSet)> {
    let parts = sub.to_vec();
    let n = sub.universe();
    let fresh = |rng: &mut SplitMix64| {
        let moving = subset(rng, &parts, n);
        (moving.clone(), sub.difference(&moving))
    };
    let mut out = vec![fresh(rng)];
    while out.len() < len {
        let (mut m, mut r) = out.last().expect("one split").clone();
        if rng.below(5) == 0 {
            out.push(fresh(rng));
            continue;
        }
        for _ in 0..1 + rng.below(2) {
            let p = parts[rng.below(parts.len() as u64) as usize];
            let (in_m, in_r) = (m.contains(p), r.contains(p));
            m.remove(p);
            r.remove(p);
            match rng.below(3) {
                0 if !in_m => m.insert(p),
                1 if !in_r => r.insert(p),
                _ => {}
            }
        }
        out.push((m, r));
    }
    out
}

/// The free sets of split sequences: batch (carried coverage), one by one, and cell by cell.
fn check_free_sets<K: Kernel>(
    ndbg: &TranslationNdbg2<K>,
    sub: &PartSet,
    rng: &mut SplitMix64,
) -> Result<(), TestCaseError> {
    if sub.is_empty() {
        return Ok(());
    }
    let splits = split_sequence(rng, sub, 12);
    let pairs: Vec<(&PartSet, &PartSet)> = splits.iter().map(|(m, r)| (m, r)).collect();
    let mut calls = Vec::new();
    let batch = ndbg.free_sets(&pairs, &mut |k, total| calls.push((k, total)));
    prop_assert_eq!(
        calls,
        (0..pairs.len())
            .map(|k| (k, pairs.len()))
            .collect::<Vec<_>>()
    );
    prop_assert_eq!(batch.len(), pairs.len());
    for (k, (m, r)) in pairs.iter().enumerate() {
        let one = ndbg.free_set(m, r);
        let cells = free_from_cells(ndbg, m, r);
        prop_assert_eq!(
            &one,
            &cells,
            "{}: free set of {:?} among {:?}",
            K::NAME,
            m,
            r
        );
        prop_assert_eq!(
            &batch[k],
            &one,
            "{}: split {} ({:?} among {:?})",
            K::NAME,
            k,
            m,
            r
        );
    }
    Ok(())
}

/// Everything above on one assembly, on kernel `K`, for the whole assembly and a few random
/// subassemblies.
fn check_kernel<K: Kernel>(asm: &Assembly2, seed: u64) -> Result<(), TestCaseError> {
    let Ok(ndbg) = TranslationNdbg2::<K>::new(asm) else {
        return Ok(()); // beyond the kernel's range: nothing to compare
    };
    let n = asm.parts.len();
    let mut rng = SplitMix64::new(seed);
    let all = PartSet::full(n);
    let mut subs = vec![all.clone()];
    for _ in 0..3 {
        subs.push(subset(&mut rng, &all.to_vec(), n));
    }
    for sub in &subs {
        check_visit(&ndbg, sub)?;
        check_free_sets(&ndbg, sub, &mut rng)?;
    }
    // the cells of `render`: strongly connected exactly where the DBG from scratch is
    let k = ndbg.directions().len();
    let blocked = ndbg.cell_blocked();
    prop_assert_eq!(blocked.len(), ndbg.cell_count());
    for (c, &b) in blocked.iter().enumerate() {
        let here = dbg_from_scratch(&ndbg, &all, (k > 0).then_some(c as u32));
        prop_assert_eq!(b, here.is_strongly_connected(), "{}: cell {}", K::NAME, c);
    }
    Ok(())
}

fn check(g: &Generated, seed: u64) -> Result<(), TestCaseError> {
    let asm = g
        .assembly()
        .map_err(|e| TestCaseError::fail(format!("{}: {e}", g.name)))?;
    check_kernel::<Exact>(&asm, seed)?;
    check_kernel::<ExactBig>(&asm, seed)?;
    check_kernel::<RobustF64>(&asm, seed)?;
    check_kernel::<NaiveF64>(&asm, seed)
}

proptest! {
    #![proptest_config(crate::prop_config(cases(48)))]

    #[test]
    fn incremental_dbgs_and_free_sets_equal_from_scratch(g in arb_assembly(), seed in any::<u64>()) {
        check(&g, seed)?;
    }
}

/// Larger assemblies than the oracle can take (its subsets are exponential; this check is
/// not), so that many arcs share a critical direction and splits have many arcs between
/// their sides (the counting sorts and the difference array, not only the few-arc paths).
#[test]
fn larger_assemblies_and_walls() {
    for family in Family::ALL {
        check(&random_assembly(family, 16, 5), 1).unwrap();
    }
    check(&wall(4, 6), 2).unwrap();
}
