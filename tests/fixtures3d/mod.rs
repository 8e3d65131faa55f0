//! Every polyhedral fixture on every kernel, and the SGAL assemblies.
//!
//! `fixtures/3d/NAME.json` (and `fixtures/3d/sgal/NAME.obj`) state their expected answer in
//! `NAME.expected.json`, derived by hand (`why` says how): for each split, the free vertices,
//! arcs and whole circles exactly, the number of free faces, and probe directions that must
//! be free or blocked. The exact kernels must match; a float kernel matches too or its
//! different answer is recorded under `"kernels"` (`APART_BLESS=1` rewrites the records).

use apart::blocking::{Ndbg, PartSet};
use apart::exact::{Exact, Kernel3, NaiveF64, RobustF64};
use apart::geom3::Assembly3;
use apart::io::load::{Model, load_model};
use apart::plan::{
    AndOrLimits, FreeCell3, TranslationNdbg3, and_or_graph, disassemble, partition_all,
};
use num_bigint::BigInt;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

mod sticks;

fn ints(v: &[BigInt; 3]) -> Value {
    json!(
        v.iter()
            .map(|x| x.to_string().parse::<i64>().unwrap())
            .collect::<Vec<_>>()
    )
}

/// The answer of one kernel; `with_sequence` adds the sequence and the tree count.
fn answer<K: Kernel3>(asm: &Assembly3, with_sequence: bool, probes: &Value) -> (Value, bool) {
    let ndbg = TranslationNdbg3::<K>::new(asm).expect("kernel coordinates");
    if K::EXACT {
        assert!(
            ndbg.arrangement.consistent,
            "exact arrangement inconsistent"
        );
    }
    let names = asm.names();
    let all = PartSet::full(asm.parts.len());
    let found = partition_all(&ndbg, &all, 10_000).unwrap();
    let mut probes_ok = true;
    let mut splits: Vec<Value> = found
        .splits
        .iter()
        .map(|s| {
            let free = ndbg.free_set(&s.moving, &s.rest);
            let moving: Vec<String> = s.moving.iter().map(|i| names[i].clone()).collect();
            let cells = ndbg.describe(&free);
            let mut vertices = Vec::new();
            let mut arcs = Vec::new();
            let mut circles = Vec::new();
            let mut faces = 0;
            for c in &cells {
                match c {
                    FreeCell3::At(v) => vertices.push(ints(v)),
                    FreeCell3::Arc { from, to, normal } => arcs.push(json!({"from": ints(from), "to": ints(to), "normal": ints(normal)})),
                    FreeCell3::Circle { normal } => circles.push(ints(normal)),
                    FreeCell3::Face { interior } => {
                        faces += 1;
                        // a reported interior direction is free
                        let d = K::from_ints3([0, 1, 2].map(|k| interior[k].to_string().parse::<i64>().unwrap_or(0)));
                        let blocked = free.blocking.iter().any(|r| apart::arrangement::in_region::<K>(r, &d));
                        assert!(!blocked || !K::EXACT, "face interior {interior:?} is blocked");
                    }
                }
            }
            for v in [&mut vertices, &mut arcs, &mut circles] {
                v.sort_by_key(|x| x.to_string());
            }
            // probes of the expected file for this split
            if let Some(p) = probes.as_array().and_then(|a| a.iter().find(|p| p["moving"] == json!(moving))) {
                for (key, want_free) in [("free", true), ("blocked", false)] {
                    for d in p[key].as_array().cloned().unwrap_or_default() {
                        let v: Vec<i64> = d.as_array().unwrap().iter().map(|x| x.as_i64().unwrap()).collect();
                        let dir = K::from_ints3([v[0], v[1], v[2]]);
                        let free_here = !free.nowhere && !free.blocking.iter().any(|r| apart::arrangement::in_region::<K>(r, &dir));
                        if free_here != want_free {
                            probes_ok = false;
                        }
                    }
                }
            }
            json!({"moving": moving, "vertices": vertices, "arcs": arcs, "circles": circles, "faces": faces})
        })
        .collect();
    splits.sort_by_key(|s| s["moving"].to_string());
    let mut out = json!({"partitionable": !splits.is_empty(), "splits": splits});
    if with_sequence {
        out["sequence"] = json!(disassemble(&ndbg, &all).unwrap().is_ok());
        let g =
            and_or_graph(&ndbg, &all, AndOrLimits::default(), &mut |_, _| {}).expect("small graph");
        out["assembly_trees"] = json!(g.count_trees().to_string());
    }
    (out, probes_ok)
}

