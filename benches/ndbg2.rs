//! Planar single-translation planning on growing running-bond walls, on every kernel.
//!
//! `ndbg2/{exact,robust,naive}/{parts}`: build the NDBG (all blocked arcs, the sorted
//! critical directions) and find one split. `ndbg2/{exact,robust,naive}/wall_1023`: what
//! `apart partition --all` does on the 1,023-brick wall (`apart generate wall --rows 22
//! --cols 46`): build the NDBG, list the splits up to the CLI's default cap of 10,000, and
//! the free directions of each. `sequence2/exact/{parts}`: a full disassembly sequence.
//! Walls: `apart::families::wall` (every brick touching its neighbours).

use apart::blocking::{Ndbg, PartSet};
use apart::exact::{Exact, Kernel, NaiveF64, RobustF64};
use apart::families::wall;
use apart::geom2::Assembly2;
use apart::plan::{TranslationNdbg2, disassemble, partition_all, partition_one};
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

/// `apart partition --all`: every split up to the default cap, each with its free set.
fn ndbg_partition_all<K: Kernel>(asm: &Assembly2) -> usize {
    let ndbg = TranslationNdbg2::<K>::new(asm).expect("coordinates");
    let Ok(all) = partition_all(&ndbg, &PartSet::full(asm.parts.len()), 10_000);
    let sides: Vec<(&PartSet, &PartSet)> =
        all.splits.iter().map(|s| (&s.moving, &s.rest)).collect();
    let free = ndbg.free_sets(&sides, &mut |_, _| {});
    free.iter().filter(|f| !ndbg.free_set_is_empty(f)).count()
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
    // the 1,023-brick wall, all splits: about a second per iteration on the naive kernel
    g.measurement_time(Duration::from_secs(20));
    let asm = wall(22, 46).assembly().expect("valid wall");
    assert_eq!(asm.parts.len(), 1023);
    g.bench_with_input(BenchmarkId::new("exact", "wall_1023"), &asm, |b, a| {
        b.iter(|| black_box(ndbg_partition_all::<Exact>(a)))
    });
    g.bench_with_input(BenchmarkId::new("robust", "wall_1023"), &asm, |b, a| {
        b.iter(|| black_box(ndbg_partition_all::<RobustF64>(a)))
    });
    g.bench_with_input(BenchmarkId::new("naive", "wall_1023"), &asm, |b, a| {
        b.iter(|| black_box(ndbg_partition_all::<NaiveF64>(a)))
    });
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
