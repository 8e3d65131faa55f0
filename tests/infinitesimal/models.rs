//! The large models of the measurements (`proofs/infinitesimal_cells.md`), committed under
//! `fixtures/contact/models/` so the command line reproduces them: each file must equal its
//! generator's output (`APART_BLESS=1` rewrites them), and the engine's answer is checked
//! against what its construction implies.

use super::common::search;
use apart::contact::{Contact, ContactModel, polyhedral_contacts, simplify};
use apart::exact::Exact;
use apart::families::{cube_grid, engine, engine_model};
use apart::geom3::{Assembly3, PartInput3};
use apart::io::contact::contact_model_to_json;
use apart::plan::MotionKind;
use serde_json::{Value, json};
use std::path::Path;

fn polyhedral_json(name: &str, parts: &[PartInput3]) -> Value {
    let num = |x: &num_rational::BigRational| -> Value {
        match x.to_integer().to_string().parse::<i64>() {
            Ok(v) if x.is_integer() => json!(v),
            _ => json!(apart::exact::format_rational(x)),
        }
    };
    json!({
        "name": name,
        "parts": parts.iter().map(|p| json!({
            "name": p.name,
            "pieces": p.pieces.iter().map(|q| json!({
                "name": q.name,
                "vertices": q.vertices.iter().map(|v| v.iter().map(num).collect::<Vec<_>>()).collect::<Vec<_>>()
            })).collect::<Vec<_>>()
        })).collect::<Vec<_>>()
    })
}

fn check_file(name: &str, doc: &Value) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/contact/models")
        .join(name);
    let text = serde_json::to_string(doc).unwrap() + "\n";
    if std::env::var("APART_BLESS").is_ok() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &text).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == text,
        "{} differs from its generator (APART_BLESS=1 rewrites it)",
        path.display()
    );
}

fn face_contacts(m: &ContactModel) -> ContactModel {
    let faces: Vec<Contact> = m
        .contacts
        .iter()
        .filter(|c| !matches!(c, Contact::AnyOf(_)))
        .cloned()
        .collect();
    ContactModel::new(
        Some("40 unit cubes 5x4x2, face contacts only".into()),
        3,
        m.parts.clone(),
        faces,
    )
    .unwrap()
}

#[test]
fn committed_models_match_their_generators() {
    let e = engine_model();
    check_file("engine40.json", &contact_model_to_json(&e));
    check_file(
        "engine40_boxes.json",
        &polyhedral_json("engine-like assembly of 40 parts made of boxes", &engine()),
    );
    let grid = cube_grid(5, 4, 2);
    check_file(
        "cube_grid_5x4x2.json",
        &polyhedral_json("40 unit cubes 5x4x2", &grid),
    );
    let asm = Assembly3::new(None, grid).unwrap();
    let faces = face_contacts(&simplify(&polyhedral_contacts(&asm).unwrap()));
    assert_eq!(faces.rows().rows.len(), 328);
    check_file("cube_grid_5x4x2_faces.json", &contact_model_to_json(&faces));
}

#[test]
fn engine_answer() {
    let m = engine_model();
    assert_eq!(m.parts.len(), 40);
    let rows = m.rows();
    let r = search::<Exact>(&rows).unwrap();
    let idx = |n: &str| m.index_of(n).unwrap();
    let free: std::collections::BTreeMap<Vec<usize>, MotionKind> = r
        .splits
        .iter()
        .map(|s| (s.moving.to_vec(), s.kind))
        .collect();
    // every fastener unscrews on its own: separating, by the screw its thread suggests
    let fasteners: Vec<usize> = (0..40).filter(|&i| m.parts[i].contains("bolt")).collect();
    assert_eq!(fasteners.len(), 14);
    for &b in &fasteners {
        assert_eq!(
            free.get(&vec![b]),
            Some(&MotionKind::Separating),
            "{}",
            m.parts[b]
        );
        let s = r
            .splits
            .iter()
            .find(|s| s.moving.to_vec() == vec![b])
            .unwrap();
        let moving: Vec<bool> = (0..40).map(|i| i == b).collect();
        assert!(
            rows.suggested_by(&moving, &s.twist).is_some(),
            "{}",
            m.parts[b]
        );
    }
    // no two fasteners together: screws about different axes have no common twist
    for (k, &a) in fasteners.iter().enumerate() {
        for &b in &fasteners[k + 1..] {
            assert!(!free.contains_key(&vec![a.min(b), a.max(b)]));
        }
    }
    // the crankshaft, the pistons and the plugs are held (pinned mechanism, cover over plugs)
    for n in ["crankshaft", "piston0", "plug0", "head", "flywheel"] {
        assert!(!free.contains_key(&vec![idx(n)]), "{n}");
    }
    // single-bolted accessories spin about their bolt, and leave with it
    for (a, b) in [("intake", "intake_bolt"), ("starter", "starter_bolt")] {
        assert_eq!(free.get(&vec![idx(a)]), Some(&MotionKind::Sliding), "{a}");
        let mut both = vec![idx(a), idx(b)];
        both.sort();
        assert_eq!(free.get(&both), Some(&MotionKind::Separating), "{a}");
    }
    assert_eq!(r.count, Some(34u32.into()));
    assert_eq!(r.splits.len(), 34);
}
