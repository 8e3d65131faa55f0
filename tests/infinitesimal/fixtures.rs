//! Every contact fixture on every kernel, by both methods.
//!
//! `fixtures/contact/NAME.json` (a contact model, or a planar or polyhedral assembly whose
//! contacts are computed) states its expected answer in `NAME.expected.json`, derived by hand
//! (`why` says how): the locally free splits with their kind and the dimension of their
//! sliding motions, the exact count, and probe twists that must be allowed or blocked for
//! each split. The exact kernel must match, its witnesses must re-check exactly (a float
//! kernel's answer includes whether its witness re-checks exactly on the true rows), and the
//! arrangement method (rays of S⁵) must find the same splits. A float kernel matches too or
//! its different answer is recorded under `"kernels"` (`APART_BLESS=1` rewrites the records).

use super::common::{fixture_model, search, splits_of};
use apart::blocking::{Ndbg, PartSet};
use apart::contact::ContactRows;
use apart::exact::{Exact, ExactBig, NaiveF64, RobustF64, RowKernel};
use apart::plan::{InfinitesimalNdbg, MotionKind, partition_all};
use num_bigint::BigInt;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

fn names(rows: &ContactRows, set: &[usize]) -> Value {
    json!(
        set.iter()
            .map(|&i| rows.parts[i].clone())
            .collect::<Vec<_>>()
    )
}

/// The canonical answer of kernel `K`: splits sorted by moving names, or the error.
fn answer<K: RowKernel>(rows: &ContactRows) -> Value {
    match search::<K>(rows) {
        Err(e) => json!({"error": e}),
        Ok(r) => {
            let mut splits: Vec<Value> = r
                .splits
                .iter()
                .map(|s| {
                    let m = s.moving.to_vec();
                    let moving: Vec<bool> =
                        (0..rows.part_count()).map(|i| m.contains(&i)).collect();
                    let c = rows.check_twist(&moving, &s.twist);
                    // the witness re-checked exactly on the model's rows
                    let verified = c.allowed && c.separating == (s.kind == MotionKind::Separating);
                    json!({
                        "moving": names(rows, &m),
                        "kind": s.kind.name(),
                        "sliding_dimension": rows.sliding_dimension(&moving),
                        "witness_verified": verified,
                    })
                })
                .collect();
            splits.sort_by_key(|s| s["moving"].to_string());
            json!({
                "partitionable": !splits.is_empty(),
                "count": r.count.map(|c| c.to_string().parse::<u64>().unwrap()),
                "splits": splits,
            })
        }
    }
}

fn canonical(expected: &Value) -> Value {
    let mut splits: Vec<Value> = expected["splits"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| json!({"moving": s["moving"], "kind": s["kind"], "sliding_dimension": s["sliding_dimension"], "witness_verified": true}))
        .collect();
    splits.sort_by_key(|s| s["moving"].to_string());
    json!({"partitionable": expected["partitionable"], "count": expected["count"], "splits": splits})
}

fn twist(v: &Value) -> Vec<BigInt> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| BigInt::from(x.as_i64().unwrap()))
        .collect()
}

/// The exact checks beyond the canonical answer: witnesses, probes, the rays method.
fn exact_checks(file: &Path, rows: &ContactRows, expected: &Value) {
    let r = search::<Exact>(rows).unwrap();
    let n = rows.part_count();
    for s in &r.splits {
        let moving: Vec<bool> = (0..n).map(|i| s.moving.contains(i)).collect();
        let c = rows.check_twist(&moving, &s.twist);
        assert!(
            c.allowed,
            "{}: witness {:?} not allowed",
            file.display(),
            s.twist
        );
        assert_eq!(
            c.separating,
            s.kind == MotionKind::Separating,
            "{}: witness kind",
            file.display()
        );
        assert!(s.twist.iter().any(|x| x.sign() != num_bigint::Sign::NoSign));
    }
    for e in expected["splits"].as_array().unwrap() {
        let want: Vec<String> = e["moving"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap().to_string())
            .collect();
        let moving: Vec<bool> = rows.parts.iter().map(|p| want.contains(p)).collect();
        for (key, allowed) in [("free", true), ("blocked", false)] {
            for t in e[key].as_array().cloned().unwrap_or_default() {
                let c = rows.check_twist(&moving, &twist(&t));
                assert_eq!(
                    c.allowed,
                    allowed,
                    "{}: probe {t} for {want:?} should be {}",
                    file.display(),
                    if allowed { "allowed" } else { "blocked" }
                );
            }
        }
    }
    // the paper's method: rays of the arrangement, the same splits and kinds
    let ndbg = InfinitesimalNdbg::<Exact>::new(rows.clone()).unwrap();
    let all = partition_all(&ndbg, &PartSet::full(n), 10_000).unwrap();
    let mut from_rays: Vec<(Vec<usize>, MotionKind)> = all
        .splits
        .iter()
        .map(|s| {
            let f = ndbg.free_set(&s.moving, &s.rest);
            (s.moving.to_vec(), f.witness.expect("a witness").1)
        })
        .collect();
    from_rays.sort();
    let from_search: Vec<(Vec<usize>, MotionKind)> = splits_of(&r).into_iter().collect();
    assert_eq!(from_rays, from_search, "{}: rays vs search", file.display());
}

fn check(file: &Path, bless: bool) {
    let exp_path = file.with_extension("expected.json");
    let mut expected: Value =
        serde_json::from_str(&std::fs::read_to_string(&exp_path).unwrap()).unwrap();
    let model = fixture_model(file);
    let rows = model.rows();
    let want = canonical(&expected);
    assert_eq!(answer::<Exact>(&rows), want, "{}: exact", file.display());
    assert_eq!(
        answer::<ExactBig>(&rows),
        want,
        "{}: exact big",
        file.display()
    );
    exact_checks(file, &rows, &expected);
    let mut changed = false;
    for (name, got) in [
        ("robust", answer::<RobustF64>(&rows)),
        ("naive", answer::<NaiveF64>(&rows)),
    ] {
        let record = expected.get("kernels").and_then(|k| k.get(name)).cloned();
        if bless {
            let kernels = expected
                .as_object_mut()
                .unwrap()
                .entry("kernels")
                .or_insert_with(|| json!({}));
            if got == want {
                kernels.as_object_mut().unwrap().remove(name);
            } else {
                kernels[name] = got.clone();
            }
            changed = true;
            continue;
        }
        match record {
            None => assert_eq!(
                got,
                want,
                "{}: kernel {name} disagrees with exact and no disagreement is recorded",
                file.display()
            ),
            Some(r) => assert_eq!(
                got,
                r,
                "{}: kernel {name} no longer gives its recorded answer",
                file.display()
            ),
        }
    }
    if changed {
        if expected
            .get("kernels")
            .is_some_and(|k| k.as_object().is_some_and(|o| o.is_empty()))
        {
            expected.as_object_mut().unwrap().remove("kernels");
        }
        std::fs::write(
            &exp_path,
            serde_json::to_string_pretty(&expected).unwrap() + "\n",
        )
        .unwrap();
    }
}

fn fixtures() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/contact");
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

#[test]
fn every_contact_fixture_on_every_kernel() {
    let bless = std::env::var("APART_BLESS").is_ok();
    let files = fixtures();
    assert!(files.len() >= 12, "{files:?}");
    for f in files {
        check(&f, bless);
    }
}
