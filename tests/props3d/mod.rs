//! Property tests of the 3D single-translation planner (issue 4) against an independent
//! brute-force oracle ([`oracle`]), on random box assemblies from `apart::geom3`'s
//! generators (degenerate on purpose: shared faces and edges, T-junctions, tight slots),
//! rotated by exact rational rotations or not; the `ExactBig` kernel against `Exact`;
//! the invariants of the planner's S² arrangement; the three SGAL split-star files.
//!
//! What is compared, for every subset `S` of the parts (at most 6) and every candidate
//! direction `d`: "`S` can translate along `d`" (oracle) ⇔ "`{S, rest}` is one of the
//! planner's splits and `d` is in its free set" (the planner's `free_set`: in none of its
//! blocking regions). The candidate directions are of two kinds:
//! - *independent* ([`oracle::Oracle::independent_directions`]): axes, facet normals, edge
//!   directions, their pairwise cross products (crossings of contact circles), vertex
//!   differences `q − p` of different parts, random points on contact circles, random
//!   directions — none of them taken from the planner;
//! - *from the planner*: every vertex, a point inside every edge piece and inside every face
//!   of its arrangement, and every point of every reported free cell.
//!
//! The reported free cells are then checked by the oracle: every point, arc end and arc
//! interior point, circle point and face interior is free; a face interior is strictly
//! inside (all 26 exact perturbations `K·f + e`, `e ∈ {−1, 0, 1}³`, are free, with `K`
//! large enough to stay in a cell adjacent to `f`); an isolated point or a free arc bounds
//! no free face (the perturbations off it are blocked).

mod filter;
mod oracle;
mod regressions;
mod voxels;

use apart::arrangement::S2Arrangement;
use apart::blocking::{Ndbg, PartSet};
use apart::exact::{Exact, ExactBig, IntVec3, Kernel3, Sign};
use apart::families::{
    BoxGridParams, GridBox, box_stack, brick_wall, cube_slab, parts_from_boxes,
    random_box_assembly, random_quaternion, scale_parts, transform_parts,
};
use apart::geom3::{Assembly3, PartInput3};
use apart::plan::{FreeCell3, S2FreeSet, TranslationNdbg3, partition_all};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};
use oracle::{Oracle, arc_interior, can_move, circle_points, cross3, dot3, neg3, primitive};
use proptest::prelude::*;
use std::collections::{BTreeMap, BTreeSet};

type D3 = [BigInt; 3];

/// `assert!` with the name of the case in front of the message.
macro_rules! ensure {
    ($label:expr, $cond:expr, $($fmt:tt)+) => {
        assert!($cond, "{}: {}", $label, format_args!($($fmt)+))
    };
}

fn iv(d: &D3) -> IntVec3 {
    IntVec3::from_big(d.clone())
}

/// Whether `d` is in the open convex region `{h · d > 0 ∀h}`.
fn in_open(normals: &[IntVec3], d: &IntVec3) -> bool {
    normals.iter().all(|h| h.dot_sign(d) == Sign::Positive)
}

/// Whether `d` is in the closed cone `{h · d ≥ 0 ∀h}` (the closure of a nonempty open one).
fn in_closed(normals: &[IntVec3], d: &IntVec3) -> bool {
    normals.iter().all(|h| h.dot_sign(d) != Sign::Negative)
}

fn mask(s: &PartSet) -> u64 {
    s.iter().fold(0, |m, i| m | 1 << i)
}

fn set_of(n: usize, m: u64) -> PartSet {
    PartSet::from_indices(n, (0..n).filter(|&i| m >> i & 1 == 1))
}

/// The 26 perturbations `e ∈ {−1, 0, 1}³ ∖ {0}`.
fn perturbations() -> Vec<D3> {
    let mut out = Vec::new();
    for x in -1..=1i64 {
        for y in -1..=1i64 {
            for z in -1..=1i64 {
                if (x, y, z) != (0, 0, 0) {
                    out.push([x.into(), y.into(), z.into()]);
                }
            }
        }
    }
    out
}

fn is_zero3(a: &D3) -> bool {
    a.iter().all(|x| x.is_zero())
}

