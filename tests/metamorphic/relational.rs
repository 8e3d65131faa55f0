//! Relational models (`src/relational`, `apart andor`): GENERATE-AND-OR-GRAPH's graph (nodes
//! and hyperarcs by part names), its numbers of assembly trees and sequences and of cut-sets
//! are invariant under renaming every entity (parts, contacts, attachments, relationships:
//! one namespace), reordering every list, reversing planar contacts (back and forward
//! swapped, normal negated), and rigid motions, scalings and reflections of the geometry
//! (normals and axis directions by the linear part, axis points by the map, a thread's pitch
//! negated by a reflection; planar shapes and locations along with them, by motions of the
//! plane `z = 0` extended to space).
//!
//! Inputs: every model of `fixtures/relational` (with the global planner for those with
//! planar shapes), with and without pruning; small random models (planar contacts of
//! repeated normals, cylinders, slots, threads, attachments).

use super::answers::Side;
use super::families::{random_fraction, random_rotation3, random_scale, shuffled};
use super::transforms::{Q, Sim2, Sim3, q, rat_text};
use super::{Check, Mode, Tally, fixture_files, run_prop, short};
use apart::families::{PYTHAGOREAN_TRIPLES, SplitMix64};
use apart::io::relational::{ModelBuilder, model_from_json};
use apart::relational::{
    FeasibilitySpec, GenerateOptions, GeometricSpec, SingleTranslation, generate_and_or_graph,
};
use num_bigint::BigUint;
use proptest::prelude::*;
use serde_json::{Value, json};
use std::collections::{BTreeMap, BTreeSet};

/// GENERATE-AND-OR-GRAPH's answer by names.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Graph {
    nodes: BTreeSet<Side>,
    hyperarcs: BTreeSet<(Side, BTreeSet<Side>)>,
    trees: BigUint,
    sequences: BigUint,
    cut_sets: u64,
    analysed: Option<u64>,
}

fn spec_for(doc: &Value) -> FeasibilitySpec {
    let shaped = doc["parts"]
        .as_array()
        .is_some_and(|ps| ps.iter().all(|p| p.get("shape").is_some()));
    FeasibilitySpec {
        geometric: if shaped {
            GeometricSpec::LocalThenGlobal(std::sync::Arc::new(SingleTranslation))
        } else {
            GeometricSpec::Local
        },
        ..FeasibilitySpec::default()
    }
}

fn graph(doc: &Value, prune: bool) -> Result<Graph, String> {
    let m = model_from_json(doc).map_err(|e| e.to_string())?;
    let names: Vec<String> = m.parts.iter().map(|p| p.name.clone()).collect();
    let opts = GenerateOptions {
        prune,
        max_decompositions: 1_000_000,
    };
    let r = generate_and_or_graph(&m, &spec_for(doc), opts).map_err(|e| e.to_string())?;
    let g = &r.graph;
    let side = |k: usize| -> Side { g.nodes[k].iter().map(|i| names[i].clone()).collect() };
    Ok(Graph {
        nodes: (0..g.nodes.len()).map(side).collect(),
        hyperarcs: g
            .hyperarcs
            .iter()
            .map(|h| {
                (
                    side(h.parent),
                    h.children.iter().map(|&c| side(c)).collect(),
                )
            })
            .collect(),
        trees: g.count_trees(),
        sequences: g.count_sequences(),
        cut_sets: r.cut_sets(),
        analysed: (!prune).then_some(r.analysed),
    })
}

fn renamed_graph(g: &Graph, map: &BTreeMap<String, String>) -> Graph {
    let side = |s: &Side| -> Side {
        s.iter()
            .map(|n| map.get(n).cloned().unwrap_or_else(|| n.clone()))
            .collect()
    };
    Graph {
        nodes: g.nodes.iter().map(side).collect(),
        hyperarcs: g
            .hyperarcs
            .iter()
            .map(|(p, c)| (side(p), c.iter().map(side).collect()))
            .collect(),
        ..g.clone()
    }
}

/// The entity names of a model document (parts, contacts, attachments, relationships).
fn entity_names(doc: &Value) -> Vec<String> {
    ["parts", "contacts", "attachments", "relationships"]
        .iter()
        .flat_map(|k| doc[*k].as_array().cloned().unwrap_or_default())
        .filter_map(|e| e["name"].as_str().map(str::to_string))
        .collect()
}

