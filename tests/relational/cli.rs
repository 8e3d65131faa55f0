//! The `andor`, `cone` and `reproduce` subcommands through the binary: JSON
//! contracts and exit codes (0 yes, 1 no, 2 error).

use serde_json::Value;
use std::process::Command;

fn apart(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_apart"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn cone_json_contract() {
    let (code, out, _) = apart(&[
        "cone", "1 0 0", "0 0 1", "0 2 1", "0 -2 1", "0 1 1", "0 -1 1", "0 0 1", "--json",
    ]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["shape"], "POLYGONAL");
    assert_eq!(
        v["point"],
        serde_json::json!([[0, 1, 2], [1, 0, 0], [0, -1, 2]])
    );
    assert_eq!(
        v["tangent"],
        serde_json::json!([[1, 0, 0], [0, -2, 1], [0, 2, 1]])
    );
    // exact rationals are scaled to integers; a closed cone is answered "no"
    let (code, out, _) = apart(&[
        "cone",
        "--json",
        "1/2 0 0",
        "-0.5 0 0",
        "0 1 0",
        "0 -1 0",
        "0 0 3",
        "0 0 -1e-3",
    ]);
    assert_eq!(code, 1);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["shape"], "POINT");
    assert_eq!(v["normals"][0], serde_json::json!([1, 0, 0]));
    let (code, _, err) = apart(&["cone", "1 0 x"]);
    assert_eq!(code, 2);
    assert!(err.contains("normal #1"), "{err}");
}

#[test]
fn andor_json_contract() {
    let (code, out, _) = apart(&["andor", "fixtures/relational/fig3_cap_stick.json", "--json"]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["nodes"], 12);
    assert_eq!(v["hyperarcs"], 15);
    assert_eq!(v["decompositions_analysed"], 17);
    assert_eq!(v["assembly_trees"], "8");
    assert_eq!(v["graph"]["hyperarcs"].as_array().unwrap().len(), 15);
    let (_, out, _) = apart(&[
        "andor",
        "fixtures/relational/fig3_cap_stick.json",
        "--json",
        "--count",
        "--prune",
    ]);
    let p: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(p["assembly_trees"], "8");
    assert!(p["decompositions_analysed"].as_u64().unwrap() < 17);
    assert!(p.get("graph").is_none());
    let (code, out, _) = apart(&["andor", "fixtures/relational/fig6_bolts.json", "--dot"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("digraph andor"));
    // Everything infeasible: no tree, exit 1.
    let dir = std::env::temp_dir().join(format!("apart-andor-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let oracle = dir.join("none.json");
    std::fs::write(&oracle, r#"{"feasibility": {"default": false}}"#).unwrap();
    let (code, out, _) = apart(&[
        "andor",
        "fixtures/relational/fig3_cap_stick.json",
        "--json",
        "--count",
        "--oracle",
        oracle.to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["assembly_trees"], "0");
    assert_eq!(v["decompositions_analysed"], 6);
    // A table naming an unknown part is an error naming the file.
    std::fs::write(
        &oracle,
        r#"{"geometric": {"decompositions": [{"sides": [["cap"], ["lid"]], "feasible": false}]}}"#,
    )
    .unwrap();
    let (code, _, err) = apart(&[
        "andor",
        "fixtures/relational/fig3_cap_stick.json",
        "--oracle",
        oracle.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("none.json") && err.contains("'lid'"), "{err}");
    let (code, _, err) = apart(&["andor", "no/such/file.json"]);
    assert_eq!(code, 2);
    assert!(err.contains("no/such/file.json"), "{err}");
}

#[test]
fn reproduce_contracts() {
    let (code, out, _) = apart(&["reproduce", "fig22", "--json"]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["match"], true);
    assert_eq!(v["final"]["shape"], "POLYGONAL");
    let (code, out, _) = apart(&["reproduce", "table2", "--json", "--quiet"]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows[0]["N"], 2);
    assert_eq!(rows[12]["N"], 30);
    assert_eq!(rows[12]["network"], 4495);
    assert_eq!(rows[12]["balanced"], 119);
    // Table 3 within a small budget: rows beyond it are not run (null) but carry the closed form.
    let (code, out, _) = apart(&[
        "reproduce",
        "table3",
        "--json",
        "--quiet",
        "--budget",
        "5000",
        "--prune",
    ]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows[6]["network"], 127); // N = 8: 2^7 − 1 with pruning
    assert_eq!(rows[6]["one_part"], 247);
    assert!(rows[10]["network"].is_null());
    assert_eq!(rows[10]["closed_form"]["network"], "524287");
}

/// `--prune` assumes monotone predicates: with a table that lists a decomposition as
/// infeasible it would infer that decomposition feasible from a larger one (3 trees instead
/// of 2), so the combination is refused; without `--prune` the table is obeyed.
#[test]
fn prune_refuses_a_table_of_individual_decompositions() {
    let dir = std::env::temp_dir().join(format!("apart-prune-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let model = dir.join("triangle.json");
    std::fs::write(
        &model,
        r#"{"parts":[{"name":"a"},{"name":"b"},{"name":"c"}],"contacts":[
{"name":"ab","parts":["a","b"],"type":"planar","normal":[0,0,1],"back":"a","forward":"b"},
{"name":"bc","parts":["b","c"],"type":"planar","normal":[0,0,1],"back":"b","forward":"c"},
{"name":"ac","parts":["a","c"],"type":"planar","normal":[0,0,1],"back":"a","forward":"c"}]}"#,
    )
    .unwrap();
    let oracle = dir.join("oracle.json");
    std::fs::write(
        &oracle,
        r#"{"geometric":{"default":true,"decompositions":[{"sides":[["c"],["b"]],"feasible":false}]}}"#,
    )
    .unwrap();
    let (m, o) = (model.to_str().unwrap(), oracle.to_str().unwrap());
    let (code, out, _) = apart(&["andor", m, "--oracle", o, "--json"]);
    assert_eq!(code, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["assembly_trees"], "2", "{v}");
    let (code, _, err) = apart(&["andor", m, "--oracle", o, "--prune"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--prune"), "{err}");
    // the generator is bounded: 3 decompositions of the whole, 1 of each pair
    let (code, _, err) = apart(&["andor", m, "--max-decompositions", "5"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("more than 5 decompositions"), "{err}");
    let (code, _, _) = apart(&["andor", m, "--max-decompositions", "6"]);
    assert_eq!(code, 0);
    // oracle tables are read strictly: a misspelled key or a string for a boolean is an error
    for (text, expect) in [
        (
            r#"{"geometric":{"default":"false"}}"#,
            "\"default\" must be true or false",
        ),
        (
            r#"{"geometric":{"decompositon":[]}}"#,
            "unknown field 'decompositon'",
        ),
        (
            r#"{"geometric":{"decompositions":[{"sides":[[1],["b"]],"feasible":false}]}}"#,
            "must be a string",
        ),
    ] {
        std::fs::write(&oracle, text).unwrap();
        let (code, _, err) = apart(&["andor", m, "--oracle", o]);
        assert_eq!(code, 2, "{text}: {err}");
        assert!(err.contains(expect), "{text}: {err}");
    }
}
