//! Bad relational models: each violation is one error naming the entity.

use apart::relational::parse_model;

fn err(json: &str) -> String {
    parse_model(json)
        .expect_err("should be refused")
        .to_string()
}

const TWO: &str = r#""parts": [{"name": "a"}, {"name": "b"}]"#;

#[test]
#[allow(clippy::useless_format)] // one model below has no placeholder, like its neighbours
fn syntactic_constraints() {
    // A contact with three part-contact relationships.
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "cylindrical", "axis": [[0,0,0],[1,0,0]], "parts": ["a", "b"]}}],
        "relationships": [{{"name": "R9", "type": "part-contact", "part": "a", "contact": "C1"}}]}}"#
    ));
    assert!(
        e.contains("duplicates relationship") || e.contains("contact 'C1'"),
        "{e}"
    );
    let e = err(&format!(
        r#"{{"parts": [{{"name": "a"}}, {{"name": "b"}}, {{"name": "c"}}], "contacts": [{{"name": "C1", "type": "cylindrical", "axis": [[0,0,0],[1,0,0]], "parts": ["a", "b"]}}],
        "relationships": [{{"name": "R9", "type": "part-contact", "part": "c", "contact": "C1"}}]}}"#
    ));
    assert!(
        e.starts_with("contact 'C1': has 3 part-contact relationships"),
        "{e}"
    );
    // A contact with one.
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "slot", "axis": [[0,0,0],[1,0,0]]}}],
        "relationships": [{{"name": "R1", "type": "part-contact", "part": "a", "contact": "C1"}}]}}"#
    ));
    assert!(
        e.starts_with("contact 'C1': has 1 part-contact relationships (R1)"),
        "{e}"
    );
    // A part without any contact.
    let e = err(r#"{"parts": [{"name": "a"}, {"name": "b"}, {"name": "c"}],
        "contacts": [{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"}]}"#);
    assert!(
        e.starts_with("part 'c': has no part-contact relationship"),
        "{e}"
    );
    // One part alone is an assembly.
    assert!(parse_model(r#"{"parts": [{"name": "a"}]}"#).is_ok());
    // An attachment without an agent, without a target.
    let base = r#""contacts": [{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"}]"#;
    let e = err(&format!(
        r#"{{{TWO}, {base}, "attachments": [{{"name": "A1", "type": "glue", "targets": ["C1"]}}]}}"#
    ));
    assert!(
        e.starts_with("attachment 'A1': has no agent-attachment"),
        "{e}"
    );
    let e = err(&format!(
        r#"{{{TWO}, {base}, "attachments": [{{"name": "A1", "type": "glue", "agents": ["a"]}}]}}"#
    ));
    assert!(
        e.starts_with("attachment 'A1': has no target-attachment"),
        "{e}"
    );
    // A disconnected graph of connections.
    let e = err(
        r#"{"parts": [{"name": "a"}, {"name": "b"}, {"name": "c"}, {"name": "d"}],
        "contacts": [{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"},
                     {"name": "C2", "type": "planar", "normal": [0,0,1], "back": "c", "forward": "d"}]}"#,
    );
    assert!(e.contains("not connected") && e.contains("'c'"), "{e}");
}

#[test]
fn normals_back_forward_and_consistency() {
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,0], "back": "a", "forward": "b"}}]}}"#
    ));
    assert_eq!(e, "contact 'C1': the normal is the zero vector");
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "a", "parts": ["a", "b"]}}]}}"#
    ));
    assert!(e.starts_with("contact 'C1': 'back' and 'forward'"), "{e}");
    // the planar shorthand naming one part twice
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "a"}}]}}"#
    ));
    assert_eq!(
        e,
        "contact 'C1': a contact joins two different parts, not 'a' with itself"
    );
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a"}}]}}"#
    ));
    assert!(e.contains("needs 'back' and 'forward'"), "{e}");
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "cylindrical", "normal": [0,0,1], "parts": ["a","b"]}}]}}"#
    ));
    assert!(
        e.starts_with("contact 'C1': a cylindrical contact has an 'axis'"),
        "{e}"
    );
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "cylindrical", "axis": [[0,0,0],[0,0,0]], "parts": ["a","b"]}}]}}"#
    ));
    assert!(e.contains("axis direction is the zero vector"), "{e}");
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,"x",1], "back": "a", "forward": "b"}}]}}"#
    ));
    assert!(e.starts_with("contact 'C1': 'normal'"), "{e}");
    // The redundant lists of Table 1 must agree with the relationships.
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "R1", "forward": "R2", "part_contact_relationships": ["R1"]}}],
        "relationships": [{{"name": "R1", "type": "part-contact", "part": "a", "contact": "C1"}},
                          {{"name": "R2", "type": "part-contact", "part": "b", "contact": "C1"}}]}}"#
    ));
    assert!(e.starts_with("contact 'C1': 'part_contact_relationships' lists (R1) but the relationships give (R1, R2)"), "{e}");
    // back names a relationship of another contact.
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "R3", "forward": "R2"}},
                                 {{"name": "C2", "type": "cylindrical", "axis": [[0,0,0],[0,0,1]], "parts": ["a", "b"]}}],
        "relationships": [{{"name": "R1", "type": "part-contact", "part": "a", "contact": "C1"}},
                          {{"name": "R2", "type": "part-contact", "part": "b", "contact": "C1"}},
                          {{"name": "R3", "type": "target-attachment", "attachment": "A1", "target": "C1"}}],
        "attachments": [{{"name": "A1", "type": "clip", "agents": ["a"]}}]}}"#
    ));
    assert!(
        e.starts_with("contact 'C1': 'back' names relationship 'R3'"),
        "{e}"
    );
}

#[test]
fn names_types_and_references() {
    let e = err(r#"{"parts": [{"name": "a"}, {"name": "a"}]}"#);
    assert_eq!(e, "part 'a': name already used by a part");
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "a", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"}}]}}"#
    ));
    assert_eq!(e, "contact 'a': name already used by a part");
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "glued", "parts": ["a","b"]}}]}}"#
    ));
    assert!(
        e.starts_with("contact 'C1': unknown contact type 'glued'"),
        "{e}"
    );
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b", "colour": 1}}]}}"#
    ));
    assert!(e.starts_with("contact 'C1': unknown field 'colour'"), "{e}");
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"}}],
        "attachments": [{{"name": "A1", "type": "screw", "targets": ["C9"], "agents": ["a"]}}]}}"#
    ));
    assert!(
        e.contains("'target' names 'C9', which is not defined"),
        "{e}"
    );
    let e = err(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"}}],
        "attachments": [{{"name": "A1", "type": "screw", "targets": ["a"], "agents": ["a"]}}]}}"#
    ));
    assert!(
        e.contains("'target' names part 'a', expected a contact"),
        "{e}"
    );
    assert!(err("[1, 2").starts_with("not valid JSON"));
    assert_eq!(err(r#"{"parts": []}"#), "the model has no parts");
    let e =
        err(r#"{"parts": [{"name": "a", "location": [[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]}]}"#);
    assert!(e.contains("not a rigid motion"), "{e}");
    // Exact rational rotations are rigid motions.
    assert!(
        parse_model(
            r#"{"parts": [{"name": "a", "shape": {"polygon": [[0,0],[1,0],[0,1]]},
        "location": [["3/5","-4/5",0,1],["4/5","3/5",0,0],[0,0,1,0],[0,0,0,1]]}]}"#
        )
        .is_ok()
    );
}
