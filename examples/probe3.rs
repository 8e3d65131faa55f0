use apart::blocking::{Ndbg, PartSet};
use apart::exact::{Exact, Kernel3, NaiveF64, RobustF64};
use apart::plan::{TranslationNdbg3, partition_all};

fn run<K: Kernel3>(a: &apart::geom3::Assembly3) {
    let t = std::time::Instant::now();
    let ndbg = TranslationNdbg3::<K>::new(a).unwrap();
    let t1 = t.elapsed();
    let arr = &ndbg.arrangement;
    let (v, e, f) = arr.cell_counts();
    let all = PartSet::full(a.parts.len());
    let splits = partition_all(&ndbg, &all, 1000);
    let names = a.names();
    println!(
        "  {}: regions {} circles {} arcs {} refined V {} E {} F {} | true V {v} E {e} F {f} consistent {} | build {:?} total {:?}",
        K::NAME,
        arr.regions.len(),
        arr.circles.len(),
        arr.arcs.len(),
        arr.vertices.len(),
        arr.edges.len(),
        arr.refined_faces,
        arr.consistent,
        t1,
        t.elapsed()
    );
    for s in splits.splits.iter().take(6) {
        let free = ndbg.free_set(&s.moving, &s.rest);
        let m: Vec<&String> = s.moving.iter().map(|i| &names[i]).collect();
        println!("    split {:?} free {:?}", m, ndbg.describe(&free));
    }
    println!(
        "    {} splits truncated {}",
        splits.splits.len(),
        splits.truncated
    );
}

fn main() {
    for f in std::env::args().skip(1) {
        let text = std::fs::read_to_string(&f).unwrap();
        let a = apart::io::read_obj(&text).unwrap();
        println!("{f}: {} parts {} pieces", a.parts.len(), a.piece_count());
        run::<Exact>(&a);
        run::<RobustF64>(&a);
        run::<NaiveF64>(&a);
    }
}
