//! Piece and pair counts of the translation NDBG's preparation (`apart::plan::prepare_regions`)
//! for polyhedral files (OBJ or JSON), with and without merging and pruning, and the time of
//! each stage: `cargo run --release --example voxel_counts -- FILE…` (proofs/voxel_puzzles.md).

use apart::blocking::PartSet;
use apart::exact::{Exact, Kernel3, NaiveF64};
use apart::io::load::{Model, load_model};
use apart::plan::{
    PiecePreparation, TranslationNdbg3, disassemble, partition_all, prepare_regions,
};
use std::path::Path;
use std::time::Instant;

fn main() {
    println!(
        "file | parts | pieces | merged | load ms | piece pairs raw → merged | regions distinct → kept | prepare ms | NDBG ms | partition --all ms | naive partition --all ms | sequence ms | cells | splits"
    );
    for f in std::env::args().skip(1) {
        let t = Instant::now();
        let loaded = load_model(Path::new(&f));
        let load = t.elapsed().as_secs_f64() * 1e3;
        let asm = match loaded {
            Ok(Model::Polyhedral(a)) => a,
            Ok(Model::Planar(_)) => {
                eprintln!("{f}: planar");
                continue;
            }
            Err(e) => {
                eprintln!("{e}");
                continue;
            }
        };
        let none = PiecePreparation {
            merge: false,
            prune: false,
        };
        let raw = prepare_regions::<Exact>(&asm, none, &mut |_, _| {}).expect("coordinates");
        let t = Instant::now();
        let p = prepare_regions::<Exact>(&asm, PiecePreparation::default(), &mut |_, _| {})
            .expect("coordinates");
        let prepare = t.elapsed().as_secs_f64() * 1e3;
        let t = Instant::now();
        let ndbg = TranslationNdbg3::<Exact>::new(&asm).expect("coordinates");
        let build = t.elapsed().as_secs_f64() * 1e3;
        let all = PartSet::full(asm.parts.len());
        let t = Instant::now();
        let splits = partition_all(&ndbg, &all, 10_000)
            .expect("planner")
            .splits
            .len();
        let part = build + t.elapsed().as_secs_f64() * 1e3;
        let naive = time_all::<NaiveF64>(&asm);
        let t = Instant::now();
        let ndbg2 = TranslationNdbg3::<Exact>::new(&asm).expect("coordinates");
        let _ = disassemble(&ndbg2, &all).expect("planner");
        let seq = t.elapsed().as_secs_f64() * 1e3;
        let c = p.counts;
        println!(
            "{} | {} | {} | {} | {load:.1} | {} → {} | {} → {} | {prepare:.1} | {build:.1} | {part:.1} | {naive:.1} | {seq:.1} | {} | {splits}",
            Path::new(&f)
                .file_name()
                .and_then(|n| n.to_str())
                .unwrap_or(&f),
            asm.parts.len(),
            c.pieces_before,
            c.pieces_after,
            raw.counts.piece_pairs,
            c.piece_pairs,
            raw.counts.regions_distinct,
            c.regions_kept,
            apart::blocking::Ndbg::cell_count(&ndbg),
        );
    }
}

/// Milliseconds of the NDBG and every split on kernel `K`.
fn time_all<K: Kernel3>(asm: &apart::geom3::Assembly3) -> f64 {
    let t = Instant::now();
    let ndbg = TranslationNdbg3::<K>::new(asm).expect("coordinates");
    let _ = partition_all(&ndbg, &PartSet::full(asm.parts.len()), 10_000).expect("planner");
    t.elapsed().as_secs_f64() * 1e3
}
