//! Spatial single-translation planning (`src/plan/translation/spatial.rs`): every split with its
//! exact free set on S² (isolated directions, free circles and arcs exactly, free faces by
//! count and by a direction inside each, free on the other side), and the AND/OR graph with
//! its number of assembly trees, are invariant under every transform of [`variants3`]:
//! quaternion rotations, reflections, scalings, translations, renaming and reordering parts,
//! pieces and vertices, cutting a piece by a plane, JSON ↔ OBJ round trips.
//!
//! Inputs: the polyhedral fixtures of `fixtures/3d` and the small SGAL files (the split
//! star, three decompositions); random box assemblies (`families::random_box_assembly`: shared
//! faces and edges, T-junctions, tight slots); pegs in slots of random dimensions, whose
//! answer is known from first principles.

use super::answers::{Free3, Translation3, check_translation3, translation3, trees3};
use super::families::{assemble3, thin, variants3};
use super::pegs::{PegSlot3, arb_peg3, peg_slot3};
use super::transforms::{json3, json3_of};
use super::{Check, Mode, Tally, fail, fixture_files, run_prop, short};
use apart::families::SplitMix64;
use apart::families::{BoxGridParams, random_box_assembly};
use apart::geom3::PartInput3;
use apart::plan::FreeCell3;
use num_bigint::BigInt;
use proptest::prelude::*;
use std::collections::BTreeSet;

/// Every variant of one polyhedral input checked against the original's answer.
pub fn spatial_case(
    tally: &Tally,
    mode: Mode,
    label: &str,
    parts: &[PartInput3],
    seed: u64,
) -> Check {
    let asm = assemble3(parts.to_vec()).map_err(|e| fail(format!("{label}: {e}")))?;
    let anchor = parts[0].name.clone();
    let want = translation3(&asm, &anchor);
    let want_trees = trees3(&asm);
    let mut rng = SplitMix64::new(seed);
    for v in thin(variants3(parts, &mut rng), keep3(parts), &mut rng) {
        let input = format!("{label} [{}]", v.label);
        super::reproducers(|| {
            let mut f = vec![("original.json".to_string(), json3(label, parts).to_string())];
            if let Ok(a) = &v.input {
                f.push(("variant.json".into(), json3_of(a).to_string()));
            }
            f
        });
        let names = |s: &str| v.rename.of(s);
        let splits = match &v.input {
            Ok(a) => check_translation3(
                &want,
                &translation3(a, &v.rename.of(&anchor)),
                &names,
                &v.sim,
            ),
            Err(e) => Err(fail(format!("the transformed assembly is invalid: {e}"))),
        };
        tally.run(mode, &input, &format!("splits: {}", v.relation), splits)?;
        let t = match &v.input {
            Ok(a) => super::answers::check_trees(&want_trees, &trees3(a), &names),
            Err(e) => Err(fail(format!("the transformed assembly is invalid: {e}"))),
        };
        tally.run(mode, &input, &format!("trees: {}", v.relation), t)?;
    }
    Ok(())
}

/// How many variants an input of these parts gets: every one up to 12 convex pieces, 4 of
/// them beyond (the split star's 18 pieces cost a few tenths of a second per variant).
pub fn keep3(parts: &[PartInput3]) -> usize {
    if parts.iter().map(|p| p.pieces.len()).sum::<usize>() > 12 {
        4
    } else {
        usize::MAX
    }
}

/// The parts of a polyhedral fixture (JSON or OBJ).
pub fn polyhedral_parts(path: &std::path::Path) -> Vec<PartInput3> {
    let text = std::fs::read_to_string(path).unwrap();
    if path.extension().is_some_and(|e| e == "obj") {
        apart::io::parts3_from_obj(&text).unwrap().1
    } else {
        let doc = apart::io::parse_json(&text).unwrap();
        apart::io::parts3_from_json(&doc)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
            .1
    }
}

/// The polyhedral fixtures: `fixtures/3d/*.json` and the split star (its finer
/// decompositions `-5`, `-8`, a few seconds per variant, only with
/// `APART_METAMORPHIC_HEAVY`; the stick mazes are too large for a test).
pub fn polyhedral_fixtures() -> Vec<std::path::PathBuf> {
    let mut files = fixture_files("fixtures/3d", "json");
    files.extend(
        fixture_files("fixtures/3d/sgal", "obj")
            .into_iter()
            .filter(|p| {
                let n = p.file_name().unwrap().to_string_lossy().to_string();
                n == "split_star_decomposed.obj" || (super::heavy() && n.starts_with("split_star"))
            }),
    );
    files
}

#[test]
fn spatial_fixtures_translation() {
    let tally = Tally::new("polyhedral fixtures, single translations");
    for (k, path) in polyhedral_fixtures().iter().enumerate() {
        tally.input();
        let parts = polyhedral_parts(path);
        let _ = spatial_case(&tally, Mode::Record, &short(path), &parts, 77 + k as u64);
    }
    tally.finish();
}

#[test]
fn spatial_random_boxes_translation() {
    let tally = Tally::new("random box assemblies, single translations");
    run_prop(
        &tally,
        6,
        file!(),
        (2u32..=3, 2usize..=4, 0usize..=6, 0u32..=40, any::<u64>()),
        |(k, parts, extra, empty, seed), tally| {
            let boxes = (parts + extra).min((k * k * k) as usize);
            let p = BoxGridParams {
                k,
                parts,
                boxes,
                empty_percent: empty,
            };
            let input = random_box_assembly(&p, seed);
            spatial_case(
                tally,
                Mode::Stop,
                &format!("{p:?}, seed {seed}"),
                &input,
                seed,
            )
        },
    );
}

/// The first-principles free set of a spatial peg in a slot: the great circle `x = 0`
/// without a floor; with one, its closed upper half (the arc from `+y` over `+z` to `−y`).
pub fn peg3_translation(d: &PegSlot3) -> Translation3 {
    let v = |x: i64, y: i64, z: i64| [BigInt::from(x), BigInt::from(y), BigInt::from(z)];
    let cells = if d.floor {
        vec![FreeCell3::Arc {
            from: v(0, 1, 0),
            to: v(0, -1, 0),
            normal: v(1, 0, 0),
        }]
    } else {
        vec![FreeCell3::Circle { normal: v(1, 0, 0) }]
    };
    Translation3::from([(
        BTreeSet::from(["peg".to_string()]),
        Free3::new(cells, Vec::new()),
    )])
}

#[test]
fn spatial_pegs_in_slots_translation() {
    let tally = Tally::new("spatial pegs in slots, single translations");
    run_prop(&tally, 6, file!(), arb_peg3(), |(d, seed), tally| {
        let parts = peg_slot3(&d);
        let asm = assemble3(parts.clone()).map_err(fail)?;
        let label = format!("{d:?}");
        let got = translation3(&asm, "frame");
        let want = peg3_translation(&d);
        let first = (|| {
            ensure!(
                got.keys().eq(want.keys()),
                "splits {:?}, expected {:?}",
                got.keys().collect::<Vec<_>>(),
                want.keys().collect::<Vec<_>>()
            );
            for (s, f) in &want {
                let g = &got[s];
                ensure!(
                    g.points == f.points
                        && g.circles == f.circles
                        && g.arcs == f.arcs
                        && g.faces.is_empty(),
                    "split {s:?}: {g:?}, expected {f:?}"
                );
            }
            Ok(())
        })();
        tally.run(Mode::Stop, &label, "first principles", first)?;
        spatial_case(tally, Mode::Stop, &label, &parts, seed)
    });
}
