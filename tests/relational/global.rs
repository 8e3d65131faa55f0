//! The optional global geometric check (Section 4's local analysis, then the exact
//! single-translation planner on the model's planar geometry).

use apart::relational::{SeparationPlanner, SingleTranslation};
use num_rational::BigRational;
use std::process::Command;

fn andor(args: &[&str]) -> serde_json::Value {
    let o = Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(
        o.status.code() == Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn the_lid_blocks_what_local_analysis_allows() {
    let local = andor(&[
        "andor",
        "fixtures/relational/lidded_cup_planar.json",
        "--json",
        "--count",
    ]);
    let global = andor(&[
        "andor",
        "fixtures/relational/lidded_cup_planar.json",
        "--json",
        "--count",
        "--geometric",
        "global",
    ]);
    // locally: block up, or lid up; globally the block must wait for the lid
    assert_eq!(local["assembly_trees"], "2");
    assert_eq!(global["assembly_trees"], "1");
    // the same answer as the translation planner's own AND/OR graph, for the split {lid}
    // (the relational model only admits connected subassemblies, so {block, lid} is not one)
    assert_eq!(global["hyperarcs"], 2);
}

#[test]
fn single_translation_planner_as_a_separation_oracle() {
    let q = |x: i64, y: i64| {
        [
            BigRational::from_integer(x.into()),
            BigRational::from_integer(y.into()),
        ]
    };
    let sq = |x: i64, y: i64| vec![q(x, y), q(x + 1, y), q(x + 1, y + 1), q(x, y + 1)];
    let p = SingleTranslation;
    assert_eq!(p.separable(&[sq(0, 1)], &[sq(0, 0)]), Ok(true));
    // a block in a closed ring of four squares cannot leave
    let ring = vec![
        sq(-1, 0),
        sq(1, 0),
        sq(0, -1),
        sq(0, 1),
        sq(-1, -1),
        sq(1, 1),
        sq(-1, 1),
        sq(1, -1),
    ];
    assert_eq!(p.separable(&[sq(0, 0)], &ring), Ok(false));
    assert!(p.separable(&[sq(0, 0)], &[sq(0, 0)]).is_err()); // overlapping sides
}
