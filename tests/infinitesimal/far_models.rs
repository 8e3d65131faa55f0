//! Float kernels on models far from the origin, very large or very small (issue 10, "float
//! kernels that hang"): the 40-part engine translated by `10¹⁰/3`-sized offsets, scaled by
//! `10^±10`, turned and moved far. Before the float kernels computed in a frame fitted to the
//! model (`src/plan/infinitesimal/frame.rs`), rounding drowned the force parts of the rows in
//! the rounding error of their moments: `naive` listed 10 000 wrong splits in 65 051 nodes and
//! 28 s (translated by `10¹⁰/3`) or 179 710 nodes and 60 s (scaled by `10⁻¹⁰`), `robust`
//! 736 wrong splits in 13 049 nodes and 19 s (translated by `10²⁰/3`); exact: 34 splits, 673
//! nodes. Termination is asserted by work counters (search nodes, LP pivots), never by time.

use crate::metamorphic::contact_transforms::{Sim2OrSim3, sim_model};
use crate::metamorphic::transforms::Sim3;
use apart::blocking::PartSet;
use apart::contact::ContactModel;
use apart::exact::{Exact, NaiveF64, RobustF64, RowKernel};
use apart::families::{engine_model, moved};
use apart::io::contact::contact_model_to_json;
use apart::plan::{Infinitesimal, LocallyFree, SearchOptions};
use num_bigint::BigInt;
use num_rational::BigRational;
use serde_json::Value;
use std::collections::BTreeSet;
use std::process::Command;

fn q(n: i128, d: i128) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

/// The model under `p ↦ s·p + t` (normals and axes unchanged, pitches scaled): an exact
/// similarity, so the locally free splits and their kinds are the same.
fn similar(m: &ContactModel, s: &BigRational, t: &[BigRational]) -> ContactModel {
    let t = [t[0].clone(), t[1].clone(), t[2].clone()];
    let sim = Sim3::scaling(s.clone()).then(&Sim3::translation(t));
    sim_model(m, &Sim2OrSim3::Three(sim))
}

/// The variants of the engine, with names.
fn variants() -> Vec<(&'static str, ContactModel)> {
    let e = engine_model();
    let one = q(1, 1);
    let far = |k: u32| {
        let big = 10i128.pow(k);
        vec![q(big, 3), q(-2 * big, 7), q(5, 11)]
    };
    let zero = vec![q(0, 1); 3];
    vec![
        ("translated by 10^10/3", similar(&e, &one, &far(10))),
        ("translated by 10^20/3", similar(&e, &one, &far(20))),
        (
            "scaled by 10^-10",
            similar(&e, &q(1, 10i128.pow(10)), &zero),
        ),
        ("scaled by 10^10", similar(&e, &q(10i128.pow(10), 1), &zero)),
        (
            "turned, translated by 10^15/3",
            similar(&moved(&e, 1), &one, &far(15)),
        ),
    ]
}

fn run<K: RowKernel>(m: &ContactModel) -> LocallyFree {
    let p = Infinitesimal::<K>::from_model(m).expect("the rows are representable");
    p.locally_free(
        &PartSet::full(m.parts.len()),
        &SearchOptions::default(),
        &mut |_, _| {},
    )
    .unwrap_or_else(|e| panic!("{}: {e}", K::NAME))
}

fn moving_sets(r: &LocallyFree) -> BTreeSet<Vec<usize>> {
    r.splits.iter().map(|s| s.moving.to_vec()).collect()
}

/// Every kernel on every variant does about the work exact does on the engine itself (673
/// nodes, 614 LPs): at most twice its nodes and LPs and three times its pivots. The exact
/// answers are the engine's; the float kernels' answers are printed (right or wrong: that is
/// what is measured, in `proofs/infinitesimal_float_kernels.md`).
#[test]
fn far_large_and_small_engines_cost_what_the_engine_costs() {
    let base = run::<Exact>(&engine_model());
    let want = moving_sets(&base);
    assert_eq!(want.len(), 34);
    let (nodes, lps, pivots) = (base.nodes, base.stats.lps, base.stats.pivots);
    let check = |what: &str, kernel: &str, r: &LocallyFree| {
        assert!(
            !r.truncated && r.count.is_some(),
            "{what}, {kernel}: complete"
        );
        assert!(
            r.nodes <= 2 * nodes && r.stats.lps <= 2 * lps && r.stats.pivots <= 3 * pivots,
            "{what}, {kernel}: {} nodes, {} LPs, {} pivots (exact on the engine: {nodes}, {lps}, {pivots})",
            r.nodes,
            r.stats.lps,
            r.stats.pivots
        );
        let got = moving_sets(r);
        println!(
            "{what:>30} {kernel:>6}: {:>4} nodes {:>4} LPs {:>5} pivots, {} splits ({})",
            r.nodes,
            r.stats.lps,
            r.stats.pivots,
            got.len(),
            if got == want { "right" } else { "WRONG" }
        );
        got
    };
    for (what, m) in variants() {
        let exact = run::<Exact>(&m);
        assert_eq!(check(what, "exact", &exact), want, "{what}: exact");
        check(what, "robust", &run::<RobustF64>(&m));
        check(what, "naive", &run::<NaiveF64>(&m));
    }
}

/// `partition FILE --motion infinitesimal --all --json --kernel K [extra]`: the JSON answer
/// (exit 0 asserted).
fn cli(file: &str, kernel: &str, extra: &[&str]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_apart"))
        .args([
            "partition",
            file,
            "--motion",
            "infinitesimal",
            "--all",
            "--json",
        ])
        .args(["--kernel", kernel])
        .args(extra)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs");
    assert_eq!(out.status.code(), Some(0), "{file}, {kernel}: {out:?}");
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["kernel"], kernel);
    v
}

/// The command line on the translated engine: every kernel answers (exit 0, complete)
/// within twice the nodes and three times the pivots exact needs on the engine itself, and
/// `--budget` bounds every kernel's search alike.
#[test]
fn the_command_line_compares_instead_of_hanging() {
    let base = cli("fixtures/contact/models/engine40.json", "exact", &[]);
    let work = |v: &Value| (v["nodes"].as_u64().unwrap(), v["pivots"].as_u64().unwrap());
    let (nodes, pivots) = work(&base);
    let (name, m) = variants().swap_remove(0);
    let dir = std::env::temp_dir().join(format!("apart-far-models-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("engine_far.json");
    std::fs::write(&file, contact_model_to_json(&m).to_string()).unwrap();
    let file = file.to_str().unwrap();
    for kernel in ["exact", "robust", "naive"] {
        let v = cli(file, kernel, &[]);
        assert_eq!(v["complete"], true, "{kernel}");
        let (n, p) = work(&v);
        assert!(
            n <= 2 * nodes && p <= 3 * pivots,
            "{name}, {kernel}: {n} nodes, {p} pivots (the engine: {nodes}, {pivots})"
        );
        let v = cli(file, kernel, &["--budget", "100"]);
        assert_eq!(v["complete"], false, "{kernel}");
        assert!(work(&v).0 <= 101, "{kernel}: {v}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
