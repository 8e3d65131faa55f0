//! How often the float kernels answer wrongly on contact models with face-face contacts
//! (four coplanar points), once moved by exact rigid motions into decimal coordinates
//! (`families::moved`). The exact kernel is the oracle; an answer is wrong when its
//! set of locally free splits or their kinds differ, or when its witness twist does not
//! re-check exactly on the model's rows, or when it fails. Recorded in
//! `proofs/infinitesimal_float_kernels.md`; `cargo test --release --test lib float_rates --
//! --nocapture` prints the table.

use super::common::search;
use apart::contact::{Contact, ContactModel};
use apart::exact::{Exact, NaiveF64, RobustF64, RowKernel};
use apart::families::{engine_model, moved, random_contact_model};
use apart::plan::MotionKind;
use std::collections::BTreeMap;

#[derive(Default, Debug)]
struct Tally {
    models: usize,
    wrong_splits: usize,
    wrong_kind: usize,
    unverified: usize,
    failed: usize,
}

impl Tally {
    fn wrong(&self) -> usize {
        self.wrong_splits + self.wrong_kind + self.unverified + self.failed
    }
}

type Answer = BTreeMap<Vec<usize>, (MotionKind, bool)>;

fn answer<K: RowKernel>(m: &ContactModel) -> Result<Answer, String> {
    let rows = m.rows();
    let r = search::<K>(&rows)?;
    Ok(r.splits
        .iter()
        .map(|s| {
            let moving: Vec<bool> = (0..rows.part_count())
                .map(|i| s.moving.contains(i))
                .collect();
            let c = rows.check_twist(&moving, &s.twist);
            let ok = c.allowed && c.separating == (s.kind == MotionKind::Separating);
            (s.moving.to_vec(), (s.kind, ok))
        })
        .collect())
}

fn tally(t: &mut Tally, exact: &Answer, got: Result<Answer, String>) {
    t.models += 1;
    match got {
        Err(_) => t.failed += 1,
        Ok(g) => {
            let keys = |a: &Answer| a.keys().cloned().collect::<Vec<_>>();
            if keys(&g) != keys(exact) {
                t.wrong_splits += 1;
            } else if g.iter().zip(exact).any(|(a, b)| a.1.0 != b.1.0) {
                t.wrong_kind += 1;
            } else if g.values().any(|v| !v.1) {
                t.unverified += 1;
            }
        }
    }
}

fn has_face_contact(m: &ContactModel) -> bool {
    m.contacts
        .iter()
        .any(|c| matches!(c, Contact::Polygon { points, .. } if points.len() >= 4))
}

#[test]
fn float_kernels_on_moved_contact_models() {
    let mut rows = Vec::new();
    let families: Vec<(&str, Vec<ContactModel>)> = vec![
        (
            "random, space, 3-5 parts, integer (not moved)",
            (0..60u64)
                .map(|s| random_contact_model(3, 3 + (s % 3) as usize, 4 + (s % 9) as usize, s))
                .filter(has_face_contact)
                .collect(),
        ),
        (
            "random, plane, 3-6 parts, integer (not moved)",
            (0..60u64)
                .map(|s| random_contact_model(2, 3 + (s % 4) as usize, 4 + (s % 9) as usize, s))
                .collect(),
        ),
        (
            "random, space, 3-5 parts",
            (0..60u64)
                .map(|s| random_contact_model(3, 3 + (s % 3) as usize, 4 + (s % 9) as usize, s))
                .filter(has_face_contact)
                .map(|m| {
                    let seed = m.contacts.len() as u64 * 7919;
                    moved(&m, seed)
                })
                .collect(),
        ),
        (
            "random, plane, 3-6 parts",
            (0..60u64)
                .map(|s| random_contact_model(2, 3 + (s % 4) as usize, 4 + (s % 9) as usize, s))
                .map(|m| moved(&m, 17))
                .collect(),
        ),
        (
            "engine40, moved",
            (0..3u64).map(|s| moved(&engine_model(), s)).collect(),
        ),
    ];
    for (name, models) in families {
        let (mut robust, mut naive) = (Tally::default(), Tally::default());
        for m in &models {
            let exact = answer::<Exact>(m).expect("the exact kernel answers");
            assert!(exact.values().all(|v| v.1), "exact witnesses re-check");
            tally(&mut robust, &exact, answer::<RobustF64>(m));
            tally(&mut naive, &exact, answer::<NaiveF64>(m));
        }
        assert!(!models.is_empty());
        for (k, t) in [("robust", &robust), ("naive", &naive)] {
            rows.push(format!(
                "| {name} | {k} | {} | {} ({:.0}%) | {} | {} | {} | {} |",
                t.models,
                t.wrong(),
                100.0 * t.wrong() as f64 / t.models as f64,
                t.wrong_splits,
                t.wrong_kind,
                t.unverified,
                t.failed
            ));
        }
    }
    println!(
        "| family | kernel | models | wrong | wrong splits | wrong kind | witness not exact | failed |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for r in rows {
        println!("{r}");
    }
}
