//! The gadget of the reduction, checked exactly (proof: `proofs/np_hardness.md`).
//!
//! (a)–(d) of `apart gadget verify` on random formulas with at most 4 variables,
//! satisfiable and not: the number of assignments whose subassembly passes the AND/OR
//! mechanism (decided by the motion planner) equals the number of models (counted by the
//! SAT solver), and each failing assignment is stopped at its first false clause. The
//! single-translation planner finds no split on any kernel. For tiny formulas, the brute
//! force over all subsets of parts finds removable exactly the subassemblies that
//! satisfying assignments select.

use super::strategies::arb_gadget_formula;
use apart::blocking::PartSet;
use apart::exact::{Exact, ExactBig, Kernel, NaiveF64, RobustF64};
use apart::families::random_ksat;
use apart::geom2::Assembly2;
use apart::hardness::cnf::{Cnf, count_models, evaluate};
use apart::hardness::gadget::{
    Gadget, GadgetError, Removal, VerifyOptions, brute_force_partition, lemma_violation, verify,
};
use apart::hardness::sidon::{SidonKind, erdos_turan};
use apart::plan::{TranslationNdbg2, partition_one};
use num_bigint::BigUint;
use num_traits::ToPrimitive;
use proptest::prelude::*;

fn check_formula(f: &Cnf) -> Result<(), TestCaseError> {
    let g = Gadget::new(f).unwrap();
    let v = verify(&g, &VerifyOptions::default(), &mut |_, _, _| {}).unwrap();
    prop_assert!(v.valid, "{:?}", v.invalid);
    prop_assert!(v.sidon && v.lemma);
    prop_assert_eq!(v.single_translation_split, Some(false));
    prop_assert!(v.exhaustive);
    prop_assert_eq!(v.assignments.len(), 1 << f.num_vars);
    let models = count_models(f);
    prop_assert_eq!(v.satisfying_assignments.as_ref(), Some(&models));
    prop_assert_eq!(BigUint::from(v.assignments_passing()), models.clone());
    for a in &v.assignments {
        prop_assert_eq!(a.satisfies, evaluate(f, &a.assignment));
        prop_assert!(a.consistent(), "{:?}", a);
    }
    prop_assert_eq!(v.satisfiable, models > BigUint::from(0u32));
    match &v.certificate {
        Some(c) => {
            prop_assert!(c.failure.is_none(), "{:?}", c.failure);
            prop_assert!(evaluate(f, &c.assignment));
            prop_assert!(c.to_cavity.len() >= 2 && c.exit.len() >= 2);
        }
        None => prop_assert!(!v.satisfiable),
    }
    prop_assert_eq!(v.certificate_verified(), v.satisfiable.then_some(true));
    prop_assert!(v.all_ok());
    Ok(())
}

proptest! {
    #![proptest_config(crate::prop_config(24))]
    #[test]
    fn random_formulas_verify(f in arb_gadget_formula(4, 7)) {
        check_formula(&f)?;
    }
}

#[test]
fn unsatisfiable_and_satisfiable_formulas_verify() {
    // all eight clauses over three variables: unsatisfiable
    let mut all8 = Vec::new();
    for mask in 0..8 {
        all8.push(
            (1..=3)
                .map(|v| if mask >> (v - 1) & 1 == 1 { v } else { -v })
                .collect(),
        );
    }
    let unsat = Cnf {
        num_vars: 3,
        clauses: all8.clone(),
    };
    check_formula(&unsat).unwrap();
    // seven of them: exactly one model
    let one = Cnf {
        num_vars: 3,
        clauses: all8[1..].to_vec(),
    };
    check_formula(&one).unwrap();
    assert_eq!(count_models(&one), BigUint::from(1u32));
    // an empty clause, a tautological clause, a repeated literal, a unit clause
    check_formula(&Cnf {
        num_vars: 2,
        clauses: vec![vec![1, -1, 2], vec![2, 2], vec![-1]],
    })
    .unwrap();
    check_formula(&Cnf {
        num_vars: 2,
        clauses: vec![vec![1, 2], vec![]],
    })
    .unwrap();
    // no clause: every assignment passes
    check_formula(&Cnf {
        num_vars: 2,
        clauses: vec![],
    })
    .unwrap();
}

fn no_single_translation_split<K: Kernel>(asm: &Assembly2) {
    let ndbg = TranslationNdbg2::<K>::new(asm).unwrap();
    assert!(
        partition_one(&ndbg, &PartSet::full(asm.parts.len()))
            .unwrap()
            .is_none(),
        "{}: a gadget has no split by a single translation",
        K::NAME
    );
}

#[test]
fn single_translation_planner_finds_no_split_on_every_kernel() {
    for (n, m, seed) in [(1, 2, 1), (2, 3, 5), (3, 6, 2), (4, 5, 9)] {
        let g = Gadget::new(&random_ksat(n, m, 3, seed)).unwrap();
        let asm = g.assembly().unwrap();
        no_single_translation_split::<Exact>(&asm);
        no_single_translation_split::<ExactBig>(&asm);
        no_single_translation_split::<RobustF64>(&asm);
        no_single_translation_split::<NaiveF64>(&asm);
    }
}