fn perturb(k: &BigInt, f: &D3, e: &D3) -> D3 {
    [0, 1, 2].map(|i| k * &f[i] + &e[i])
}

/// Invariants of the planner's arrangement: consistent; Euler's relation for the refined
/// (connected) arrangement, `V − E + F = 2`, and for the true one, `V − E + F = 1 + C` with
/// `C` its connected components (a whole circle without vertex is a component and no edge
/// of the count: an open circle has Euler characteristic 0); the sets recorded at every
/// vertex, edge and face equal a direct evaluation of the regions at a point of the cell.
fn check_arrangement<K: Kernel3<Dir = IntVec3>>(label: &str, arr: &S2Arrangement<K>) {
    ensure!(
        label,
        arr.consistent,
        "the exact arrangement is inconsistent"
    );
    let used: BTreeSet<usize> = arr.edges.iter().flat_map(|e| [e.from, e.to]).collect();
    if !arr.edges.is_empty() {
        let (v, e, f) = (used.len(), arr.edges.len(), arr.refined_faces);
        ensure!(
            label,
            v as i64 - e as i64 + f as i64 == 2,
            "Euler's relation of the refined arrangement: V={v} E={e} F={f}"
        );
    }
    let (v, _, f) = arr.cell_counts();
    let mut parent: Vec<usize> = (0..arr.vertices.len()).collect();
    fn find(p: &mut [usize], x: usize) -> usize {
        let mut r = x;
        while p[r] != r {
            r = p[r];
        }
        p[x] = r;
        r
    }
    let mut open_edges = 0;
    let mut circles = 0;
    for te in &arr.true_edges {
        match te.ends {
            Some((a, b)) => {
                ensure!(
                    label,
                    arr.vertices[a].real && arr.vertices[b].real,
                    "a true edge ends at a virtual vertex"
                );
                open_edges += 1;
                let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
                parent[ra] = rb;
            }
            None => circles += 1,
        }
    }
    let roots: BTreeSet<usize> = (0..arr.vertices.len())
        .filter(|&x| arr.vertices[x].real)
        .map(|x| find(&mut parent, x))
        .collect();
    let c = roots.len() + circles;
    ensure!(
        label,
        v as i64 - open_edges + f as i64 == 1 + c as i64,
        "Euler's relation of the true arrangement (V={v}, open edges={open_edges}, F={f}, C={c})"
    );
    let direct = |d: &IntVec3| -> Vec<u32> {
        (0..arr.regions.len() as u32)
            .filter(|&r| {
                arr.regions[r as usize]
                    .regions
                    .iter()
                    .any(|reg| in_open(reg, d))
            })
            .collect()
    };
    for (i, vert) in arr.vertices.iter().enumerate() {
        if vert.real {
            ensure!(
                label,
                direct(&vert.dir) == vert.inside,
                "sets at vertex {i}"
            );
        }
    }
    for (i, e) in arr.edges.iter().enumerate() {
        let n = arr.circles[e.circle].to_big();
        let m = arc_interior(
            &n,
            &arr.vertices[e.from].dir.to_big(),
            &arr.vertices[e.to].dir.to_big(),
        );
        ensure!(
            label,
            direct(&iv(&m)) == e.inside,
            "sets inside edge piece {i}"
        );
    }
    for (i, face) in arr.true_faces.iter().enumerate() {
        let p = arr.face_interior(i);
        ensure!(label, direct(&p) == face.inside, "sets inside face {i}");
    }
}

/// Every point of a reported free cell (points, arc ends and interior points, circle points,
/// face interiors).
fn cell_points(cell: &FreeCell3) -> Vec<D3> {
    match cell {
        FreeCell3::At(p) => vec![p.clone()],
        FreeCell3::Arc { from, to, normal } => {
            vec![from.clone(), to.clone(), arc_interior(normal, from, to)]
        }
        FreeCell3::Circle { normal } => circle_points(normal),
        FreeCell3::Face { interior } => vec![interior.clone()],
    }
}

/// A split's blocking regions (`free_set(moving, rest).blocking`) and its reported free cells
/// (empty when they were not computed).
type SplitAnswer = (Vec<Vec<IntVec3>>, Vec<FreeCell3>);

