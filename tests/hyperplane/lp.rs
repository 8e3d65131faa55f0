//! LP certificates always verify, on random and degenerate inputs (repeated, opposite and
//! zero rows, rank-deficient sets), and the LP agrees with the arrangement.

use super::brute;
use super::rowgen::degenerate_rows;
use apart::arrangement::hyperplane::{Arrangement, Options, SignVector};
use apart::exact::certificate::check;
use apart::exact::lp::{Constraint, LpAnswer, feasible, solve};
use apart::exact::{Exact, ExactBig, RobustF64, RowKernel, RowSet, Sign};
use proptest::prelude::*;
use std::collections::BTreeSet;

fn constraint(k: u8) -> Constraint {
    match k % 6 {
        0 => Constraint::Positive,
        1 => Constraint::Negative,
        2 => Constraint::Zero,
        3 => Constraint::NonNegative,
        4 => Constraint::NonPositive,
        _ => Constraint::Free,
    }
}

fn verified<K: RowKernel>(rows: &RowSet, p: &[Constraint]) -> Result<LpAnswer, TestCaseError> {
    let a = feasible::<K>(rows, p).unwrap();
    if let Err(e) = check(rows.rationals(), p, &a) {
        return Err(TestCaseError::fail(format!("{}: {e}: {a:?}", K::NAME)));
    }
    Ok(a)
}

proptest! {
    #![proptest_config(crate::prop_config(200))]

    #[test]
    fn certificates_always_verify(
        ((d, rows), pattern) in degenerate_rows(1, 6, 10).prop_flat_map(|(d, rows)| {
            let n = rows.len();
            (Just((d, rows)), prop::collection::vec(0u8..6, n))
        })
    ) {
        let set = RowSet::from_i64(d, &rows).unwrap();
        let p: Vec<Constraint> = pattern.into_iter().map(constraint).collect();
        let a = verified::<Exact>(&set, &p)?;
        let b = verified::<ExactBig>(&set, &p)?;
        let c = verified::<RobustF64>(&set, &p)?;
        prop_assert_eq!(a.is_feasible(), b.is_feasible());
        prop_assert_eq!(a.is_feasible(), c.is_feasible());
        // the exact kernels run the same pivots on any width, so the answers are the same
        prop_assert_eq!(&a, &b);
    }
}

proptest! {
    #![proptest_config(crate::prop_config(48))]

    #[test]
    fn a_sign_pattern_is_feasible_iff_it_is_a_face((d, rows) in degenerate_rows(2, 4, 6)) {
        let set = RowSet::from_i64(d, &rows).unwrap();
        let arr = Arrangement::build::<Exact>(&set, &Options::faces()).unwrap();
        let faces: BTreeSet<String> =
            arr.faces().unwrap().iter().map(|f| f.signs.to_string()).collect();
        // every face is feasible, with a point inside it
        for f in arr.faces().unwrap() {
            let p: Vec<Constraint> = f.signs.iter().map(Constraint::of_sign).collect();
            match verified::<Exact>(&set, &p)? {
                LpAnswer::Feasible { point } => {
                    prop_assert_eq!(Arrangement::signs_of(&set, &point), f.signs.clone());
                }
                LpAnswer::Infeasible { .. } => prop_assert!(false, "face {} infeasible", f.signs),
            }
        }
        // sign vectors that are not faces are infeasible, with multipliers
        let m = rows.len();
        let total = 3usize.pow(m as u32).min(729);
        for code in 0..total {
            let mut c = code;
            let signs: Vec<Sign> = (0..m)
                .map(|_| {
                    let s = [Sign::Negative, Sign::Zero, Sign::Positive][c % 3];
                    c /= 3;
                    s
                })
                .collect();
            let v = SignVector::from_signs(&signs);
            let p: Vec<Constraint> = signs.iter().map(|&s| Constraint::of_sign(s)).collect();
            let a = verified::<Exact>(&set, &p)?;
            prop_assert_eq!(a.is_feasible(), faces.contains(&v.to_string()), "{}", v);
        }
        // and the brute-force face set agrees (independent of both)
        let brute: BTreeSet<String> = brute::faces(&rows, d).into_iter().map(|f| f.1).collect();
        prop_assert_eq!(brute, faces);
    }
}

#[test]
fn degenerate_systems_terminate_with_few_pivots() {
    // 24 copies of the same three hyperplanes, with signs: heavy degeneracy for the ratio test
    let mut rows = Vec::new();
    for k in 1..=8 {
        rows.push(vec![k, 0, 0]);
        rows.push(vec![0, -k, 0]);
        rows.push(vec![k, k, 0]);
    }
    let set = RowSet::from_i64(3, &rows).unwrap();
    let p = vec![Constraint::NonNegative; rows.len()];
    let mut strict = p.clone();
    strict[0] = Constraint::Positive;
    let r = solve::<Exact>(&set, &strict).unwrap();
    check(set.rationals(), &strict, &r.answer).unwrap();
    assert!(r.answer.is_feasible());
    assert!(r.pivots <= 20, "{} pivots", r.pivots);
    let mut infeasible = p;
    infeasible[2] = Constraint::Negative; // (1,1,0)·x < 0 while x_1 ≥ 0 and −x_2 ≥ 0 … feasible?
    infeasible[1] = Constraint::Positive; // −x_2 > 0
    infeasible[0] = Constraint::Negative; // x_1 < 0 contradicts 2x_1 ≥ 0
    let r = solve::<Exact>(&set, &infeasible).unwrap();
    assert!(!r.answer.is_feasible());
    check(set.rationals(), &infeasible, &r.answer).unwrap();
}
