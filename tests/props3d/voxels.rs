//! Voxel puzzles (issue 12, item 5): the merged and pruned blocked sets of
//! `apart::plan::prepare_regions` against the unreduced ones and against independent oracles,
//! on random polycube partitions and six-piece burrs (`apart::families::voxels`).
//!
//! - the oracle of this folder on small polycubes (every subset, every candidate direction);
//! - each part pair's union of kept regions against the union of every piece pair's region
//!   (no merging, no pruning), at exactly sampled directions: the 26 directions of
//!   `{−1, 0, 1}³`, random integer directions, and every vertex of the unreduced arrangement
//!   with its 26 exact perturbations;
//! - the splits found and their free sets, identical with and without each reduction;
//! - axis directions by a sweep over the unit cubes: a subset moves along `±e_t` iff no cube of
//!   the rest lies ahead of one of its cubes in the same column.

use super::{D3, check_against_oracle, in_open, mask, perturbations, set_of};
use apart::blocking::{Ndbg, PartSet};
use apart::exact::{Exact, IntVec3};
use apart::families::{BurrDesign, VoxelPuzzle, burr6, random_polycube};
use apart::geom3::Assembly3;
use apart::plan::{PiecePreparation, TranslationNdbg3, partition_all, prepare_regions};
use num_bigint::BigInt;
use proptest::prelude::*;
use std::collections::{BTreeMap, BTreeSet};

const NONE: PiecePreparation = PiecePreparation {
    merge: false,
    prune: false,
};

fn variants() -> [PiecePreparation; 3] {
    [
        PiecePreparation::default(),
        PiecePreparation {
            merge: true,
            prune: false,
        },
        PiecePreparation {
            merge: false,
            prune: true,
        },
    ]
}

fn d(v: [i64; 3]) -> D3 {
    v.map(BigInt::from)
}

/// Directions to sample: `{−1, 0, 1}³ ∖ 0`, random ones in `[−7, 7]³`, and every vertex of
/// `ndbg`'s arrangement with its 26 perturbations `K·v + e`.
fn samples(ndbg: &TranslationNdbg3<Exact>, seed: u64) -> Vec<IntVec3> {
    let mut out: Vec<D3> = perturbations();
    let mut rng = apart::families::SplitMix64::new(seed);
    for _ in 0..64 {
        let v = [0, 1, 2].map(|_| rng.below(15) as i64 - 7);
        if v != [0; 3] {
            out.push(d(v));
        }
    }
    let k = BigInt::from(1_000_003);
    for v in &ndbg.arrangement.vertices {
        let v = v.dir.to_big();
        for e in perturbations() {
            out.push([0, 1, 2].map(|t| &k * &v[t] + &e[t]));
        }
        out.push(v);
    }
    out.iter().map(|x| IntVec3::from_big(x.clone())).collect()
}

/// The ordered part pairs blocked at `dir`, from the regions of `prepare_regions`.
fn blocked_pairs(asm: &Assembly3, prep: PiecePreparation, dir: &[IntVec3]) -> Vec<BTreeSet<u32>> {
    let p = prepare_regions::<Exact>(asm, prep, &mut |_, _| {}).unwrap();
    dir.iter()
        .map(|x| {
            p.regions
                .iter()
                .filter(|r| r.regions.iter().any(|h| in_open(h, x)))
                .map(|r| r.label)
                .collect()
        })
        .collect()
}

/// The splits (moving sets) and, for each, the sampled directions it is free along.
fn answers(asm: &Assembly3, prep: PiecePreparation, dirs: &[IntVec3]) -> BTreeMap<u64, Vec<bool>> {
    let ndbg = TranslationNdbg3::<Exact>::with_preparation(asm, prep, &mut |_, _| {}).unwrap();
    let all = PartSet::full(asm.parts.len());
    partition_all(&ndbg, &all, 10_000)
        .unwrap()
        .splits
        .iter()
        .map(|s| {
            let free = ndbg.free_set(&s.moving, &s.rest);
            let at = dirs
                .iter()
                .map(|x| !free.nowhere && !free.blocking.iter().any(|h| in_open(h, x)))
                .collect();
            (mask(&s.moving), at)
        })
        .collect()
}

/// Whether subset `s` (a mask) of the puzzle's parts can move along `sign·e_t`: no cube of the
/// rest ahead of one of its cubes in the same column.
fn sweep_free(p: &VoxelPuzzle, s: u64, t: usize, sign: i64) -> bool {
    let (u, w) = ((t + 1) % 3, (t + 2) % 3);
    let mut columns: BTreeMap<(i64, i64), (Vec<i64>, Vec<i64>)> = BTreeMap::new();
    for (i, part) in p.parts.iter().enumerate() {
        for c in &part.cells {
            let e = columns.entry((c[u], c[w])).or_default();
            if s >> i & 1 == 1 {
                e.0.push(c[t] * sign);
            } else {
                e.1.push(c[t] * sign);
            }
        }
    }
    // a cube of the rest ahead of some cube of s (beyond the rearmost one) blocks the column
    columns.values().all(|(mine, rest)| {
        mine.iter()
            .min()
            .is_none_or(|rearmost| rest.iter().all(|r| r < rearmost))
    })
}

