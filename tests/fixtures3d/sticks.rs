//! The generated stick mazes (`apart generate sticks`, `src/families/sticks.rs`) against the
//! SGAL files: the same vertices and faces for N = 4, 8 (`fixtures/3d/sgal`, SGAL's
//! originals) and 16, 32 (`fixtures/3d/sgal/generated`, the originals as generated; see its
//! README), the SGAL vertex counts, the same partition answers for N = 4 on the exact kernel,
//! valid assemblies up to the bound, and the command line.
//!
//! Not here: the planner on N ≥ 8 (about two minutes per file on the exact kernel today,
//! issue 12); for N = 8 the files being identical is what makes the answers the same.

use apart::families::sticks::{Circle, MAX_SEGMENTS, StickMaze};
use apart::geom3::{Assembly3, PartInput3};
use apart::io::{parts3_from_obj, write_obj};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The SGAL file of a maze (N = 4, 8 the originals, 16 and 32 the generated copies).
fn sgal_file(n: usize, interlocked: bool) -> PathBuf {
    let kind = if interlocked {
        "interlocked"
    } else {
        "separable"
    };
    let dir = if n <= 8 {
        "fixtures/3d/sgal"
    } else {
        "fixtures/3d/sgal/generated"
    };
    root().join(dir).join(format!("stick_maze_{n}_{kind}.obj"))
}

/// A file's text without its `#` lines.
fn without_comments(text: &str) -> String {
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| format!("{l}\n"))
        .collect()
}

fn maze(n: usize, interlocked: bool, circle: Circle) -> StickMaze {
    StickMaze::new(n, interlocked, circle).unwrap()
}

fn vertex_count(parts: &[PartInput3]) -> usize {
    parts
        .iter()
        .flat_map(|p| &p.pieces)
        .map(|k| k.vertices.len())
        .sum()
}

/// N = 4, 8, 16, 32: the generator writes the SGAL file (every vertex, face, name, in
/// order), reads back to the same exact parts, and has SGAL's counts.
#[test]
fn generated_mazes_are_the_sgal_files() {
    for (n, separable_vertices) in [(4, 424), (8, 704), (16, 1_264), (32, 2_384)] {
        for interlocked in [false, true] {
            let m = maze(n, interlocked, Circle::Sgal);
            let parts = m.parts();
            let file = sgal_file(n, interlocked);
            let text = std::fs::read_to_string(&file).unwrap();
            // the vertices as exact numbers, and the faces, piece by piece
            let (_, read) = parts3_from_obj(&text).unwrap();
            assert_eq!(read, parts, "{}", file.display());
            // and the text itself
            assert_eq!(
                write_obj("", &parts).unwrap(),
                without_comments(&text),
                "{}",
                file.display()
            );
            let want = separable_vertices + if interlocked { 2 * n } else { 0 };
            assert_eq!((vertex_count(&parts), m.vertices()), (want, want));
            assert_eq!(text.lines().filter(|l| l.starts_with("v ")).count(), want);
            let pieces: usize = parts.iter().map(|p| p.pieces.len()).sum();
            assert_eq!(
                (parts.len(), pieces),
                (18, if interlocked { 54 } else { 53 })
            );
        }
    }
}

/// The exact answer of a maze, as the fixture test states it.
fn exact_answer(asm: &Assembly3) -> Value {
    apart::with_exact_kernel!(asm.fits_exact_i64(), super::answer, asm, false, &json!([])).0
}

