//! `apart arrangement`: the JSON contract, the readable output, bad input (exit 2, one line
//! naming the file and the row, never a panic).

use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/rows")
        .join(name)
}

fn apart(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(args)
        .output()
        .expect("the binary runs");
    (
        out.status.code().expect("exited"),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn temp_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("apart-hyperplane-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn json_contract() {
    let p = fixture("block_in_corner_d3.json");
    let (code, out, err) = apart(&["arrangement", p.to_str().unwrap(), "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["dimension"], 3);
    assert_eq!(v["f_vector"], serde_json::json!([1, 12, 24, 14]));
    assert_eq!(v["rays"], 12);
    assert_eq!(v["cells"], 14);
    assert_eq!(v["lineality_dimension"], 0);
    assert_eq!(v["euler_characteristic"], -1);
    assert!(v.get("faces").is_none());
}

#[test]
fn faces_with_sign_vectors_and_ray_directions() {
    let p = fixture("cube_on_table_d6.json");
    let (code, out, err) = apart(&["arrangement", p.to_str().unwrap(), "--json", "--faces"]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["f_vector"], serde_json::json!([0, 0, 0, 1, 12, 24, 14]));
    // one-dimensional faces in R^6: none (the lineality space has dimension 3)
    assert_eq!(v["rays"], 0);
    assert_eq!(v["rays_modulo_lineality"], 12);
    assert_eq!(v["lineality_dimension"], 3);
    assert_eq!(v["lineality_basis"].as_array().unwrap().len(), 3);
    let faces = v["faces"].as_array().unwrap();
    assert_eq!(faces.len(), 1 + 12 + 24 + 14);
    let with_direction: Vec<&Value> = faces
        .iter()
        .filter(|f| f.get("direction").is_some())
        .collect();
    assert_eq!(with_direction.len(), 12);
    for f in with_direction {
        assert_eq!(f["dimension"], 4);
        assert_eq!(f["signs"].as_str().unwrap().len(), 4);
    }
    let (code, text, _) = apart(&["arrangement", p.to_str().unwrap(), "--faces"]);
    assert_eq!(code, 0);
    assert!(
        text.contains("f-vector (f_0 .. f_6): 0 0 0 1 12 24 14"),
        "{text}"
    );
    assert!(text.contains("lineality space of dimension 3"));
    assert!(text.lines().filter(|l| l.starts_with("dim ")).count() == 51);
}

#[test]
fn kernels_on_the_command_line() {
    let p = fixture("decimal_dependent_d3.json");
    let get = |k: &str| -> Value {
        let (code, out, err) =
            apart(&["arrangement", p.to_str().unwrap(), "--json", "--kernel", k]);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str(&out).unwrap()
    };
    assert_eq!(get("exact")["f_vector"], serde_json::json!([0, 1, 6, 6]));
    assert_eq!(get("robust")["f_vector"], serde_json::json!([1, 6, 12, 8]));
    assert_eq!(get("naive")["kernel"], "naive");
}

#[test]
fn bad_input_is_one_line_exit_2() {
    let cases = [
        ("notjson.json", "{", "not JSON"),
        ("array.json", "[1, 2]", "expected an object"),
        (
            "nodim.json",
            "{\"rows\": []}",
            "missing field \"dimension\"",
        ),
        (
            "zerodim.json",
            "{\"dimension\": 0, \"rows\": []}",
            "positive integer",
        ),
        (
            "norows.json",
            "{\"dimension\": 2}",
            "missing field \"rows\"",
        ),
        (
            "rowsobj.json",
            "{\"dimension\": 2, \"rows\": {}}",
            "\"rows\" must be an array",
        ),
        (
            "rowint.json",
            "{\"dimension\": 2, \"rows\": [[1, 2], 3]}",
            "rows[1] must be an array",
        ),
        (
            "short.json",
            "{\"dimension\": 3, \"rows\": [[1, 2, 3], [1, 2]]}",
            "rows[1] has 2 entries, expected 3",
        ),
        (
            "word.json",
            "{\"dimension\": 2, \"rows\": [[1, \"abc\"]]}",
            "rows[0][1]: 'abc' is not a number",
        ),
        (
            "zeroden.json",
            "{\"dimension\": 1, \"rows\": [[\"1/0\"]]}",
            "rows[0][0]: '1/0' has a zero denominator",
        ),
        (
            "bool.json",
            "{\"dimension\": 1, \"rows\": [[true]]}",
            "rows[0][0]",
        ),
        (
            "huge_dim.json",
            "{\"dimension\": 1000000000, \"rows\": []}",
            "beyond the supported maximum",
        ),
    ];
    for (name, text, want) in cases {
        let p = temp_file(name, text);
        let (code, out, err) = apart(&["arrangement", p.to_str().unwrap()]);
        assert_eq!(code, 2, "{name}: {out}");
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
        assert!(err.contains(name), "{name}: {err}");
        assert!(err.contains(want), "{name}: {err}");
    }
    let (code, _, err) = apart(&["arrangement", "/nonexistent/rows.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("/nonexistent/rows.json") && err.contains("cannot read"));
    let p = fixture("octants_d3.json");
    let (code, _, err) = apart(&["arrangement", p.to_str().unwrap(), "--max-faces", "5"]);
    assert_eq!(code, 2);
    assert!(err.contains("more than 5 faces"), "{err}");
    // beyond the f64 range: the float kernels refuse, naming the entry
    let p = temp_file("huge.json", "{\"dimension\": 1, \"rows\": [[\"1e400\"]]}");
    let (code, _, err) = apart(&["arrangement", p.to_str().unwrap(), "--kernel", "naive"]);
    assert_eq!(code, 2);
    assert!(err.contains("rows[0][0]"), "{err}");
    let (code, _, _) = apart(&["arrangement", p.to_str().unwrap()]);
    assert_eq!(code, 0, "the exact kernel takes any size");
}

#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    use std::io::Read;
    use std::process::Stdio;
    let p = fixture("cube_in_corner_d6.json");
    let mut child = Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(["arrangement", p.to_str().unwrap(), "--faces"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child
        .stdout
        .as_mut()
        .unwrap()
        .read_exact(&mut first)
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
