//! Contacts computed from geometry (planar and polyhedral assemblies), checked against code
//! paths that know nothing of them:
//!
//! - **small motions, exactly**: a twist moves the pieces of one side by `ε` (an exact rational
//!   rotation, Cayley's `tan(θ/2)` form, and a translation, `ε = 2^-30`); when every contact
//!   across the split has an alternative with all rows strictly positive, the moved pieces must
//!   not overlap the fixed ones, and when some contact has a strictly negative row in every
//!   alternative, they must (exact convex intersection of the moved pieces);
//! - **translations**: every split the single-translation planner finds is locally free, and
//!   its free direction `d` gives an allowed twist `(d, 0)`;
//! - **simplification**: the merged contacts give the same locally free splits, with the same
//!   kinds, as the raw ones.
//!
//! Generators: the degenerate random planar families (`families::random_assembly`: shared
//! edges, T-junctions, slots, diagonal cuts), walls, and the polyhedral fixtures.

use super::common::{search, splits_of};
use apart::blocking::{Ndbg, PartSet};
use apart::contact::{ContactRows, planar_contacts, polyhedral_contacts, simplify};
use apart::exact::lp::{Constraint, solve_checked};
use apart::exact::{Exact, Sign};
use apart::exact::{RowSet, linalg};
use apart::families::{Family, SplitMix64, random_assembly, wall};
use apart::geom2::{Assembly2, interior_witness};
use apart::geom3::Assembly3;
use apart::io::load::{Model, load_model};
use apart::plan::{TranslationNdbg2, TranslationNdbg3, partition_all};
use num_bigint::BigInt;
use num_rational::BigRational;
use proptest::prelude::*;
use std::path::Path;

/// How a twist acts on the constraints across a split, to first order.
#[derive(Debug, PartialEq, Eq)]
enum Verdict {
    /// Every contact across has an alternative with every row strictly positive.
    StrictlyAllowed,
    /// Some contact across has a strictly negative row in every alternative.
    StrictlyViolated,
    /// Decided only at higher order.
    Degenerate,
}

fn verdict(rows: &ContactRows, moving: &[bool], twist: &[BigInt]) -> Verdict {
    let mut all_strict = true;
    for c in &rows.constraints {
        let (a, b) = (moving[c.parts[0]], moving[c.parts[1]]);
        if a == b {
            continue;
        }
        let s = if a { Sign::Positive } else { Sign::Negative };
        let signs: Vec<Vec<Sign>> = c
            .alternatives
            .iter()
            .map(|alt| alt.iter().map(|&r| rows.row_sign(r, twist) * s).collect())
            .collect();
        if signs.iter().all(|alt| alt.iter().any(|x| x.is_negative())) {
            return Verdict::StrictlyViolated;
        }
        if !signs.iter().any(|alt| alt.iter().all(|x| x.is_positive())) {
            all_strict = false;
        }
    }
    if all_strict {
        Verdict::StrictlyAllowed
    } else {
        Verdict::Degenerate
    }
}

fn q(x: i64) -> BigRational {
    BigRational::from_integer(x.into())
}

fn eps() -> BigRational {
    BigRational::new(1.into(), BigInt::from(1) << 30usize)
}

/// The pieces of the moving side moved by `ε·twist` overlap a fixed piece (planar).
fn overlaps2(asm: &Assembly2, moving: &[bool], twist: &[BigInt]) -> bool {
    let e = eps();
    let t = &e * BigRational::from_integer(twist[2].clone()) / q(2);
    let den = q(1) + &t * &t;
    let (c, s) = ((q(1) - &t * &t) / &den, &t * q(2) / &den);
    let (vx, vy) = (
        &e * BigRational::from_integer(twist[0].clone()),
        &e * BigRational::from_integer(twist[1].clone()),
    );
    let pieces = |i: usize| -> Vec<Vec<[BigRational; 2]>> {
        asm.parts[i]
            .pieces
            .iter()
            .map(|p| p.iter().map(|v| asm.rational(v)).collect())
            .collect()
    };
    let n = asm.parts.len();
    for i in (0..n).filter(|&i| moving[i]) {
        let moved: Vec<Vec<[BigRational; 2]>> = pieces(i)
            .iter()
            .map(|p| {
                p.iter()
                    .map(|[x, y]| [&c * x - &s * y + &vx, &s * x + &c * y + &vy])
                    .collect()
            })
            .collect();
        for j in (0..n).filter(|&j| !moving[j]) {
            for a in &moved {
                for b in pieces(j) {
                    if interior_witness(a, &b).is_some() {
                        return true;
                    }
                }
            }
        }
    }
    false
}