/// N = 4: the generated mazes (both circles, which agree on the square) give the SGAL
/// files' expected answers on the exact kernel.
#[test]
fn generated_square_mazes_partition_as_sgal() {
    for interlocked in [false, true] {
        let expected: Value = serde_json::from_str(
            &std::fs::read_to_string(sgal_file(4, interlocked).with_extension("expected.json"))
                .unwrap(),
        )
        .unwrap();
        let want = super::canonical(&expected);
        for circle in [Circle::Sgal, Circle::Rational] {
            let asm = Assembly3::new(None, maze(4, interlocked, circle).parts()).unwrap();
            assert_eq!(exact_answer(&asm), want, "{interlocked} {circle:?}");
        }
    }
    // the separable answer is a single direction: PART_15 along exactly (0, 1, 0)
    let asm = Assembly3::new(None, maze(4, false, Circle::Sgal).parts()).unwrap();
    let a = exact_answer(&asm);
    assert_eq!(a["splits"][0]["moving"], json!(["PART_15"]));
    assert_eq!(a["splits"][0]["vertices"], json!([[0, 1, 0]]));
}

/// Valid assemblies (each piece convex as declared, interiors of parts disjoint) on both
/// circles up to the bound, with the grids the family documents (bits of the largest grid
/// coordinate): SGAL's rounding needs 51 bits for N = 8 and 53 beyond, the rational circle 46
/// and 50; the square pins are tenths either way.
#[test]
fn generated_mazes_are_valid_up_to_the_bound() {
    for (n, circle, bits) in [
        (4, Circle::Sgal, 7),
        (8, Circle::Sgal, 51),
        (8, Circle::Rational, 46),
        (16, Circle::Sgal, 53),
        (32, Circle::Sgal, 53),
        (16, Circle::Rational, 50),
        (64, Circle::Rational, 50),
        (MAX_SEGMENTS, Circle::Rational, 50),
    ] {
        let m = maze(n, true, circle);
        let asm = Assembly3::new(None, m.parts()).unwrap_or_else(|e| panic!("{}: {e}", m.name()));
        assert_eq!(asm.max_bits, bits, "{}", m.name());
        assert!(asm.fits_exact_i64());
    }
}

fn apart(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("run apart")
}

/// `apart generate sticks`: the OBJ of the SGAL file, the command in its first line, the
/// bound refused with exit 2.
#[test]
fn generate_sticks_command_line() {
    let o = apart(&["generate", "sticks", "--segments", "8", "--interlocked"]);
    assert_eq!(o.status.code(), Some(0));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.starts_with("# apart generate sticks --segments 8 --interlocked\n"));
    let sgal = std::fs::read_to_string(sgal_file(8, true)).unwrap();
    assert_eq!(without_comments(&text), without_comments(&sgal));
    // the exact circle: fractions apart reads, the same counts
    let o = apart(&["generate", "sticks", "--segments", "8", "--exact-circle"]);
    assert_eq!(o.status.code(), Some(0));
    let text = String::from_utf8(o.stdout).unwrap();
    let (_, parts) = parts3_from_obj(&text).unwrap();
    assert_eq!(parts, maze(8, false, Circle::Rational).parts());
    assert_eq!(vertex_count(&parts), 704);
    for bad in ["2", "257"] {
        let o = apart(&["generate", "sticks", "--segments", bad]);
        assert_eq!(o.status.code(), Some(2));
        let err = String::from_utf8(o.stderr).unwrap();
        assert!(
            err.contains("--segments must be between 3 and 256") && err.contains(bad),
            "{err}"
        );
    }
}

/// N = 8, SGAL's own files (47-bit grid denominators, 51-bit grid integers): the exact
/// answers — `PART_15` alone along exactly (0, 1, 0), and no split for the interlocked maze
/// — which the naive kernel misses (it finds no split on either). Seconds on the filtered
/// exact kernel (two minutes before the filter).
#[test]
fn eight_segment_mazes_exactly() {
    let load = |interlocked: bool| {
        Assembly3::new(None, maze(8, interlocked, Circle::Sgal).parts()).unwrap()
    };
    let a = exact_answer(&load(false));
    assert_eq!(a["splits"].as_array().map(|s| s.len()), Some(1), "{a}");
    assert_eq!(a["splits"][0]["moving"], json!(["PART_15"]));
    assert_eq!(a["splits"][0]["vertices"], json!([[0, 1, 0]]));
    let b = exact_answer(&load(true));
    assert_eq!(b["splits"], json!([]), "{b}");
}