/// Every string naming an entity replaced (keys that hold no names are left alone).
fn rename_json(v: &Value, map: &BTreeMap<String, String>, key: &str) -> Value {
    match v {
        Value::String(s) if !matches!(key, "type" | "comment" | "description") => {
            Value::String(map.get(s).cloned().unwrap_or_else(|| s.clone()))
        }
        Value::Array(a) => Value::Array(a.iter().map(|x| rename_json(x, map, key)).collect()),
        Value::Object(o) => Value::Object(
            o.iter()
                .map(|(k, x)| (k.clone(), rename_json(x, map, k)))
                .collect(),
        ),
        other => other.clone(),
    }
}

fn num(v: &Value) -> Q {
    apart::io::json::number_from_json(v).expect("an exact number")
}

fn vec_json(v: &[Q]) -> Value {
    Value::Array(v.iter().map(|x| json!(rat_text(x))).collect())
}

/// The model's geometry moved by a similarity of space (for models with planar shapes, one
/// that maps the plane `z = 0` to itself, `planar` its planar part).
fn move_json(doc: &Value, s: &Sim3, planar: Option<&Sim2>) -> Value {
    let mut d = doc.clone();
    let lin = |v: &Value| -> Value {
        let a: Vec<Q> = v.as_array().unwrap().iter().map(num).collect();
        vec_json(&s.linear(&a))
    };
    let pt = |v: &Value| -> Value {
        let a: Vec<Q> = v.as_array().unwrap().iter().map(num).collect();
        vec_json(&s.apply(&a))
    };
    for c in d["contacts"].as_array_mut().into_iter().flatten() {
        if let Some(n) = c.get("normal").cloned() {
            c["normal"] = lin(&n);
        }
        match c.get("axis").cloned() {
            Some(Value::Array(a)) => c["axis"] = json!([pt(&a[0]), lin(&a[1])]),
            Some(Value::Object(o)) => {
                c["axis"] = json!({"point": pt(&o["point"]), "direction": lin(&o["direction"])})
            }
            _ => {}
        }
        if let Some(p) = c.get("pitch").cloned() {
            let h = num(&p) * &s.scale;
            c["pitch"] = json!(rat_text(&if s.reflects { -h } else { h }));
        }
    }
    for p in d["parts"].as_array_mut().into_iter().flatten() {
        if let (Some(sh), Some(pl)) = (p.get("shape").cloned(), planar) {
            if let Some(poly) = sh.get("polygon").and_then(Value::as_array) {
                let ring: Vec<Value> = poly
                    .iter()
                    .map(|v| {
                        let a: Vec<Q> = v.as_array().unwrap().iter().map(num).collect();
                        vec_json(&pl.apply(&a))
                    })
                    .collect();
                p["shape"] = json!({ "polygon": ring });
            }
        }
        if let Some(l) = p.get("location").cloned() {
            // new location = (the map) ∘ location
            let m: Vec<Vec<Q>> = l
                .as_array()
                .unwrap()
                .iter()
                .map(|r| r.as_array().unwrap().iter().map(num).collect())
                .collect();
            let mut h = vec![vec![q(0); 4]; 4];
            for i in 0..3 {
                for j in 0..3 {
                    h[i][j] = &s.m[i][j] / &s.scale;
                }
                h[i][3] = s.t[i].clone();
            }
            h[3][3] = q(1);
            let prod: Vec<Value> = (0..4)
                .map(|i| {
                    vec_json(
                        &(0..4)
                            .map(|j| (0..4).map(|k| &h[i][k] * &m[k][j]).sum())
                            .collect::<Vec<Q>>(),
                    )
                })
                .collect();
            p["location"] = Value::Array(prod);
        }
    }
    d
}

/// Planar contacts reversed: back and forward swapped, normal negated.
fn reverse_planar(doc: &Value, rng: &mut SplitMix64) -> Value {
    let mut d = doc.clone();
    for c in d["contacts"].as_array_mut().into_iter().flatten() {
        if c["type"] == "planar" && c.get("back").is_some() && rng.chance(1, 2) {
            let (b, f) = (c["back"].clone(), c["forward"].clone());
            c["back"] = f;
            c["forward"] = b;
            let n: Vec<Q> = c["normal"].as_array().unwrap().iter().map(num).collect();
            c["normal"] = vec_json(&n.iter().map(|x| -x).collect::<Vec<_>>());
        }
    }
    d
}

