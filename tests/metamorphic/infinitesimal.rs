//! Infinitesimal rigid-motion partitioning (`src/plan/infinitesimal*.rs`), from geometry and
//! from contact models: the locally free splits, their kinds (`separating`/`sliding`) and
//! their exact count are invariant under every transform, and every witness twist, mapped
//! by the transform (`ω` through `det R · R`, `v` through `M` and the translation), is
//! allowed exactly on the transformed model's rows (`ContactRows::check_twist`) and
//! separating iff its kind is; and back, every witness of the transformed input mapped by the
//! inverse is allowed on the original's rows.
//!
//! From geometry the contacts are computed as the command line does (`load_contacts`):
//! `planar_contacts` or `polyhedral_contacts`, then `simplify`. Contact models are taken as
//! given (the command line does not simplify them).
//!
//! Known failure (issue 10): contacts are extracted per pair of convex pieces, and a vertex
//! contact at a piece boundary can survive, so the kind of a planar peg sliding in a slot
//! depends on where its vertex list starts (`fixtures/metamorphic/peg_slot_*.json`); the
//! geometric tests below fail on that until it is fixed, and name the failing inputs.

use super::answers::{
    Local, MANY_PARTS, Side, check_kinds, check_trees, check_witnesses, local, trees,
};
use super::contact_transforms::Sim2OrSim3;
use super::families::{
    Rename, assemble2, assemble3, cells_of, thin, variants_model, variants2, variants3,
};
use super::pegs::{PegSlot2, PegSlot3, arb_peg2, arb_peg3, peg_slot2, peg_slot3};
use super::spatial::{keep3, polyhedral_fixtures, polyhedral_parts};
use super::transforms::{Q, Sim2, Sim3, json2, json3, json3_of};
use super::{Check, Mode, Tally, fail, fixture_files, run_prop, short};
use apart::contact::{ContactModel, ContactRows, planar_contacts, polyhedral_contacts, simplify};
use apart::exact::Exact;
use apart::families::random_contact_model;
use apart::families::{Family, SplitMix64, random_assembly};
use apart::geom2::{Assembly2, PartInput};
use apart::geom3::{Assembly3, PartInput3};
use apart::io::contact::{contact_model_from_json, contact_model_to_json};
use apart::plan::{Infinitesimal, MotionKind};
use num_bigint::BigInt;
use proptest::prelude::*;
use std::collections::BTreeMap;

/// The contact rows of a planar assembly, as the command line computes them.
pub fn rows2(asm: &Assembly2) -> ContactRows {
    simplify(&planar_contacts(asm)).rows()
}

/// The contact rows of a polyhedral assembly, as the command line computes them.
pub fn rows3(asm: &Assembly3) -> Result<ContactRows, String> {
    Ok(simplify(&polyhedral_contacts(asm).map_err(|e| e.to_string())?).rows())
}

/// The kinds and witness relations of one variant, both ways.
#[allow(clippy::too_many_arguments)]
fn local_relations(
    tally: &Tally,
    mode: Mode,
    input: &str,
    relation: &str,
    want: (&Local, &ContactRows),
    got: Result<(Local, ContactRows), String>,
    rename: &Rename,
    twist: &dyn Fn(&[BigInt]) -> Vec<BigInt>,
    back: &dyn Fn(&[BigInt]) -> Vec<BigInt>,
) -> Check {
    let (got, rows) = match got {
        Ok(g) => g,
        Err(e) => {
            let e = fail(format!("the transformed input is invalid: {e}"));
            tally.run(mode, input, &format!("kinds: {relation}"), Err(e))?;
            return Ok(());
        }
    };
    let names = |s: &str| rename.of(s);
    let inv = rename.inverse();
    let back_names = |s: &str| inv.of(s);
    tally.run(
        mode,
        input,
        &format!("kinds: {relation}"),
        check_kinds(want, (&got, &rows), &names, &back_names),
    )?;
    let w = check_witnesses(want.0, &rows, &names, twist)
        .and_then(|_| check_witnesses(&got, want.1, &back_names, back));
    tally.run(mode, input, &format!("witnesses: {relation}"), w)
}

/// Every planar variant's locally free splits against the original's.
pub fn planar_local_case(
    tally: &Tally,
    mode: Mode,
    label: &str,
    parts: &[PartInput],
    cells: &[Vec<Vec<[Q; 2]>>],
    seed: u64,
) -> Check {
    let asm = assemble2(parts).map_err(|e| fail(format!("{label}: {e}")))?;
    let anchor = parts[0].name.clone();
    let rows = rows2(&asm);
    let want = local(&rows, &anchor);
    let mut rng = SplitMix64::new(seed);
    for v in variants2(parts, cells, &mut rng) {
        let input = format!("{label} [{}]", v.label);
        super::reproducers(|| {
            vec![
                ("original.json".into(), json2(label, parts).to_string()),
                ("variant.json".into(), json2(&input, &v.input).to_string()),
            ]
        });
        let got = assemble2(&v.input).map(|a| {
            let r = rows2(&a);
            (local(&r, &v.rename.of(&anchor)), r)
        });
        let inv: Sim2 = v.sim.inverse();
        local_relations(
            tally,
            mode,
            &input,
            v.relation,
            (&want, &rows),
            got,
            &v.rename,
            &|t| v.sim.twist(t),
            &|t| inv.twist(t),
        )?;
    }
    Ok(())
}

