//! Every planar fixture on every kernel.
//!
//! A fixture `fixtures/2d/NAME.json` states its expected answer next to it in
//! `NAME.expected.json` (derived by hand; the `why` field says how): the splits
//! with their exact free directions, whether a full disassembly exists, and the
//! number of assembly trees. The exact kernels (machine integers and big
//! integers) must match it. A float kernel either matches it too, or its
//! different answer is recorded under `"kernels": {"robust": {...}}` and must
//! match that record exactly — disagreements are recorded, not hidden. Set
//! `APART_BLESS=1` to (re)write the float records.

use apart::blocking::{Ndbg, PartSet};
use apart::exact::{ExactBig, Kernel, NaiveF64, RobustF64};
use apart::geom2::Assembly2;
use apart::io::answers::free_json;
use apart::io::read_assembly2;
use apart::plan::{AndOrLimits, TranslationNdbg2, and_or_graph, disassemble, partition_all};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// The answer of one kernel, in the expected file's format (splits sorted).
fn answer<K: Kernel>(asm: &Assembly2) -> Value {
    let ndbg = TranslationNdbg2::<K>::new(asm).expect("kernel coordinates");
    assert_eq!(
        ndbg.arrangement.sanity_check(),
        Ok(()),
        "{}: S¹ arrangement invariants",
        K::NAME
    );
    let names = asm.names();
    let all = PartSet::full(asm.parts.len());
    let found = partition_all(&ndbg, &all, 10_000).unwrap();
    assert!(!found.truncated);
    let mut splits: Vec<Value> = found
        .splits
        .iter()
        .map(|s| {
            let free = ndbg.free_set(&s.moving, &s.rest);
            assert!(
                !ndbg.free_set_is_empty(&free),
                "{}: a split found in a cell has free directions",
                K::NAME
            );
            let moving: Vec<String> = s.moving.iter().map(|i| names[i].clone()).collect();
            let mut dirs: Vec<Value> = ndbg.describe(&free).iter().map(free_json).collect();
            dirs.sort_by_key(|d| d.to_string());
            json!({"moving": moving, "directions": dirs})
        })
        .collect();
    splits.sort_by_key(|s| s["moving"].to_string());
    let sequence = disassemble(&ndbg, &all).unwrap().is_ok();
    let trees = and_or_graph(&ndbg, &all, AndOrLimits::default(), &mut |_, _| {})
        .expect("small graph")
        .count_trees();
    json!({"partitionable": !splits.is_empty(), "splits": splits, "sequence": sequence, "assembly_trees": trees.to_string()})
}

fn canonical(expected: &Value) -> Value {
    let mut splits = expected["splits"].as_array().cloned().unwrap_or_default();
    for s in splits.iter_mut() {
        if let Some(d) = s["directions"].as_array_mut() {
            d.sort_by_key(|d| d.to_string());
        }
    }
    splits.sort_by_key(|s| s["moving"].to_string());
    json!({
        "partitionable": expected["partitionable"],
        "splits": splits,
        "sequence": expected["sequence"],
        "assembly_trees": expected["assembly_trees"],
    })
}

fn fixtures() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/2d");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("fixtures/2d")
        .map(|e| e.expect("entry").path())
        .filter(|p| {
            p.extension().is_some_and(|e| e == "json")
                && !p.to_string_lossy().ends_with(".expected.json")
        })
        .collect();
    v.sort();
    v
}

#[test]
fn every_fixture_on_every_kernel() {
    let files = fixtures();
    assert!(files.len() >= 8, "fixtures found: {files:?}");
    for file in files {
        let exp_path = file.with_extension("expected.json");
        let text = std::fs::read_to_string(&file).unwrap();
        let asm = read_assembly2(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let expected: Value = serde_json::from_str(
            &std::fs::read_to_string(&exp_path)
                .unwrap_or_else(|_| panic!("{} missing", exp_path.display())),
        )
        .unwrap();
        let want = canonical(&expected);
        let exact = apart::with_exact_kernel!(asm.fits_exact_i64(), answer, &asm);
        assert_eq!(exact, want, "{}: exact kernel", file.display());
        // the big-integer kernel must agree with the machine-integer one on every fixture
        assert_eq!(
            answer::<ExactBig>(&asm),
            want,
            "{}: big-integer kernel",
            file.display()
        );
        crate::check_float_records(
            &exp_path,
            &want,
            vec![
                ("robust", answer::<RobustF64>(&asm)),
                ("naive", answer::<NaiveF64>(&asm)),
            ],
        );
    }
}