#[test]
fn brute_force_over_subsets_removes_exactly_the_satisfying_selections() {
    for (n, m, seed) in [(1, 1, 3), (1, 2, 4), (2, 2, 1), (2, 4, 2), (3, 4, 1)] {
        let f = random_ksat(n, m, 3, seed);
        let g = Gadget::new(&f).unwrap();
        let asm = g.assembly().unwrap();
        let bf = brute_force_partition(&g, &asm, true, &mut |_, _| true);
        assert_eq!(bf.tried, bf.total);
        assert_eq!(bf.total, (1 << (2 * n + 1)) - 1);
        let mut want: Vec<Vec<usize>> = (0..1usize << n)
            .map(|mask| (0..n).map(|i| mask >> i & 1 == 1).collect::<Vec<bool>>())
            .filter(|a| evaluate(&f, a))
            .map(|a| {
                let mut s = g.selection(&a);
                s.sort();
                s
            })
            .collect();
        want.sort();
        let mut got: Vec<Vec<usize>> = bf.removable.iter().map(|(s, _)| s.clone()).collect();
        got.sort();
        assert_eq!(got, want, "{f:?}");
        assert!(
            bf.removable
                .iter()
                .all(|(_, how)| *how == Removal::TurnInCavity)
        );
        assert_eq!(bf.partitionable, Some(!want.is_empty()));
        assert_eq!(count_models(&f).to_usize(), Some(want.len()));
    }
}

#[test]
fn lemma_on_the_generated_positions() {
    for n in 1..=40 {
        let g = Gadget::new(&Cnf {
            num_vars: n,
            clauses: vec![],
        })
        .unwrap();
        assert_eq!(g.x.len(), n + 2);
        assert!(
            g.x.iter()
                .zip(&erdos_turan(n + 2).terms)
                .all(|(x, a)| *x == 8 * *a as i64)
        );
        assert_eq!(lemma_violation(&g.x, n + 1), None, "n = {n}");
    }
    let p2 = Gadget::with_sequence(
        &Cnf {
            num_vars: 6,
            clauses: vec![],
        },
        SidonKind::PowersOfTwo,
    )
    .unwrap();
    assert_eq!(lemma_violation(&p2.x, 7), None);
    // the Lemma needs distinct differences: 8·(0, 1, 2, 4) repeats 1 − 0 = 2 − 1
    assert_eq!(lemma_violation(&[0, 8, 16, 32], 3), Some([0, 1, 1, 2]));
    // and the factor 8: 7·a_i breaks it (|7 − 0| < 8 for a difference of differences of 1)
    assert!(lemma_violation(&[0, 7, 21, 49], 3).is_some());
}

#[test]
fn sizes_are_polynomial_with_erdos_turan() {
    // largest coordinate: the box is at most (3m + 4)(x_{n+1} + 16) wide and below
    // y = 5 down to −(x_n + 14); with x_{n+1} < 8·4(n + 2)² this is O(m n²)
    for n in 1..=30 {
        for m in [0, n, 4 * n] {
            let g = Gadget::new(&random_ksat(n, m, 3, 7)).unwrap();
            let xg = g.x[n + 1];
            assert!(xg < 32 * ((n + 2) * (n + 2)) as i64);
            assert!(
                g.max_coordinate() <= (3 * m as i64 + 4) * (xg + 16),
                "n = {n}, m = {m}"
            );
            assert_eq!(g.parts.len(), 2 * n + 2);
            // vertices: O(n + Σ|clause|) rectangles of the frame
            assert!(g.vertex_count() <= 4 * (2 * n + 2) + 4 * (30 * m + 8 * n + 40));
        }
    }
    // with 2^i the positions double with every variable
    let g20 = Gadget::with_sequence(&random_ksat(20, 0, 3, 1), SidonKind::PowersOfTwo).unwrap();
    assert!(g20.max_coordinate() >= 8 * (1 << 20));
    assert!(matches!(
        Gadget::with_sequence(&random_ksat(62, 0, 3, 1), SidonKind::PowersOfTwo),
        Err(GadgetError::SequenceTooLong(64))
    ));
    // 2^i positions leave 64-bit coordinates long before the sequence does
    assert!(matches!(
        Gadget::with_sequence(&random_ksat(61, 10, 3, 1), SidonKind::PowersOfTwo),
        Err(GadgetError::TooLarge { .. })
    ));
    assert!(Gadget::with_sequence(&random_ksat(40, 10, 3, 1), SidonKind::PowersOfTwo).is_ok());
}

#[test]
fn bad_formulas_are_errors() {
    assert_eq!(
        Gadget::new(&Cnf {
            num_vars: 0,
            clauses: vec![]
        })
        .unwrap_err(),
        GadgetError::NoVariables
    );
    // n = 1: L = 8·7 + 3 = 59; a clause of k literals makes rooms 6k − 2 tall, and the
    // subassembly must not fit upright in them: k = 11 (64) is refused, k = 10 (58) is not
    let long = Cnf {
        num_vars: 1,
        clauses: vec![vec![1; 11]],
    };
    assert_eq!(
        Gadget::new(&long).unwrap_err(),
        GadgetError::ClauseTooLong {
            clause: 0,
            len: 11,
            max: 10
        }
    );
    let tall = Gadget::new(&Cnf {
        num_vars: 1,
        clauses: vec![vec![1; 10]],
    })
    .unwrap();
    assert!(tall.assembly().is_ok());
}
