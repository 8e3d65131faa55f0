//! The JSON contract under transforms, through the binary: files transformed exactly and
//! written out, the answers read back from `--json` and compared as the library tests do.
//!
//! - `partition FILE --all --json` (single translations): the same moving sets (up to the
//!   side convention) with their directions mapped, planar and on S² (free faces by number);
//! - `partition FILE --motion infinitesimal --all --json`: the same splits and kinds, every
//!   witness `twist` mapped and allowed on the transformed file's contacts;
//! - `sequence FILE --count --json`: the same `assembly_trees`;
//! - `andor MODEL --json --count`: the same `nodes`, `hyperarcs`, `assembly_trees`;
//! - `gadget verify --cnf F --json`: the same verdicts;
//! - `arrangement ROWS --json`: the same f-vector.

use super::answers::Free3;
use super::families::{Rename, assemble2, cells_of, variants2};
use super::planar::planar_parts;
use super::spatial::polyhedral_parts;
use super::transforms::{Sim2, Sim3, json2, json3, obj3, q, qf, sim_parts3};
use super::{Check, Tally, fail, root};
use apart::families::SplitMix64;
use apart::plan::FreeCell3;
use num_bigint::BigInt;
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

fn apart(args: &[&str]) -> (Option<i32>, Value) {
    let o = Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run apart");
    let v = serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "apart {args:?}: not JSON ({e}): {}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    });
    (o.status.code(), v)
}

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("apart-metamorphic-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(name: &str, text: &str) -> PathBuf {
    let p = dir().join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn ints(v: &Value) -> Vec<BigInt> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| apart::io::json::number_from_json(x).unwrap().to_integer())
        .collect()
}

type Key = BTreeSet<String>;

/// `partition --json` splits by side (the side without `anchor`), each with its list of
/// direction entries as `(tag, vectors)`, negated when the side is the planner's rest.
fn partition_splits(
    v: &Value,
    all: &[String],
    anchor: &str,
) -> BTreeMap<Key, BTreeSet<(String, Vec<Vec<BigInt>>)>> {
    let mut out = BTreeMap::new();
    for sp in v["splits"].as_array().unwrap() {
        let moving: Key = sp["moving"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap().to_string())
            .collect();
        let flip = moving.contains(anchor);
        let side: Key = if flip {
            all.iter()
                .filter(|n| !moving.contains(*n))
                .cloned()
                .collect()
        } else {
            moving
        };
        let dirs = sp["directions"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| {
                let get = |k: &str| {
                    let v = ints(&d[k]);
                    if flip {
                        v.iter().map(|x| -x).collect()
                    } else {
                        v
                    }
                };
                if d.get("at").is_some() {
                    ("at".to_string(), vec![get("at")])
                } else if d.get("from").is_some() {
                    ("arc".to_string(), vec![get("from"), get("to")])
                } else {
                    ("circle".to_string(), vec![])
                }
            })
            .collect();
        out.insert(side, dirs);
    }
    out
}

fn map_entries(
    e: &BTreeMap<Key, BTreeSet<(String, Vec<Vec<BigInt>>)>>,
    ren: &Rename,
    sim: &Sim2,
) -> BTreeMap<Key, BTreeSet<(String, Vec<Vec<BigInt>>)>> {
    e.iter()
        .map(|(k, ds)| {
            let k2 = k.iter().map(|n| ren.of(n)).collect();
            let ds2 = ds
                .iter()
                .map(|(tag, vs)| {
                    let mut m: Vec<Vec<BigInt>> =
                        vs.iter().map(|v| sim.direction(v).to_vec()).collect();
                    if sim.reflects {
                        m.reverse();
                    }
                    (tag.clone(), m)
                })
                .collect();
            (k2, ds2)
        })
        .collect()
}

/// `partition --json` splits of a polyhedral assembly (sides as the planner names them: the
/// files compared keep the order of the parts) with their free cells.
fn free3_of(v: &Value) -> BTreeMap<Key, Free3> {
    let v3 = |x: &Value| -> [BigInt; 3] {
        let a = ints(x);
        [a[0].clone(), a[1].clone(), a[2].clone()]
    };
    v["splits"]
        .as_array()
        .unwrap()
        .iter()
        .map(|sp| {
            let moving: Key = sp["moving"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_str().unwrap().to_string())
                .collect();
            let cells = sp["directions"]
                .as_array()
                .unwrap()
                .iter()
                .map(|d| match d["kind"].as_str().unwrap() {
                    "vertex" => FreeCell3::At(v3(&d["at"])),
                    "arc" => FreeCell3::Arc {
                        from: v3(&d["from"]),
                        to: v3(&d["to"]),
                        normal: v3(&d["normal"]),
                    },
                    "circle" => FreeCell3::Circle {
                        normal: v3(&d["normal"]),
                    },
                    _ => FreeCell3::Face {
                        interior: v3(&d["interior"]),
                    },
                })
                .collect();
            (moving, Free3::new(cells, Vec::new()))
        })
        .collect()
}

