//! The integration tests of `apart`: one binary, one module per area.

mod cli;
mod fixtures2d;
mod fixtures3d;
mod hardness;
mod hyperplane;
mod infinitesimal;
mod limits;
mod metamorphic;
mod props2d;
mod props3d;
mod relational;

/// The proptest configuration of every property test: `cases` cases (overridden by
/// `PROPTEST_CASES`), regressions kept beside the test's source as `NAME.regressions`
/// (committed, replayed first).
pub fn prop_config(cases: u32) -> proptest::test_runner::Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|c| c.parse().ok())
        .unwrap_or(cases);
    proptest::test_runner::Config {
        cases,
        failure_persistence: Some(Box::new(
            proptest::test_runner::FileFailurePersistence::WithSource("regressions"),
        )),
        ..proptest::test_runner::Config::default()
    }
}

/// Checks the float kernels' answers against a fixture's expected file: each kernel must
/// give the exact answer `want`, or its recorded disagreement (`"kernels": {name: answer}`).
/// With `APART_BLESS` set, the records are rewritten instead (a disagreement recorded, an
/// agreement removed) — disagreements are recorded, never hidden.
pub fn check_float_records(
    exp_path: &std::path::Path,
    want: &serde_json::Value,
    answers: Vec<(&str, serde_json::Value)>,
) {
    let bless = std::env::var("APART_BLESS").is_ok();
    let mut expected: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(exp_path).unwrap()).unwrap();
    for (name, got) in answers {
        if bless {
            let kernels = expected
                .as_object_mut()
                .unwrap()
                .entry("kernels")
                .or_insert_with(|| serde_json::json!({}));
            if got == *want {
                kernels.as_object_mut().unwrap().remove(name);
            } else {
                kernels[name] = got;
            }
            continue;
        }
        match expected.get("kernels").and_then(|k| k.get(name)) {
            None => assert_eq!(
                &got,
                want,
                "{}: kernel {name} disagrees with exact and no disagreement is recorded",
                exp_path.display()
            ),
            Some(r) => assert_eq!(
                &got,
                r,
                "{}: kernel {name} no longer gives its recorded answer",
                exp_path.display()
            ),
        }
    }
    if bless {
        if expected
            .get("kernels")
            .is_some_and(|k| k.as_object().is_some_and(|o| o.is_empty()))
        {
            expected.as_object_mut().unwrap().remove("kernels");
        }
        std::fs::write(
            exp_path,
            serde_json::to_string_pretty(&expected).unwrap() + "\n",
        )
        .unwrap();
    }
}