/// Whether the interiors of two convex polytopes (vertex lists) meet: iff no plane weakly
/// separates them, i.e. iff the cone of `(a, b)` with `a·p ≤ b ≤ a·q` (p in the first, q in the
/// second) is `{0}` (a nonzero solution has `a ≠ 0`). Decided by the exact LP with its
/// certificate checked, and a rank (not the planner's code).
fn interiors_meet(a: &[[BigRational; 3]], b: &[[BigRational; 3]]) -> bool {
    let mut rows: Vec<Vec<BigRational>> = Vec::new();
    for p in a {
        rows.push(vec![-&p[0], -&p[1], -&p[2], q(1)]);
    }
    for x in b {
        rows.push(vec![x[0].clone(), x[1].clone(), x[2].clone(), q(-1)]);
    }
    let mut sum = vec![q(0); 4];
    for r in &rows {
        for (s, x) in sum.iter_mut().zip(r) {
            *s += x;
        }
    }
    let mut all = rows.clone();
    all.push(sum);
    let mut pattern = vec![Constraint::NonNegative; rows.len()];
    pattern.push(Constraint::Positive);
    let set = RowSet::new(4, all).unwrap();
    let report = solve_checked::<Exact>(&set, &pattern).unwrap();
    if report.answer.is_feasible() {
        return false;
    }
    linalg::rank::<Exact>(&RowSet::new(4, rows).unwrap()).unwrap() == 4
}

/// The same in space: the rotation is Cayley's `(I − K)⁻¹(I + K)`, `K` the cross-product
/// matrix of `ε·ω/2`.
fn overlaps3(asm: &Assembly3, moving: &[bool], twist: &[BigInt]) -> bool {
    let e = eps();
    let r = |k: usize| &e * BigRational::from_integer(twist[k].clone());
    let w = [r(3) / q(2), r(4) / q(2), r(5) / q(2)];
    let v = [r(0), r(1), r(2)];
    // R = I + 2/(1 + |w|²) · (K + K²) for the unit-free Cayley form
    let nn = &w[0] * &w[0] + &w[1] * &w[1] + &w[2] * &w[2];
    let f = q(2) / (q(1) + nn);
    let cross = |a: &[BigRational; 3], b: &[BigRational; 3]| {
        [
            &a[1] * &b[2] - &a[2] * &b[1],
            &a[2] * &b[0] - &a[0] * &b[2],
            &a[0] * &b[1] - &a[1] * &b[0],
        ]
    };
    let rotate = |p: &[BigRational; 3]| {
        let kp = cross(&w, p);
        let kkp = cross(&w, &kp);
        [0, 1, 2].map(|m| &p[m] + &f * (&kp[m] + &kkp[m]) + &v[m])
    };
    let pieces = |i: usize| -> Vec<Vec<[BigRational; 3]>> {
        asm.parts[i]
            .pieces
            .iter()
            .map(|p| p.iter().map(|x| asm.rational(x)).collect())
            .collect()
    };
    let n = asm.parts.len();
    for i in (0..n).filter(|&i| moving[i]) {
        let moved: Vec<Vec<[BigRational; 3]>> = pieces(i)
            .iter()
            .map(|p| p.iter().map(rotate).collect())
            .collect();
        for j in (0..n).filter(|&j| !moving[j]) {
            for a in &moved {
                for b in pieces(j) {
                    if interiors_meet(a, &b) {
                        return true;
                    }
                }
            }
        }
    }
    false
}

fn random_twist(rng: &mut SplitMix64, d: usize) -> Vec<BigInt> {
    loop {
        let t: Vec<BigInt> = (0..d)
            .map(|_| BigInt::from(rng.below(5) as i64 - 2))
            .collect();
        if t.iter().any(|x| x.sign() != num_bigint::Sign::NoSign) {
            return t;
        }
    }
}

fn random_split(rng: &mut SplitMix64, n: usize) -> Vec<bool> {
    loop {
        let m: Vec<bool> = (0..n).map(|i| i > 0 && rng.chance(1, 2)).collect();
        if m.iter().any(|&b| b) {
            return m;
        }
    }
}

/// Every translation split is locally free, with `(d, 0)` allowed.
fn translations_are_local_motions2(asm: &Assembly2, rows: &ContactRows) {
    let t = TranslationNdbg2::<Exact>::new(asm).unwrap();
    let n = asm.parts.len();
    let found = partition_all(&t, &PartSet::full(n), 100_000).unwrap();
    let local = splits_of(&search::<Exact>(rows).unwrap());
    for s in &found.splits {
        assert!(local.contains_key(&s.moving.to_vec()), "{:?}", s.moving);
        let d = t.pick_motion(&t.free_set(&s.moving, &s.rest)).unwrap();
        let moving: Vec<bool> = (0..n).map(|i| s.moving.contains(i)).collect();
        let twist = vec![d[0].clone(), d[1].clone(), BigInt::from(0)];
        assert!(rows.check_twist(&moving, &twist).allowed, "{twist:?}");
    }
}

