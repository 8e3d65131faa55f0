//! Bad relational models: each violation is one error naming the entity.

use apart::io::relational::{
    Entity, EntityKind, ModelError, ModelNumber, ModelProblem as P, parse_model,
};
use apart::relational::ContactKind;
use std::collections::BTreeSet;

fn err(json: &str) -> ModelError {
    parse_model(json).expect_err("should be refused")
}

/// The problem and the entity (`None` for the model as a whole) of a refused model.
fn problem(json: &str) -> (Option<Entity>, P) {
    let e = err(json);
    let p = e.problem().unwrap_or_else(|| panic!("{e}")).clone();
    (e.entity().cloned(), p)
}

fn named(kind: EntityKind, name: &str) -> Option<Entity> {
    Some(Entity::Named {
        kind,
        name: name.into(),
    })
}

fn contact(name: &str) -> Option<Entity> {
    named(EntityKind::Contact, name)
}

fn names(xs: &[&str]) -> BTreeSet<String> {
    xs.iter().map(|x| x.to_string()).collect()
}

const TWO: &str = r#""parts": [{"name": "a"}, {"name": "b"}]"#;

#[test]
#[allow(clippy::useless_format)] // one model below has no placeholder, like its neighbours
fn syntactic_constraints() {
    // A contact with three part-contact relationships.
    let (who, p) = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "cylindrical", "axis": [[0,0,0],[1,0,0]], "parts": ["a", "b"]}}],
        "relationships": [{{"name": "R9", "type": "part-contact", "part": "a", "contact": "C1"}}]}}"#
    ));
    assert!(
        matches!(p, P::DuplicateRelationship { .. }) || who == contact("C1"),
        "{who:?}: {p:?}"
    );
    let (who, p) = problem(&format!(
        r#"{{"parts": [{{"name": "a"}}, {{"name": "b"}}, {{"name": "c"}}], "contacts": [{{"name": "C1", "type": "cylindrical", "axis": [[0,0,0],[1,0,0]], "parts": ["a", "b"]}}],
        "relationships": [{{"name": "R9", "type": "part-contact", "part": "c", "contact": "C1"}}]}}"#
    ));
    assert_eq!(who, contact("C1"));
    assert!(
        matches!(&p, P::PartContactCount { found } if found.len() == 3),
        "{p:?}"
    );
    // A contact with one.
    let (who, p) = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "slot", "axis": [[0,0,0],[1,0,0]]}}],
        "relationships": [{{"name": "R1", "type": "part-contact", "part": "a", "contact": "C1"}}]}}"#
    ));
    assert_eq!(who, contact("C1"));
    assert_eq!(
        p,
        P::PartContactCount {
            found: vec!["R1".into()]
        }
    );
    // A part without any contact.
    let (who, p) = problem(
        r#"{"parts": [{"name": "a"}, {"name": "b"}, {"name": "c"}],
        "contacts": [{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"}]}"#,
    );
    assert_eq!((who, p), (named(EntityKind::Part, "c"), P::NoPartContact));
    // One part alone is an assembly.
    assert!(parse_model(r#"{"parts": [{"name": "a"}]}"#).is_ok());
    // An attachment without an agent, without a target.
    let base = r#""contacts": [{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"}]"#;
    let a1 = named(EntityKind::Attachment, "A1");
    let e = problem(&format!(
        r#"{{{TWO}, {base}, "attachments": [{{"name": "A1", "type": "glue", "targets": ["C1"]}}]}}"#
    ));
    assert_eq!(e, (a1.clone(), P::NoAgent));
    let e = problem(&format!(
        r#"{{{TWO}, {base}, "attachments": [{{"name": "A1", "type": "glue", "agents": ["a"]}}]}}"#
    ));
    assert_eq!(e, (a1, P::NoTarget));
    // A disconnected graph of connections.
    let e = problem(
        r#"{"parts": [{"name": "a"}, {"name": "b"}, {"name": "c"}, {"name": "d"}],
        "contacts": [{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"},
                     {"name": "C2", "type": "planar", "normal": [0,0,1], "back": "c", "forward": "d"}]}"#,
    );
    assert_eq!(
        e,
        (
            None,
            P::NotConnected {
                first: "a".into(),
                missing: vec!["c".into(), "d".into()]
            }
        )
    );
}

#[test]
fn normals_back_forward_and_consistency() {
    let c1 = |p: P| (contact("C1"), p);
    let e = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,0], "back": "a", "forward": "b"}}]}}"#
    ));
    assert_eq!(e, c1(P::ZeroNormal));
    let e = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "a", "parts": ["a", "b"]}}]}}"#
    ));
    assert_eq!(e, c1(P::SameSides));
    // the planar shorthand naming one part twice
    let e = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "a"}}]}}"#
    ));
    assert_eq!(e, c1(P::SelfContact { part: "a".into() }));
    let e = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a"}}]}}"#
    ));
    assert_eq!(e, c1(P::PlanarWithoutSides));
    let e = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "cylindrical", "normal": [0,0,1], "parts": ["a","b"]}}]}}"#
    ));
    assert_eq!(
        e,
        c1(P::AxialWithNormal {
            kind: ContactKind::Cylindrical
        })
    );
    let e = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "cylindrical", "axis": [[0,0,0],[0,0,0]], "parts": ["a","b"]}}]}}"#
    ));
    assert_eq!(e, c1(P::ZeroAxis));
    let (who, p) = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,"x",1], "back": "a", "forward": "b"}}]}}"#
    ));
    assert_eq!(who, contact("C1"));
    assert!(
        matches!(
            p,
            P::Number {
                what: ModelNumber::Normal,
                ..
            }
        ),
        "{p:?}"
    );
    // The redundant lists of Table 1 must agree with the relationships.
    let e = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "R1", "forward": "R2", "part_contact_relationships": ["R1"]}}],
        "relationships": [{{"name": "R1", "type": "part-contact", "part": "a", "contact": "C1"}},
                          {{"name": "R2", "type": "part-contact", "part": "b", "contact": "C1"}}]}}"#
    ));
    assert_eq!(
        e,
        c1(P::ListMismatch {
            attribute: "part_contact_relationships",
            given: names(&["R1"]),
            derived: names(&["R1", "R2"])
        })
    );
    // back names a relationship of another contact.
    let e = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "R3", "forward": "R2"}},
                                 {{"name": "C2", "type": "cylindrical", "axis": [[0,0,0],[0,0,1]], "parts": ["a", "b"]}}],
        "relationships": [{{"name": "R1", "type": "part-contact", "part": "a", "contact": "C1"}},
                          {{"name": "R2", "type": "part-contact", "part": "b", "contact": "C1"}},
                          {{"name": "R3", "type": "target-attachment", "attachment": "A1", "target": "C1"}}],
        "attachments": [{{"name": "A1", "type": "clip", "agents": ["a"]}}]}}"#
    ));
    assert_eq!(
        e,
        c1(P::SideNotOwnRelationship {
            role: "back",
            name: "R3".into()
        })
    );
}

