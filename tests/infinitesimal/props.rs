//! Property tests on random small contact models with degenerate contacts (repeated points
//! and normals, four coplanar points per face contact, vertex-vertex `any_of`, cylinders,
//! threads): the locally free splits of the search equal those of a brute force over all
//! subsets with the LP (an independent code path, every certificate verified), and those of
//! both NDBGs (rays of the arrangement, witness twists); every kernel runs, exact is the
//! oracle; witnesses re-check exactly; simplification and the JSON round trip keep answers;
//! the blocking graphs of every face of the full arrangement give the same splits as its rays.

use super::common::{brute, search, splits_of};
use apart::blocking::{Ndbg, PartSet};
use apart::contact::{ContactRows, simplify};
use apart::exact::{Exact, ExactBig, NaiveF64, RobustF64};
use apart::families::random_contact_model;
use apart::io::contact::{contact_model_from_json, contact_model_to_json};
use apart::plan::{Infinitesimal, InfinitesimalNdbg, MotionKind, disassemble, partition_all};
use num_bigint::BigUint;
use proptest::prelude::*;
use std::collections::BTreeSet;

fn moving_sets<N: Ndbg>(ndbg: &N, n: usize) -> BTreeSet<Vec<usize>> {
    partition_all(ndbg, &PartSet::full(n), 100_000)
        .unwrap()
        .splits
        .iter()
        .map(|s| s.moving.to_vec())
        .collect()
}

