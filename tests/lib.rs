//! The integration tests of `apart`: one binary, one module per area.

mod cli;
mod fixtures2d;
mod fixtures3d;
mod hyperplane;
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
