//! `apart gadget`: JSON contracts, the SAT fixtures, one-line errors on bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn apart(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run apart")
}

fn json_of(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout)
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&o.stdout)))
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("apart-gadget-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Every `fixtures/sat/*.cnf` verifies, with the expected counts.
#[test]
fn sat_fixtures_verify_with_their_expected_answers() {
    let mut seen = 0;
    for entry in std::fs::read_dir("fixtures/sat").unwrap() {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("cnf") {
            continue;
        }
        let expected: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(path.with_extension("expected.json")).unwrap(),
        )
        .unwrap();
        let o = apart(&[
            "gadget",
            "verify",
            "--cnf",
            path.to_str().unwrap(),
            "--json",
            "-q",
        ]);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}: {}",
            path.display(),
            String::from_utf8_lossy(&o.stderr)
        );
        let v = json_of(&o);
        for key in [
            "satisfiable",
            "satisfying_assignments",
            "assignments_checked",
            "assignments_passing",
        ] {
            assert_eq!(v[key], expected[key], "{}: {key}", path.display());
        }
        assert_eq!(v["valid"], true);
        assert_eq!(v["lemma"], true);
        assert_eq!(v["ok"], true);
        let want_cert = if expected["satisfiable"] == true {
            serde_json::json!(true)
        } else {
            serde_json::Value::Null
        };
        assert_eq!(v["certificate_verified"], want_cert, "{}", path.display());
        seen += 1;
    }
    assert!(seen >= 5);
}

