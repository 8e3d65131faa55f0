//! Planar single-translation planning on growing running-bond walls, on every kernel.
//!
//! `ndbg2/{exact,robust,naive}/{parts}`: build the NDBG (all blocked arcs, the sorted
//! critical directions) and find one split. `sequence2/exact/{parts}`: a full disassembly
//! sequence. Walls: `apart::families::wall` (every brick touching its neighbours).

use apart::blocking::PartSet;
use apart::exact::{Exact, Kernel, NaiveF64, RobustF64};
use apart::families::wall;
use apart::geom2::Assembly2;
use apart::plan::{TranslationNdbg2, disassemble, partition_one};
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

fn walls() -> Vec<Assembly2> {
    [(2, 5), (5, 10), (10, 20), (25, 40)]
        .iter()
        .map(|&(r, c)| wall(r, c).assembly().expect("valid wall"))
        .collect()
}

fn ndbg_partition<K: Kernel>(asm: &Assembly2) -> bool {
    let ndbg = TranslationNdbg2::<K>::new(asm).expect("coordinates");
    partition_one(&ndbg, &PartSet::full(asm.parts.len()))
        .unwrap()
        .is_some()
}

fn bench_ndbg2(c: &mut Criterion) {
    let mut g = c.benchmark_group("ndbg2");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    for asm in walls() {
        let n = asm.parts.len();
        g.bench_with_input(BenchmarkId::new("exact", n), &asm, |b, a| {
            b.iter(|| black_box(ndbg_partition::<Exact>(a)))
        });
        g.bench_with_input(BenchmarkId::new("robust", n), &asm, |b, a| {
            b.iter(|| black_box(ndbg_partition::<RobustF64>(a)))
        });
        g.bench_with_input(BenchmarkId::new("naive", n), &asm, |b, a| {
            b.iter(|| black_box(ndbg_partition::<NaiveF64>(a)))
        });
    }
    g.finish();
}

fn bench_sequence2(c: &mut Criterion) {
    let mut g = c.benchmark_group("sequence2");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    let asm = wall(25, 40).assembly().expect("valid wall");
    let n = asm.parts.len();
    g.bench_with_input(BenchmarkId::new("exact", n), &asm, |b, a| {
        b.iter(|| {
            let ndbg = TranslationNdbg2::<Exact>::new(a).expect("coordinates");
            black_box(
                disassemble(&ndbg, &PartSet::full(a.parts.len()))
                    .unwrap()
                    .expect("a wall comes apart")
                    .len(),
            )
        })
    });
    g.finish();
}

criterion_group!(benches, bench_ndbg2, bench_sequence2);
criterion_main!(benches);