#[test]
fn names_types_and_references() {
    let used_by_part = P::NameUsed {
        by: EntityKind::Part,
    };
    let e = problem(r#"{"parts": [{"name": "a"}, {"name": "a"}]}"#);
    assert_eq!(e, (named(EntityKind::Part, "a"), used_by_part.clone()));
    let e = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "a", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"}}]}}"#
    ));
    assert_eq!(e, (contact("a"), used_by_part));
    let e = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "glued", "parts": ["a","b"]}}]}}"#
    ));
    assert_eq!(
        e,
        (
            contact("C1"),
            P::UnknownContactType {
                found: "glued".into()
            }
        )
    );
    let (who, p) = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b", "colour": 1}}]}}"#
    ));
    assert_eq!(who, contact("C1"));
    assert!(
        matches!(&p, P::UnknownField { field, .. } if field == "colour"),
        "{p:?}"
    );
    let (_, p) = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"}}],
        "attachments": [{{"name": "A1", "type": "screw", "targets": ["C9"], "agents": ["a"]}}]}}"#
    ));
    assert_eq!(
        p,
        P::Undefined {
            field: "target",
            name: "C9".into()
        }
    );
    let (_, p) = problem(&format!(
        r#"{{{TWO}, "contacts": [{{"name": "C1", "type": "planar", "normal": [0,0,1], "back": "a", "forward": "b"}}],
        "attachments": [{{"name": "A1", "type": "screw", "targets": ["a"], "agents": ["a"]}}]}}"#
    ));
    assert!(
        matches!(
            &p,
            P::WrongKind { field: "target", found: EntityKind::Part, name, expected: [EntityKind::Contact] }
                if name == "a"
        ),
        "{p:?}"
    );
    assert!(matches!(err("[1, 2"), ModelError::Json(_)));
    assert_eq!(problem(r#"{"parts": []}"#), (None, P::NoParts));
    let e = problem(
        r#"{"parts": [{"name": "a", "location": [[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]}]}"#,
    );
    assert_eq!(e, (named(EntityKind::Part, "a"), P::LocationNotOrthonormal));
    // Exact rational rotations are rigid motions.
    assert!(
        parse_model(
            r#"{"parts": [{"name": "a", "shape": {"polygon": [[0,0],[1,0],[0,1]]},
        "location": [["3/5","-4/5",0,1],["4/5","3/5",0,0],[0,0,1,0],[0,0,0,1]]}]}"#
        )
        .is_ok()
    );
}