fn canonical(expected: &Value) -> Value {
    let mut splits: Vec<Value> = expected["splits"]
        .as_array()
        .cloned()
        .unwrap_or_default()
        .into_iter()
        .map(|s| {
            let mut s = json!({"moving": s["moving"], "vertices": s["vertices"], "arcs": s["arcs"], "circles": s["circles"], "faces": s["faces"]});
            for k in ["vertices", "arcs", "circles"] {
                if let Some(a) = s[k].as_array_mut() {
                    a.sort_by_key(|x| x.to_string());
                }
            }
            s
        })
        .collect();
    splits.sort_by_key(|s| s["moving"].to_string());
    let mut out = json!({"partitionable": expected["partitionable"], "splits": splits});
    if expected.get("sequence").is_some() {
        out["sequence"] = expected["sequence"].clone();
        out["assembly_trees"] = expected["assembly_trees"].clone();
    }
    out
}

fn load(path: &Path) -> Assembly3 {
    match load_model(path).unwrap_or_else(|e| panic!("{e}")) {
        Model::Polyhedral(a) => a,
        Model::Planar(_) => panic!("{}: not polyhedral", path.display()),
    }
}

fn fixtures(dir: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("fixtures")
        .map(|e| e.expect("entry").path())
        .filter(|p| {
            p.with_extension("expected.json").exists()
                && !p.to_string_lossy().ends_with(".expected.json")
        })
        .collect();
    v.sort();
    v
}

fn check(file: &Path) {
    let exp_path = file.with_extension("expected.json");
    let expected: Value =
        serde_json::from_str(&std::fs::read_to_string(&exp_path).unwrap()).unwrap();
    let asm = load(file);
    let with_sequence = expected.get("sequence").is_some();
    let want = canonical(&expected);
    let probes = expected["splits"].clone();
    let (exact, ok) =
        apart::with_exact_kernel!(asm.fits_exact_i64(), answer, &asm, with_sequence, &probes);
    assert_eq!(exact, want, "{}: exact kernel", file.display());
    assert!(
        ok,
        "{}: a probe direction is on the wrong side",
        file.display()
    );
    crate::check_float_records(
        &exp_path,
        &want,
        vec![
            (
                "robust",
                answer::<RobustF64>(&asm, with_sequence, &probes).0,
            ),
            ("naive", answer::<NaiveF64>(&asm, with_sequence, &probes).0),
        ],
    );
}

#[test]
fn every_polyhedral_fixture_on_every_kernel() {
    let files = fixtures("fixtures/3d");
    assert!(files.len() >= 5, "{files:?}");
    for f in files {
        check(&f);
    }
}

#[test]
fn sgal_stick_maze() {
    for f in fixtures("fixtures/3d/sgal") {
        check(&f);
    }
}

#[test]
fn sgal_split_star_decompositions_agree() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/3d/sgal");
    let answers: Vec<Value> = [
        "split_star_decomposed.obj",
        "split_star_decomposed-5.obj",
        "split_star_decomposed-8.obj",
    ]
    .iter()
    .map(|f| answer::<Exact>(&load(&dir.join(f)), true, &json!([])).0)
    .collect();
    assert_eq!(answers[0], answers[1]);
    assert_eq!(answers[0], answers[2]);
    assert_eq!(answers[0]["partitionable"], true);
}

/// Voxel puzzles (`fixtures/3d/voxels`, issue 12): each file is what `apart generate` writes
/// for its generator's arguments, and its expected answer carries axis probes decided by a
/// sweep over the unit cubes (see `tests/props3d/voxels.rs` for the same check on random
/// puzzles and the comparison with the unmerged, unpruned blocked sets).
#[test]
fn voxel_puzzles_on_every_kernel() {
    use apart::families::{BurrDesign, burr6, random_polycube};
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/3d/voxels");
    for (file, puzzle) in [
        ("polycube_3x3x3_3.obj", random_polycube(3, 3, 1)),
        ("polycube_4x4x4_4.obj", random_polycube(4, 4, 2)),
        (
            "burr6_key.obj",
            burr6(&BurrDesign::Named("key".into())).unwrap(),
        ),
        (
            "burr6_hollow.obj",
            burr6(&BurrDesign::Named("hollow".into())).unwrap(),
        ),
    ] {
        let text = std::fs::read_to_string(dir.join(file)).unwrap();
        assert_eq!(
            text,
            apart::io::write_obj(&puzzle.name, &puzzle.parts_input()).unwrap(),
            "{file}: not the generator's output"
        );
    }
    let files = fixtures("fixtures/3d/voxels");
    assert_eq!(files.len(), 4, "{files:?}");
    for f in files {
        check(&f);
    }
}
