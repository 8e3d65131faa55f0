//! Face counts of arrangements in general position equal the closed forms
//! (proofs/hyperplane_arrangement_counts.md).

use super::brute::{general_position, to_q};
use super::rowgen::moment_curve;
use apart::arrangement::hyperplane::counts::{
    euler_characteristic, euler_expected, general_position_cells, general_position_f_vector,
    general_position_rays,
};
use apart::arrangement::hyperplane::{Arrangement, Options};
use apart::exact::{Exact, RowSet};
use proptest::prelude::*;

fn f_vector(d: usize, rows: &[Vec<i64>]) -> Vec<u64> {
    let rows = RowSet::from_i64(d, rows).unwrap();
    Arrangement::build::<Exact>(&rows, &Options::faces())
        .unwrap()
        .f_vector()
        .unwrap()
}

fn closed(m: usize, d: usize) -> Vec<u64> {
    general_position_f_vector(m as u64, d as u64)
        .unwrap()
        .iter()
        .map(|&x| x as u64)
        .collect()
}

#[test]
fn moment_curve_arrangements_reproduce_the_closed_forms() {
    println!("d  m  f-vector (measured = closed form)");
    for d in 2..=6 {
        let max_m = if d <= 3 { 12 } else { 9 };
        for m in 1..=max_m {
            let rows = moment_curve(d, m);
            let f = f_vector(d, &rows);
            assert_eq!(f, closed(m, d), "d = {d}, m = {m}");
            if m >= d {
                assert_eq!(
                    f[1] as u128,
                    general_position_rays(m as u64, d as u64).unwrap()
                );
            }
            assert_eq!(
                f[d] as u128,
                general_position_cells(m as u64, d as u64).unwrap()
            );
            assert_eq!(euler_characteristic(&f), euler_expected(d));
            println!("{d}  {m:2} {f:?}");
        }
    }
}

#[test]
fn repeated_and_opposite_copies_do_not_change_the_counts() {
    let mut rows = moment_curve(4, 6);
    let extra: Vec<Vec<i64>> = rows
        .iter()
        .step_by(2)
        .map(|r| r.iter().map(|x| -3 * x).collect())
        .collect();
    rows.extend(extra);
    rows.push(rows[1].clone());
    assert_eq!(f_vector(4, &rows), closed(6, 4));
}

proptest! {
    #![proptest_config(crate::prop_config(24))]

    #[test]
    fn random_generic_rows_reproduce_the_closed_forms(
        (d, rows) in (2usize..=5).prop_flat_map(|d| {
            (Just(d), prop::collection::vec(prop::collection::vec(-40i64..=40, d), 1..=7))
        })
    ) {
        prop_assume!(general_position(&to_q(&rows), d));
        prop_assert_eq!(f_vector(d, &rows), closed(rows.len(), d));
    }
}