/// Every polyhedral variant's locally free splits against the original's.
pub fn spatial_local_case(
    tally: &Tally,
    mode: Mode,
    label: &str,
    parts: &[PartInput3],
    seed: u64,
) -> Check {
    let asm = assemble3(parts.to_vec()).map_err(|e| fail(format!("{label}: {e}")))?;
    let anchor = parts[0].name.clone();
    let rows = rows3(&asm).map_err(|e| fail(format!("{label}: {e}")))?;
    let want = local(&rows, &anchor);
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
        let got = v.input.clone().and_then(|a| {
            let r = rows3(&a)?;
            Ok((local(&r, &v.rename.of(&anchor)), r))
        });
        let inv: Sim3 = v.sim.inverse();
        local_relations(
            tally,
            mode,
            &input,
            v.relation,
            (&want, &rows),
            got,
            &v.rename,
            &|t| v.sim.twist(t),
            &|t| inv.twist(t),
        )?;
    }
    Ok(())
}

/// Every variant of a contact model against the original (and its AND/OR graph under
/// infinitesimal motions when `with_trees`).
pub fn model_case(
    tally: &Tally,
    mode: Mode,
    label: &str,
    m: &ContactModel,
    seed: u64,
    with_trees: bool,
) -> Check {
    let anchor = m.parts[0].clone();
    let rows = m.rows();
    let want = local(&rows, &anchor);
    let want_trees = with_trees.then(|| model_trees(&rows));
    let mut rng = SplitMix64::new(seed);
    let keep = if m.parts.len() > MANY_PARTS {
        4
    } else {
        usize::MAX
    };
    for v in thin(variants_model(m, &mut rng), keep, &mut rng) {
        let input = format!("{label} [{}]", v.label);
        super::reproducers(|| {
            vec![
                ("original.json".into(), contact_model_to_json(m).to_string()),
                (
                    "variant.json".into(),
                    contact_model_to_json(&v.input).to_string(),
                ),
            ]
        });
        let r = v.input.rows();
        let got = local(&r, &v.rename.of(&anchor));
        let inv = match &v.sim {
            Sim2OrSim3::Two(s) => Sim2OrSim3::Two(s.inverse()),
            Sim2OrSim3::Three(s) => Sim2OrSim3::Three(s.inverse()),
        };
        if let Some(t) = &want_trees {
            let names = |s: &str| v.rename.of(s);
            tally.run(
                mode,
                &input,
                &format!("trees: {}", v.relation),
                check_trees(t, &model_trees(&r), &names),
            )?;
        }
        local_relations(
            tally,
            mode,
            &input,
            v.relation,
            (&want, &rows),
            Ok((got, r)),
            &v.rename,
            &|t| v.sim.twist(t),
            &|t| inv.twist(t),
        )?;
    }
    Ok(())
}

fn model_trees(rows: &ContactRows) -> super::answers::Trees {
    let p = Infinitesimal::<Exact>::new(rows.clone()).expect("exact rows");
    trees(&p, &rows.parts)
}

/// The geometric fixtures (planar and polyhedral) and the contact-model fixtures.
fn contact_fixtures() -> (
    Vec<std::path::PathBuf>,
    Vec<std::path::PathBuf>,
    Vec<std::path::PathBuf>,
) {
    let mut planar = fixture_files("fixtures/2d", "json");
    let mut spatial = polyhedral_fixtures();
    let mut models = Vec::new();
    let mut all = fixture_files("fixtures/contact", "json");
    all.extend(fixture_files("fixtures/metamorphic", "json"));
    all.extend(fixture_files("fixtures/contact/models", "json"));
    for p in all {
        // the two 40-part assemblies of boxes cost about a second per variant for their
        // contacts alone: only with APART_METAMORPHIC_HEAVY (their contact models stay)
        let doc = apart::io::parse_json(&std::fs::read_to_string(&p).unwrap()).unwrap();
        let geometry = !apart::io::contact::is_contact_model_json(&doc);
        if geometry && p.to_string_lossy().contains("models/") && !super::heavy() {
            continue;
        }
        if !geometry {
            models.push(p);
        } else if apart::io::is_assembly3_json(&doc) {
            spatial.push(p);
        } else {
            planar.push(p);
        }
    }
    (planar, spatial, models)
}

#[test]
fn planar_geometry_fixtures_infinitesimal() {
    let tally = Tally::new("planar fixtures, infinitesimal motions from geometry");
    for (k, path) in contact_fixtures().0.iter().enumerate() {
        tally.input();
        let parts = super::planar::planar_parts(path);
        let cells = cells_of(&assemble2(&parts).unwrap());
        for round in 0..2u64 {
            let _ = planar_local_case(
                &tally,
                Mode::Record,
                &short(path),
                &parts,
                &cells,
                31 * k as u64 + round,
            );
        }
    }
    tally.finish();
}

