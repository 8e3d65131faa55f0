//! The command line: exit codes, JSON contracts, one-line errors on bad input.

use std::path::Path;
use std::process::{Command, Output};

fn apart(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run apart")
}

fn stdout_json(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout)
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&o.stdout)))
}

#[test]
fn partition_json_contract() {
    let o = apart(&["partition", "fixtures/2d/peg_slot.json", "--json"]);
    assert_eq!(o.status.code(), Some(0));
    let v = stdout_json(&o);
    assert_eq!(v["partitionable"], true);
    assert_eq!(v["splits"][0]["moving"], serde_json::json!(["peg"]));
    assert_eq!(
        v["splits"][0]["directions"],
        serde_json::json!([{"at": [0, 1]}])
    );
    assert!(v["cells"].as_u64().unwrap() >= 2);
    let o = apart(&["partition", "fixtures/2d/u_block.json", "--all", "--json"]);
    let v = stdout_json(&o);
    assert_eq!(
        v["splits"][0]["directions"],
        serde_json::json!([{"from": [1, 3], "to": [-1, 3]}])
    );
}

#[test]
fn not_partitionable_exits_one() {
    let o = apart(&["partition", "fixtures/2d/interlocked.json", "--json"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(stdout_json(&o)["partitionable"], false);
    let o = apart(&["sequence", "fixtures/2d/interlocked.json"]);
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn sequence_json_contract() {
    let o = apart(&["sequence", "fixtures/2d/stack.json", "--count", "--json"]);
    assert_eq!(o.status.code(), Some(0));
    let v = stdout_json(&o);
    assert_eq!(v["assembly_trees"], "3");
    let steps = v["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 2);
    for s in steps {
        assert!(
            s["moving"].is_array()
                && s["rest"].is_array()
                && s["direction"].as_array().unwrap().len() == 2
        );
    }
    let o = apart(&["sequence", "fixtures/2d/stack.json", "--dot"]);
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("digraph"));
}

#[test]
fn every_kernel_flag() {
    for k in ["exact", "robust", "naive"] {
        let o = apart(&[
            "partition",
            "fixtures/2d/stack.json",
            "--kernel",
            k,
            "--json",
        ]);
        assert_eq!(o.status.code(), Some(0), "{k}");
        assert_eq!(stdout_json(&o)["kernel"], k);
    }
}

fn bad_input(name: &str, text: &str, expect: &[&str]) {
    let dir = std::env::temp_dir().join(format!("apart-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    let o = apart(&["partition", path.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{name}: {err}");
    assert!(err.lines().count() == 1, "{name}: one line expected: {err}");
    assert!(err.contains(name), "{name}: the file is named: {err}");
    for e in expect {
        assert!(err.contains(e), "{name}: expected {e:?} in {err}");
    }
    assert!(!err.contains("panicked"), "{name}: {err}");
}

#[test]
fn bad_input_is_a_one_line_error_naming_file_and_part() {
    bad_input("syntax.json", "{\"parts\": [", &["invalid JSON", "line 1"]);
    bad_input(
        "empty_name3.json",
        r#"{"parts": [{"name": "", "pieces": [{"vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]]}]}, {"name": "B", "pieces": [{"vertices": [[2,0,0],[3,0,0],[2,1,0],[2,0,1]]}]}]}"#,
        &["part 0 has an empty name"],
    );
    bad_input(
        "number.json",
        r#"{"parts": [{"name": "A", "polygon": [[0,0],[1,"x"],[0,1]]}, {"name": "B", "polygon": [[5,5],[6,5],[6,6]]}]}"#,
        &["part \"A\"", "vertex 1", "'x'"],
    );
    bad_input(
        "zero.json",
        r#"{"parts": [{"name": "A", "polygon": [[0,0],["1/0",1],[0,1]]}, {"name": "B", "polygon": [[5,5],[6,5],[6,6]]}]}"#,
        &["zero denominator"],
    );
    bad_input(
        "dup.json",
        r#"{"parts": [{"name": "A", "polygon": [[0,0],[1,0],[0,1]]}, {"name": "A", "polygon": [[5,5],[6,5],[6,6]]}]}"#,
        &["two parts are named \"A\""],
    );
    bad_input(
        "bowtie.json",
        r#"{"parts": [{"name": "A", "polygon": [[0,0],[2,2],[2,0],[0,2]]}, {"name": "B", "polygon": [[5,5],[6,5],[6,6]]}]}"#,
        &["part \"A\"", "not simple"],
    );
    bad_input(
        "flat.json",
        r#"{"parts": [{"name": "A", "polygon": [[0,0],[1,1],[2,2]]}, {"name": "B", "polygon": [[5,5],[6,5],[6,6]]}]}"#,
        &["part \"A\"", "zero area"],
    );
    bad_input(
        "overlap.json",
        r#"{"parts": [{"name": "A", "polygon": [[0,0],[2,0],[2,2],[0,2]]}, {"name": "B", "polygon": [[1,1],[3,1],[3,3],[1,3]]}]}"#,
        &["\"A\"", "\"B\"", "overlap", "(3/2, 3/2)"],
    );
    bad_input(
        "one.json",
        r#"{"parts": [{"name": "A", "polygon": [[0,0],[2,0],[2,2],[0,2]]}]}"#,
        &["at least 2 parts"],
    );
    bad_input(
        "shape.json",
        r#"{"parts": {"name": "A"}}"#,
        &["\"parts\" must be an array"],
    );
    bad_input(
        "missing.json",
        r#"{"parts": [{"name": "A"}, {"name": "B", "polygon": [[5,5],[6,5],[6,6]]}]}"#,
        &["part \"A\" has neither"],
    );
    let o = apart(&["partition", "no/such/file.json"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no/such/file.json"));
    let o = apart(&["partition"]);
    assert_eq!(o.status.code(), Some(2));
    let _ = Path::new(".");
}
