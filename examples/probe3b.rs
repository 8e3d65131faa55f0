fn main() {
    let f = std::env::args().nth(1).unwrap();
    let text = std::fs::read_to_string(&f).unwrap();
    let a = apart::io::read_obj(&text).unwrap();
    let ndbg = apart::plan::TranslationNdbg3::<apart::exact::Exact>::new(&a).unwrap();
    println!("{}", ndbg.arrangement.vertices.len());
}
