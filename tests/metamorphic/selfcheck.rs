//! Checks of the test library itself: the transforms are what they claim (similarities,
//! exact inverses, twists pushed forward as velocity fields, cuts that tile), and the
//! relations can fail (a wrongly mapped answer is told apart from the right one).

use super::answers::{check_witnesses, local, map_translation2, translation2};
use super::contact_transforms::{Sim2OrSim3, sim_model};
use super::families::{assemble2, random_rotation2, random_rotation3, random_scale, shuffled};
use super::infinitesimal::rows2;
use super::planar::planar_parts;
use super::transforms::*;
use super::{Tally, root};
use apart::families::SplitMix64;
use num_bigint::BigInt;
use num_traits::{Signed, Zero};

fn frac(rng: &mut SplitMix64) -> Q {
    qf(rng.below(21) as i64 - 10, 1 + rng.below(6) as i64)
}

fn small_int(rng: &mut SplitMix64) -> BigInt {
    BigInt::from(rng.below(7) as i64 - 3)
}

/// `Some(Some(k))` when `a = k·b` with `k > 0`, `Some(None)` when both are zero, `None`
/// otherwise.
fn positive_multiple(a: &[Q], b: &[Q]) -> Option<Option<Q>> {
    match a
        .iter()
        .zip(b)
        .find(|(_, y)| !y.is_zero())
        .map(|(x, y)| x / y)
    {
        None => a.iter().all(Zero::is_zero).then_some(None),
        Some(k) => {
            (k.is_positive() && a.iter().zip(b).all(|(x, y)| *x == &k * y)).then_some(Some(k))
        }
    }
}

/// The pushed-forward field is one positive multiple of `M·u` at every point.
fn one_factor(ks: &[Option<Option<Q>>]) -> bool {
    let mut seen: Option<&Q> = None;
    for k in ks {
        match k {
            None => return false,
            Some(None) => {}
            Some(Some(k)) => {
                if seen.is_some_and(|s| s != k) {
                    return false;
                }
                seen = Some(k);
            }
        }
    }
    true
}

#[test]
fn transforms_are_exact_similarities() {
    let tally = Tally::new("the transforms themselves");
    let mut rng = SplitMix64::new(2024);
    for round in 0..40 {
        tally.input();
        // the plane
        let (a, b) = (1 + rng.below(3) as i64, rng.below(4) as i64 - 2);
        let s = random_rotation2(&mut rng)
            .then(&if round % 2 == 0 {
                Sim2::reflection(a, b)
            } else {
                Sim2::identity()
            })
            .then(&Sim2::scaling(random_scale(&mut rng)))
            .then(&Sim2::translation([frac(&mut rng), frac(&mut rng)]));
        let m = &s.m;
        let det = &m[0][0] * &m[1][1] - &m[0][1] * &m[1][0];
        assert_eq!(det.is_negative(), s.reflects, "{}", s.label);
        assert!(
            &m[0][0] * &m[0][1] + &m[1][0] * &m[1][1] == q(0),
            "{}: columns orthogonal",
            s.label
        );
        assert_eq!(
            &m[0][0] * &m[0][0] + &m[1][0] * &m[1][0],
            &m[0][1] * &m[0][1] + &m[1][1] * &m[1][1]
        );
        let p = [frac(&mut rng), frac(&mut rng)];
        assert_eq!(s.inverse().apply(&s.apply(&p)), p, "{}: inverse", s.label);
        // the twist: u'(s(p)) is one positive multiple of M·u(p) for every p
        let tw: Vec<BigInt> = (0..3).map(|_| small_int(&mut rng)).collect();
        let t2 = s.twist(&tw);
        let u = |t: &[BigInt], p: &[Q; 2]| -> [Q; 2] {
            let (vx, vy, w) = (
                Q::from(t[0].clone()),
                Q::from(t[1].clone()),
                Q::from(t[2].clone()),
            );
            [vx - &w * &p[1], vy + &w * &p[0]]
        };
        let ks: Vec<_> = (0..4)
            .map(|_| {
                let p = [frac(&mut rng), frac(&mut rng)];
                positive_multiple(&u(&t2, &s.apply(&p)), &s.linear(&u(&tw, &p)))
            })
            .collect();
        assert!(
            one_factor(&ks),
            "{}: twist {tw:?} ↦ {t2:?} is not the pushed-forward field",
            s.label
        );
        tally.count("planar similarity, inverse and twist");
        // space
        let s = random_rotation3(&mut rng)
            .then(&if round % 2 == 0 {
                Sim3::reflection([1, 2, -2])
            } else {
                Sim3::identity()
            })
            .then(&Sim3::scaling(random_scale(&mut rng)))
            .then(&Sim3::translation([
                frac(&mut rng),
                frac(&mut rng),
                frac(&mut rng),
            ]));
        let s2 = &s.scale * &s.scale;
        for i in 0..3 {
            for j in 0..3 {
                let dot: Q = (0..3).map(|k| &s.m[k][i] * &s.m[k][j]).sum();
                assert_eq!(
                    dot,
                    if i == j { s2.clone() } else { q(0) },
                    "{}: MᵀM = s²I",
                    s.label
                );
            }
        }
        let p = [frac(&mut rng), frac(&mut rng), frac(&mut rng)];
        assert_eq!(s.inverse().apply(&s.apply(&p)), p, "{}: inverse", s.label);
        let tw: Vec<BigInt> = (0..6).map(|_| small_int(&mut rng)).collect();
        let t3 = s.twist(&tw);
        let u = |t: &[BigInt], p: &[Q; 3]| -> [Q; 3] {
            let v: Vec<Q> = t.iter().map(|x| Q::from(x.clone())).collect();
            let c = [
                &v[4] * &p[2] - &v[5] * &p[1],
                &v[5] * &p[0] - &v[3] * &p[2],
                &v[3] * &p[1] - &v[4] * &p[0],
            ];
            [0, 1, 2].map(|i| &v[i] + &c[i])
        };
        let ks: Vec<_> = (0..4)
            .map(|_| {
                let p = [frac(&mut rng), frac(&mut rng), frac(&mut rng)];
                positive_multiple(&u(&t3, &s.apply(&p)), &s.linear(&u(&tw, &p)))
            })
            .collect();
        assert!(
            one_factor(&ks),
            "{}: twist {tw:?} ↦ {t3:?} is not the pushed-forward field",
            s.label
        );
        tally.count("spatial similarity, inverse and twist");
        // cuts tile
        let ring = vec![[q(0), q(0)], [q(4), q(0)], [q(5), q(3)], [q(1), q(4)]];
        let (i, j) = (rng.index(4), rng.index(4));
        if let Some([x, y]) = cut_convex(&ring, i, &qf(1, 3), j, &qf(1, 2)) {
            assert!(is_convex_ccw(&x) && is_convex_ccw(&y));
            assert_eq!(twice_area(&x) + twice_area(&y), twice_area(&ring));
            tally.count("chord cut tiles");
        }
        let order = shuffled(5, &mut rng);
        let mut seen = order.clone();
        seen.sort();
        assert_eq!(seen, vec![0, 1, 2, 3, 4]);
        assert_ne!(order[0], 0);
    }
    tally.finish();
}

