//! Every kernel runs; the exact kernel is the oracle. `RobustF64` is exact on the rounded
//! rows, `NaiveF64` decides zero by an epsilon: on near-degenerate input they disagree
//! with the exact answer in documented ways.

use super::rowgen::degenerate_rows;
use apart::arrangement::hyperplane::{Arrangement, Options};
use apart::exact::certificate::check;
use apart::exact::lp::{Constraint, feasible};
use apart::exact::{
    Exact, ExactBig, NaiveF64, RobustF64, RowKernel, RowSet, linalg, parse_rational,
};
use proptest::prelude::*;

fn rows_of(d: usize, text: &[&[&str]]) -> RowSet {
    RowSet::new(
        d,
        text.iter()
            .map(|r| r.iter().map(|x| parse_rational(x).unwrap()).collect())
            .collect(),
    )
    .unwrap()
}

fn f<K: RowKernel>(rows: &RowSet) -> Vec<u64> {
    Arrangement::build::<K>(rows, &Options::faces())
        .unwrap()
        .f_vector()
        .unwrap()
}

#[test]
fn decimal_rows_that_are_dependent_only_in_exact_arithmetic() {
    // (0.3, 0.3, 2) = (0.1, 0.2, 1) + (0.2, 0.1, 1) exactly, not after rounding to f64
    let rows = rows_of(
        3,
        &[
            &["0.1", "0.2", "1"],
            &["0.2", "0.1", "1"],
            &["0.3", "0.3", "2"],
        ],
    );
    assert_eq!(f::<Exact>(&rows), vec![0, 1, 6, 6]);
    assert_eq!(f::<ExactBig>(&rows), vec![0, 1, 6, 6]);
    // robust is exact on the rounded rows, which are independent
    assert_eq!(f::<RobustF64>(&rows), vec![1, 6, 12, 8]);
    let seen = RowSet::new(3, RobustF64::seen_rows(&rows).unwrap()).unwrap();
    assert_eq!(f::<Exact>(&seen), vec![1, 6, 12, 8]);
    // naive's epsilon happens to absorb the rounding here
    assert_eq!(f::<NaiveF64>(&rows), vec![0, 1, 6, 6]);
    assert_eq!(linalg::rank::<Exact>(&rows).unwrap(), 2);
    assert_eq!(linalg::rank::<RobustF64>(&rows).unwrap(), 3);
}

#[test]
fn a_tiny_but_nonzero_entry() {
    // (1, 1, 1e-10) is independent of (1, 0, 0) and (0, 1, 0); naive's epsilon says otherwise
    let rows = rows_of(
        3,
        &[&["1", "0", "0"], &["0", "1", "0"], &["1", "1", "1e-10"]],
    );
    assert_eq!(f::<Exact>(&rows), vec![1, 6, 12, 8]);
    assert_eq!(f::<RobustF64>(&rows), vec![1, 6, 12, 8]);
    assert_eq!(f::<NaiveF64>(&rows), vec![0, 1, 6, 6]);
    // the LP too: x3 > 0 with the others zero is feasible, naive cannot see it
    let p = [Constraint::Zero, Constraint::Zero, Constraint::Positive];
    let exact = feasible::<Exact>(&rows, &p).unwrap();
    assert!(exact.is_feasible());
    check(rows.rationals(), &p, &exact).unwrap();
    assert!(!feasible::<NaiveF64>(&rows, &p).unwrap().is_feasible());
}

proptest! {
    #![proptest_config(crate::prop_config(48))]

    #[test]
    fn on_small_integer_rows_every_kernel_agrees((d, rows) in degenerate_rows(1, 5, 8)) {
        let set = RowSet::from_i64(d, &rows).unwrap();
        let faces = |a: Arrangement| -> Vec<String> {
            let mut v: Vec<String> = a.faces().unwrap().iter().map(|f| format!("{}{}", f.dimension, f.signs)).collect();
            v.sort();
            v
        };
        let want = faces(Arrangement::build::<Exact>(&set, &Options::faces()).unwrap());
        prop_assert_eq!(&faces(Arrangement::build::<ExactBig>(&set, &Options::faces()).unwrap()), &want);
        prop_assert_eq!(&faces(Arrangement::build::<RobustF64>(&set, &Options::faces()).unwrap()), &want);
        prop_assert_eq!(&faces(Arrangement::build::<NaiveF64>(&set, &Options::faces()).unwrap()), &want);
    }
}

#[test]
fn robust_answers_are_exact_on_the_rounded_rows() {
    // exactly: (0.3, 0.3, 2) = row 0 + row 1, so "rows 0 and 1 > 0, row 2 = 0" is infeasible;
    // after rounding the rows are independent and the pattern is feasible
    let rows = rows_of(
        3,
        &[
            &["0.1", "0.2", "1"],
            &["0.2", "0.1", "1"],
            &["0.3", "0.3", "2"],
        ],
    );
    let p = [Constraint::Positive, Constraint::Positive, Constraint::Zero];
    let exact = feasible::<Exact>(&rows, &p).unwrap();
    assert!(!exact.is_feasible());
    check(rows.rationals(), &p, &exact).unwrap();
    let robust = feasible::<RobustF64>(&rows, &p).unwrap();
    assert!(robust.is_feasible());
    let seen = RobustF64::seen_rows(&rows).unwrap();
    check(&seen, &p, &robust).unwrap();
    // its point is exact for the rounded rows, not for the input
    assert!(check(rows.rationals(), &p, &robust).is_err());
}
