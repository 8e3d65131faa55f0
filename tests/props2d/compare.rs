//! `apart compare`: the wrong-answer experiment of `proofs/float_kernels_wrong_answers.md`,
//! run through the binary.

use serde_json::Value;
use std::process::Command;

fn apart(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn kernel<'a>(report: &'a Value, name: &str) -> &'a Value {
    report["kernels"]
        .as_array()
        .unwrap()
        .iter()
        .find(|k| k["kernel"] == name)
        .unwrap()
}

fn count(v: &Value) -> u64 {
    v["count"].as_u64().unwrap()
}

/// On small integer grids every f64 operation of the planner is exact: both float kernels
/// must agree with the exact one on every input, splits and free directions alike.
#[test]
fn float_kernels_are_right_on_small_integers() {
    let (code, out, err) = apart(&["compare", "--count", "24", "--seed", "3", "--json", "-q"]);
    assert_eq!(code, 0, "{err}");
    let r: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(r["inputs"], 24);
    for k in ["robust", "naive"] {
        let t = kernel(&r, k);
        assert_eq!(t["compared"], 24);
        assert_eq!(count(&t["wrong"]), 0, "{k}: {t}");
        assert!(t["common_splits"].as_u64().unwrap() > 24);
    }
    assert_eq!(r["wrong_inputs"].as_array().unwrap().len(), 0);
}

/// Rotated by Pythagorean rotations, the inputs are rounded: robust misses splits (touching
/// parts overlap after rounding), naive keeps the splits but reports rounded free directions.
#[test]
fn float_kernels_are_wrong_on_rotated_inputs() {
    let (code, out, err) = apart(&[
        "compare", "--count", "16", "--seed", "3", "--rotate", "--json", "-q",
    ]);
    assert_eq!(code, 0, "{err}");
    let r: Value = serde_json::from_str(&out).unwrap();
    let robust = kernel(&r, "robust");
    assert!(count(&robust["splits_differ"]) >= 8, "{robust}");
    assert!(robust["missed_splits"].as_u64().unwrap() > 0);
    let naive = kernel(&r, "naive");
    assert!(count(&naive["wrong"]) >= 8, "{naive}");
    assert!(naive["unsafe_free_sets"].as_u64().unwrap() > 0);
    // every reported failure names its input, reproducibly
    let again = apart(&[
        "compare", "--count", "16", "--seed", "3", "--rotate", "--json", "-q",
    ]);
    assert_eq!(again.1, out);
}

#[test]
fn files_and_errors() {
    let (code, out, _) = apart(&[
        "compare",
        "fixtures/2d/stack.json",
        "fixtures/2d/peg_slot_rotated.json",
        "-q",
    ]);
    assert_eq!(code, 0);
    assert!(out.contains("2 files"), "{out}");
    // robust cannot free the rotated peg (its tight slot is lost to rounding)
    assert!(out.contains("robust: wrong on 1 of 2 inputs"), "{out}");
    let dir = std::env::temp_dir().join(format!("apart-compare-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, "{\"parts\": [").unwrap();
    let (code, out, err) = apart(&["compare", "fixtures/2d/stack.json", bad.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("bad.json"), "{err}");
    let (code, _, err) = apart(&["compare", "--size", "1"]);
    assert_eq!((code, err.lines().count()), (2, 1), "{err}");
    let (code, _, err) = apart(&["compare", "--offset", "1/0"]);
    assert_eq!((code, err.lines().count()), (2, 1), "{err}");
    // saved failures are inputs `apart partition` reads back
    let saved = dir.join("saved");
    let (code, _, err) = apart(&[
        "compare",
        "--count",
        "2",
        "--rotate",
        "-q",
        "--save-failures",
        saved.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let files: Vec<_> = std::fs::read_dir(&saved).unwrap().collect();
    assert!(!files.is_empty());
    for f in files {
        let p = f.unwrap().path();
        let (code, _, err) = apart(&["partition", "--all", "-q", p.to_str().unwrap()]);
        assert!(code == 0 || code == 1, "{err}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
