//! Central hyperplane arrangements (`src/arrangement/hyperplane`, `apart arrangement`): the
//! f-vector, the rank, the lineality dimension, the number of distinct hyperplanes and rays
//! are invariant under an invertible rational change of coordinates (rows `r ↦ r·A`),
//! reordering the rows, scaling rows by nonzero rationals and repeating a row; and the
//! faces' sign vectors map exactly (permuted with the rows, negated with a negative scale,
//! the repeated row's entry copied).
//!
//! Inputs: `fixtures/rows/*.json`; the rows of random contact models, and of the same
//! models moved by a similarity — the arrangement on S⁵ of Wilson et al.'s Section 6 must
//! not see the motion.

use super::contact_transforms::rebuild;
use super::families::{shuffled, variants_model};
use super::transforms::{Q, q};
use super::{Check, Mode, Tally, fixture_files, run_prop, short};
use apart::arrangement::hyperplane::{Arrangement, Options};
use apart::contact::Contact;
use apart::exact::{Exact, RowSet, Sign};
use apart::families::SplitMix64;
use apart::families::random_contact_model;
use proptest::prelude::*;
use std::collections::BTreeSet;

/// The invariants of an arrangement and its faces as (dimension, sign vector).
#[derive(Clone, Debug, PartialEq, Eq)]
struct Shape {
    f_vector: Vec<u64>,
    rank: usize,
    lineality: usize,
    hyperplanes: usize,
    rays: usize,
    faces: BTreeSet<(usize, Vec<i8>)>,
}

fn sign(s: Sign) -> i8 {
    match s {
        Sign::Positive => 1,
        Sign::Negative => -1,
        Sign::Zero => 0,
    }
}

fn shape(rows: &RowSet) -> Shape {
    let a = Arrangement::build::<Exact>(rows, &Options::faces()).expect("a small arrangement");
    Shape {
        f_vector: a.f_vector().unwrap(),
        rank: a.rank(),
        lineality: a.lineality_dimension(),
        hyperplanes: a.hyperplanes().len(),
        rays: a.rays().len(),
        faces: a
            .faces()
            .unwrap()
            .iter()
            .map(|f| {
                (
                    f.dimension,
                    (0..rows.len()).map(|i| sign(f.signs.get(i))).collect(),
                )
            })
            .collect(),
    }
}

/// A row transform: new row `k` is `scale[k] ·` old row `source[k]`, the whole set then
/// multiplied on the right by `a` (invertible).
struct RowMap {
    source: Vec<usize>,
    scale: Vec<Q>,
    a: Vec<Vec<Q>>,
}

impl RowMap {
    fn apply(&self, rows: &RowSet) -> RowSet {
        let d = rows.dimension();
        let out: Vec<Vec<Q>> = self
            .source
            .iter()
            .zip(&self.scale)
            .map(|(&i, s)| {
                let r = rows.rational(i);
                (0..d)
                    .map(|j| (0..d).map(|k| &r[k] * &self.a[k][j]).sum::<Q>() * s)
                    .collect()
            })
            .collect();
        RowSet::new(d, out).unwrap()
    }

    fn faces(&self, s: &Shape) -> Shape {
        let faces = s
            .faces
            .iter()
            .map(|(dim, v)| {
                let w = self
                    .source
                    .iter()
                    .zip(&self.scale)
                    .map(|(&i, sc)| if *sc < q(0) { -v[i] } else { v[i] })
                    .collect();
                (*dim, w)
            })
            .collect();
        Shape { faces, ..s.clone() }
    }
}

fn det(m: &[Vec<Q>]) -> Q {
    // fraction-free enough for d ≤ 6: Gaussian elimination on rationals
    let mut a = m.to_vec();
    let n = a.len();
    let mut d = q(1);
    for c in 0..n {
        let Some(p) = (c..n).find(|&r| a[r][c] != q(0)) else {
            return q(0);
        };
        if p != c {
            a.swap(p, c);
            d = -d;
        }
        d *= &a[c][c];
        for r in c + 1..n {
            let f = &a[r][c] / &a[c][c];
            for k in c..n {
                let x = &f * &a[c][k];
                a[r][k] -= x;
            }
        }
    }
    d
}

fn random_invertible(d: usize, rng: &mut SplitMix64) -> Vec<Vec<Q>> {
    loop {
        let a: Vec<Vec<Q>> = (0..d)
            .map(|_| {
                (0..d)
                    .map(|_| {
                        Q::new(
                            (rng.below(7) as i64 - 3).into(),
                            (1 + rng.below(3) as i64).into(),
                        )
                    })
                    .collect()
            })
            .collect();
        if det(&a) != q(0) {
            return a;
        }
    }
}