fn shuffle_lists(doc: &Value, rng: &mut SplitMix64) -> Value {
    let mut d = doc.clone();
    for k in ["parts", "contacts", "attachments", "relationships"] {
        if let Some(a) = d.get_mut(k).and_then(Value::as_array_mut) {
            let order = shuffled(a.len(), rng);
            *a = order.iter().map(|&i| a[i].clone()).collect();
        }
    }
    d
}

/// Every variant of a relational model document: (relation, label, document, part renaming).
fn variants(
    doc: &Value,
    rng: &mut SplitMix64,
) -> Vec<(&'static str, String, Value, BTreeMap<String, String>)> {
    let none = BTreeMap::new();
    let mut out = Vec::new();
    let names = entity_names(doc);
    let mut ids: Vec<usize> = (0..names.len()).collect();
    rng.shuffle(&mut ids);
    let map: BTreeMap<String, String> = names
        .iter()
        .zip(&ids)
        .map(|(n, k)| (n.clone(), format!("e{k}·{}", n.len())))
        .collect();
    out.push((
        "renaming entities",
        "every entity renamed".into(),
        rename_json(doc, &map, ""),
        map,
    ));
    out.push((
        "reordering lists",
        "every list shuffled".into(),
        shuffle_lists(doc, rng),
        none.clone(),
    ));
    out.push((
        "reversing planar contacts",
        "back and forward swapped, normals negated".into(),
        reverse_planar(doc, rng),
        none.clone(),
    ));
    let shaped = doc["parts"]
        .as_array()
        .is_some_and(|ps| ps.iter().any(|p| p.get("shape").is_some()));
    let t = [
        random_fraction(rng),
        random_fraction(rng),
        if shaped { q(0) } else { random_fraction(rng) },
    ];
    let sims: Vec<(&'static str, Sim3, Option<Sim2>)> = if shaped {
        let (a, b, c) = PYTHAGOREAN_TRIPLES[rng.index(PYTHAGOREAN_TRIPLES.len())];
        let sc = random_scale(rng);
        let t2 = Sim2::translation([t[0].clone(), t[1].clone()]);
        vec![
            (
                "rotation and translation",
                Sim3::about_z(a, b, c).then(&Sim3::translation(t.clone())),
                Some(Sim2::rotation(a, b, c).then(&t2)),
            ),
            (
                "reflection",
                Sim3::reflection([b, -a, 0]).then(&Sim3::translation(t.clone())),
                Some(Sim2::reflection(a, b).then(&t2)),
            ),
            (
                "scaling",
                Sim3::scaling(sc.clone()).then(&Sim3::translation(t.clone())),
                Some(Sim2::scaling(sc).then(&t2)),
            ),
        ]
    } else {
        vec![
            (
                "rotation and translation",
                random_rotation3(rng).then(&Sim3::translation(t.clone())),
                None,
            ),
            (
                "reflection",
                Sim3::reflection([1, -2, 2]).then(&random_rotation3(rng)),
                None,
            ),
            (
                "scaling",
                Sim3::scaling(random_scale(rng)).then(&Sim3::translation(t)),
                None,
            ),
        ]
    };
    for (rel, s, p) in sims {
        out.push((
            rel,
            s.label.clone(),
            move_json(doc, &s, p.as_ref()),
            none.clone(),
        ));
    }
    out
}