fn planar_case(asm: &Assembly2, seed: u64) {
    let raw = planar_contacts(asm);
    let simple = simplify(&raw);
    let rows = simple.rows();
    // simplification keeps, for every twist, whether it is allowed and whether it separates:
    // the locally free splits and their kinds are the same
    let before = splits_of(&search::<Exact>(&raw.rows()).unwrap());
    let after = splits_of(&search::<Exact>(&rows).unwrap());
    assert_eq!(before, after, "simplification changed an answer");
    translations_are_local_motions2(asm, &rows);
    let mut rng = SplitMix64::new(seed);
    let n = asm.parts.len();
    for _ in 0..6 {
        let moving = random_split(&mut rng, n);
        let twist = random_twist(&mut rng, 3);
        match verdict(&rows, &moving, &twist) {
            Verdict::StrictlyAllowed => {
                assert!(!overlaps2(asm, &moving, &twist), "{moving:?} {twist:?}")
            }
            Verdict::StrictlyViolated => {
                assert!(overlaps2(asm, &moving, &twist), "{moving:?} {twist:?}")
            }
            Verdict::Degenerate => {}
        }
    }
}

proptest! {
    #![proptest_config(crate::prop_config(24))]

    #[test]
    fn planar_contacts_are_exact_first_order(f in 0usize..4, parts in 2usize..=6, seed in any::<u64>()) {
        let g = random_assembly(Family::ALL[f], parts, seed);
        let asm = g.assembly().unwrap();
        planar_case(&asm, seed);
    }
}

#[test]
fn wall_contacts() {
    let asm = wall(3, 3).assembly().unwrap();
    planar_case(&asm, 3);
    // a running bond: the top bricks lift off, the bottom row is held by those above
    let rows = simplify(&planar_contacts(&asm)).rows();
    assert!(!search::<Exact>(&rows).unwrap().splits.is_empty());
}

fn polyhedral(path: &Path) -> Assembly3 {
    match load_model(path).unwrap() {
        Model::Polyhedral(a) => a,
        Model::Planar(_) => panic!("{} is planar", path.display()),
    }
}

#[test]
fn polyhedral_contacts_are_exact_first_order() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files = [
        "fixtures/3d/stack3d.json",
        "fixtures/3d/peg_square_hole.json",
        "fixtures/3d/box_in_open_box.json",
        "fixtures/3d/chain_links.json",
        "fixtures/contact/peg_in_hole_geometry.json",
        "fixtures/contact/crossed_ridges.json",
        "fixtures/contact/apex_to_apex.json",
    ];
    let mut rng = SplitMix64::new(11);
    let mut decided = 0;
    for f in files {
        let asm = polyhedral(&root.join(f));
        let raw = polyhedral_contacts(&asm).unwrap();
        let rows = simplify(&raw).rows();
        let local = splits_of(&search::<Exact>(&rows).unwrap());
        assert_eq!(
            local,
            splits_of(&search::<Exact>(&raw.rows()).unwrap()),
            "{f}"
        );
        // translations
        let t = TranslationNdbg3::<Exact>::new(&asm).unwrap();
        let n = asm.parts.len();
        for s in &partition_all(&t, &PartSet::full(n), 100_000)
            .unwrap()
            .splits
        {
            assert!(
                local.contains_key(&s.moving.to_vec()),
                "{f}: {:?}",
                s.moving
            );
            let d = t.pick_motion(&t.free_set(&s.moving, &s.rest)).unwrap();
            let moving: Vec<bool> = (0..n).map(|i| s.moving.contains(i)).collect();
            let mut twist = d.to_vec();
            twist.extend([0, 0, 0].map(BigInt::from));
            assert!(rows.check_twist(&moving, &twist).allowed, "{f}: {twist:?}");
        }
        // small motions
        for _ in 0..4 {
            let moving = random_split(&mut rng, n);
            let twist = random_twist(&mut rng, 6);
            match verdict(&rows, &moving, &twist) {
                Verdict::StrictlyAllowed => {
                    decided += 1;
                    assert!(
                        !overlaps3(&asm, &moving, &twist),
                        "{f}: {moving:?} {twist:?}"
                    )
                }
                Verdict::StrictlyViolated => {
                    decided += 1;
                    assert!(
                        overlaps3(&asm, &moving, &twist),
                        "{f}: {moving:?} {twist:?}"
                    )
                }
                Verdict::Degenerate => {}
            }
        }
    }
    assert!(
        decided >= 10,
        "only {decided} motions decided at first order"
    );
}