fn check_model(rows: &ContactRows) -> Result<(), TestCaseError> {
    let n = rows.part_count();
    let oracle = brute::<Exact>(rows);
    let found = search::<Exact>(rows).map_err(TestCaseError::fail)?;
    prop_assert_eq!(&splits_of(&found), &oracle);
    prop_assert_eq!(found.count, Some(BigUint::from(oracle.len())));
    for s in &found.splits {
        let moving: Vec<bool> = (0..n).map(|i| s.moving.contains(i)).collect();
        let c = rows.check_twist(&moving, &s.twist);
        prop_assert!(c.allowed, "witness {:?}", s.twist);
        prop_assert_eq!(c.separating, s.kind == MotionKind::Separating);
    }
    // the oracle on the other exact kernel
    prop_assert_eq!(&brute::<ExactBig>(rows), &oracle);
    // every kernel (small integer rows: the float kernels see them exactly)
    for other in [
        search::<ExactBig>(rows),
        search::<RobustF64>(rows),
        search::<NaiveF64>(rows),
    ] {
        let other = other.map_err(TestCaseError::fail)?;
        prop_assert_eq!(&splits_of(&other), &oracle);
    }
    let keys: BTreeSet<Vec<usize>> = oracle.keys().cloned().collect();
    // the paper's method: rays of the arrangement
    let rays = InfinitesimalNdbg::<Exact>::new(rows.clone())
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert_eq!(&moving_sets(&rays, n), &keys);
    // the witness NDBG, and disassembly on it
    let planner = Infinitesimal::<Exact>::new(rows.clone())
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert_eq!(&moving_sets(&planner, n), &keys);
    if let Ok(steps) = disassemble(&planner, &PartSet::full(n)).unwrap() {
        for st in steps {
            let s = &st.split;
            let moving: Vec<bool> = (0..n).map(|i| s.moving.contains(i)).collect();
            let rest: Vec<bool> = (0..n).map(|i| s.rest.contains(i)).collect();
            // each step's twist is allowed between its two sides (removed parts ignored)
            let twist = planner.cell_motion(s.cell, s.reversed);
            prop_assert!(rows.check_split(&moving, &rest, &twist).allowed);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(crate::prop_config(48))]

    #[test]
    fn planar_search_matches_brute_force(parts in 2usize..=6, extra in 0usize..=12, seed in any::<u64>()) {
        let m = random_contact_model(2, parts, parts - 1 + extra, seed);
        check_model(&m.rows())?;
    }

    #[test]
    fn spatial_search_matches_brute_force(parts in 2usize..=5, extra in 0usize..=10, seed in any::<u64>()) {
        let m = random_contact_model(3, parts, parts - 1 + extra, seed);
        check_model(&m.rows())?;
    }

    #[test]
    fn simplification_and_json_keep_the_answer(dim in 2usize..=3, parts in 2usize..=5, extra in 0usize..=10, seed in any::<u64>()) {
        let m = random_contact_model(dim, parts, parts - 1 + extra, seed);
        let back = contact_model_from_json(&contact_model_to_json(&m)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(&back, &m);
        let s = simplify(&m);
        prop_assert!(s.rows().rows.len() <= m.rows().rows.len());
        let a = brute::<Exact>(&m.rows());
        let b = brute::<Exact>(&s.rows());
        prop_assert_eq!(a, b);
    }
}

proptest! {
    #![proptest_config(crate::prop_config(16))]

    /// Moving a model by an exact rigid motion keeps its locally free splits and their kinds.
    #[test]
    fn rigid_motions_keep_the_answer(dim in 2usize..=3, parts in 2usize..=4, extra in 0usize..=6, seed in any::<u64>()) {
        let m = random_contact_model(dim, parts, parts - 1 + extra, seed);
        let mm = apart::families::moved(&m, seed ^ 0x9e37);
        let a = splits_of(&search::<Exact>(&m.rows()).map_err(TestCaseError::fail)?);
        let b = splits_of(&search::<Exact>(&mm.rows()).map_err(TestCaseError::fail)?);
        prop_assert_eq!(a, b);
    }
}

/// The moving sets (first part fixed) free at some nonzero face of the *full* arrangement of
/// the rows: every face of every dimension carries one blocking graph (Wilson et al. 1995,
/// Section 6); `S` is free at a face when every constraint across the split has an
/// alternative whose rows keep their sign (oriented by the side that moves) on that face.
fn free_at_some_face(rows: &ContactRows) -> BTreeSet<Vec<usize>> {
    use apart::arrangement::hyperplane::{Arrangement, Options};
    use apart::exact::Sign;
    let n = rows.part_count();
    let arr = Arrangement::build::<Exact>(&rows.rows, &Options::faces()).expect("small model");
    let faces = arr.faces().expect("faces were enumerated");
    let mut out = BTreeSet::new();
    for mask in 0u32..(1 << (n - 1)) {
        let moving: Vec<bool> = (0..n).map(|i| i > 0 && mask >> (i - 1) & 1 == 1).collect();
        if !moving.iter().any(|&m| m) {
            continue;
        }
        let free = faces.iter().filter(|f| f.dimension >= 1).any(|f| {
            rows.constraints.iter().all(|c| {
                let [a, b] = c.parts;
                let s = match (moving[a], moving[b]) {
                    (true, false) => Sign::Positive,
                    (false, true) => Sign::Negative,
                    _ => return true,
                };
                c.alternatives
                    .iter()
                    .any(|alt| alt.iter().all(|&r| !(f.signs.get(r) * s).is_negative()))
            })
        });
        if free {
            out.insert((0..n).filter(|&i| moving[i]).collect());
        }
    }
    out
}

proptest! {
    #![proptest_config(crate::prop_config(16))]

    /// "Rays suffice": the splits free at some face of the full arrangement (all dimensions)
    /// are exactly those the brute force finds, and those of the ray NDBG.
    #[test]
    fn full_arrangement_cross_check(dim in 2usize..=3, parts in 2usize..=4, extra in 0usize..=5, seed in any::<u64>()) {
        let m = random_contact_model(dim, parts, parts - 1 + extra, seed);
        let rows = m.rows();
        let keys: BTreeSet<Vec<usize>> = brute::<Exact>(&rows).keys().cloned().collect();
        prop_assert_eq!(&free_at_some_face(&rows), &keys);
        let ndbg = InfinitesimalNdbg::<Exact>::new(rows.clone())
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(&moving_sets(&ndbg, rows.part_count()), &keys);
    }
}

/// Regression (issue 10, found by a fresh seed): `simplify` dropped an `any_of` implied by a
/// polygon of the same pair although another of its alternatives, with another normal, is
/// strictly positive on a twist that keeps the polygon's rows at zero. The raw model calls
/// that twist separating (a row of a holding alternative breaks), so the split `[2]` was
/// separating before simplification and sliding after it. Both must agree, exactly.
#[test]
fn simplification_keeps_kinds_regression() {
    let m = random_contact_model(2, 4, 4 - 1 + 4, 16072341314101985399);
    let s = simplify(&m);
    assert_eq!(brute::<Exact>(&m.rows()), brute::<Exact>(&s.rows()));
    let found = search::<Exact>(&s.rows()).unwrap();
    assert_eq!(splits_of(&found), brute::<Exact>(&m.rows()));
}
