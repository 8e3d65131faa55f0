//! Benches of issue 3 (ids `op/kernel/size`), all locally free subassemblies by an
//! infinitesimal rigid motion (Wilson et al. 1995, Section 6):
//!
//! - `infinitesimal/{exact,robust,naive}/{c}`: the exact cone search
//!   (`plan/infinitesimal/search.rs`) on random models of face-face contacts (four coplanar
//!   points each, `c` point-plane rows, `c/3` parts: the `faces` family of
//!   `apart scaling --motion infinitesimal`);
//! - `infinitesimal/{exact,robust,naive}/engine40`: all 34 locally free splits of the 40-part
//!   engine contact model (613 rows, `fixtures/contact/models/engine40.json`), the issue's
//!   target size; `.../cube_grid40_first10000`: the first 10 000 of the astronomically many
//!   locally free splits of a 5×4×2 grid of unit cubes (contacts computed from the geometry);
//! - `infinitesimal_rays/{exact,robust,naive}/{c}`: the paper's method, the rays of the
//!   arrangement on S⁵ with a blocking graph at each, on the same random models.
//!
//! Float kernels may fail on a model (an LP answer that does not re-check); a failure is
//! timed like an answer. Figures are recorded in `proofs/infinitesimal_cells.md` and
//! `proofs/infinitesimal_engine40.md`.

use apart::blocking::PartSet;
use apart::contact::{ContactRows, polyhedral_contacts, simplify};
use apart::exact::{Exact, NaiveF64, RobustF64, RowKernel};
use apart::families::{cube_grid, engine_model, random_point_contacts};
use apart::geom3::Assembly3;
use apart::plan::{Infinitesimal, InfinitesimalNdbg, SearchOptions, partition_all};
use criterion::{BenchmarkId, Criterion, black_box, criterion_group, criterion_main};
use std::time::Duration;

fn faces_model(c: usize) -> ContactRows {
    random_point_contacts((c / 3).max(2), c, true, c as u64).rows()
}

fn all_free<K: RowKernel>(rows: &ContactRows, count: bool) -> Option<usize> {
    let p = Infinitesimal::<K>::new(rows.clone()).ok()?;
    let opts = SearchOptions {
        count,
        ..SearchOptions::default()
    };
    let r = p
        .locally_free(&PartSet::full(rows.part_count()), &opts, &mut |_, _| {})
        .ok()?;
    Some(r.splits.len())
}

fn by_rays<K: RowKernel>(rows: &ContactRows) -> Option<usize> {
    let ndbg = InfinitesimalNdbg::<K>::new(rows.clone()).ok()?;
    Some(
        partition_all(&ndbg, &PartSet::full(rows.part_count()), usize::MAX)
            .unwrap()
            .splits
            .len(),
    )
}

fn search_benches(c: &mut Criterion) {
    let cube = Assembly3::new(Some("cube grid".into()), cube_grid(5, 4, 2)).expect("valid");
    let cube = simplify(&polyhedral_contacts(&cube).expect("contacts")).rows();
    let mut cases: Vec<(String, ContactRows, bool)> = [8usize, 16, 24, 32, 48]
        .into_iter()
        .map(|c| (c.to_string(), faces_model(c), true))
        .collect();
    cases.push(("engine40".into(), engine_model().rows(), true));
    // the grid has astronomically many locally free subassemblies: list the first 10 000
    cases.push(("cube_grid40_first10000".into(), cube, false));
    let mut g = c.benchmark_group("infinitesimal");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2));
    for (name, rows, count) in &cases {
        let count = *count;
        g.bench_with_input(BenchmarkId::new("exact", name), rows, |b, r| {
            b.iter(|| all_free::<Exact>(black_box(r), count))
        });
        g.bench_with_input(BenchmarkId::new("robust", name), rows, |b, r| {
            b.iter(|| all_free::<RobustF64>(black_box(r), count))
        });
        g.bench_with_input(BenchmarkId::new("naive", name), rows, |b, r| {
            b.iter(|| all_free::<NaiveF64>(black_box(r), count))
        });
    }
    g.finish();
}

fn ray_benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("infinitesimal_rays");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2));
    for c in [8usize, 12, 16, 20] {
        let rows = faces_model(c);
        g.bench_with_input(BenchmarkId::new("exact", c), &rows, |b, r| {
            b.iter(|| by_rays::<Exact>(black_box(r)))
        });
        g.bench_with_input(BenchmarkId::new("robust", c), &rows, |b, r| {
            b.iter(|| by_rays::<RobustF64>(black_box(r)))
        });
        g.bench_with_input(BenchmarkId::new("naive", c), &rows, |b, r| {
            b.iter(|| by_rays::<NaiveF64>(black_box(r)))
        });
    }
    g.finish();
}

criterion_group!(benches, search_benches, ray_benches);
criterion_main!(benches);