/// The planner's answer for one assembly, checked against the oracle (see the module docs).
/// `seed` drives the oracle's own random directions. With `describe`, the free cells of every
/// split are computed (`free_set`, `describe`) and checked; without, only the blocking regions
/// of the splits are (`free_set` builds an arrangement per split, slow on many pieces).
/// Returns every split (moving side as a bit set) with its answer.
fn check_against_oracle(
    label: &str,
    parts: &[PartInput3],
    seed: u64,
    describe: bool,
) -> BTreeMap<u64, SplitAnswer> {
    let asm = Assembly3::new(None, parts.to_vec()).expect("a valid assembly");
    let n = asm.parts.len();
    ensure!(
        label,
        n <= 6,
        "the oracle enumerates all subsets of at most 6 parts"
    );
    let ndbg = TranslationNdbg3::<Exact>::new(&asm).expect("fits the i64 kernel");
    ensure!(
        label,
        ndbg.full_pairs().is_empty(),
        "a pair blocked everywhere"
    );
    let arr = &ndbg.arrangement;
    check_arrangement(label, arr);
    let all = partition_all(&ndbg, &PartSet::full(n), usize::MAX).unwrap();
    ensure!(label, !all.truncated, "no cap");
    let full = (1u64 << n) - 1;
    let listed: BTreeSet<u64> = all.splits.iter().map(|s| mask(&s.moving)).collect();
    ensure!(
        label,
        listed.len() == all.splits.len(),
        "a split listed twice"
    );
    let oracle = Oracle::new(parts);
    let k = oracle.perturbation_scale();
    let pert = perturbations();

    // candidate directions
    let mut cands: BTreeSet<D3> = BTreeSet::new();
    let add = |c: &mut BTreeSet<D3>, d: D3| {
        if !d.iter().all(|x| x.is_zero()) {
            c.insert(primitive(&neg3(&d)));
            c.insert(primitive(&d));
        }
    };
    for d in oracle.independent_directions(seed, 200, 60, 40) {
        add(&mut cands, d);
    }
    for v in &arr.vertices {
        add(&mut cands, v.dir.to_big());
    }
    for e in &arr.edges {
        let nrm = arr.circles[e.circle].to_big();
        let m = arc_interior(
            &nrm,
            &arr.vertices[e.from].dir.to_big(),
            &arr.vertices[e.to].dir.to_big(),
        );
        add(&mut cands, m);
    }
    for f in 0..arr.true_faces.len() {
        add(&mut cands, arr.face_interior(f).to_big());
    }
    // blocked sets of every ordered pair in the planner, for a pairwise diagnosis
    let mut pair_regions: Vec<Vec<&Vec<IntVec3>>> = vec![Vec::new(); n * n];
    for r in &arr.regions {
        pair_regions[r.label as usize].extend(r.regions.iter());
    }
    // the free sets of the listed splits, and their cells
    let mut free: BTreeMap<u64, SplitAnswer> = BTreeMap::new();
    let mut free_sets: BTreeMap<u64, S2FreeSet<IntVec3>> = BTreeMap::new();
    for s in &all.splits {
        let m = mask(&s.moving);
        let answer = if describe {
            let fs = ndbg.free_set(&s.moving, &s.rest);
            ensure!(label, !fs.nowhere, "split {m:#b} blocked everywhere");
            let cells = ndbg.describe(&fs);
            ensure!(
                label,
                !cells.is_empty(),
                "split {m:#b} has no free direction"
            );
            for c in &cells {
                for p in cell_points(c) {
                    add(&mut cands, p);
                }
            }
            let blocking = fs.blocking.clone();
            free_sets.insert(m, fs);
            (blocking, cells)
        } else {
            // what `free_set` collects: the regions of the pairs from the moving side to the rest
            let mut blocking = Vec::new();
            for i in s.moving.iter() {
                for j in s.rest.iter() {
                    blocking.extend(pair_regions[i * n + j].iter().map(|r| (*r).clone()));
                }
            }
            (blocking, Vec::new())
        };
        add(&mut cands, ndbg.cell_motion(s.cell, s.reversed));
        free.insert(m, answer);
    }

    for d in &cands {
        let bl = oracle.blockers(d);
        let dv = iv(d);
        for i in 0..n {
            for j in 0..n {
                if i == j {
                    continue;
                }
                let planner = pair_regions[i * n + j].iter().any(|r| in_open(r, &dv));
                let exact = bl[i] >> j & 1 == 1;
                ensure!(
                    label,
                    planner == exact,
                    "part {i} moving along {d:?} is {}blocked by part {j}, the planner's region says otherwise",
                    if exact { "" } else { "not " }
                );
            }
        }
        let minus = iv(&neg3(d));
        for s in 1..full {
            let o = can_move(&bl, s);
            // the split's moving side never holds part 0: S = rest moves along d iff the
            // moving side moves along −d
            let (m, dir) = if s & 1 == 0 {
                (s, &dv)
            } else {
                (full & !s, &minus)
            };
            let p = match free.get(&m) {
                Some((blocking, _)) => !blocking.iter().any(|r| in_open(r, dir)),
                None => false,
            };
            ensure!(
                label,
                o == p,
                "parts {s:#b} along {d:?}: oracle says {}, planner says {} (split listed: {})",
                if o { "free" } else { "blocked" },
                if p { "free" } else { "blocked" },
                free.contains_key(&m)
            );
        }
    }
    // the reported cells themselves
    for s in &all.splits {
        let m = mask(&s.moving);
        let (blocking, cells) = &free[&m];
        let free_at = |d: &D3| can_move(&oracle.blockers(d), m);
        let motion = ndbg.cell_motion(s.cell, s.reversed);
        ensure!(
            label,
            free_at(&motion),
            "the motion of split {m:#b} is blocked"
        );
        if !describe {
            continue;
        }
        let picked = ndbg.pick_motion(&free_sets[&m]).expect("a motion");
        ensure!(label, free_at(&picked), "the picked motion of split {m:#b}");
        for c in cells {
            for p in cell_points(c) {
                ensure!(
                    label,
                    free_at(&p),
                    "split {m:#b}: point {p:?} of {c:?} is blocked"
                );
            }
            match c {
                FreeCell3::Face { interior } => {
                    let f = iv(interior);
                    ensure!(
                        label,
                        !blocking.iter().any(|r| in_closed(r, &f)),
                        "split {m:#b}: face interior {interior:?} on a blocking region's closure"
                    );
                    for e in &pert {
                        let g = perturb(&k, interior, e);
                        ensure!(
                            label,
                            free_at(&g),
                            "split {m:#b}: face interior {interior:?} not strictly inside (towards {e:?})"
                        );
                    }
                }
                FreeCell3::At(p) => {
                    // (a perturbation along p is p itself)
                    for e in pert.iter().filter(|e| !is_zero3(&cross3(p, e))) {
                        let g = perturb(&k, p, e);
                        ensure!(
                            label,
                            !free_at(&g),
                            "split {m:#b}: the isolated free direction {p:?} bounds a larger free cell (towards {e:?})"
                        );
                    }
                }
                FreeCell3::Arc { from, to, normal } => {
                    ensure!(
                        label,
                        dot3(normal, from).is_zero() && dot3(normal, to).is_zero(),
                        "split {m:#b}: the ends of {c:?} are off its circle"
                    );
                    let mid = arc_interior(normal, from, to);
                    for e in pert.iter().filter(|e| !dot3(normal, e).is_zero()) {
                        let g = perturb(&k, &mid, e);
                        ensure!(
                            label,
                            !free_at(&g),
                            "split {m:#b}: the free arc {c:?} bounds a free face (towards {e:?})"
                        );
                    }
                }
                FreeCell3::Circle { normal } => {
                    for p in circle_points(normal) {
                        for e in pert.iter().filter(|e| !dot3(normal, e).is_zero()) {
                            ensure!(
                                label,
                                !free_at(&perturb(&k, &p, e)),
                                "split {m:#b}: the free circle {normal:?} bounds a free face"
                            );
                        }
                    }
                }
            }
        }
    }
    free
}

