//! Every fixture in `fixtures/rows/` runs on every kernel. A fixture states the exact
//! answer next to its input (`expected`) and, where a float kernel answers differently,
//! that kernel's answer (`kernels`); every other kernel must give the exact answer.

use apart::arrangement::hyperplane::{Arrangement, Options};
use apart::exact::{Exact, ExactBig, NaiveF64, RobustF64, RowKernel, RowSet};
use apart::io::answers::arrangement::report_json;
use apart::io::rows::parse_rows;
use serde_json::Value;
use std::path::PathBuf;

fn answer<K: RowKernel>(rows: &RowSet) -> Value {
    report_json(
        &Arrangement::build::<K>(rows, &Options::faces()).unwrap(),
        false,
    )
}

fn agrees(got: &Value, want: &Value) -> Result<(), String> {
    for (k, v) in want.as_object().expect("an object of expected fields") {
        if &got[k] != v {
            return Err(format!("{k}: got {}, expected {v}", got[k]));
        }
    }
    Ok(())
}

#[test]
fn every_fixture_on_every_kernel() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fixtures/rows");
    let mut count = 0;
    let mut entries: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    entries.sort();
    for path in entries {
        let text = std::fs::read_to_string(&path).unwrap();
        let v: Value = serde_json::from_str(&text).unwrap();
        let rows = parse_rows(&path, &text).unwrap();
        let expected = &v["expected"];
        assert!(
            expected.is_object(),
            "{}: no expected answer",
            path.display()
        );
        let runs = [
            ("exact", answer::<Exact>(&rows)),
            ("exact", answer::<ExactBig>(&rows)),
            ("robust", answer::<RobustF64>(&rows)),
            ("naive", answer::<NaiveF64>(&rows)),
        ];
        for (kernel, got) in runs {
            let want = v["kernels"].get(kernel).unwrap_or(expected);
            if let Err(e) = agrees(&got, want) {
                panic!("{} on {kernel}: {e}", path.display());
            }
        }
        count += 1;
    }
    assert!(count >= 8, "only {count} fixtures");
}
