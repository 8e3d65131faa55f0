//! The regression fixtures of `fixtures/metamorphic/`: each file states its expected answer
//! (derived from first principles, explained in its `comment`) in an `expected` field — the
//! locally free splits with their kinds, and for planar files the single-translation splits
//! with their exact directions, optionally sliding dimensions and twists with their kinds
//! (`twists`, checked exactly on the computed contact rows) — which the exact planners must
//! give; and every transform of
//! it must give the same (the metamorphic relations of [`super::planar`],
//! [`super::spatial`] and [`super::infinitesimal`]).

use super::answers::{Dir2, Side, local, same, translation2};
use super::families::{assemble2, assemble3, cells_of};
use super::infinitesimal::{planar_local_case, rows2, rows3, spatial_local_case};
use super::planar::{planar_case, planar_parts};
use super::spatial::{polyhedral_parts, spatial_case};
use super::{Check, Mode, Tally, fixture_files, short};
use apart::contact::ContactRows;
use apart::plan::MotionKind;
use num_bigint::BigInt;
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};

fn side(v: &Value) -> Side {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap().to_string())
        .collect()
}

fn ints(v: &Value) -> [BigInt; 2] {
    let a: Vec<BigInt> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|x| BigInt::from(x.as_i64().unwrap()))
        .collect();
    [a[0].clone(), a[1].clone()]
}

fn kind(label: &str, v: &Value) -> MotionKind {
    match v.as_str().unwrap() {
        "sliding" => MotionKind::Sliding,
        "separating" => MotionKind::Separating,
        other => panic!("{label}: kind {other}"),
    }
}

/// The expected sliding dimensions and twists: every `twists` entry allowed on the computed
/// rows, separating iff its kind says so.
fn check_twists(label: &str, e: &Value, rows: &ContactRows) -> Check {
    let moving = |s: &Value| -> Vec<bool> {
        let side = side(s);
        rows.parts.iter().map(|p| side.contains(p)).collect()
    };
    for s in e["infinitesimal"].as_array().unwrap() {
        if let Some(d) = s.get("sliding_dimension") {
            let got = rows.sliding_dimension(&moving(&s["moving"]));
            ensure!(
                Some(got as u64) == d.as_u64(),
                "{}: sliding dimension {got}, expected {d}",
                s["moving"]
            );
        }
    }
    for t in e["twists"].as_array().into_iter().flatten() {
        let twist: Vec<BigInt> = t["twist"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| BigInt::from(x.as_i64().unwrap()))
            .collect();
        let c = rows.check_twist(&moving(&t["moving"]), &twist);
        let k = kind(label, &t["kind"]);
        ensure!(
            c.allowed,
            "{}: the twist {twist:?} is forbidden",
            t["moving"]
        );
        ensure!(
            c.separating == (k == MotionKind::Separating),
            "{}: the twist {twist:?} is {}, expected {k:?}",
            t["moving"],
            if c.separating {
                "separating"
            } else {
                "sliding"
            }
        );
    }
    Ok(())
}

fn expected_kinds(label: &str, e: &Value) -> BTreeMap<Side, MotionKind> {
    e["infinitesimal"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| (side(&s["moving"]), kind(label, &s["kind"])))
        .collect()
}

#[test]
fn metamorphic_regression_fixtures() {
    let tally = Tally::new("regression fixtures of fixtures/metamorphic");
    for (k, path) in fixture_files("fixtures/metamorphic", "json")
        .iter()
        .enumerate()
    {
        tally.input();
        let label = short(path);
        let doc: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let e = &doc["expected"];
        let kinds = expected_kinds(&label, e);
        if apart::io::is_assembly3_json(&doc) {
            let parts = polyhedral_parts(path);
            let asm = assemble3(parts.clone()).unwrap();
            let anchor = parts[0].name.clone();
            let rows = rows3(&asm).unwrap();
            let got = local(&rows, &anchor);
            tally.record(
                &label,
                "expected answer: infinitesimal",
                same("locally free splits", &kinds, &got.kinds()),
            );
            tally.record(
                &label,
                "expected answer: twists",
                check_twists(&label, e, &rows),
            );
            for round in 0..2u64 {
                let seed = 100 * k as u64 + round;
                let _ = spatial_case(&tally, Mode::Record, &label, &parts, seed);
                let _ = spatial_local_case(&tally, Mode::Record, &label, &parts, seed);
            }
            continue;
        }
        let parts = planar_parts(path);
        let asm = assemble2(&parts).unwrap();
        let anchor = parts[0].name.clone();
        let rows = rows2(&asm);
        let got = local(&rows, &anchor);
        tally.record(
            &label,
            "expected answer: infinitesimal",
            same("locally free splits", &kinds, &got.kinds()),
        );
        tally.record(
            &label,
            "expected answer: twists",
            check_twists(&label, e, &rows),
        );
        let dirs: BTreeMap<Side, BTreeSet<Dir2>> = e["translation"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| {
                let d = s["directions"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|d| match (d.get("at"), d.get("from")) {
                        (Some(a), _) => Dir2::At(ints(a)),
                        (None, Some(f)) => Dir2::Arc(ints(f), ints(&d["to"])),
                        _ => Dir2::Circle,
                    })
                    .collect();
                (side(&s["moving"]), d)
            })
            .collect();
        tally.record(
            &label,
            "expected answer: single translations",
            same(
                "single-translation splits",
                &dirs,
                &translation2(&asm, &anchor),
            ),
        );
        let cells = cells_of(&asm);
        for round in 0..3u64 {
            let seed = 100 * k as u64 + round;
            let _ = planar_case(&tally, Mode::Record, &label, &parts, &cells, seed);
            let _ = planar_local_case(&tally, Mode::Record, &label, &parts, &cells, seed);
        }
    }
    tally.finish();
}