fn rational(p: i64, q: i64) -> BigRational {
    BigRational::new(p.into(), q.into())
}

prop_compose! {
    fn box_params()(k in 2u32..=4, parts in 2usize..=6, empty in 0u32..=40)
        (boxes in parts..=((k as usize).pow(3)).min(parts + 5), k in Just(k), parts in Just(parts),
         empty in Just(empty)) -> BoxGridParams {
        BoxGridParams { k, parts, boxes, empty_percent: empty }
    }
}

prop_compose! {
    /// Smaller assemblies, for the big-integer kernel.
    fn small_box_params()(k in 2u32..=3, parts in 2usize..=4, empty in 0u32..=40)
        (boxes in parts..=((k as usize).pow(3)).min(parts + 2), k in Just(k), parts in Just(parts),
         empty in Just(empty)) -> BoxGridParams {
        BoxGridParams { k, parts, boxes, empty_percent: empty }
    }
}

prop_compose! {
    fn translation()(t in proptest::array::uniform3((-9i64..=9, 1i64..=4))) -> [BigRational; 3] {
        t.map(|(p, q)| rational(p, q))
    }
}

proptest! {
    #![proptest_config(crate::prop_config(256))]
    #[test]
    fn box_assemblies_match_the_oracle(params in box_params(), seed in any::<u64>()) {
        check_against_oracle(&format!("{params:?} seed {seed}"), &random_box_assembly(&params, seed), seed ^ 0x5eed, true);
    }

    #[test]
    fn rotated_box_assemblies_match_the_oracle(
        params in box_params(), seed in any::<u64>(), qseed in any::<u64>(), t in translation()
    ) {
        let q = random_quaternion(qseed, 2);
        let parts = transform_parts(&random_box_assembly(&params, seed), q, &t);
        check_against_oracle(&format!("{params:?} seed {seed} rotated by {q:?}"), &parts, seed ^ 0x5eed, true);
    }
}

