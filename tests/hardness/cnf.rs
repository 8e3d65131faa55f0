//! CNF tools: DIMACS round trips and errors, the solver and the counter against brute force.

use super::strategies::arb_cnf;
use apart::families::random_ksat;
use apart::hardness::cnf::{Cnf, brute_force_count, count_models, evaluate, solve};
use apart::io::dimacs::{DimacsErrorKind, ToDimacs, parse_dimacs};
use num_bigint::BigUint;
use num_traits::ToPrimitive;
use proptest::prelude::*;

proptest! {
    #![proptest_config(crate::prop_config(256))]
    #[test]
    fn dimacs_round_trip(f in arb_cnf(12, 30, 3)) {
        let text = f.to_dimacs(&["round trip", "two comment lines"]);
        prop_assert_eq!(parse_dimacs(&text).unwrap(), f);
    }

    #[test]
    fn solver_and_counter_agree_with_brute_force(f in arb_cnf(10, 45, 3)) {
        let bf = brute_force_count(&f).unwrap();
        prop_assert_eq!(count_models(&f), BigUint::from(bf));
        match solve(&f) {
            Some(a) => {
                prop_assert_eq!(a.len(), f.num_vars);
                prop_assert!(evaluate(&f, &a));
            }
            None => prop_assert_eq!(bf, 0),
        }
    }

    #[test]
    fn mixed_clause_lengths(f in arb_cnf(8, 12, 1), g in arb_cnf(8, 12, 2)) {
        // unit and binary clauses joined into one formula
        let n = f.num_vars.max(g.num_vars);
        let h = Cnf { num_vars: n, clauses: f.clauses.iter().chain(&g.clauses).cloned().collect() };
        prop_assert_eq!(count_models(&h), BigUint::from(brute_force_count(&h).unwrap()));
    }
}

#[test]
fn random_generator_is_seeded_and_well_formed() {
    let f = random_ksat(6, 40, 3, 11);
    assert_eq!(f, random_ksat(6, 40, 3, 11));
    assert_ne!(f, random_ksat(6, 40, 3, 12));
    for c in &f.clauses {
        assert_eq!(c.len(), 3);
        let mut v: Vec<u32> = c.iter().map(|l| l.unsigned_abs()).collect();
        v.sort();
        v.dedup();
        assert_eq!(v.len(), 3, "distinct variables");
        assert!(v.iter().all(|&x| (1..=6).contains(&x)));
    }
    // fewer variables than k: clauses use all of them
    assert!(random_ksat(2, 5, 3, 1).clauses.iter().all(|c| c.len() == 2));
    // signs are balanced over many clauses (not a fixed pattern)
    let big = random_ksat(50, 2000, 3, 5);
    let neg = big.clauses.iter().flatten().filter(|&&l| l < 0).count();
    assert!(
        (2400..3600).contains(&neg),
        "{neg} negative literals of 6000"
    );
}

#[test]
fn dimacs_errors() {
    let e = parse_dimacs("c x\np cnf 3 2\n1 -2 0\n4 0\n").unwrap_err();
    assert_eq!(
        (e.line, e.kind.clone()),
        (
            4,
            DimacsErrorKind::VariableOutOfRange {
                literal: 4,
                num_vars: 3
            }
        )
    );
    assert!(e.to_string().starts_with("line 4: "));
    let e = parse_dimacs("p cnf 3\n").unwrap_err();
    assert!(matches!(e.kind, DimacsErrorKind::BadHeader(_)));
    let e = parse_dimacs("p cnf 2 1\n1 2.5 0\n").unwrap_err();
    assert_eq!(e.kind, DimacsErrorKind::BadLiteral("2.5".into()));
    // a clause may span lines and lines may hold several clauses
    let f = parse_dimacs("p cnf 3 3\n1 2\n3 0 -1 0\n-2\n0\n").unwrap();
    assert_eq!(f.clauses, vec![vec![1, 2, 3], vec![-1], vec![-2]]);
}

#[test]
fn seeded_formulas_agree_with_brute_force() {
    for seed in 0..200u64 {
        let n = 1 + (seed % 7) as usize;
        let m = (seed % 23) as usize;
        let f = random_ksat(n, m, 3, seed);
        let bf = brute_force_count(&f).unwrap();
        assert_eq!(count_models(&f).to_u64().unwrap(), bf, "{f:?}");
        match solve(&f) {
            Some(a) => assert!(evaluate(&f, &a)),
            None => assert_eq!(bf, 0, "{f:?}"),
        }
    }
}