fn relational_case(tally: &Tally, mode: Mode, label: &str, doc: &Value, seed: u64) -> Check {
    let mut rng = SplitMix64::new(seed);
    for prune in [false, true] {
        let want = graph(doc, prune).unwrap_or_else(|e| panic!("{label}: {e}"));
        for (rel, what, d2, map) in variants(doc, &mut rng) {
            let input = format!("{label} [{what}{}]", if prune { ", pruned" } else { "" });
            let check = match graph(&d2, prune) {
                Ok(got) => {
                    let mapped = renamed_graph(&want, &map);
                    if mapped == got {
                        Ok(())
                    } else {
                        Err(super::fail(format!(
                            "trees {} / {}, sequences {} / {}, cut-sets {} / {}, analysed {:?} / {:?}, nodes equal: {}, hyperarcs equal: {}",
                            mapped.trees,
                            got.trees,
                            mapped.sequences,
                            got.sequences,
                            mapped.cut_sets,
                            got.cut_sets,
                            mapped.analysed,
                            got.analysed,
                            mapped.nodes == got.nodes,
                            mapped.hyperarcs == got.hyperarcs
                        )))
                    }
                }
                Err(e) => Err(super::fail(format!(
                    "the transformed model is refused: {e}"
                ))),
            };
            tally.run(mode, &input, rel, check)?;
        }
    }
    Ok(())
}

#[test]
fn relational_fixtures_andor() {
    let tally = Tally::new("relational fixtures, AND/OR graphs");
    for (k, path) in fixture_files("fixtures/relational", "json")
        .iter()
        .enumerate()
    {
        tally.input();
        let doc: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let _ = relational_case(&tally, Mode::Record, &short(path), &doc, 17 + k as u64);
    }
    tally.finish();
}

/// A small random relational model in the shorthand form: a chain of contacts plus extra
/// ones (planar with repeated normals, cylindrical, slot, threaded), a few attachments.
fn random_model(n: usize, extra: &[(usize, usize, u8)], atts: &[(u8, u8, u8)]) -> Option<Value> {
    let normals = [
        [0, 0, 1],
        [0, 0, -1],
        [1, 0, 0],
        [0, 1, 1],
        [0, 0, 1],
        [2, -1, 0],
    ];
    let mut b = ModelBuilder::new();
    for i in 0..n {
        b.part(&format!("p{i}"));
    }
    let mut pairs: Vec<(usize, usize, u8)> = (1..n).map(|i| (i - 1, i, i as u8)).collect();
    for &(a, c, r) in extra {
        let (a, c) = (a % n, c % n);
        if a != c {
            pairs.push((a, c, r));
        }
    }
    let mut names = Vec::new();
    for (k, &(a, c, r)) in pairs.iter().enumerate() {
        let name = format!("c{k}");
        let (pa, pc) = (format!("p{a}"), format!("p{c}"));
        match r % 6 {
            0..=2 => {
                b.planar(&name, &pa, &pc, normals[r as usize % normals.len()]);
            }
            3 => {
                b.axial(&name, "cylindrical", [&pa, &pc], [0, 0, 0], [0, 0, 1], None);
            }
            4 => {
                b.axial(&name, "slot", [&pa, &pc], [1, 0, 0], [0, 1, 0], None);
            }
            _ => {
                b.axial(
                    &name,
                    "threaded-cylindrical",
                    [&pa, &pc],
                    [0, 0, 0],
                    [0, 0, 1],
                    Some(1 + (r as i64 % 2)),
                );
            }
        }
        names.push(name);
    }
    for (i, &(t, g, bl)) in atts.iter().enumerate() {
        let target = names[t as usize % names.len()].clone();
        let agent = if g % 2 == 0 {
            target.clone()
        } else {
            format!("p{}", g as usize % n)
        };
        let blocked = if bl % 3 == 0 {
            vec![format!("p{}", bl as usize % n)]
        } else {
            vec![]
        };
        let blocked: Vec<&str> = blocked.iter().map(String::as_str).collect();
        b.attachment(
            &format!("a{i}"),
            ["clip", "screw", "glue"][bl as usize % 3],
            &[&target],
            &[&agent],
            &blocked,
        );
    }
    b.build().ok().map(|_| b.to_json())
}

#[test]
fn random_relational_models_andor() {
    let tally = Tally::new("random relational models, AND/OR graphs");
    run_prop(
        &tally,
        12,
        file!(),
        (
            2usize..=5,
            prop::collection::vec((0usize..6, 0usize..6, any::<u8>()), 0..5),
            prop::collection::vec(any::<(u8, u8, u8)>(), 0..3),
            any::<u64>(),
        ),
        |(n, extra, atts, seed), tally| {
            let Some(doc) = random_model(n, &extra, &atts) else {
                return Ok(());
            };
            relational_case(
                tally,
                Mode::Stop,
                &format!("random model {doc}"),
                &doc,
                seed,
            )
        },
    );
}