#[test]
fn oracle_on_hand_examples() {
    let d = |x: i64, y: i64, z: i64| -> D3 { [x.into(), y.into(), z.into()] };
    let layout = |boxes: &[([i64; 3], [i64; 3])]| -> Vec<PartInput3> {
        let l: Vec<Vec<GridBox>> = boxes
            .iter()
            .map(|&(lo, hi)| vec![GridBox::new(lo, hi)])
            .collect();
        parts_from_boxes(&l, "P")
    };
    // a cube resting on another: the top one leaves in the closed upper hemisphere
    let o = Oracle::new(&layout(&[([0, 0, 0], [1, 1, 1]), ([0, 0, 1], [1, 1, 2])]));
    for (dir, free) in [
        (d(0, 0, 1), true),
        (d(1, 0, 0), true),
        (d(1, 1, 0), true),
        (d(3, -2, 1), true),
        (d(1, 0, -1), false),
        (d(0, 0, -1), false),
    ] {
        assert_eq!(can_move(&o.blockers(&dir), 0b10), free, "{dir:?}");
        // the bottom one moves along the opposite directions
        assert_eq!(can_move(&o.blockers(&neg3(&dir)), 0b01), free, "{dir:?}");
    }
    // a peg in a tight channel (four walls around it): only ±z
    let o = Oracle::new(&layout(&[
        ([1, 1, 0], [2, 2, 1]),
        ([0, 0, 0], [1, 3, 1]),
        ([2, 0, 0], [3, 3, 1]),
        ([1, 0, 0], [2, 1, 1]),
        ([1, 2, 0], [2, 3, 1]),
    ]));
    assert!(can_move(&o.blockers(&d(0, 0, 1)), 1));
    assert!(can_move(&o.blockers(&d(0, 0, -1)), 1));
    for dir in [d(1, 0, 1), d(0, 1, 5), d(1, 1, 100), d(1, 0, 0)] {
        assert!(!can_move(&o.blockers(&dir), 1), "{dir:?}");
    }
    // diagonal neighbours sharing only an edge: blocked only in the open quarter towards
    // the other, and free on its boundary
    let o = Oracle::new(&layout(&[([0, 0, 0], [1, 1, 1]), ([1, 1, 0], [2, 2, 1])]));
    assert!(!can_move(&o.blockers(&d(1, 1, 0)), 1));
    assert!(!can_move(&o.blockers(&d(1, 5, 3)), 1));
    assert!(can_move(&o.blockers(&d(1, 0, 0)), 1));
    assert!(can_move(&o.blockers(&d(0, 1, 7)), 1));
    assert!(can_move(&o.blockers(&d(-1, 1, 0)), 1));
    // far apart: blocked exactly in the directions that sweep into the other
    let o = Oracle::new(&layout(&[([0, 0, 0], [1, 1, 1]), ([5, 0, 0], [6, 1, 1])]));
    assert!(!can_move(&o.blockers(&d(1, 0, 0)), 1));
    assert!(!can_move(&o.blockers(&d(5, 0, 0)), 1));
    // x from [0, 1] to [5, 6], y in [0, 1]: along (4, 1, 0) the corner (1, 1) slides exactly
    // over the corner (5, 1) — a graze, free; steeper is free, flatter is blocked
    assert!(can_move(&o.blockers(&d(4, 1, 0)), 1));
    assert!(can_move(&o.blockers(&d(3, 1, 0)), 1));
    assert!(!can_move(&o.blockers(&d(5, 1, 0)), 1));
    // the facets and edges found by brute force
    let cube = o.pieces[0].clone();
    assert_eq!(cube.facets.len(), 6);
    assert_eq!(cube.edges.len(), 3);
}

