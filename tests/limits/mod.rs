//! Bad input never hangs, never exhausts memory, never aborts, never misparses silently
//! (issue 10, item 4 and the fuzzing defects): byte-order marks, unknown OBJ statements,
//! limits checked before allocating, bounds that stop the work early, user text quoted and
//! truncated in one-line errors that name the file. Each test reproduces a defect found by
//! fuzzing the command line; large inputs are generated here, not committed.

mod bounds;
mod messages;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn apart(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run apart")
}

/// Runs `apart` with stdout discarded, killing it (and failing the test) when it runs past
/// `secs` seconds; returns its exit code and stderr.
fn apart_within(args: &[&str], secs: u64) -> (Option<i32>, String) {
    use std::io::Read;
    let mut child = Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run apart");
    // drain stderr on a thread: a child blocked on a full pipe would look like a hang
    let mut pipe = child.stderr.take().expect("stderr");
    let reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = pipe.read_to_end(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().expect("wait") {
            break st;
        }
        if start.elapsed() > Duration::from_secs(secs) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("apart {args:?} did not stop within {secs} s");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let err = reader.join().expect("stderr reader");
    (status.code(), String::from_utf8_lossy(&err).into_owned())
}

/// A refusal: exit 2 within `secs` seconds, one line, naming the file (when given) and
/// every expected fragment (the limit, the flag).
fn refused(args: &[&str], secs: u64, file: Option<&str>, expect: &[&str]) {
    let (code, err) = apart_within(args, secs);
    assert_eq!(code, Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: one line expected: {err}");
    assert!(err.len() < 1000, "{args:?}: a short line expected: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    if let Some(f) = file {
        assert!(err.contains(f), "{args:?}: the file {f:?} is named: {err}");
    }
    for e in expect {
        assert!(err.contains(e), "{args:?}: expected {e:?} in {err}");
    }
}

/// Removes a generated file once a test is done with it (the large ones would pile up in
/// the temporary directory).
fn discard(path: &str) {
    let _ = std::fs::remove_file(path);
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("apart-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn write(name: &str, text: &str) -> String {
    let p = temp(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

fn json_out(args: &[&str]) -> serde_json::Value {
    let o = apart(args);
    assert!(
        o.status.code() == Some(0) || o.status.code() == Some(1),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{args:?}: not JSON ({e})"))
}

fn with_bom(name: &str, text: &str) -> String {
    write(name, &format!("\u{feff}{text}"))
}

fn fixture(path: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

/// `split_star_decomposed.obj` without its comment line and with a byte-order mark was read
/// as another assembly (its first `o` not recognised: 23 splits instead of 4, exit 0).
#[test]
fn a_byte_order_mark_does_not_change_the_obj_assembly() {
    let original = "fixtures/3d/sgal/split_star_decomposed.obj";
    let stripped: String = fixture(original)
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| format!("{l}\n"))
        .collect();
    assert!(stripped.starts_with("o PIECE_RED"));
    let bom = with_bom("split_star_bom.obj", &stripped);
    let want = json_out(&["partition", original, "--all", "--json"]);
    let got = json_out(&["partition", &bom, "--all", "--json"]);
    assert_eq!(got["splits"].as_array().unwrap().len(), 4);
    assert_eq!(got["splits"], want["splits"]);
}

/// Every reader skips the mark: planar and polyhedral JSON, rows, relational models and
/// oracle tables, DIMACS (a JSON file with a mark was refused as "invalid JSON", a DIMACS
/// file's header not recognised).
#[test]
fn every_reader_skips_a_byte_order_mark() {
    for (file, before, after) in [
        (
            "fixtures/2d/peg_slot.json",
            &["partition"][..],
            &["--all", "--json"][..],
        ),
        (
            "fixtures/3d/stack3d.json",
            &["partition"][..],
            &["--all", "--json"][..],
        ),
        (
            "fixtures/rows/octants_d3.json",
            &["arrangement"][..],
            &["--json"][..],
        ),
        (
            "fixtures/relational/fig3_cap_stick.json",
            &["andor"][..],
            &["--count", "--json"][..],
        ),
        (
            "fixtures/contact/models/engine40.json",
            &["partition"][..],
            &["--motion", "infinitesimal", "--all", "--json"][..],
        ),
        (
            "fixtures/2d/peg_slot.json",
            &["partition"][..],
            &["--motion", "infinitesimal", "--all", "--json"][..],
        ),
        (
            "fixtures/sat/paper_clause.cnf",
            &["gadget", "verify", "--cnf"][..],
            &["--json", "-q"][..],
        ),
    ] {
        let name = Path::new(file).file_name().unwrap().to_str().unwrap();
        let bom = with_bom(&format!("bom_{name}"), &fixture(file));
        let run = |f: &str| {
            let mut a: Vec<&str> = before.to_vec();
            a.push(f);
            a.extend_from_slice(after);
            let mut v = json_out(&a);
            v.as_object_mut().unwrap().remove("seconds");
            v
        };
        assert_eq!(run(&bom), run(file), "{file}");
    }
    // an oracle table with a mark
    let oracle = with_bom("bom_oracle.json", r#"{"feasibility": {"default": false}}"#);
    let v = json_out(&[
        "andor",
        "fixtures/relational/fig3_cap_stick.json",
        "--oracle",
        &oracle,
        "--count",
        "--json",
    ]);
    assert_eq!(v["assembly_trees"], "0");
}

/// An unknown OBJ statement was skipped silently; now it is an error naming the line and
/// the statement, and the statements that do not change the solids are still ignored.
#[test]
fn unknown_obj_statements_are_errors_naming_the_line() {
    // a tetrahedron at x, its vertices numbered from `first`
    let tet = |o: &str, x: i64, first: usize| {
        let [a, b, c, d] = [first, first + 1, first + 2, first + 3];
        format!(
            "o {o}\nv {x} 0 0\nv {} 0 0\nv {x} 1 0\nv {x} 0 1\nf {a} {c} {b}\nf {a} {b} {d}\nf {a} {d} {c}\nf {b} {c} {d}\n",
            x + 1
        )
    };
    let ok = write(
        "ignored.obj",
        &format!(
            "mtllib a.mtl\nusemtl red\ns 1\nvt 0 0\nvn 0 0 1\n{}{}l 1 2\np 3\n",
            tet("A", 0, 1),
            tet("B", 5, 5)
        ),
    );
    let (code, err) = apart_within(&["partition", &ok, "--json"], 20);
    assert_eq!(code, Some(0), "{err}");
    let bad = write("unknown.obj", &format!("{}0 B\n", tet("A", 0, 1)));
    refused(
        &["partition", &bad],
        20,
        Some("unknown.obj"),
        &["line 10", "unknown OBJ statement \"0 B\""],
    );
    let free = write("freeform.obj", "cstype bezier\n");
    refused(
        &["partition", &free],
        20,
        Some("freeform.obj"),
        &["line 1", "free-form"],
    );
}
