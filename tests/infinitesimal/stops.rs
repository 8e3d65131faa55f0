//! "No split" and "stopped" are told apart (issue 11, item 6): on the witness-twist NDBG of
//! [`Infinitesimal`], a node budget that runs out is an `Err` of the shared planner core
//! (`partition_one`, `partition_all`, `disassemble`, `and_or_graph`) and of the search
//! (`first_free`, `locally_free`), never an empty answer; a locally interlocked fixture with
//! a budget to spare is an `Ok` with no split. Errors are matched by variant.

use apart::blocking::PartSet;
use apart::contact::planar_contacts;
use apart::exact::Exact;
use apart::io::read_assembly2;
use apart::plan::{
    AndOrError, AndOrLimits, Infinitesimal, InfinitesimalError, SearchOptions, and_or_graph,
    disassemble, partition_all, partition_one,
};

/// The planner of a planar fixture's exact contacts, its [`apart::blocking::Ndbg`] searches
/// bounded by `budget` nodes.
fn planner(fixture: &str, budget: u64) -> Infinitesimal<Exact> {
    let path = format!("{}/fixtures/{fixture}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("fixture");
    let asm = read_assembly2(&text).expect("a valid assembly");
    let mut p = Infinitesimal::<Exact>::from_model(&planar_contacts(&asm)).expect("exact rows");
    p.ndbg_options.node_budget = budget;
    p
}

/// Two squares filling a frame's window: neither translates nor turns, even a little.
const LOCKED: &str = "contact/locally_interlocked.json";

const TIGHT: u64 = 1;

fn is_budget(e: &InfinitesimalError) -> bool {
    matches!(e, InfinitesimalError::Budget { budget: TIGHT })
}

#[test]
fn a_budget_stop_is_an_error_of_the_planner_core() {
    // with one node the covering search stops before any twist
    let p = planner(LOCKED, TIGHT);
    let all = PartSet::full(3);
    let e = partition_one(&p, &all).expect_err("stopped, not answered");
    assert!(is_budget(&e), "{e:?}");
    let e = disassemble(&p, &all).expect_err("stopped, not stuck");
    assert!(is_budget(&e), "{e:?}");
    let e = partition_all(&p, &all, usize::MAX).expect_err("an incomplete list");
    assert!(is_budget(&e), "{e:?}");
    match and_or_graph(&p, &all, AndOrLimits::default(), &mut |_, _| {}) {
        Err(AndOrError::Ndbg(e)) => assert!(is_budget(&e), "{e:?}"),
        other => panic!("expected a budget stop, got {other:?}"),
    }
}

#[test]
fn no_split_is_an_answer() {
    let p = planner(LOCKED, SearchOptions::default().node_budget);
    let all = PartSet::full(3);
    assert_eq!(partition_one(&p, &all), Ok(None));
    assert!(
        partition_all(&p, &all, usize::MAX)
            .unwrap()
            .splits
            .is_empty()
    );
    let stuck = disassemble(&p, &all)
        .expect("decided")
        .expect_err("no disassembly");
    assert_eq!(stuck.subassembly, all);
    assert!(stuck.steps.is_empty());
    // and a free one is split
    let p = planner("2d/stack.json", SearchOptions::default().node_budget);
    let steps = disassemble(&p, &PartSet::full(3))
        .expect("decided")
        .expect("a stack comes apart");
    assert_eq!(steps.len(), 2);
}

#[test]
fn a_budget_stop_is_an_error_of_the_search() {
    let p = planner(LOCKED, TIGHT);
    let all = PartSet::full(3);
    let tight = SearchOptions {
        node_budget: TIGHT,
        ..SearchOptions::default()
    };
    let e = p
        .first_free(&all, &tight, &mut |_, _| {})
        .expect_err("stopped");
    assert!(is_budget(&e), "{e:?}");
    let e = p
        .locally_free(&all, &tight, &mut |_, _| {})
        .expect_err("stopped");
    assert!(is_budget(&e), "{e:?}");
    // with its budget the search says "no split"
    let opts = SearchOptions::default();
    let first = p.first_free(&all, &opts, &mut |_, _| {}).expect("decided");
    assert!(first.split.is_none());
    let listed = p
        .locally_free(&all, &opts, &mut |_, _| {})
        .expect("decided");
    assert!(listed.splits.is_empty());
    assert_eq!(listed.count, Some(0u32.into()));
}