#[test]
fn structured_families_match_the_oracle() {
    check_against_oracle("box_stack(4)", &box_stack(4), 1, true);
    check_against_oracle("cube_slab(2)", &cube_slab(2), 2, true);
    check_against_oracle("brick_wall(2, 2, 1)", &brick_wall(2, 2, 1), 3, true);
    check_against_oracle("brick_wall(1, 2, 2)", &brick_wall(1, 2, 2), 4, true);
    let t = [rational(1, 2), rational(-3, 4), rational(2, 3)];
    let wall = transform_parts(&brick_wall(2, 2, 1), [2, 1, -1, 1], &t);
    check_against_oracle("rotated brick_wall(2, 2, 1)", &wall, 5, true);
    let slab = transform_parts(&cube_slab(2), [3, 1, 2, -1], &t);
    check_against_oracle("rotated cube_slab(2)", &slab, 6, true);
    // interlocked: a cube enclosed in a shell of six boxes (one part), and the same rotated
    let b = GridBox::new;
    let shell = vec![
        vec![
            b([0, 0, 0], [3, 3, 1]),
            b([0, 0, 2], [3, 3, 3]),
            b([0, 0, 1], [1, 3, 2]),
            b([2, 0, 1], [3, 3, 2]),
            b([1, 0, 1], [2, 1, 2]),
            b([1, 2, 1], [2, 3, 2]),
        ],
        vec![b([1, 1, 1], [2, 2, 2])],
    ];
    let shell = parts_from_boxes(&shell, "E");
    assert!(check_against_oracle("enclosed cube", &shell, 7, true).is_empty());
    let shell = transform_parts(&shell, [1, 2, 3, 4], &t);
    assert!(check_against_oracle("rotated enclosed cube", &shell, 8, true).is_empty());
}

/// The free cells of a split, as a sorted list of their debug forms (a canonical form for
/// comparing two kernels' answers).
fn cells_key(cells: &[FreeCell3]) -> Vec<String> {
    let mut k: Vec<String> = cells.iter().map(|c| format!("{c:?}")).collect();
    k.sort();
    k
}