#[test]
fn polyhedral_geometry_fixtures_infinitesimal() {
    let tally = Tally::new("polyhedral fixtures, infinitesimal motions from geometry");
    for (k, path) in contact_fixtures().1.iter().enumerate() {
        tally.input();
        let parts = polyhedral_parts(path);
        let _ = spatial_local_case(&tally, Mode::Record, &short(path), &parts, 5 + k as u64);
    }
    tally.finish();
}

#[test]
fn contact_model_fixtures_infinitesimal() {
    let tally = Tally::new("contact-model fixtures, infinitesimal motions");
    for (k, path) in contact_fixtures().2.iter().enumerate() {
        tally.input();
        let doc = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let m = contact_model_from_json(&doc).unwrap();
        let small = m.parts.len() <= 6;
        let _ = model_case(&tally, Mode::Record, &short(path), &m, 3 + k as u64, small);
    }
    tally.finish();
}

#[test]
fn planar_random_families_infinitesimal() {
    let tally = Tally::new("random planar families, infinitesimal motions from geometry");
    run_prop(
        &tally,
        8,
        file!(),
        (0usize..4, 2usize..=5, any::<u64>()),
        |(f, n, seed), tally| {
            let g = random_assembly(Family::ALL[f], n, seed);
            planar_local_case(tally, Mode::Stop, &g.name, &g.parts, &g.pieces, seed)
        },
    );
}

#[test]
fn random_boxes_infinitesimal() {
    let tally = Tally::new("random box assemblies, infinitesimal motions from geometry");
    run_prop(
        &tally,
        4,
        file!(),
        (2u32..=3, 2usize..=4, 0usize..=4, any::<u64>()),
        |(k, parts, extra, seed), tally| {
            let p = apart::families::BoxGridParams {
                k,
                parts,
                boxes: (parts + extra).min((k * k * k) as usize),
                empty_percent: 20,
            };
            let input = apart::families::random_box_assembly(&p, seed);
            spatial_local_case(
                tally,
                Mode::Stop,
                &format!("{p:?}, seed {seed}"),
                &input,
                seed,
            )
        },
    );
}

#[test]
fn random_contact_models_infinitesimal() {
    let tally = Tally::new("random contact models, infinitesimal motions");
    run_prop(
        &tally,
        16,
        file!(),
        (2usize..=3, 2usize..=5, 0usize..=8, any::<u64>()),
        |(dim, parts, extra, seed), tally| {
            let m = random_contact_model(dim, parts, parts - 1 + extra, seed);
            model_case(
                tally,
                Mode::Stop,
                &format!(
                    "random_contact_model({dim}, {parts}, {}, {seed})",
                    parts - 1 + extra
                ),
                &m,
                seed,
                parts <= 4,
            )
        },
    );
}

/// The first-principles kinds of a peg in a slot: one locally free split, the peg,
/// sliding — separating when a floor touches it.
fn peg_kinds(floor: bool) -> BTreeMap<Side, MotionKind> {
    let kind = if floor {
        MotionKind::Separating
    } else {
        MotionKind::Sliding
    };
    BTreeMap::from([(std::collections::BTreeSet::from(["peg".to_string()]), kind)])
}

fn first_principles(want: BTreeMap<Side, MotionKind>, rows: &ContactRows) -> Check {
    let got = local(rows, "frame");
    super::answers::same("locally free splits and kinds", &want, &got.kinds())?;
    Ok(())
}

#[test]
fn planar_pegs_in_slots_infinitesimal() {
    let tally = Tally::new("planar pegs in slots, infinitesimal motions from geometry");
    run_prop(
        &tally,
        16,
        file!(),
        arb_peg2(),
        |(d, seed): (PegSlot2, u64), tally| {
            let parts = peg_slot2(&d);
            let asm = assemble2(&parts).map_err(fail)?;
            let label = format!("{d:?}");
            super::reproducers(|| {
                vec![("original.json".into(), json2(&label, &parts).to_string())]
            });
            tally.run(
                Mode::Stop,
                &label,
                "first principles",
                first_principles(peg_kinds(d.floor), &rows2(&asm)),
            )?;
            planar_local_case(tally, Mode::Stop, &label, &parts, &cells_of(&asm), seed)
        },
    );
}

#[test]
fn spatial_pegs_in_slots_infinitesimal() {
    let tally = Tally::new("spatial pegs in slots, infinitesimal motions from geometry");
    run_prop(
        &tally,
        6,
        file!(),
        arb_peg3(),
        |(d, seed): (PegSlot3, u64), tally| {
            let parts = peg_slot3(&d);
            let asm = assemble3(parts.clone()).map_err(fail)?;
            let label = format!("{d:?}");
            let rows = rows3(&asm).map_err(fail)?;
            super::reproducers(|| {
                vec![("original.json".into(), json3(&label, &parts).to_string())]
            });
            tally.run(
                Mode::Stop,
                &label,
                "first principles",
                first_principles(peg_kinds(d.floor), &rows),
            )?;
            spatial_local_case(tally, Mode::Stop, &label, &parts, seed)
        },
    );
}
