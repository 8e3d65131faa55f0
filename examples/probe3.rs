fn main() {
    for f in std::env::args().skip(1) {
        let t = std::time::Instant::now();
        let text = std::fs::read_to_string(&f).unwrap();
        match apart::io::read_obj(&text) {
            Ok(a) => println!("{f}: {} parts {} pieces {} vertices bits {} in {:?}", a.parts.len(), a.piece_count(), a.vertex_count(), a.max_bits, t.elapsed()),
            Err(e) => println!("{f}: error {e}"),
        }
    }
}
