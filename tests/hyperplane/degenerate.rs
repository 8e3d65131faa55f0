//! Property tests against independent brute force on small degenerate row sets: rays
//! (subsets of rows and their null spaces), faces (sign vectors of sums of rays), cells
//! (Whitney/Zaslavsky), the Euler relation on every arrangement.

use super::brute::{self, Q, to_q};
use super::rowgen::degenerate_rows;
use apart::arrangement::hyperplane::counts::{euler_characteristic, euler_expected};
use apart::arrangement::hyperplane::{Arrangement, Options};
use apart::exact::{Exact, RowSet};
use num_traits::Zero;
use proptest::prelude::*;
use std::collections::BTreeSet;

fn build(d: usize, rows: &[Vec<i64>]) -> (RowSet, Arrangement) {
    let set = RowSet::from_i64(d, rows).unwrap();
    let a = Arrangement::build::<Exact>(&set, &Options::faces()).unwrap();
    (set, a)
}

/// The invariants every arrangement satisfies, checked against the brute-force rank,
/// rays and Whitney's cell count.
fn check_invariants(d: usize, rows: &[Vec<i64>]) -> Result<(), TestCaseError> {
    let (_, a) = build(d, rows);
    let q = to_q(rows);
    let f = a.f_vector().unwrap();
    // Euler relation in R^d, minimal face (lineality space) included
    prop_assert_eq!(euler_characteristic(&f), euler_expected(d));
    let l = d - brute::rank(&q, d);
    prop_assert_eq!(a.lineality_dimension(), l);
    prop_assert_eq!(f[l], 1);
    prop_assert!(f[..l].iter().all(|&x| x == 0));
    if l == 0 {
        // on the sphere S^{d-1}: faces other than the origin are cells of one dimension less
        let sphere: i128 = (1..=d)
            .map(|k| {
                if k % 2 == 1 {
                    f[k] as i128
                } else {
                    -(f[k] as i128)
                }
            })
            .sum();
        prop_assert_eq!(sphere, 1 + if d % 2 == 1 { 1 } else { -1 });
    }
    // lineality basis
    prop_assert_eq!(a.lineality_basis().len(), l);
    for b in a.lineality_basis() {
        for r in &q {
            prop_assert!(brute::dot(r, b).is_zero());
        }
    }
    prop_assert_eq!(brute::rank(a.lineality_basis(), d), l);
    // rays against (r-1)-subsets and their null spaces
    let want: BTreeSet<String> = brute::rays(&q, d).into_keys().collect();
    let got: BTreeSet<String> = a.rays().iter().map(|r| r.signs.to_string()).collect();
    prop_assert_eq!(got.len(), a.rays().len(), "rays are deduplicated");
    prop_assert_eq!(&got, &want);
    if l < d {
        prop_assert_eq!(a.rays().len() as u64, 2 * a.flat_counts()[l + 1]);
    }
    // cells against Whitney's formula
    prop_assert_eq!(f[d] as i64, brute::whitney_cells(&q, d));
    // distinct hyperplanes: two nonzero rows share one iff they are parallel
    for i in 0..rows.len() {
        for j in 0..rows.len() {
            let (hi, hj) = (a.hyperplane_of(i), a.hyperplane_of(j));
            let zero = |k: usize| q[k].iter().all(Zero::is_zero);
            prop_assert_eq!(hi.is_none(), zero(i));
            if let (Some((x, _)), Some((y, _))) = (hi, hj) {
                let pair: Vec<Vec<Q>> = vec![q[i].clone(), q[j].clone()];
                prop_assert_eq!(x == y, brute::rank(&pair, d) == 1);
            }
        }
    }
    Ok(())
}

fn check_faces(d: usize, rows: &[Vec<i64>]) -> Result<(), TestCaseError> {
    let (set, a) = build(d, rows);
    let got: BTreeSet<(usize, String)> = a
        .faces()
        .unwrap()
        .iter()
        .map(|f| (f.dimension, f.signs.to_string()))
        .collect();
    prop_assert_eq!(got.len(), a.faces().unwrap().len(), "faces are distinct");
    prop_assert_eq!(got, brute::faces(rows, d));
    // ray directions realise their sign vectors
    let b = Arrangement::build::<Exact>(&set, &Options::rays().with_directions()).unwrap();
    for r in b.rays() {
        let x = r.direction.as_ref().unwrap();
        prop_assert_eq!(Arrangement::signs_of(&set, x), r.signs.clone());
    }
    Ok(())
}

proptest! {
    #![proptest_config(crate::prop_config(64))]

    #[test]
    fn small_degenerate_arrangements_match_brute_force((d, rows) in degenerate_rows(1, 4, 7)) {
        check_invariants(d, &rows)?;
        check_faces(d, &rows)?;
    }

    #[test]
    fn six_dimensional_degenerate_arrangements_match_brute_force(
        (d, rows) in degenerate_rows(5, 6, 9)
    ) {
        check_invariants(d, &rows)?;
    }
}

#[test]
fn contact_like_rows_in_six_dimensions() {
    // a unit cube in a corner: floor z = 0, walls x = 0 and y = 0, four contacts each;
    // rows [n, p x n] of the twist (v, w)
    let mut rows = Vec::new();
    for (x, y) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
        rows.push(vec![0, 0, 1, y, -x, 0]);
    }
    for (y, z) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
        rows.push(vec![1, 0, 0, 0, z, -y]);
    }
    for (x, z) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
        rows.push(vec![0, 1, 0, -z, 0, x]);
    }
    check_invariants(6, &rows).unwrap();
}

#[test]
fn the_braid_arrangement() {
    // x_i − x_j in R^4: faces are the ordered set partitions of {1, 2, 3, 4}
    let mut rows = Vec::new();
    for i in 0..4 {
        for j in i + 1..4 {
            let mut r = vec![0; 4];
            r[i] = 1;
            r[j] = -1;
            rows.push(r);
        }
    }
    let (_, a) = build(4, &rows);
    assert_eq!(a.f_vector().unwrap(), vec![0, 1, 14, 36, 24]);
    check_invariants(4, &rows).unwrap();
    check_faces(4, &rows).unwrap();
}
