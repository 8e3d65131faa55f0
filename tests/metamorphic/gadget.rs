//! Gadget verification (`src/hardness/gadget/verify.rs`, `apart gadget verify`): the
//! verdicts — valid, Sidon, Lemma, no single-translation split, satisfiable, the model
//! count, the certificate, the number of assignments whose subassembly passes the AND/OR
//! mechanism, all checks passing — are invariant under renaming variables (a permutation,
//! with some variables negated everywhere), reordering clauses and reordering the literals
//! of every clause; and per assignment, mapped through the renaming, the planner's verdicts
//! (it leaves the assignment mechanism, it passes, it satisfies) are the same, and the first
//! gate it cannot pass is the first false clause of the transformed formula.
//!
//! Inputs: `fixtures/sat/*.cnf` and small random 3-SAT formulas (the gadget of a formula
//! with n variables has 2n + m + 3 parts; every assignment is planned, so they stay small).

use super::families::shuffled;
use super::{Check, Mode, Tally, fixture_files, run_prop, short};
use apart::families::SplitMix64;
use apart::families::random_ksat;
use apart::hardness::cnf::Cnf;
use apart::hardness::gadget::{Gadget, Verification, VerifyOptions, verify};
use apart::io::dimacs::parse_dimacs;
use proptest::prelude::*;

fn run(f: &Cnf) -> Verification {
    let g = Gadget::new(f).unwrap_or_else(|e| panic!("{f:?}: {e}"));
    verify(&g, &VerifyOptions::default(), &mut |_, _, _| {}).expect("decided within the budget")
}

/// A renaming of the variables: variable `v` becomes `perm[v − 1] + 1`, negated when
/// `flip[v − 1]`.
struct Renaming {
    perm: Vec<usize>,
    flip: Vec<bool>,
}

impl Renaming {
    fn literal(&self, l: i32) -> i32 {
        let v = l.unsigned_abs() as usize - 1;
        let w = self.perm[v] as i32 + 1;
        if (l > 0) != self.flip[v] { w } else { -w }
    }

    /// The assignment of the renamed formula that corresponds to `a`.
    fn assignment(&self, a: &[bool]) -> Vec<bool> {
        let mut out = vec![false; a.len()];
        for (v, &x) in a.iter().enumerate() {
            out[self.perm[v]] = x != self.flip[v];
        }
        out
    }
}

fn compare(
    want: &Verification,
    got: &Verification,
    ren: &Renaming,
    same_clause_order: bool,
) -> Check {
    let global = |v: &Verification| {
        (
            v.valid,
            v.sidon,
            v.lemma,
            v.single_translation_split,
            v.satisfiable,
            v.satisfying_assignments.clone(),
            v.certificate_verified(),
            v.exhaustive,
            v.assignments.len(),
            v.assignments_passing(),
            v.all_ok(),
        )
    };
    ensure!(
        global(want) == global(got),
        "verdicts (valid, sidon, lemma, split, satisfiable, models, certificate, exhaustive, assignments, passing, ok): expected {:?}, got {:?}",
        global(want),
        global(got)
    );
    for a in &want.assignments {
        let b = ren.assignment(&a.assignment);
        let Some(g) = got.assignments.iter().find(|x| x.assignment == b) else {
            return Err(super::fail(format!("assignment {b:?} was not checked")));
        };
        ensure!(
            (a.satisfies, a.leaves_assignment, a.passes)
                == (g.satisfies, g.leaves_assignment, g.passes),
            "assignment {:?} → {b:?}: (satisfies, leaves, passes) {:?}, got {:?}",
            a.assignment,
            (a.satisfies, a.leaves_assignment, a.passes),
            (g.satisfies, g.leaves_assignment, g.passes)
        );
        ensure!(
            g.consistent(),
            "assignment {b:?}: the planner's verdicts do not match the formula: {g:?}"
        );
        if same_clause_order {
            ensure!(
                a.first_blocked_gate == g.first_blocked_gate,
                "assignment {b:?}: first blocked gate {:?}, expected {:?}",
                g.first_blocked_gate,
                a.first_blocked_gate
            );
        }
    }
    Ok(())
}

fn gadget_case(tally: &Tally, mode: Mode, label: &str, f: &Cnf, seed: u64) -> Check {
    let want = run(f);
    let mut rng = SplitMix64::new(seed);
    let n = f.num_vars;
    let identity = Renaming {
        perm: (0..n).collect(),
        flip: vec![false; n],
    };
    let ren = Renaming {
        perm: shuffled(n, &mut rng),
        flip: (0..n).map(|_| rng.chance(1, 2)).collect(),
    };
    let renamed = Cnf {
        num_vars: n,
        clauses: f
            .clauses
            .iter()
            .map(|c| c.iter().map(|&l| ren.literal(l)).collect())
            .collect(),
    };
    let order = shuffled(f.clauses.len(), &mut rng);
    let reordered = Cnf {
        num_vars: n,
        clauses: order.iter().map(|&i| f.clauses[i].clone()).collect(),
    };
    let literals = Cnf {
        num_vars: n,
        clauses: f
            .clauses
            .iter()
            .map(|c| {
                let o = shuffled(c.len(), &mut rng);
                o.iter().map(|&i| c[i]).collect()
            })
            .collect(),
    };
    let cases = [
        (
            "renaming variables",
            format!("variables {:?}, negated {:?}", ren.perm, ren.flip),
            renamed,
            &ren,
            true,
        ),
        (
            "reordering clauses",
            format!("clauses in the order {order:?}"),
            reordered,
            &identity,
            false,
        ),
        (
            "reordering literals",
            "literals of every clause shuffled".into(),
            literals,
            &identity,
            true,
        ),
    ];
    for (rel, what, g, r, same_order) in cases {
        let got = run(&g);
        tally.run(
            mode,
            &format!("{label} [{what}]"),
            rel,
            compare(&want, &got, r, same_order),
        )?;
    }
    Ok(())
}

#[test]
fn sat_fixtures_gadget_verification() {
    let tally = Tally::new("SAT fixtures, gadget verification");
    for (k, path) in fixture_files("fixtures/sat", "cnf").iter().enumerate() {
        tally.input();
        let f = parse_dimacs(&std::fs::read_to_string(path).unwrap()).unwrap();
        let _ = gadget_case(&tally, Mode::Record, &short(path), &f, 90 + k as u64);
    }
    tally.finish();
}

#[test]
fn random_formulas_gadget_verification() {
    let tally = Tally::new("random 3-SAT formulas, gadget verification");
    run_prop(
        &tally,
        3,
        file!(),
        (1usize..=3, 1usize..=4, any::<u64>()),
        |(n, m, seed), tally| {
            let f = random_ksat(n, m, 3, seed);
            gadget_case(
                tally,
                Mode::Stop,
                &format!("random_ksat({n}, {m}, 3, {seed})"),
                &f,
                seed,
            )
        },
    );
}