proptest! {
    #![proptest_config(crate::prop_config(256))]
    /// The same assembly scaled by `2^61 + 1` and shifted by about `2^63` (grid coordinates
    /// beyond `Exact`'s `2^60`): `Exact` refuses it, `ExactBig` gives the same arrangement
    /// counts, the same splits and the same free cells as `Exact` on the original (every
    /// direction is a primitive integer vector, invariant under the homothety).
    #[test]
    fn exact_big_gives_identical_splits(
        params in small_box_params(), seed in any::<u64>(), qseed in any::<u64>(),
        rotate in any::<bool>(), t in translation()
    ) {
        let mut parts = random_box_assembly(&params, seed);
        if rotate {
            parts = transform_parts(&parts, random_quaternion(qseed, 2), &t);
        }
        let scale = (BigInt::one() << 61u32) + 1;
        let shift = [BigInt::from(3) << 62u32, -(BigInt::one() << 63u32), BigInt::from(5)];
        let small = Assembly3::new(None, parts.clone()).unwrap();
        let big = Assembly3::new(None, scale_parts(&parts, &scale, &shift)).unwrap();
        prop_assert!(small.fits_exact_i64());
        prop_assert!(!big.fits_exact_i64());
        prop_assert!(TranslationNdbg3::<Exact>::new(&big).is_err());
        let a = TranslationNdbg3::<Exact>::new(&small).unwrap();
        let b = TranslationNdbg3::<ExactBig>::new(&big).unwrap();
        check_arrangement("ExactBig", &b.arrangement);
        prop_assert_eq!(a.arrangement.cell_counts(), b.arrangement.cell_counts());
        let n = small.parts.len();
        let sa = partition_all(&a, &PartSet::full(n), usize::MAX).unwrap();
        let sb = partition_all(&b, &PartSet::full(n), usize::MAX).unwrap();
        let key = |s: &apart::plan::CellSplit<apart::plan::S2Cell>| mask(&s.moving);
        let ma: BTreeSet<u64> = sa.splits.iter().map(key).collect();
        let mb: BTreeSet<u64> = sb.splits.iter().map(key).collect();
        prop_assert_eq!(&ma, &mb);
        for m in ma {
            let (mv, rest) = (set_of(n, m), set_of(n, ((1u64 << n) - 1) & !m));
            let ca = cells_key(&a.describe(&a.free_set(&mv, &rest)));
            let cb = cells_key(&b.describe(&b.free_set(&mv, &rest)));
            prop_assert_eq!(ca, cb, "free cells of split {:#b}", m);
        }
    }
}

const SPLIT_STARS: [(&str, &str); 3] = [
    (
        "split_star_decomposed",
        include_str!("../../fixtures/3d/sgal/split_star_decomposed.obj"),
    ),
    (
        "split_star_decomposed-5",
        include_str!("../../fixtures/3d/sgal/split_star_decomposed-5.obj"),
    ),
    (
        "split_star_decomposed-8",
        include_str!("../../fixtures/3d/sgal/split_star_decomposed-8.obj"),
    ),
];

/// The SGAL split star (Fogel & Halperin's benchmark, `../shared/data/sgal/README.md`), its
/// six parts decomposed into 18, 30 and 48 convex pieces: each file against the oracle (every
/// subset, every candidate direction; the free cells of the 48-piece file are not described,
/// only its blocking regions checked: `free_set` takes seconds there), and the three files give
/// the same splits and the same free sets — every reported free direction of one file (points,
/// arc ends and interior points, circle points, face interiors) is free in the others, every
/// face interior outside the closure of their blocking regions.
#[test]
fn sgal_split_star_decompositions_agree() {
    let mut answers = Vec::new();
    for (k, (name, text)) in SPLIT_STARS.iter().enumerate() {
        let (_, parts) = apart::io::parts3_from_obj(text).unwrap();
        let names: Vec<String> = parts.iter().map(|p| p.name.clone()).collect();
        answers.push((names, check_against_oracle(name, &parts, k as u64, k < 2)));
    }
    assert!(!answers[0].1.is_empty());
    for (a, (names_a, splits_a)) in answers.iter().enumerate() {
        for (b, (names_b, splits_b)) in answers.iter().enumerate() {
            let (na, nb) = (SPLIT_STARS[a].0, SPLIT_STARS[b].0);
            assert_eq!(names_a, names_b, "the parts of {na} and {nb}");
            let ka: Vec<&u64> = splits_a.keys().collect();
            let kb: Vec<&u64> = splits_b.keys().collect();
            assert_eq!(ka, kb, "the splits of {na} and {nb}");
            for (m, (_, cells)) in splits_a {
                let blocking_b = &splits_b[m].0;
                for c in cells {
                    for p in cell_points(c) {
                        assert!(
                            !blocking_b.iter().any(|r| in_open(r, &iv(&p))),
                            "split {m:#b}: {p:?} of {c:?} ({na}) is blocked in {nb}"
                        );
                    }
                    if let FreeCell3::Face { interior } = c {
                        assert!(
                            !blocking_b.iter().any(|r| in_closed(r, &iv(interior))),
                            "split {m:#b}: the free face around {interior:?} of {na} is not inside the free set of {nb}"
                        );
                    }
                }
            }
        }
    }
}
