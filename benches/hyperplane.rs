//! Benches of issue 3, phase 1 (ids `op/kernel/size`):
//!
//! - `hyperplane/{exact,robust,naive}/rays_d{3,6}/{m}` and `.../faces_d{3,6}/{m}`: ray
//!   enumeration and full face enumeration of `m` random rows (general position), `m` growing;
//! - `hyperplane/{exact,robust,naive}/contact_rays_d6/{parts}`: rays of the point-plane contact
//!   rows of a grid of unit cubes (4 rows per shared face: 328 rows for 40 cubes);
//! - `det6/{i64,i128,i256,bigint,chain,chain_sign}/{input}`: 6×6 Bareiss determinants on each
//!   width of the widening chain, random and singular, small (|a| ≤ 7) and medium
//!   (|a| ≤ 1000) entries; `chain` picks the width from the Hadamard bound;
//! - `lp/{exact,naive}/d6/{m}`: one feasibility LP with certificate on contact rows;
//! - `gcd/{lehmer,stein}/{bits}`: the gcd of two random numbers of the same size with a
//!   common factor, `exact::num::gcd_big` (Lehmer) beside num-bigint's (Stein's binary
//!   algorithm); the numbers of a 1,400-bit grid made Stein's 72% of a rays search.
//!
//! Figures are recorded in `proofs/hyperplane_arrangement_counts.md`.

use apart::arrangement::hyperplane::{Arrangement, Options};
use apart::exact::linalg::{det, det_chain, det_chain_sign};
use apart::exact::lp::{Constraint, feasible};
use apart::exact::num::{I256, Int};
use apart::exact::{Exact, NaiveF64, RobustF64, RowKernel, RowSet};
use criterion::{BenchmarkId, Criterion, black_box, criterion_group, criterion_main};
use num_bigint::BigInt;
use std::time::Duration;

struct Lcg(u64);

impl Lcg {
    fn next(&mut self, lo: i64, hi: i64) -> i64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + ((self.0 >> 33) % (hi - lo + 1) as u64) as i64
    }
}

fn random_rows(d: usize, m: usize, seed: u64) -> RowSet {
    let mut g = Lcg(seed);
    let rows: Vec<Vec<i64>> = (0..m)
        .map(|_| (0..d).map(|_| g.next(-20, 20)).collect())
        .collect();
    RowSet::from_i64(d, &rows).unwrap()
}