fn check_puzzle(label: &str, p: &VoxelPuzzle, seed: u64) {
    let asm = Assembly3::new(None, p.parts_input()).unwrap();
    let raw = TranslationNdbg3::<Exact>::with_preparation(&asm, NONE, &mut |_, _| {}).unwrap();
    let dirs = samples(&raw, seed);
    // the unions of every part pair, at every sampled direction
    let want = blocked_pairs(&asm, NONE, &dirs);
    for prep in variants() {
        assert_eq!(
            blocked_pairs(&asm, prep, &dirs),
            want,
            "{label}: unions with {prep:?}"
        );
    }
    // the splits and their free sets
    let want = answers(&asm, NONE, &dirs);
    for prep in variants() {
        assert_eq!(
            answers(&asm, prep, &dirs),
            want,
            "{label}: splits with {prep:?}"
        );
    }
    // axis directions against the sweep, for every subset (up to 6 parts)
    let n = p.parts.len();
    if n <= 6 {
        let ndbg = TranslationNdbg3::<Exact>::new(&asm).unwrap();
        let all = PartSet::full(n);
        let splits: BTreeSet<u64> = partition_all(&ndbg, &all, 10_000)
            .unwrap()
            .splits
            .iter()
            .map(|s| mask(&s.moving))
            .collect();
        let full = (1u64 << n) - 1;
        for s in 1..full {
            let moving = set_of(n, s);
            let rest = set_of(n, full & !s);
            let free = ndbg.free_set(&moving, &rest);
            let mut any = false;
            for t in 0..3 {
                for sign in [1, -1] {
                    let mut e = [0i64; 3];
                    e[t] = sign;
                    let planner = !free.nowhere
                        && !free
                            .blocking
                            .iter()
                            .any(|h| in_open(h, &IntVec3::from_big(d(e))));
                    let sweep = sweep_free(p, s, t, sign);
                    assert_eq!(planner, sweep, "{label}: subset {s:b} along {e:?}");
                    any |= sweep;
                }
            }
            // a subset free along an axis is one side of a listed split
            let side = if s & 1 == 1 { full & !s } else { s };
            if any {
                assert!(
                    splits.contains(&side),
                    "{label}: {s:b} moves but is not listed"
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(crate::prop_config(24))]
    #[test]
    fn small_polycubes_match_the_oracle(n in 2usize..=3, k in 2usize..=4, seed in any::<u64>()) {
        let p = random_polycube(n, k, seed);
        check_against_oracle(&p.name, &p.parts_input(), seed ^ 0x5eed, true);
    }

    #[test]
    fn polycube_reductions_change_no_union_and_no_answer(
        n in 2usize..=4, k in 2usize..=5, seed in any::<u64>()
    ) {
        let p = random_polycube(n, k, seed);
        check_puzzle(&p.name, &p, seed);
    }
}

proptest! {
    // the unreduced NDBG of a 104-cube burr takes seconds: fewer cases
    #![proptest_config(crate::prop_config(6))]
    #[test]
    fn burr_reductions_change_no_union_and_no_answer(seed in any::<u64>(), holes in 0u32..=30) {
        let p = burr6(&BurrDesign::Random { seed, holes_percent: holes }).unwrap();
        check_puzzle(&p.name, &p, seed);
    }
}

#[test]
fn named_burrs_match_the_sweep_and_the_unreduced_sets() {
    for (name, _) in apart::families::BURR_DESIGNS {
        let p = burr6(&BurrDesign::Named(name.into())).unwrap();
        check_puzzle(name, &p, 7);
    }
}

#[test]
fn the_sweep_oracle_on_a_hand_example() {
    // two cubes side by side along x: the left one leaves along −x and along y, z
    let p = VoxelPuzzle {
        name: "pair".into(),
        parts: vec![
            apart::families::VoxelPart {
                name: "L".into(),
                cells: vec![[0, 0, 0]],
            },
            apart::families::VoxelPart {
                name: "R".into(),
                cells: vec![[1, 0, 0]],
            },
        ],
    };
    assert!(!sweep_free(&p, 0b01, 0, 1));
    assert!(sweep_free(&p, 0b01, 0, -1));
    assert!(sweep_free(&p, 0b01, 1, 1));
    assert!(sweep_free(&p, 0b10, 0, 1));
    assert!(!sweep_free(&p, 0b10, 0, -1));
    check_puzzle("pair", &p, 1);
}
