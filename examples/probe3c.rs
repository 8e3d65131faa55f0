fn main() {
    for f in std::env::args().skip(1) {
        let m = apart::cli::common::load_model(std::path::Path::new(&f)).unwrap();
        let apart::cli::common::Model::Polyhedral(a) = m else {
            continue;
        };
        let nd = apart::plan::TranslationNdbg3::<apart::exact::Exact>::new(&a).unwrap();
        let arr = &nd.arrangement;
        println!(
            "{f}: consistent {} V {} E {} F {} arcs {} isolated {} cells {:?}",
            arr.consistent,
            arr.vertices.len(),
            arr.edges.len(),
            arr.refined_faces,
            arr.arcs.len(),
            arr.isolated.len(),
            arr.cell_counts()
        );
    }
}
