//! Benches of the NP-hardness tools (ids `op/kernel/size`; the planner is exact):
//! gadget generation, the exact free space of a selected subassembly, a full
//! verification, the SAT solver on the same formulas, and the Sidon constructions.
//! `cargo bench --bench hardness`; the scaling figures of `proofs/np_hardness.md` come
//! from `apart gadget sizes` and `apart gadget experiment`.

use apart::families::random_ksat;
use apart::hardness::cnf::{count_models, solve};
use apart::hardness::gadget::verify::split_pieces;
use apart::hardness::gadget::{Gadget, VerifyOptions, verify};
use apart::hardness::sidon::{erdos_turan, sidon_violation};
use apart::motion::FreeSpace2;
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn formula(n: usize) -> apart::hardness::cnf::Cnf {
    // clause/variable ratio 2: mostly satisfiable, so every gadget has a certificate
    random_ksat(n, 2 * n, 3, 1)
}

fn gadget(c: &mut Criterion) {
    let mut g = c.benchmark_group("gadget_build");
    for n in [4usize, 16, 64] {
        let f = formula(n);
        g.bench_with_input(BenchmarkId::new("exact", n), &f, |b, f| {
            b.iter(|| Gadget::new(black_box(f)).unwrap().assembly().unwrap())
        });
    }
    g.finish();
}

fn free_space(c: &mut Criterion) {
    let mut g = c.benchmark_group("free_space_selected");
    g.sample_size(10);
    for n in [2usize, 4, 8, 16, 32] {
        let f = formula(n);
        let gd = Gadget::new(&f).unwrap();
        let asm = gd.assembly().unwrap();
        let a = solve(&f).unwrap_or_else(|| vec![true; n]);
        let (mv, fx) = split_pieces(&asm, &gd.selection(&a));
        g.bench_with_input(BenchmarkId::new("exact", n), &(mv, fx), |b, (mv, fx)| {
            b.iter(|| {
                FreeSpace2::translating(black_box(mv), black_box(fx))
                    .unwrap()
                    .stats
            })
        });
    }
    g.finish();
}

fn verification(c: &mut Criterion) {
    let mut g = c.benchmark_group("gadget_verify");
    g.sample_size(10);
    for n in [2usize, 3, 4] {
        let f = random_ksat(n, (426 * n + 50) / 100, 3, 1);
        let gd = Gadget::new(&f).unwrap();
        g.bench_with_input(BenchmarkId::new("exact", n), &gd, |b, gd| {
            b.iter(|| {
                verify(black_box(gd), &VerifyOptions::default(), &mut |_, _, _| {})
                    .map(|v| v.all_ok())
            })
        });
    }
    g.finish();
}

fn sat(c: &mut Criterion) {
    let mut g = c.benchmark_group("sat_dpll");
    for n in [4usize, 8, 16, 32] {
        let f = random_ksat(n, (426 * n + 50) / 100, 3, 1);
        g.bench_with_input(BenchmarkId::new("solve", n), &f, |b, f| {
            b.iter(|| solve(black_box(f)).is_some())
        });
        if n <= 16 {
            g.bench_with_input(BenchmarkId::new("count", n), &f, |b, f| {
                b.iter(|| count_models(black_box(f)))
            });
        }
    }
    g.finish();
}

fn sidon(c: &mut Criterion) {
    let mut g = c.benchmark_group("sidon_check");
    for n in [16usize, 128, 1024] {
        let a = erdos_turan(n).terms;
        g.bench_with_input(BenchmarkId::new("erdos_turan", n), &a, |b, a| {
            b.iter(|| sidon_violation(black_box(a)).is_none())
        });
    }
    g.finish();
}

criterion_group!(benches, gadget, free_space, verification, sat, sidon);
criterion_main!(benches);