#[test]
fn the_relations_can_fail() {
    let tally = Tally::new("the relations tell a wrong mapping apart");
    // single translations: the lidded cup's answer mapped by a rotation is not the answer of
    // the unrotated cup, nor is the rotated cup's answer the unmapped one
    let parts = planar_parts(&root().join("fixtures/2d/lidded_cup.json"));
    tally.input();
    let asm = assemble2(&parts).unwrap();
    let want = translation2(&asm, "cup");
    let rot = Sim2::rotation(3, 4, 5);
    let moved = assemble2(&sim_parts2(&parts, &rot)).unwrap();
    let got = translation2(&moved, "cup");
    let id = |s: &str| s.to_string();
    assert_eq!(
        map_translation2(&want, &id, &rot),
        got,
        "the right mapping agrees"
    );
    assert_ne!(want, got, "an unmapped answer differs");
    let refl = Sim2::reflection(1, 0);
    let mirrored = translation2(&assemble2(&sim_parts2(&parts, &refl)).unwrap(), "cup");
    assert_eq!(map_translation2(&want, &id, &refl), mirrored);
    let mut wrong = refl.clone();
    wrong.reflects = false; // arcs not reversed
    assert_ne!(
        map_translation2(&want, &id, &wrong),
        mirrored,
        "arcs must be reversed"
    );
    tally.count("single translations");
    // infinitesimal: the peg's witness twists, rotated, are allowed on the rotated contacts;
    // unrotated (or with ω not negated by a reflection) they are not
    let parts = planar_parts(&root().join("fixtures/2d/peg_slot.json"));
    tally.input();
    let rows = rows2(&assemble2(&parts).unwrap());
    let want = local(&rows, "holder");
    let rot = Sim2::rotation(3, 4, 5).then(&Sim2::translation([qf(1, 2), q(3)]));
    let rows_rot = rows2(&assemble2(&sim_parts2(&parts, &rot)).unwrap());
    assert!(check_witnesses(&want, &rows_rot, &id, &|t| rot.twist(t)).is_ok());
    assert!(
        check_witnesses(&want, &rows_rot, &id, &|t| t.to_vec()).is_err(),
        "unmapped witnesses"
    );
    tally.count("infinitesimal witnesses");
    // a twist with a rotation: the bolt in the plate's screw motion
    let doc = serde_json::from_str(
        &std::fs::read_to_string(root().join("fixtures/contact/bolt_in_plate.json")).unwrap(),
    )
    .unwrap();
    let m = apart::io::contact::contact_model_from_json(&doc).unwrap();
    tally.input();
    let want = local(&m.rows(), &m.parts[0]);
    let refl = Sim3::reflection([0, 1, 1]).then(&Sim3::translation([q(1), qf(2, 3), q(0)]));
    let moved = sim_model(&m, &Sim2OrSim3::Three(refl.clone()));
    assert!(check_witnesses(&want, &moved.rows(), &id, &|t| refl.twist(t)).is_ok());
    let mut wrong = refl.clone();
    wrong.reflects = false; // ω not negated
    assert!(
        check_witnesses(&want, &moved.rows(), &id, &|t| wrong.twist(t)).is_err(),
        "ω must be negated"
    );
    tally.count("screw witnesses");
    tally.finish();
}
