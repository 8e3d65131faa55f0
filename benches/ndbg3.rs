//! Polyhedral single-translation planning on S², on every kernel.
//!
//! `ndbg3/{exact,robust,naive}/{case}`: build the NDBG (blocked regions of all piece
//! pairs, the exact arrangement of their union boundaries with the sets containing every
//! cell) and list every split. Cases: the SGAL benchmark assemblies (`fixtures/3d/sgal`,
//! from the exact CGAL-based planner of Fogel and Halperin, whose published run on
//! stick_maze_4 spent about 260 s) and the hand-made fixtures.

use apart::blocking::PartSet;
use apart::exact::{Exact, Kernel3, NaiveF64, RobustF64};
use apart::geom3::Assembly3;
use apart::io::load::{Model, load_model};
use apart::plan::{TranslationNdbg3, partition_all};
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

fn load(rel: &str) -> Assembly3 {
    match load_model(&Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)).expect("fixture") {
        Model::Polyhedral(a) => a,
        Model::Planar(_) => panic!("{rel} is planar"),
    }
}

fn splits<K: Kernel3>(asm: &Assembly3) -> usize {
    let ndbg = TranslationNdbg3::<K>::new(asm).expect("coordinates");
    partition_all(&ndbg, &PartSet::full(asm.parts.len()), 10_000)
        .unwrap()
        .splits
        .len()
}

fn bench_ndbg3(c: &mut Criterion) {
    let mut g = c.benchmark_group("ndbg3");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    let cases = [
        ("box_in_open_box", "fixtures/3d/box_in_open_box.json"),
        (
            "peg_square_hole_rotated",
            "fixtures/3d/peg_square_hole_rotated.json",
        ),
        ("split_star", "fixtures/3d/sgal/split_star_decomposed.obj"),
        (
            "split_star_8",
            "fixtures/3d/sgal/split_star_decomposed-8.obj",
        ),
        (
            "stick_maze_4",
            "fixtures/3d/sgal/stick_maze_4_separable.obj",
        ),
    ];
    for (name, file) in cases {
        let asm = load(file);
        g.bench_with_input(BenchmarkId::new("exact", name), &asm, |b, a| {
            b.iter(|| black_box(splits::<Exact>(a)))
        });
        g.bench_with_input(BenchmarkId::new("robust", name), &asm, |b, a| {
            b.iter(|| black_box(splits::<RobustF64>(a)))
        });
        g.bench_with_input(BenchmarkId::new("naive", name), &asm, |b, a| {
            b.iter(|| black_box(splits::<NaiveF64>(a)))
        });
    }
    g.finish();
}

/// The finer stick mazes (`ndbg3/{exact,naive}/stick_maze_8`, `…/stick_maze_16`): the
/// exact kernel against the naive one, whose answer is wrong on both (robust takes half a
/// minute per run on the 8-segment maze and is left out).
fn bench_ndbg3_fine(c: &mut Criterion) {
    let mut g = c.benchmark_group("ndbg3");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    let cases = [
        (
            "stick_maze_8",
            "fixtures/3d/sgal/stick_maze_8_separable.obj",
        ),
        (
            "stick_maze_16",
            "fixtures/3d/sgal/generated/stick_maze_16_separable.obj",
        ),
    ];
    for (name, file) in cases {
        let asm = load(file);
        g.bench_with_input(BenchmarkId::new("exact", name), &asm, |b, a| {
            b.iter(|| black_box(splits::<Exact>(a)))
        });
        g.bench_with_input(BenchmarkId::new("naive", name), &asm, |b, a| {
            b.iter(|| black_box(splits::<NaiveF64>(a)))
        });
    }
    g.finish();
}

/// Voxel puzzles (issue 12): `ndbg3/{kernel}/polycube_5x5x5_{3,5}` (random partitions of the
/// 5×5×5 cube, seed 1) and `ndbg3/{kernel}/burr6_{key,random1}` (six-piece burrs), from the
/// generators of `apart generate polycube` / `burr`, one unit-cube piece per voxel: NDBG and
/// every split, pieces merged and contained regions pruned.
fn bench_voxels(c: &mut Criterion) {
    use apart::families::{BurrDesign, burr6, random_polycube};
    let mut g = c.benchmark_group("ndbg3");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    let cases = [
        ("polycube_5x5x5_3", random_polycube(5, 3, 1)),
        ("polycube_5x5x5_5", random_polycube(5, 5, 1)),
        (
            "burr6_key",
            burr6(&BurrDesign::Named("key".into())).unwrap(),
        ),
        (
            "burr6_random1",
            burr6(&BurrDesign::Random {
                seed: 1,
                holes_percent: 0,
            })
            .unwrap(),
        ),
    ];
    for (name, puzzle) in cases {
        let asm = Assembly3::new(None, puzzle.parts_input()).expect("a valid puzzle");
        g.bench_with_input(BenchmarkId::new("exact", name), &asm, |b, a| {
            b.iter(|| black_box(splits::<Exact>(a)))
        });
        g.bench_with_input(BenchmarkId::new("robust", name), &asm, |b, a| {
            b.iter(|| black_box(splits::<RobustF64>(a)))
        });
        g.bench_with_input(BenchmarkId::new("naive", name), &asm, |b, a| {
            b.iter(|| black_box(splits::<NaiveF64>(a)))
        });
    }
    g.finish();
}

criterion_group!(benches, bench_ndbg3, bench_ndbg3_fine, bench_voxels);
criterion_main!(benches);
