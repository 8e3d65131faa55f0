//! Planar single-translation planning (`src/plan/translation/planar.rs`): every split with its exact
//! free directions, and the AND/OR graph of all disassemblies with its number of assembly
//! trees, are invariant under every transform of [`variants2`] (directions mapped by the
//! linear part, arcs reversed by a reflection).
//!
//! Inputs: every fixture of `fixtures/2d`; the random degenerate families of
//! `families::random_assembly` (shared edges, T-junctions, slots, diagonal cuts) with their own
//! convex cells; pegs in slots of random dimensions, whose answer is also known from first
//! principles.

use super::answers::{
    Dir2, Translation2, check_trees, map_translation2, same, translation2, trees2,
};
use super::families::{assemble2, cells_of, variants2};
use super::pegs::{PegSlot2, arb_peg2, peg_slot2};
use super::transforms::{Q, json2};
use super::{Check, Mode, Tally, fail, fixture_files, run_prop, short};
use apart::families::{Family, SplitMix64, random_assembly};
use apart::geom2::PartInput;
use apart::io::{parse_json, parts_from_json};
use num_bigint::BigInt;
use proptest::prelude::*;
use std::collections::BTreeSet;

/// Every variant of one planar input checked against the original's answer.
pub fn planar_case(
    tally: &Tally,
    mode: Mode,
    label: &str,
    parts: &[PartInput],
    cells: &[Vec<Vec<[Q; 2]>>],
    seed: u64,
) -> Check {
    let asm = assemble2(parts).map_err(|e| fail(format!("{label}: {e}")))?;
    let anchor = parts[0].name.clone();
    let want = translation2(&asm, &anchor);
    let want_trees = trees2(&asm);
    let mut rng = SplitMix64::new(seed);
    for v in variants2(parts, cells, &mut rng) {
        let input = format!("{label} [{}]", v.label);
        super::reproducers(|| {
            vec![
                ("original.json".into(), json2(label, parts).to_string()),
                ("variant.json".into(), json2(&input, &v.input).to_string()),
            ]
        });
        let names = |s: &str| v.rename.of(s);
        let asm2 = assemble2(&v.input);
        let splits = match &asm2 {
            Ok(a) => same(
                "single-translation splits",
                &map_translation2(&want, &names, &v.sim),
                &translation2(a, &v.rename.of(&anchor)),
            ),
            Err(e) => Err(fail(format!("the transformed assembly is invalid: {e}"))),
        };
        tally.run(mode, &input, &format!("splits: {}", v.relation), splits)?;
        let t = match &asm2 {
            Ok(a) => check_trees(&want_trees, &trees2(a), &names),
            Err(e) => Err(fail(format!("the transformed assembly is invalid: {e}"))),
        };
        tally.run(mode, &input, &format!("trees: {}", v.relation), t)?;
    }
    Ok(())
}

/// Reads the parts of a planar fixture.
pub fn planar_parts(path: &std::path::Path) -> Vec<PartInput> {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = parse_json(&text).unwrap();
    parts_from_json(&doc)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .1
}

#[test]
fn planar_fixtures_translation() {
    let tally = Tally::new("planar fixtures, single translations");
    for (k, path) in fixture_files("fixtures/2d", "json").iter().enumerate() {
        tally.input();
        let parts = planar_parts(path);
        let cells = cells_of(&assemble2(&parts).unwrap());
        for round in 0..2u64 {
            let _ = planar_case(
                &tally,
                Mode::Record,
                &short(path),
                &parts,
                &cells,
                1000 * k as u64 + round,
            );
        }
    }
    tally.finish();
}

#[test]
fn planar_random_families_translation() {
    let tally = Tally::new("random planar families, single translations");
    run_prop(
        &tally,
        10,
        file!(),
        (0usize..4, 2usize..=6, any::<u64>()),
        |(f, n, seed), tally| {
            let g = random_assembly(Family::ALL[f], n, seed);
            planar_case(tally, Mode::Stop, &g.name, &g.parts, &g.pieces, seed)
        },
    );
}

/// The first-principles translation answer of a peg in a slot: one split, the peg, leaving
/// exactly along `(0, 1)` and, without a floor, `(0, −1)`.
pub fn peg2_translation(d: &PegSlot2) -> Translation2 {
    let at = |x: i64, y: i64| Dir2::At([BigInt::from(x), BigInt::from(y)]);
    let mut dirs = BTreeSet::from([at(0, 1)]);
    if !d.floor {
        dirs.insert(at(0, -1));
    }
    Translation2::from([(BTreeSet::from(["peg".to_string()]), dirs)])
}

#[test]
fn planar_pegs_in_slots_translation() {
    let tally = Tally::new("planar pegs in slots, single translations");
    run_prop(&tally, 10, file!(), arb_peg2(), |(d, seed), tally| {
        let parts = peg_slot2(&d);
        let asm = assemble2(&parts).map_err(fail)?;
        let label = format!("{d:?}");
        tally.run(
            Mode::Stop,
            &label,
            "first principles",
            same(
                "single-translation splits",
                &peg2_translation(&d),
                &translation2(&asm, "frame"),
            ),
        )?;
        planar_case(tally, Mode::Stop, &label, &parts, &cells_of(&asm), seed)
    });
}