/// Point-plane rows `[n, p × n]` of a grid of `nx × ny × nz` unit cubes, four corners per
/// shared face (the moving part's vertex on the fixed part's face, normal towards it).
pub fn cube_grid_rows(nx: i64, ny: i64, nz: i64) -> RowSet {
    let cross = |a: [i64; 3], b: [i64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let n = [nx, ny, nz];
    let mut rows = Vec::new();
    for a in 0..3 {
        let (b, c) = ((a + 1) % 3, (a + 2) % 3);
        for i in 1..n[a] {
            for j in 0..n[b] {
                for k in 0..n[c] {
                    let mut normal = [0; 3];
                    normal[a] = -1;
                    for pb in [j, j + 1] {
                        for pc in [k, k + 1] {
                            let mut p = [0; 3];
                            p[a] = i;
                            p[b] = pb;
                            p[c] = pc;
                            let m = cross(p, normal);
                            rows.push(vec![normal[0], normal[1], normal[2], m[0], m[1], m[2]]);
                        }
                    }
                }
            }
        }
    }
    RowSet::from_i64(6, &rows).unwrap()
}

fn arrangement<K: RowKernel>(c: &mut Criterion) {
    let mut g = c.benchmark_group("hyperplane");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    let cases: [(&str, usize, &[usize], bool); 4] = [
        ("rays_d3", 3, &[10, 20, 40, 80, 160], false),
        ("faces_d3", 3, &[10, 20, 40, 80], true),
        ("rays_d6", 6, &[8, 12, 16, 24, 32], false),
        ("faces_d6", 6, &[8, 10, 12, 14], true),
    ];
    for (what, d, sizes, faces) in cases {
        for &m in sizes {
            let rows = random_rows(d, m, 1000 + m as u64);
            let opts = if faces {
                Options::faces()
            } else {
                Options::rays()
            };
            g.bench_with_input(
                BenchmarkId::new(format!("{}/{what}", K::NAME), m),
                &rows,
                |b, rows| b.iter(|| Arrangement::build::<K>(black_box(rows), &opts).unwrap()),
            );
        }
    }
    for (parts, (nx, ny, nz)) in [(10, (5, 2, 1)), (20, (5, 4, 1)), (40, (5, 4, 2))] {
        let rows = cube_grid_rows(nx, ny, nz);
        g.bench_with_input(
            BenchmarkId::new(format!("{}/contact_rays_d6", K::NAME), parts),
            &rows,
            |b, rows| {
                b.iter(|| Arrangement::build::<K>(black_box(rows), &Options::rays()).unwrap())
            },
        );
    }
    g.finish();
}

fn det_inputs() -> Vec<(&'static str, Vec<i64>)> {
    let mut g = Lcg(7);
    let mut out = Vec::new();
    for (name, bound) in [("small", 7), ("medium", 1000)] {
        let random: Vec<i64> = (0..36).map(|_| g.next(-bound, bound)).collect();
        let mut singular = random.clone();
        // row 5 = row 0 + row 1 - row 2: singular, found only at the last elimination step
        for j in 0..6 {
            singular[30 + j] = singular[j] + singular[6 + j] - singular[12 + j];
        }
        out.push((name, random));
        out.push((name, singular));
    }
    out
}

fn det6(c: &mut Criterion) {
    let mut g = c.benchmark_group("det6");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for (k, (size, m)) in det_inputs().into_iter().enumerate() {
        let input = format!("{}_{size}", if k % 2 == 0 { "random" } else { "singular" });
        fn widen<I: Int>(m: &[i64]) -> Vec<I> {
            m.iter().map(|&x| I::from_i64(x)).collect()
        }
        if size == "small" {
            let a = widen::<i64>(&m);
            g.bench_function(BenchmarkId::new("i64", &input), |b| {
                b.iter(|| det::<i64>(black_box(&a), 6))
            });
        }
        let a = widen::<i128>(&m);
        g.bench_function(BenchmarkId::new("i128", &input), |b| {
            b.iter(|| det::<i128>(black_box(&a), 6))
        });
        let a = widen::<I256>(&m);
        g.bench_function(BenchmarkId::new("i256", &input), |b| {
            b.iter(|| det::<I256>(black_box(&a), 6))
        });
        let a = widen::<BigInt>(&m);
        g.bench_function(BenchmarkId::new("bigint", &input), |b| {
            b.iter(|| det::<BigInt>(black_box(&a), 6))
        });
        g.bench_function(BenchmarkId::new("chain", &input), |b| {
            b.iter(|| det_chain(black_box(&m), 6))
        });
        g.bench_function(BenchmarkId::new("chain_sign", &input), |b| {
            b.iter(|| det_chain_sign(black_box(&m), 6))
        });
    }
    g.finish();
}

fn lp<K: RowKernel>(c: &mut Criterion) {
    let mut g = c.benchmark_group("lp");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for (nx, ny, nz) in [(5, 2, 1), (5, 4, 2)] {
        let rows = cube_grid_rows(nx, ny, nz);
        // can the first cube move, all contacts kept non-penetrating, one of them breaking?
        let mut p = vec![Constraint::NonNegative; rows.len()];
        p[0] = Constraint::Positive;
        g.bench_with_input(
            BenchmarkId::new(format!("{}/d6", K::NAME), rows.len()),
            &rows,
            |b, rows| b.iter(|| feasible::<K>(black_box(rows), &p).unwrap()),
        );
    }
    g.finish();
}

fn gcd(c: &mut Criterion) {
    use num_integer::Integer;
    let mut g = c.benchmark_group("gcd");
    g.warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1));
    let mut l = Lcg(7);
    let mut number = |bits: u64| {
        let mut v = BigInt::from(1);
        while v.bits() < bits {
            v = (v << 30) + BigInt::from(l.next(0, (1 << 30) - 1));
        }
        v
    };
    for bits in [128u64, 512, 1400, 4096] {
        let common = number(bits / 4);
        let (a, b) = (number(bits) * &common, number(bits) * &common);
        g.bench_function(BenchmarkId::new("lehmer", bits), |bn| {
            bn.iter(|| apart::exact::num::gcd_big(black_box(&a), black_box(&b)))
        });
        g.bench_function(BenchmarkId::new("stein", bits), |bn| {
            bn.iter(|| Integer::gcd(black_box(&a), black_box(&b)))
        });
    }
    g.finish();
}

fn benches(c: &mut Criterion) {
    gcd(c);
    arrangement::<Exact>(c);
    arrangement::<RobustF64>(c);
    arrangement::<NaiveF64>(c);
    det6(c);
    lp::<Exact>(c);
    lp::<NaiveF64>(c);
}

criterion_group!(hyperplane, benches);
criterion_main!(hyperplane);