fn planar_cli_case(tally: &Tally, file: &str) {
    let path = root().join(file);
    let parts = planar_parts(&path);
    let names: Vec<String> = parts.iter().map(|p| p.name.clone()).collect();
    let anchor = names[0].clone();
    let (_, want) = apart(&["partition", s(&path), "--all", "--json"]);
    let want_splits = partition_splits(&want, &names, &anchor);
    let (_, want_seq) = apart(&["sequence", s(&path), "--count", "--json"]);
    let cells = cells_of(&assemble2(&parts).unwrap());
    let mut rng = SplitMix64::new(5);
    for (k, v) in variants2(&parts, &cells, &mut rng).into_iter().enumerate() {
        let f = write(
            &format!("planar-{k}.json"),
            &json2("variant", &v.input).to_string(),
        );
        let input = format!("{file} [{}]", v.label);
        let names2: Vec<String> = v.input.iter().map(|p| p.name.clone()).collect();
        let (_, got) = apart(&["partition", s(&f), "--all", "--json"]);
        let check: Check = {
            let expected = map_entries(&want_splits, &v.rename, &v.sim);
            let got = partition_splits(&got, &names2, &v.rename.of(&anchor));
            if expected == got {
                Ok(())
            } else {
                Err(fail(format!("expected {expected:?}, got {got:?}")))
            }
        };
        tally.record(
            &input,
            &format!("partition --all --json: {}", v.relation),
            check,
        );
        let (_, seq) = apart(&["sequence", s(&f), "--count", "--json"]);
        tally.record(
            &input,
            &format!("sequence --count --json: {}", v.relation),
            if seq["assembly_trees"] == want_seq["assembly_trees"] {
                Ok(())
            } else {
                Err(fail(format!(
                    "assembly_trees {} became {}",
                    want_seq["assembly_trees"], seq["assembly_trees"]
                )))
            },
        );
    }
}

#[test]
fn cli_json_contract_under_transforms() {
    let tally = Tally::new("command line, JSON contract under transforms");
    for f in [
        "fixtures/2d/lidded_cup.json",
        "fixtures/2d/u_block_pieces.json",
    ] {
        tally.input();
        planar_cli_case(&tally, f);
    }
    // polyhedral: the free cells on S² of `partition --all --json`, rotated and reflected
    // (faces by their number: the JSON gives no blocking regions to test a direction with)
    tally.input();
    let path = root().join("fixtures/3d/box_in_open_box.json");
    let parts = polyhedral_parts(&path);
    let (_, want) = apart(&["partition", s(&path), "--all", "--json"]);
    for (rel, sim) in [
        (
            "rotation and translation",
            Sim3::quaternion([2, -1, 3, 1]).then(&Sim3::translation([qf(1, 3), q(0), qf(-5, 7)])),
        ),
        ("reflection", Sim3::reflection([1, 2, -2])),
    ] {
        let f = write(
            "box-moved.json",
            &json3("moved", &sim_parts3(&parts, &sim)).to_string(),
        );
        let (_, got) = apart(&["partition", s(&f), "--all", "--json"]);
        let mapped: BTreeMap<Key, Free3> = free3_of(&want)
            .into_iter()
            .map(|(k, v)| (k, v.mapped(&sim)))
            .collect();
        let got = free3_of(&got);
        let check = if mapped.keys().eq(got.keys()) {
            mapped
                .iter()
                .try_for_each(|(k, f)| f.compare(&got[k]).map_err(|e| fail(format!("{k:?}: {e}"))))
        } else {
            Err(fail(format!(
                "splits {:?} became {:?}",
                mapped.keys().collect::<Vec<_>>(),
                got.keys().collect::<Vec<_>>()
            )))
        };
        tally.record(
            "fixtures/3d/box_in_open_box.json",
            &format!("partition --all --json (S²): {rel}"),
            check,
        );
    }
    // polyhedral: JSON → OBJ, the same trees
    let (_, want) = apart(&["sequence", s(&path), "--count", "--json"]);
    let obj = write("box.obj", &obj3(&parts));
    let js = write("box.json", &json3("box", &parts).to_string());
    for (rel, f) in [("OBJ round trip", obj), ("JSON round trip", js)] {
        let (_, got) = apart(&["sequence", s(&f), "--count", "--json"]);
        tally.record(
            "fixtures/3d/box_in_open_box.json",
            &format!("sequence --count --json: {rel}"),
            if got["assembly_trees"] == want["assembly_trees"]
                && got["sequence"] == want["sequence"]
            {
                Ok(())
            } else {
                Err(fail(format!(
                    "{} became {}",
                    want["assembly_trees"], got["assembly_trees"]
                )))
            },
        );
    }
    // gadget verify: renamed variables
    tally.input();
    let cnf = "p cnf 3 2\n1 -2 3 0\n-1 2 0\n";
    let renamed = "p cnf 3 2\n-2 -3 1 0\n2 3 0\n"; // 1→2 negated, 2→3, 3→1
    let a = write("a.cnf", cnf);
    let b = write("b.cnf", renamed);
    let (ca, va) = apart(&["gadget", "verify", "--cnf", s(&a), "--json"]);
    let (cb, vb) = apart(&["gadget", "verify", "--cnf", s(&b), "--json"]);
    let keys = [
        "valid",
        "lemma",
        "satisfiable",
        "certificate_verified",
        "assignments_checked",
        "assignments_passing",
        "satisfying_assignments",
        "ok",
    ];
    let diff: Vec<&str> = keys.iter().copied().filter(|k| va[*k] != vb[*k]).collect();
    tally.record(
        "p cnf 3 2 / 1 -2 3 / -1 2",
        "gadget verify --json: renaming variables",
        if ca == cb && diff.is_empty() {
            Ok(())
        } else {
            Err(fail(format!("exit {ca:?}/{cb:?}, fields {diff:?} differ")))
        },
    );
    // andor: reordered parts and contacts
    tally.input();
    let fig = root().join("fixtures/relational/fig9_box_cover_clip.json");
    let mut doc: Value = serde_json::from_str(&std::fs::read_to_string(&fig).unwrap()).unwrap();
    for k in ["parts", "contacts", "relationships"] {
        doc[k].as_array_mut().unwrap().reverse();
    }
    let re = write("fig9.json", &doc.to_string());
    let (_, x) = apart(&["andor", s(&fig), "--json", "--count"]);
    let (_, y) = apart(&["andor", s(&re), "--json", "--count"]);
    let keys = ["nodes", "hyperarcs", "assembly_trees", "assembly_sequences"];
    let diff: Vec<&str> = keys.iter().copied().filter(|k| x[*k] != y[*k]).collect();
    tally.record(
        "fixtures/relational/fig9_box_cover_clip.json",
        "andor --json --count: reordering lists",
        if diff.is_empty() {
            Ok(())
        } else {
            Err(fail(format!("fields {diff:?} differ")))
        },
    );
    // arrangement: a change of coordinates
    tally.input();
    let rows = root().join("fixtures/rows/peg_in_slot_d3.json");
    let r: Value = serde_json::from_str(&std::fs::read_to_string(&rows).unwrap()).unwrap();
    let a = [[1i64, 2, 0], [0, 1, -1], [1, 0, 1]]; // det 1·(1·1 − 0) − 2·(0 + 1) + 0 = −1
    let moved: Vec<Value> = r["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|row| {
            let v = ints(row);
            Value::Array(
                (0..3)
                    .map(|j| {
                        serde_json::json!(
                            (0..3).map(|k| &v[k] * a[k][j]).sum::<BigInt>().to_string()
                        )
                    })
                    .collect(),
            )
        })
        .collect();
    let mf = write(
        "rows.json",
        &serde_json::json!({"dimension": 3, "rows": moved}).to_string(),
    );
    let (_, x) = apart(&["arrangement", s(&rows), "--json"]);
    let (_, y) = apart(&["arrangement", s(&mf), "--json"]);
    tally.record(
        "fixtures/rows/peg_in_slot_d3.json",
        "arrangement --json: change of coordinates",
        if x["f_vector"] == y["f_vector"] && !x["f_vector"].is_null() {
            Ok(())
        } else {
            Err(fail(format!("{} became {}", x["f_vector"], y["f_vector"])))
        },
    );
    tally.finish();
}