#[test]
fn verify_json_contract() {
    let o = apart(&["gadget", "verify", "--random", "3,5,2", "--json", "-q"]);
    assert_eq!(o.status.code(), Some(0));
    let v = json_of(&o);
    for key in [
        "valid",
        "lemma",
        "satisfiable",
        "certificate_verified",
        "assignments_checked",
        "assignments_passing",
        "satisfying_assignments",
    ] {
        assert!(v.get(key).is_some(), "{key}");
    }
    assert!(v["valid"].is_boolean() && v["lemma"].is_boolean() && v["satisfiable"].is_boolean());
    assert!(v["certificate_verified"].is_boolean() || v["certificate_verified"].is_null());
    assert_eq!(v["assignments_checked"], 8);
    assert_eq!(v["assignments_passing"], v["satisfying_assignments"]);
    // beyond --exhaustive-up-to, (d) is skipped and says so
    let o = apart(&[
        "gadget",
        "verify",
        "--random",
        "3,5,2",
        "--json",
        "-q",
        "--exhaustive-up-to",
        "2",
    ]);
    let v = json_of(&o);
    assert_eq!(v["assignments_checked"], 0);
    assert_eq!(v["exhaustive"], false);
    let o = apart(&["gadget", "verify", "--random", "2,3,7"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("(d) 4 assignments") && text.contains("verified"),
        "{text}"
    );
}

#[test]
fn generate_json_and_svg() {
    let out = temp("g.json");
    let svg = temp("g.svg");
    let o = apart(&[
        "gadget",
        "--random",
        "2,3,7",
        "-o",
        out.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let names: Vec<&str> = doc["parts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["frame", "key", "U1", "notU1", "U2", "notU2"]);
    assert_eq!(doc["gadget"]["x"], serde_json::json!([0, 88, 192, 272]));
    let pic = std::fs::read_to_string(&svg).unwrap();
    assert!(
        pic.starts_with("<svg")
            && pic.contains(">key<")
            && pic.contains(">U2<")
            && pic.contains("exit gate (height 1)")
    );
    // every planar subcommand reads it: no single-translation split
    let o = apart(&["partition", out.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(json_of(&o)["partitionable"], false);
    // without -o the JSON goes to stdout
    let o = apart(&["gadget", "--random", "1,1,1"]);
    assert_eq!(json_of(&o)["parts"].as_array().unwrap().len(), 4);
}

fn one_line_error(args: &[&str], expect: &[&str]) {
    let o = apart(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: one line expected: {err}");
    for e in expect {
        assert!(err.contains(e), "{args:?}: expected {e:?} in {err}");
    }
    assert!(!err.contains("panicked"));
}

#[test]
fn bad_input_is_a_one_line_error() {
    let bad = temp("bad.cnf");
    std::fs::write(&bad, "p cnf 2 1\n1 3 0\n").unwrap();
    let b = bad.to_str().unwrap();
    one_line_error(&["gadget", "--cnf", b], &["bad.cnf", "line 2", "literal 3"]);
    one_line_error(&["gadget", "verify", "--cnf", b], &["bad.cnf", "line 2"]);
    let count = temp("count.cnf");
    std::fs::write(&count, "p cnf 2 3\n1 2 0\n").unwrap();
    one_line_error(
        &["gadget", "--cnf", count.to_str().unwrap()],
        &["count.cnf", "announces 3 clauses"],
    );
    let nohdr = temp("nohdr.cnf");
    std::fs::write(&nohdr, "c nothing\n").unwrap();
    one_line_error(
        &["gadget", "verify", "--cnf", nohdr.to_str().unwrap()],
        &["nohdr.cnf", "header"],
    );
    let novar = temp("novar.cnf");
    std::fs::write(&novar, "p cnf 0 0\n").unwrap();
    one_line_error(
        &["gadget", "--cnf", novar.to_str().unwrap()],
        &["novar.cnf", "no variable"],
    );
    one_line_error(
        &["gadget", "--cnf", "no/such.cnf"],
        &["no/such.cnf", "cannot read"],
    );
    for spec in ["3,4", "a,b,c", "0,3,1", "3,-1,2", "3,4,5,6", ""] {
        one_line_error(&["gadget", "--random", spec], &["--random", "N,M,SEED"]);
    }
    one_line_error(&["gadget", "sizes", "--ratio", "x"], &["--ratio"]);
    one_line_error(
        &["gadget", "experiment", "--n-min", "3", "--n-max", "2"],
        &["--n-min"],
    );
    let o = apart(&["gadget", "--cnf", b, "--random", "1,1,1"]);
    assert_eq!(o.status.code(), Some(2));
    let _ = Path::new(".");
}

#[test]
fn sizes_and_experiment_run() {
    let o = apart(&[
        "gadget",
        "sizes",
        "--n-max",
        "6",
        "--fixed-n",
        "3",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0));
    let v = json_of(&o);
    assert_eq!(v["versus_n"].as_array().unwrap().len(), 6);
    let plot = temp("plot.svg");
    let o = apart(&[
        "gadget",
        "experiment",
        "--n-max",
        "2",
        "--seeds",
        "2",
        "--all",
        "--json",
        "-q",
        "--svg",
        plot.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = json_of(&o);
    assert_eq!(v["all_agree"], true);
    assert_eq!(v["instances"].as_array().unwrap().len(), 4);
    assert!(
        std::fs::read_to_string(&plot)
            .unwrap()
            .contains("brute force over subsets")
    );
}

/// Regression (issue 10): `gadget verify` ran an unbounded SAT search; a pigeonhole formula
/// within the variable and clause caps is now refused at `--max-decisions` with one line.
#[test]
fn verify_bounds_the_sat_solver() {
    // five pigeons, four holes: unsatisfiable, and DPLL needs many decisions to see it
    let (p, h) = (5, 4);
    let var = |a: usize, b: usize| a * h + b + 1;
    let mut text = String::new();
    let mut clauses = 0;
    for a in 0..p {
        let c: Vec<String> = (0..h).map(|b| var(a, b).to_string()).collect();
        text += &format!("{} 0\n", c.join(" "));
        clauses += 1;
    }
    for b in 0..h {
        for a in 0..p {
            for a2 in a + 1..p {
                text += &format!("-{} -{} 0\n", var(a, b), var(a2, b));
                clauses += 1;
            }
        }
    }
    let path = temp("pigeons_5_4.cnf");
    std::fs::write(&path, format!("p cnf {} {clauses}\n{text}", p * h)).unwrap();
    let file = path.to_str().unwrap();
    let o = apart(&[
        "gadget",
        "verify",
        "--cnf",
        file,
        "--max-decisions",
        "3",
        "--quiet",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(
        err.contains("--max-decisions") && err.contains("pigeons_5_4"),
        "{err}"
    );
    let o = apart(&["gadget", "verify", "--cnf", file, "--json", "--quiet"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert_eq!(json_of(&o)["satisfiable"], false);
}
