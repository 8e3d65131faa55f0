//! The widening chain gives the same answers on every width: a unimodular change of
//! coordinates `x = T y` with huge entries maps the arrangement of `R` to that of `R·T`
//! (same sign vectors, same dimensions) while forcing `i128`, `I256` or `BigInt`.

use super::rowgen::degenerate_rows;
use apart::arrangement::hyperplane::{Arrangement, Options};
use apart::exact::certificate::check;
use apart::exact::lp::{Constraint, solve};
use apart::exact::{Exact, ExactBig, RowSet};
use num_bigint::BigInt;
use proptest::prelude::*;

/// `R·T` for `T` upper unitriangular with entries `±2^shift + small` above the diagonal.
fn transformed(rows: &[Vec<i64>], d: usize, shift: u32, seed: u64) -> Vec<Vec<BigInt>> {
    let mut t = vec![vec![BigInt::from(0); d]; d];
    let mut s = seed;
    for (i, row) in t.iter_mut().enumerate() {
        row[i] = BigInt::from(1);
        for x in row.iter_mut().skip(i + 1) {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let sign = if s >> 63 == 1 { -1 } else { 1 };
            *x = (BigInt::from(1) << shift) * sign + BigInt::from((s >> 40) % 7);
        }
    }
    rows.iter()
        .map(|r| {
            (0..d)
                .map(|j| (0..d).map(|k| BigInt::from(r[k]) * &t[k][j]).sum())
                .collect()
        })
        .collect()
}

fn faces_of(a: &Arrangement) -> Vec<(usize, String)> {
    let mut f: Vec<(usize, String)> = a
        .faces()
        .unwrap()
        .iter()
        .map(|f| (f.dimension, f.signs.to_string()))
        .collect();
    f.sort();
    f
}

proptest! {
    #![proptest_config(crate::prop_config(24))]

    #[test]
    fn every_width_gives_the_same_arrangement(
        (d, rows) in degenerate_rows(2, 4, 7),
        seed in any::<u64>(),
    ) {
        let base = Arrangement::build::<Exact>(&RowSet::from_i64(d, &rows).unwrap(), &Options::faces()).unwrap();
        let want = faces_of(&base);
        let mut widths = Vec::new();
        for shift in [12u32, 40, 130] {
            let big = RowSet::from_bigints(d, &transformed(&rows, d, shift, seed)).unwrap();
            let a = Arrangement::build::<Exact>(&big, &Options::faces()).unwrap();
            prop_assert_eq!(&faces_of(&a), &want, "shift {}", shift);
            let b = Arrangement::build::<ExactBig>(&big, &Options::faces()).unwrap();
            prop_assert_eq!(&faces_of(&b), &want);
            widths.push((big.max_bits(), a.number_type()));
            // the LP on the same rows: certificates verify on every width
            for f in base.faces().unwrap().iter().take(6) {
                let p: Vec<Constraint> = f.signs.iter().map(Constraint::of_sign).collect();
                let r = solve::<Exact>(&big, &p).unwrap();
                prop_assert!(r.answer.is_feasible());
                check(big.rationals(), &p, &r.answer).unwrap();
            }
        }
        // entries of 130 bits or more force big integers (the bound is at least twice that)
        for (bits, name) in widths {
            prop_assert!(bits < 130 || name == "bigint", "{} bits on {}", bits, name);
        }
    }
}

#[test]
fn the_chain_picks_each_width() {
    let rows = vec![vec![1, 2, 0], vec![0, 1, 1], vec![1, 0, -1], vec![2, 2, 1]];
    let names: Vec<&str> = [0u32, 20, 40, 130]
        .iter()
        .map(|&shift| {
            let r = if shift == 0 {
                RowSet::from_i64(3, &rows).unwrap()
            } else {
                RowSet::from_bigints(3, &transformed(&rows, 3, shift, 1)).unwrap()
            };
            Arrangement::build::<Exact>(&r, &Options::rays())
                .unwrap()
                .number_type()
        })
        .collect();
    assert_eq!(names, vec!["i64", "i128", "i256", "bigint"]);
}