/// `partition --motion infinitesimal --all --json` on every start vertex of the peg of the
/// issue's slot (and reflected): the same kinds, and every witness allowed on the file's
/// own contacts (`verified`).
#[test]
fn cli_infinitesimal_peg_start_vertices() {
    let tally = Tally::new("command line, infinitesimal kinds of the issue's peg");
    let base = planar_parts(&root().join("fixtures/metamorphic/peg_slot_sliding.json"));
    tally.input();
    let peg = base[1].polygons[0].clone();
    for k in 0..peg.len() {
        for reflect in [false, true] {
            let mut parts = base.clone();
            parts[1].polygons[0] = super::transforms::rotate_ring(&peg, k);
            if reflect {
                parts = super::transforms::sim_parts2(&parts, &Sim2::reflection(0, 1));
            }
            let f = write(
                &format!("peg-{k}-{reflect}.json"),
                &json2("peg", &parts).to_string(),
            );
            let (code, v) = apart(&[
                "partition",
                s(&f),
                "--motion",
                "infinitesimal",
                "--all",
                "--json",
            ]);
            let splits = v["splits"].as_array().cloned().unwrap_or_default();
            let got: Vec<(String, String, bool)> = splits
                .iter()
                .map(|sp| {
                    (
                        sp["moving"].to_string(),
                        sp["kind"].as_str().unwrap_or("").to_string(),
                        sp["verified"] == true,
                    )
                })
                .collect();
            let want = vec![("[\"peg\"]".to_string(), "sliding".to_string(), true)];
            tally.record(
                &format!(
                    "the issue's peg started at vertex {k}{}",
                    if reflect { ", reflected" } else { "" }
                ),
                "partition --motion infinitesimal --json: rotating vertex lists",
                if code == Some(0) && got == want {
                    Ok(())
                } else {
                    Err(fail(format!(
                        "exit {code:?}, splits {got:?}, expected {want:?}"
                    )))
                },
            );
        }
    }
    tally.finish();
}
