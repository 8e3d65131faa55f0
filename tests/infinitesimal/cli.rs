//! `apart partition --motion infinitesimal`: the JSON contract, exit codes, both methods,
//! every input kind (contact model, planar JSON, polyhedral JSON, OBJ), and one-line errors
//! naming the file and the contact (exit 2, never a panic).

use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

fn apart(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs");
    (
        out.status.code().expect("exited"),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn json(args: &[&str]) -> (i32, Value) {
    let (code, out, err) = apart(args);
    let v = serde_json::from_str(&out).unwrap_or_else(|e| panic!("not JSON ({e}): {out} {err}"));
    (code, v)
}

fn temp_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("apart-infinitesimal-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn json_contract_on_a_contact_model() {
    let (code, v) = json(&[
        "partition",
        "fixtures/contact/peg_in_hole.json",
        "--motion",
        "infinitesimal",
        "--json",
    ]);
    assert_eq!(code, 0);
    assert_eq!(v["partitionable"], true);
    let s = &v["splits"][0];
    assert_eq!(s["moving"], serde_json::json!(["peg"]));
    assert_eq!(s["kind"], "sliding");
    assert_eq!(s["twist"].as_array().unwrap().len(), 6);
    assert_eq!(s["verified"], true);
    assert_eq!(v["dimension"], 3);
    assert_eq!(v["twist_coordinates"].as_array().unwrap().len(), 6);
    // --all: every split, an exact count
    let (code, v) = json(&[
        "partition",
        "fixtures/contact/bolt_in_plate.json",
        "--motion",
        "infinitesimal",
        "--all",
        "--json",
    ]);
    assert_eq!(code, 0);
    assert_eq!(v["splits"].as_array().unwrap().len(), 3);
    assert_eq!(v["count"], "3");
    assert_eq!(v["complete"], true);
    let bolt = v["splits"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["moving"] == serde_json::json!(["bolt"]))
        .unwrap();
    assert_eq!(bolt["kind"], "separating");
    assert_eq!(bolt["suggested_by"], 2);
}

#[test]
fn planar_assemblies_and_the_rays_method() {
    let args = |m: &'static str| {
        vec![
            "partition",
            "fixtures/contact/planar_key_in_lock.json",
            "--motion",
            "infinitesimal",
            "--all",
            "--json",
            "--method",
            m,
        ]
    };
    let (code, a) = json(&args("search"));
    assert_eq!(code, 0);
    let (code, b) = json(&args("rays"));
    assert_eq!(code, 0);
    assert_eq!(a["splits"][0]["moving"], serde_json::json!(["pin"]));
    assert_eq!(a["splits"][0]["twist"].as_array().unwrap().len(), 3);
    assert_eq!(a["splits"], b["splits"]);
    assert!(b["rays"].as_u64().unwrap() > 0);
    // every planar assembly file works, e.g. the translation fixtures
    let (code, v) = json(&[
        "partition",
        "fixtures/2d/peg_slot.json",
        "--motion",
        "infinitesimal",
        "--json",
    ]);
    assert_eq!(code, 0, "{v}");
    assert_eq!(v["source"], "planar assembly");
}

#[test]
fn interlocked_exits_one() {
    let (code, v) = json(&[
        "partition",
        "fixtures/contact/locally_interlocked.json",
        "--motion",
        "infinitesimal",
        "--all",
        "--json",
    ]);
    assert_eq!(code, 1);
    assert_eq!(v["partitionable"], false);
    assert_eq!(v["count"], "0");
    let (code, out, _) = apart(&[
        "partition",
        "fixtures/contact/locally_interlocked.json",
        "--motion",
        "infinitesimal",
    ]);
    assert_eq!(code, 1);
    assert!(out.contains("not partitionable"), "{out}");
}

#[test]
fn polyhedral_files_and_obj() {
    let (code, v) = json(&[
        "partition",
        "fixtures/contact/peg_in_hole_geometry.json",
        "--motion",
        "infinitesimal",
        "--json",
    ]);
    assert_eq!(code, 0);
    assert_eq!(v["source"], "polyhedral assembly");
    assert_eq!(v["splits"][0]["kind"], "sliding");
    // the stick maze's contacts from its OBJ geometry: locally, too, only PART_15 is free
    // (along +y, as by single translation); the interlocked maze has no locally free split
    let (code, v) = json(&[
        "partition",
        "fixtures/3d/sgal/stick_maze_4_separable.obj",
        "--motion",
        "infinitesimal",
        "--all",
        "--json",
    ]);
    assert_eq!(code, 0, "{v}");
    assert_eq!(v["count"], "1");
    assert_eq!(v["splits"][0]["moving"], serde_json::json!(["PART_15"]));
    assert_eq!(v["splits"][0]["kind"], "separating");
    assert_eq!(
        v["splits"][0]["twist"],
        serde_json::json!([0, 1, 0, 0, 0, 0])
    );
    let (code, v) = json(&[
        "partition",
        "fixtures/3d/sgal/stick_maze_4_interlocked.obj",
        "--motion",
        "infinitesimal",
        "--all",
        "--json",
    ]);
    assert_eq!(code, 1, "{v}");
    assert_eq!(v["partitionable"], false);
    assert_eq!(v["count"], "0");
}

#[test]
fn bad_input_is_one_line_exit_two() {
    let cases = [
        (
            r#"{"dimension": 3, "parts": ["A", "B"], "contacts": [{"parts": ["A", "C"], "point": [0,0,0], "normal": [0,0,1]}]}"#,
            "contact 0: unknown part \"C\"",
        ),
        (
            r#"{"dimension": 3, "parts": ["A", "B"], "contacts": [{"parts": ["A", "B"], "polygon": [[0,0,0],[1,0,1]], "normal": [0,0,1]}]}"#,
            "contact 0 (\"A\", \"B\"): polygon vertex 1",
        ),
        (
            r#"{"dimension": 2, "parts": ["A", "B"], "contacts": [{"parts": ["A", "B"], "point": [0,"x"], "normal": [0,1]}]}"#,
            "contact 0 (\"A\", \"B\"): \"point\"[1]",
        ),
        (
            r#"{"dimension": 4, "parts": ["A", "B"], "contacts": []}"#,
            "\"dimension\" must be 2 or 3",
        ),
        (
            r#"{"dimension": 2, "parts": ["A", "B"], "contacts": [{"any_of": [{"parts": ["A", "B"], "point": [0,0], "normal": [0,1]}, {"parts": ["A", "A"], "point": [0,0], "normal": [1,0]}]}]}"#,
            "contact 0: both parts are \"A\"",
        ),
        (
            r#"{"dimension": 2, "parts": ["A", "B"], "contacts": [{"parts": ["A", "B"], "thread": {"point": [0,0], "axis": [0,1], "pitch": 1}}]}"#,
            "threads exist only in space",
        ),
        ("{not json", "invalid JSON"),
    ];
    for (k, (text, want)) in cases.iter().enumerate() {
        let p = temp_file(&format!("bad{k}.json"), text);
        let (code, out, err) = apart(&[
            "partition",
            p.to_str().unwrap(),
            "--motion",
            "infinitesimal",
        ]);
        assert_eq!(code, 2, "{text}: {out}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains(want), "{text}: {err}");
        assert!(err.contains(p.to_str().unwrap()), "{err}");
    }
    // a contact model needs --motion infinitesimal
    let (code, _, err) = apart(&["partition", "fixtures/contact/peg_in_hole.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("--motion infinitesimal"), "{err}");
}

/// `apart scaling --motion infinitesimal`: on rows in general position the enumerated
/// arrangement equals the closed forms, its f-vector satisfies the Euler relation, and both
/// planners (rays, search) ran and agreed (the command fails otherwise).
#[test]
fn scaling_infinitesimal_measures_the_arrangement() {
    let (code, v) = json(&[
        "scaling",
        "--motion",
        "infinitesimal",
        "--family",
        "points",
        "--max-rows",
        "10",
        "--repeat",
        "1",
        "--json",
    ]);
    assert_eq!(code, 0);
    assert_eq!(v["dim"], 6);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    for r in rows {
        assert_eq!(r["cells"], r["general_position_cells"], "{r}");
        assert_eq!(r["rays"], r["general_position_rays"], "{r}");
        let f: Vec<i64> = r["f_vector"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_i64().unwrap())
            .collect();
        let euler: i64 = f
            .iter()
            .enumerate()
            .map(|(k, x)| if k % 2 == 0 { *x } else { -x })
            .sum();
        assert_eq!(euler, 1, "Σ(−1)^k f_k = (−1)^6 on {r}");
        assert!(r["splits"].as_u64().unwrap() >= 1);
    }
    assert!(v["fitted_exponents"]["cells"].as_f64().is_some());
    let (code, _, err) = apart(&["scaling", "--motion", "sideways"]);
    assert_eq!(code, 2, "{err}");
    let (code, _, err) = apart(&["scaling", "--motion", "infinitesimal", "--family", "nope"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("unknown family 'nope'"), "{err}");
}

/// The ray method is bounded: beyond `--max-rays` lines it stops early with a one-line error
/// (exit 2) instead of exhausting memory; at 20 lines (40 rays) it answers.
#[test]
fn ray_enumeration_is_bounded() {
    let f = "fixtures/contact/peg_in_hole.json";
    let args = [
        "partition",
        f,
        "--motion",
        "infinitesimal",
        "--method",
        "rays",
    ];
    let (code, out, err) = apart(&[&args[..], &["--max-rays", "19"]].concat());
    assert_eq!(code, 2, "{out}");
    assert!(err.contains("more than 19 lines"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    let (code, v) = json(&[&args[..], &["--max-rays", "20", "--json"]].concat());
    assert_eq!(code, 0);
    assert_eq!(v["rays"], 40);
}