fn identity(d: usize) -> Vec<Vec<Q>> {
    (0..d)
        .map(|i| (0..d).map(|j| q((i == j) as i64)).collect())
        .collect()
}

fn arrangement_case(tally: &Tally, mode: Mode, label: &str, rows: &RowSet, seed: u64) -> Check {
    let want = shape(rows);
    let mut rng = SplitMix64::new(seed);
    let (m, d) = (rows.len(), rows.dimension());
    let all: Vec<usize> = (0..m).collect();
    let ones = vec![q(1); m];
    let mut dup = all.clone();
    if m > 0 {
        dup.push(rng.index(m));
    }
    let maps = [
        (
            "change of coordinates",
            RowMap {
                source: all.clone(),
                scale: ones.clone(),
                a: random_invertible(d, &mut rng),
            },
        ),
        (
            "reordering rows",
            RowMap {
                source: shuffled(m, &mut rng),
                scale: ones.clone(),
                a: identity(d),
            },
        ),
        (
            "scaling rows",
            RowMap {
                source: all.clone(),
                scale: (0..m)
                    .map(|_| {
                        Q::new((rng.below(9) as i64 - 4).max(1).into(), 3.into())
                            * q(if rng.chance(1, 2) { -1 } else { 1 })
                    })
                    .collect(),
                a: identity(d),
            },
        ),
        (
            "repeating a row",
            RowMap {
                scale: vec![q(1); dup.len()],
                source: dup,
                a: identity(d),
            },
        ),
    ];
    for (rel, map) in maps {
        let got = shape(&map.apply(rows));
        let expected = map.faces(&want);
        let check = if got == expected {
            Ok(())
        } else {
            Err(super::fail(format!(
                "f-vector {:?} / {:?}, rank {} / {}, lineality {} / {}, hyperplanes {} / {}, rays {} / {}, faces equal: {}",
                expected.f_vector,
                got.f_vector,
                expected.rank,
                got.rank,
                expected.lineality,
                got.lineality,
                expected.hyperplanes,
                got.hyperplanes,
                expected.rays,
                got.rays,
                expected.faces == got.faces
            )))
        };
        tally.run(mode, label, rel, check)?;
    }
    Ok(())
}

#[test]
fn rows_fixtures_arrangement() {
    let tally = Tally::new("rows fixtures, hyperplane arrangements");
    for (k, path) in fixture_files("fixtures/rows", "json").iter().enumerate() {
        tally.input();
        let text = std::fs::read_to_string(path).unwrap();
        let rows = apart::io::rows::parse_rows(path, &text).unwrap();
        let _ = arrangement_case(&tally, Mode::Record, &short(path), &rows, 40 + k as u64);
    }
    tally.finish();
}

#[test]
fn contact_rows_arrangement() {
    let tally = Tally::new("rows of random contact models, hyperplane arrangements");
    run_prop(
        &tally,
        6,
        file!(),
        (2usize..=3, 2usize..=3, 0usize..=3, any::<u64>()),
        |(dim, parts, extra, seed), tally| {
            // point and region contacts only: a cylinder's or a thread's rows are a basis of
            // an annihilator, which a motion may change (the same space, other hyperplanes)
            let m0 = random_contact_model(dim, parts, parts - 1 + extra, seed);
            let kept: Vec<Contact> = m0
                .contacts
                .iter()
                .filter(|c| !matches!(c, Contact::Cylinder { .. } | Contact::Thread { .. }))
                .cloned()
                .collect();
            let m = rebuild(&m0, m0.parts.clone(), kept);
            let rows = m.rows().rows;
            let label = format!(
                "random_contact_model({dim}, {parts}, {}, {seed})",
                parts - 1 + extra
            );
            arrangement_case(tally, Mode::Stop, &label, &rows, seed)?;
            // the rows of the model moved by a similarity: the same arrangement, row by row
            let mut rng = SplitMix64::new(seed);
            let want = shape(&rows);
            for v in variants_model(&m, &mut rng).into_iter().take(4) {
                let got = shape(&v.input.rows().rows);
                tally.run(
                    Mode::Stop,
                    &format!("{label} [{}]", v.label),
                    &format!("contact rows: {}", v.relation),
                    if got == want {
                        Ok(())
                    } else {
                        Err(super::fail(format!("{want:?} became {got:?}")))
                    },
                )?;
            }
            Ok(())
        },
    );
}
