//! The JSON format of the relational model, and its validation.
//!
//! ```json
//! {
//!   "name": "Figure 3",
//!   "parts": [{"name": "cap"}, {"name": "stick"}],
//!   "contacts": [{"name": "C1", "type": "planar", "normal": [0, 1, 0],
//!                 "back": "R1", "forward": "R2"}],
//!   "attachments": [],
//!   "relationships": [
//!     {"name": "R1", "type": "part-contact", "part": "cap", "contact": "C1"},
//!     {"name": "R2", "type": "part-contact", "part": "stick", "contact": "C1"}]
//! }
//! ```
//!
//! Entities: `parts` (`name`, optional `shape` — `{"polygon": [[x, y], …]}` or
//! `{"description": "…"}` — and optional `location`, a 4×4 rigid homogeneous
//! matrix); `contacts` (`type` one of `planar`, `cylindrical`, `slot` (alias
//! `polyhedral-shaft`), `threaded-cylindrical` (alias `threaded`); planar:
//! `normal` pointing from the back part to the forward part, `back`,
//! `forward`; the others: `axis` as `[point, direction]` or
//! `{"point": …, "direction": …}`, threaded ones an optional `pitch`);
//! `attachments` (`type` one of `clip`, `pressure`, `screw`, `glue`);
//! `relationships` (`part-contact` with `part`, `contact`; `target-attachment`
//! with `attachment`, `target`; `agent-attachment` with `attachment`, `agent`
//! (a part or a contact); `blocking-part-attachment` with `attachment`,
//! `blocking_part`). Numbers are exact (integers, `"p/q"`, decimals).
//!
//! Shorthand, expanded into relationships named `X/…`: a contact's
//! `"parts": [p, q]` (for a planar contact, or `back`/`forward` naming parts
//! when `parts` is absent); an attachment's `targets`, `agents`, `blocked_by`.
//! `back`/`forward` may name a part-contact relationship of the contact (the
//! formal definition) or its part (as Table 1 writes them).
//!
//! The paper's redundant attribute lists (`part_contact_relationships`,
//! `target_attachment_relationships`, `agent_attachment_relationships`,
//! `blocking_part_attachment_relationships`) may be given on entities; each must
//! then be exactly the set the relationships define (the consistency constraint).
//!
//! Syntactic constraints checked (Section 3): every contact has exactly two
//! part-contact relationships, to two different parts; every part has at least
//! one unless the assembly has one part; every attachment has at least one
//! target-attachment and one agent-attachment relationship; `back` and `forward`
//! are the contact's two part-contact relationships; normals and axis
//! directions are nonzero; the graph of connections is connected. Each
//! violation is a [`ModelError`] naming the entity (names quoted, escaped and truncated).
//! A leading UTF-8 byte-order mark is skipped; numbers have at most
//! [`crate::exact::max_digits`] digits, and the placed polygons a common grid within
//! [`crate::exact::max_grid_bits`].

pub use super::error::ModelError;
use super::error::{Entity, ModelNumber, ModelProblem as P};
use super::model::*;
use crate::cone::primitive_rational;
use crate::exact::text::quote_with;
use crate::io::json::{check_grid, json_kind, number_from_json};
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use serde_json::{Map, Value};
use std::collections::{BTreeSet, HashMap};

use super::error::EntityKind as Kind;

/// User text in the relational modules' messages: single-quoted, escaped and truncated
/// ([`quote_with`]).
pub(crate) fn q(text: &str) -> String {
    quote_with(text, '\'')
}

fn ent(kind: Kind, name: &str) -> Entity {
    Entity::named(kind, name)
}

fn numbered(kind: Kind, index: usize) -> Entity {
    Entity::Numbered { kind, index }
}

fn object<'a>(v: &'a Value, who: &Entity) -> Result<&'a Map<String, Value>, ModelError> {
    v.as_object().ok_or_else(|| {
        ModelError::at(
            who.clone(),
            P::NotAnObject {
                found: json_kind(v),
            },
        )
    })
}

/// An entry of one of the model's named lists: its object and its name, with the entity it
/// is (for messages) and its keys checked — in this order, so that the first problem of an
/// entry is the one reported.
fn named<'a>(
    v: &'a Value,
    kind: Kind,
    index: usize,
    keys: &'static [&'static str],
) -> Result<(&'a Map<String, Value>, String, Entity), ModelError> {
    let o = object(v, &numbered(kind, index))?;
    let name = string(o, "name", &numbered(kind, index))?
        .ok_or_else(|| ModelError::at(numbered(kind, index), P::MissingName))?;
    let who = ent(kind, &name);
    check_keys(o, keys, &who)?;
    Ok((o, name, who))
}

fn check_keys(
    o: &Map<String, Value>,
    allowed: &'static [&'static str],
    who: &Entity,
) -> Result<(), ModelError> {
    for k in o.keys() {
        if !allowed.contains(&k.as_str()) {
            return Err(ModelError::at(
                who.clone(),
                P::UnknownField {
                    field: k.clone(),
                    allowed,
                },
            ));
        }
    }
    Ok(())
}

fn string(
    o: &Map<String, Value>,
    key: &'static str,
    who: &Entity,
) -> Result<Option<String>, ModelError> {
    match o.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(Value::String(s)) => Ok(Some(s.clone())),
        Some(v) => Err(ModelError::at(
            who.clone(),
            P::NotAString {
                key,
                found: json_kind(v),
            },
        )),
    }
}

fn strings(
    o: &Map<String, Value>,
    key: &'static str,
    who: &Entity,
) -> Result<Option<Vec<String>>, ModelError> {
    let not_names = |v: &Value| {
        ModelError::at(
            who.clone(),
            P::NotANameList {
                key,
                found: json_kind(v),
            },
        )
    };
    match o.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(Value::Array(a)) => a
            .iter()
            .map(|v| match v {
                Value::String(s) => Ok(s.clone()),
                _ => Err(not_names(v)),
            })
            .collect::<Result<Vec<_>, _>>()
            .map(Some),
        Some(v) => Err(not_names(v)),
    }
}

fn number(v: &Value, who: &Entity, what: ModelNumber) -> Result<BigRational, ModelError> {
    number_from_json(v).map_err(|source| ModelError::at(who.clone(), P::Number { what, source }))
}

fn vec3(v: &Value, who: &Entity, what: ModelNumber) -> Result<[BigRational; 3], ModelError> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 3)
        .ok_or_else(|| ModelError::at(who.clone(), P::NotAVector3 { what }))?;
    Ok([
        number(&a[0], who, what)?,
        number(&a[1], who, what)?,
        number(&a[2], who, what)?,
    ])
}

fn entries<'a>(root: &'a Map<String, Value>, key: &'static str) -> Result<&'a [Value], ModelError> {
    match root.get(key) {
        None | Some(Value::Null) => Ok(&[]),
        Some(Value::Array(a)) => Ok(a),
        Some(v) => Err(ModelError::top(P::NotAList {
            key,
            found: json_kind(v),
        })),
    }
}

/// An optional list of names (the redundant attribute lists).
type NameList = Option<Vec<String>>;

struct RawRel {
    name: String,
    kind: String,
    fields: HashMap<&'static str, String>,
}

/// Reads and validates a relational model from JSON text.
pub fn parse_model(text: &str) -> Result<Model, ModelError> {
    let v: Value = serde_json::from_str(crate::exact::text::strip_bom(text))?;
    model_from_json(&v)
}

/// Reads and validates a relational model from a JSON value.
pub fn model_from_json(v: &Value) -> Result<Model, ModelError> {
    let root = object(v, &Entity::Model)?;
    check_keys(
        root,
        &[
            "name",
            "comment",
            "parts",
            "contacts",
            "attachments",
            "relationships",
        ],
        &Entity::Model,
    )?;
    let name = string(root, "name", &Entity::Model)?;
    let mut names: HashMap<String, (Kind, usize)> = HashMap::new();
    let mut register = |n: &str, k: Kind, i: usize| -> Result<(), ModelError> {
        if n.is_empty() {
            return Err(ModelError::at(numbered(k, i), P::EmptyName));
        }
        if let Some((k0, _)) = names.get(n) {
            return Err(ModelError::at(ent(k, n), P::NameUsed { by: *k0 }));
        }
        names.insert(n.to_string(), (k, i));
        Ok(())
    };

    // Parts.
    let mut parts = Vec::new();
    let mut part_lists: Vec<[NameList; 2]> = Vec::new();
    for (i, pv) in entries(root, "parts")?.iter().enumerate() {
        let (o, pname, who) = named(
            pv,
            Kind::Part,
            i,
            &[
                "name",
                "shape",
                "location",
                "part_contact_relationships",
                "agent_attachment_relationships",
            ],
        )?;
        register(&pname, Kind::Part, i)?;
        let shape = match o.get("shape") {
            None | Some(Value::Null) => None,
            Some(s) => Some(parse_shape(s, &pname)?),
        };
        let location = match o.get("location") {
            None | Some(Value::Null) => None,
            Some(l) => Some(parse_location(l, &pname)?),
        };
        part_lists.push([
            strings(o, "part_contact_relationships", &who)?,
            strings(o, "agent_attachment_relationships", &who)?,
        ]);
        parts.push(Part {
            name: pname,
            shape,
            location,
        });
    }
    if parts.is_empty() {
        return Err(ModelError::top(P::NoParts));
    }

    // Contacts (geometry read now, relationships resolved later).
    struct RawContact {
        name: String,
        kind: ContactKind,
        normal: Option<[BigRational; 3]>,
        back: Option<String>,
        forward: Option<String>,
        axis: Option<([BigRational; 3], [BigRational; 3])>,
        pitch: Option<BigRational>,
        lists: [Option<Vec<String>>; 3],
    }
    let mut raw_contacts = Vec::new();
    let mut relationships: Vec<RawRel> = Vec::new();
    for (i, cv) in entries(root, "contacts")?.iter().enumerate() {
        let (o, cname, who) = named(
            cv,
            Kind::Contact,
            i,
            &[
                "name",
                "type",
                "normal",
                "back",
                "forward",
                "axis",
                "pitch",
                "parts",
                "part_contact_relationships",
                "target_attachment_relationships",
                "agent_attachment_relationships",
            ],
        )?;
        register(&cname, Kind::Contact, i)?;
        let t =
            string(o, "type", &who)?.ok_or_else(|| ModelError::at(who.clone(), P::MissingType))?;
        let kind = match t.as_str() {
            "planar" => ContactKind::Planar,
            "cylindrical" => ContactKind::Cylindrical,
            "slot" | "polyhedral-shaft" => ContactKind::Slot,
            "threaded-cylindrical" | "threaded" => ContactKind::ThreadedCylindrical,
            other => {
                return Err(ModelError::at(
                    who.clone(),
                    P::UnknownContactType {
                        found: other.to_string(),
                    },
                ));
            }
        };
        let normal = match o.get("normal") {
            None | Some(Value::Null) => None,
            Some(n) => Some(vec3(n, &who, ModelNumber::Normal)?),
        };
        let axis = match o.get("axis") {
            None | Some(Value::Null) => None,
            Some(Value::Array(a)) if a.len() == 2 => Some((
                vec3(&a[0], &who, ModelNumber::AxisPoint)?,
                vec3(&a[1], &who, ModelNumber::AxisDirection)?,
            )),
            Some(Value::Object(a)) => {
                check_keys(
                    a,
                    &["point", "direction"],
                    &Entity::Axis {
                        contact: cname.clone(),
                    },
                )?;
                let missing = |key| ModelError::at(who.clone(), P::AxisMissing { key });
                let p = a.get("point").ok_or_else(|| missing("point"))?;
                let d = a.get("direction").ok_or_else(|| missing("direction"))?;
                Some((
                    vec3(p, &who, ModelNumber::AxisPoint)?,
                    vec3(d, &who, ModelNumber::AxisDirection)?,
                ))
            }
            Some(_) => {
                return Err(ModelError::at(who.clone(), P::AxisShape));
            }
        };
        let pitch = match o.get("pitch") {
            None | Some(Value::Null) => None,
            Some(p) => Some(number(p, &who, ModelNumber::Pitch)?),
        };
        let back = string(o, "back", &who)?;
        let forward = string(o, "forward", &who)?;
        match kind {
            ContactKind::Planar => {
                if axis.is_some() || pitch.is_some() {
                    return Err(ModelError::at(who.clone(), P::PlanarWithAxis));
                }
                let n = normal
                    .as_ref()
                    .ok_or_else(|| ModelError::at(who.clone(), P::PlanarWithoutNormal))?;
                if n.iter().all(|x| x.is_zero()) {
                    return Err(ModelError::at(who.clone(), P::ZeroNormal));
                }
                if back.is_none() || forward.is_none() {
                    return Err(ModelError::at(who.clone(), P::PlanarWithoutSides));
                }
            }
            _ => {
                if normal.is_some() || back.is_some() || forward.is_some() {
                    return Err(ModelError::at(who.clone(), P::AxialWithNormal { kind }));
                }
                let (_, d) = axis
                    .as_ref()
                    .ok_or_else(|| ModelError::at(who.clone(), P::AxialWithoutAxis { kind }))?;
                if d.iter().all(|x| x.is_zero()) {
                    return Err(ModelError::at(who.clone(), P::ZeroAxis));
                }
                if pitch.is_some() && kind != ContactKind::ThreadedCylindrical {
                    return Err(ModelError::at(who.clone(), P::PitchNotThreaded));
                }
                if pitch.as_ref().is_some_and(|p| p.is_zero()) {
                    return Err(ModelError::at(who.clone(), P::ZeroPitch));
                }
            }
        }
        // Shorthand part-contact relationships.
        let short_parts = match strings(o, "parts", &who)? {
            Some(ps) => Some(ps),
            None if kind == ContactKind::Planar => {
                let b = back.clone().unwrap_or_default();
                let f = forward.clone().unwrap_or_default();
                let is_part = |n: &str| parts.iter().any(|p| p.name == n);
                if is_part(&b) && is_part(&f) {
                    Some(vec![b, f])
                } else {
                    None
                }
            }
            None => None,
        };
        if let Some(ps) = short_parts {
            if ps.len() == 2 && ps[0] == ps[1] {
                return Err(ModelError::at(
                    who.clone(),
                    P::SelfContact {
                        part: ps[0].clone(),
                    },
                ));
            }
            for p in ps {
                relationships.push(RawRel {
                    name: format!("{cname}/{p}"),
                    kind: "part-contact".into(),
                    fields: HashMap::from([("part", p), ("contact", cname.clone())]),
                });
            }
        }
        raw_contacts.push(RawContact {
            name: cname,
            kind,
            normal,
            back,
            forward,
            axis,
            pitch,
            lists: [
                strings(o, "part_contact_relationships", &who)?,
                strings(o, "target_attachment_relationships", &who)?,
                strings(o, "agent_attachment_relationships", &who)?,
            ],
        });
    }

    // Attachments.
    let mut raw_attachments: Vec<(String, AttachmentKind, [NameList; 3])> = Vec::new();
    for (i, av) in entries(root, "attachments")?.iter().enumerate() {
        let (o, aname, who) = named(
            av,
            Kind::Attachment,
            i,
            &[
                "name",
                "type",
                "targets",
                "agents",
                "blocked_by",
                "target_attachment_relationships",
                "agent_attachment_relationships",
                "blocking_part_attachment_relationships",
            ],
        )?;
        register(&aname, Kind::Attachment, i)?;
        let t =
            string(o, "type", &who)?.ok_or_else(|| ModelError::at(who.clone(), P::MissingType))?;
        let kind = match t.as_str() {
            "clip" => AttachmentKind::Clip,
            "pressure" | "pressure-fit" => AttachmentKind::Pressure,
            "screw" => AttachmentKind::Screw,
            "glue" => AttachmentKind::Glue,
            other => {
                return Err(ModelError::at(
                    who.clone(),
                    P::UnknownAttachmentType {
                        found: other.to_string(),
                    },
                ));
            }
        };
        for (key, rkind, field, tag) in [
            ("targets", "target-attachment", "target", "target"),
            ("agents", "agent-attachment", "agent", "agent"),
            (
                "blocked_by",
                "blocking-part-attachment",
                "blocking_part",
                "blocked-by",
            ),
        ] {
            for x in strings(o, key, &who)?.unwrap_or_default() {
                relationships.push(RawRel {
                    name: format!("{aname}/{tag}/{x}"),
                    kind: rkind.into(),
                    fields: HashMap::from([("attachment", aname.clone()), (field, x)]),
                });
            }
        }
        raw_attachments.push((
            aname,
            kind,
            [
                strings(o, "target_attachment_relationships", &who)?,
                strings(o, "agent_attachment_relationships", &who)?,
                strings(o, "blocking_part_attachment_relationships", &who)?,
            ],
        ));
    }

    // Explicit relationships.
    let mut explicit = Vec::new();
    for (i, rv) in entries(root, "relationships")?.iter().enumerate() {
        let (o, rname, who) = named(
            rv,
            Kind::Relationship,
            i,
            &[
                "name",
                "type",
                "part",
                "contact",
                "attachment",
                "target",
                "agent",
                "blocking_part",
            ],
        )?;
        let t =
            string(o, "type", &who)?.ok_or_else(|| ModelError::at(who.clone(), P::MissingType))?;
        let mut fields = HashMap::new();
        for f in [
            "part",
            "contact",
            "attachment",
            "target",
            "agent",
            "blocking_part",
        ] {
            if let Some(s) = string(o, f, &who)? {
                fields.insert(f, s);
            }
        }
        explicit.push(RawRel {
            name: rname,
            kind: t,
            fields,
        });
    }
    let mut all_rels = explicit;
    all_rels.extend(relationships);
    for (i, r) in all_rels.iter().enumerate() {
        register(&r.name, Kind::Relationship, i)?;
    }

    // Resolve relationships.
    let lookup = |n: &str,
                  want: &'static [Kind],
                  who: &Entity,
                  field: &'static str|
     -> Result<(Kind, usize), ModelError> {
        match names.get(n) {
            Some(&(k, i)) if want.contains(&k) => Ok((k, i)),
            Some(&(k, _)) => Err(ModelError::at(
                who.clone(),
                P::WrongKind {
                    field,
                    found: k,
                    name: n.to_string(),
                    expected: want,
                },
            )),
            None => Err(ModelError::at(
                who.clone(),
                P::Undefined {
                    field,
                    name: n.to_string(),
                },
            )),
        }
    };
    let mut rels = Vec::with_capacity(all_rels.len());
    for r in &all_rels {
        let who = ent(Kind::Relationship, &r.name);
        let need = |f: &'static str| -> Result<&String, ModelError> {
            r.fields.get(f).ok_or_else(|| {
                ModelError::at(
                    who.clone(),
                    P::RelationshipNeeds {
                        kind: r.kind.clone(),
                        field: f,
                    },
                )
            })
        };
        let (kind, used): (RelationshipKind, &[&str]) = match r.kind.as_str() {
            "part-contact" => (
                RelationshipKind::PartContact {
                    part: lookup(need("part")?, &[Kind::Part], &who, "part")?.1,
                    contact: lookup(need("contact")?, &[Kind::Contact], &who, "contact")?.1,
                },
                &["part", "contact"],
            ),
            "target-attachment" => (
                RelationshipKind::TargetAttachment {
                    attachment: lookup(
                        need("attachment")?,
                        &[Kind::Attachment],
                        &who,
                        "attachment",
                    )?
                    .1,
                    target: lookup(need("target")?, &[Kind::Contact], &who, "target")?.1,
                },
                &["attachment", "target"],
            ),
            "agent-attachment" => {
                let (k, i) = lookup(need("agent")?, &[Kind::Part, Kind::Contact], &who, "agent")?;
                (
                    RelationshipKind::AgentAttachment {
                        attachment: lookup(
                            need("attachment")?,
                            &[Kind::Attachment],
                            &who,
                            "attachment",
                        )?
                        .1,
                        agent: if k == Kind::Part {
                            Agent::Part(i)
                        } else {
                            Agent::Contact(i)
                        },
                    },
                    &["attachment", "agent"],
                )
            }
            "blocking-part-attachment" => (
                RelationshipKind::BlockingPartAttachment {
                    attachment: lookup(
                        need("attachment")?,
                        &[Kind::Attachment],
                        &who,
                        "attachment",
                    )?
                    .1,
                    part: lookup(need("blocking_part")?, &[Kind::Part], &who, "blocking_part")?.1,
                },
                &["attachment", "blocking_part"],
            ),
            other => {
                return Err(ModelError::at(
                    who.clone(),
                    P::UnknownRelationshipType {
                        found: other.to_string(),
                    },
                ));
            }
        };
        for f in r.fields.keys() {
            if !used.contains(f) {
                return Err(ModelError::at(
                    who.clone(),
                    P::RelationshipHasNo {
                        kind: r.kind.clone(),
                        field: f,
                    },
                ));
            }
        }
        if let Some(j) = rels.iter().position(|x: &Relationship| x.kind == kind) {
            return Err(ModelError::at(
                who.clone(),
                P::DuplicateRelationship {
                    of: rels[j].name.clone(),
                },
            ));
        }
        rels.push(Relationship {
            name: r.name.clone(),
            kind,
        });
    }

    // Contacts: exactly two part-contact relationships to two different parts.
    let mut contacts = Vec::with_capacity(raw_contacts.len());
    for (ci, rc) in raw_contacts.iter().enumerate() {
        let who = ent(Kind::Contact, &rc.name);
        let pcs: Vec<usize> = (0..rels.len())
            .filter(|&r| matches!(rels[r].kind, RelationshipKind::PartContact { contact, .. } if contact == ci))
            .collect();
        if pcs.len() != 2 {
            return Err(ModelError::at(
                who.clone(),
                P::PartContactCount {
                    found: pcs.iter().map(|&r| rels[r].name.clone()).collect(),
                },
            ));
        }
        let part_of = |r: usize| match rels[r].kind {
            RelationshipKind::PartContact { part, .. } => part,
            _ => unreachable!("filtered part-contact"),
        };
        let (p0, p1) = (part_of(pcs[0]), part_of(pcs[1]));
        if p0 == p1 {
            return Err(ModelError::at(
                who.clone(),
                P::SamePart {
                    part: parts[p0].name.clone(),
                },
            ));
        }
        let (relationships, geometry) = match rc.kind {
            ContactKind::Planar => {
                let resolve =
                    |n: &str, role: &'static str| -> Result<usize, ModelError> {
                        let name = || n.to_string();
                        if let Some(&(Kind::Relationship, r)) = names.get(n) {
                            if pcs.contains(&r) {
                                return Ok(r);
                            }
                            return Err(ModelError::at(
                                who.clone(),
                                P::SideNotOwnRelationship { role, name: name() },
                            ));
                        }
                        if let Some(&(Kind::Part, p)) = names.get(n) {
                            return pcs.iter().copied().find(|&r| part_of(r) == p).ok_or_else(
                                || {
                                    ModelError::at(
                                        who.clone(),
                                        P::SideNotOwnPart { role, name: name() },
                                    )
                                },
                            );
                        }
                        Err(ModelError::at(
                            who.clone(),
                            P::SideUnknown { role, name: name() },
                        ))
                    };
                let back = resolve(rc.back.as_deref().unwrap_or(""), "back")?;
                let forward = resolve(rc.forward.as_deref().unwrap_or(""), "forward")?;
                if back == forward {
                    return Err(ModelError::at(who.clone(), P::SameSides));
                }
                let normal = rc.normal.clone().expect("checked above");
                let normal_int = primitive_rational(&normal);
                (
                    [back, forward],
                    ContactGeometry::Planar {
                        normal,
                        normal_int,
                        back,
                        forward,
                    },
                )
            }
            _ => {
                let (point, direction) = rc.axis.clone().expect("checked above");
                let mut d = primitive_rational(&direction);
                if d.iter()
                    .find(|x| !x.is_zero())
                    .is_some_and(|x| x.is_negative())
                {
                    d = d.map(|x| -x);
                }
                let dq = d.clone().map(BigRational::from_integer);
                let moment = [
                    &point[1] * &dq[2] - &point[2] * &dq[1],
                    &point[2] * &dq[0] - &point[0] * &dq[2],
                    &point[0] * &dq[1] - &point[1] * &dq[0],
                ];
                (
                    [pcs[0], pcs[1]],
                    ContactGeometry::Axial {
                        point,
                        direction,
                        direction_int: d,
                        moment,
                        pitch: rc.pitch.clone(),
                    },
                )
            }
        };
        contacts.push(Contact {
            name: rc.name.clone(),
            kind: rc.kind,
            parts: [part_of(relationships[0]), part_of(relationships[1])],
            relationships,
            geometry,
        });
    }

    // Attachments: at least one target and one agent.
    let mut attachments = Vec::with_capacity(raw_attachments.len());
    for (ai, (aname, kind, _)) in raw_attachments.iter().enumerate() {
        let who = ent(Kind::Attachment, aname);
        let mut targets = Vec::new();
        let mut agents = Vec::new();
        let mut blocking = Vec::new();
        for r in &rels {
            match r.kind {
                RelationshipKind::TargetAttachment { attachment, target } if attachment == ai => {
                    targets.push(target)
                }
                RelationshipKind::AgentAttachment { attachment, agent } if attachment == ai => {
                    agents.push(agent)
                }
                RelationshipKind::BlockingPartAttachment { attachment, part }
                    if attachment == ai =>
                {
                    blocking.push(part)
                }
                _ => {}
            }
        }
        if targets.is_empty() {
            return Err(ModelError::at(who.clone(), P::NoTarget));
        }
        if agents.is_empty() {
            return Err(ModelError::at(who.clone(), P::NoAgent));
        }
        attachments.push(Attachment {
            name: aname.clone(),
            kind: *kind,
            targets,
            agents,
            blocking,
        });
    }

    // Parts: at least one part-contact relationship unless the assembly has one part.
    let mut part_contacts = vec![Vec::new(); parts.len()];
    for (ci, c) in contacts.iter().enumerate() {
        part_contacts[c.parts[0]].push(ci);
        part_contacts[c.parts[1]].push(ci);
    }
    if parts.len() > 1 {
        for (p, pcs) in part_contacts.iter().enumerate() {
            if pcs.is_empty() {
                return Err(ModelError::at(
                    ent(Kind::Part, &parts[p].name),
                    P::NoPartContact,
                ));
            }
        }
    }
    let mut contact_attachments = vec![Vec::new(); contacts.len()];
    for (ai, a) in attachments.iter().enumerate() {
        for &t in &a.targets {
            if !contact_attachments[t].contains(&ai) {
                contact_attachments[t].push(ai);
            }
        }
    }

    // The redundant attribute lists must agree with the relationships (consistency).
    let rel_set = |pred: &dyn Fn(&RelationshipKind) -> bool| -> BTreeSet<String> {
        rels.iter()
            .filter(|r| pred(&r.kind))
            .map(|r| r.name.clone())
            .collect()
    };
    let check_list = |who: Entity,
                      attribute: &'static str,
                      given: &Option<Vec<String>>,
                      want: BTreeSet<String>|
     -> Result<(), ModelError> {
        if let Some(g) = given {
            let g: BTreeSet<String> = g.iter().cloned().collect();
            if g != want {
                return Err(ModelError::at(
                    who,
                    P::ListMismatch {
                        attribute,
                        given: g,
                        derived: want,
                    },
                ));
            }
        }
        Ok(())
    };
    for (p, [pc, ag]) in part_lists.iter().enumerate() {
        let who = ent(Kind::Part, &parts[p].name);
        check_list(
            who.clone(),
            "part_contact_relationships",
            pc,
            rel_set(&|k| matches!(k, RelationshipKind::PartContact { part, .. } if *part == p)),
        )?;
        check_list(
            who,
            "agent_attachment_relationships",
            ag,
            rel_set(
                &|k| matches!(k, RelationshipKind::AgentAttachment { agent: Agent::Part(x), .. } if *x == p),
            ),
        )?;
    }
    for (ci, rc) in raw_contacts.iter().enumerate() {
        let who = ent(Kind::Contact, &rc.name);
        check_list(
            who.clone(),
            "part_contact_relationships",
            &rc.lists[0],
            rel_set(
                &|k| matches!(k, RelationshipKind::PartContact { contact, .. } if *contact == ci),
            ),
        )?;
        check_list(
            who.clone(),
            "target_attachment_relationships",
            &rc.lists[1],
            rel_set(
                &|k| matches!(k, RelationshipKind::TargetAttachment { target, .. } if *target == ci),
            ),
        )?;
        check_list(
            who,
            "agent_attachment_relationships",
            &rc.lists[2],
            rel_set(
                &|k| matches!(k, RelationshipKind::AgentAttachment { agent: Agent::Contact(x), .. } if *x == ci),
            ),
        )?;
    }
    for (ai, (aname, _, lists)) in raw_attachments.iter().enumerate() {
        let who = ent(Kind::Attachment, aname);
        check_list(
            who.clone(),
            "target_attachment_relationships",
            &lists[0],
            rel_set(
                &|k| matches!(k, RelationshipKind::TargetAttachment { attachment, .. } if *attachment == ai),
            ),
        )?;
        check_list(
            who.clone(),
            "agent_attachment_relationships",
            &lists[1],
            rel_set(
                &|k| matches!(k, RelationshipKind::AgentAttachment { attachment, .. } if *attachment == ai),
            ),
        )?;
        check_list(
            who,
            "blocking_part_attachment_relationships",
            &lists[2],
            rel_set(
                &|k| matches!(k, RelationshipKind::BlockingPartAttachment { attachment, .. } if *attachment == ai),
            ),
        )?;
    }

    let model = Model {
        name,
        parts,
        contacts,
        attachments,
        relationships: rels,
        part_contacts,
        contact_attachments,
    };
    // The whole assembly must be a subassembly: its graph of connections connected.
    let reach = super::connections::reachable_from(&model, 0);
    if reach.len() < model.parts.len() {
        let missing = (0..model.parts.len())
            .filter(|p| !reach.contains(p))
            .map(|p| model.parts[p].name.clone())
            .collect();
        return Err(ModelError::top(P::NotConnected {
            first: model.parts[0].name.clone(),
            missing,
        }));
    }
    // The placed polygons are the planar assembly of the global planner: their common grid
    // must stay within the limit, as for every assembly read.
    let placed: Vec<Vec<[BigRational; 2]>> = (0..model.parts.len())
        .filter_map(|p| model.placed_polygon(p))
        .collect();
    check_grid(placed.iter().flatten().flatten()).map_err(|e| ModelError::top(P::Grid(e)))?;
    Ok(model)
}

fn parse_shape(v: &Value, part: &str) -> Result<PartShape, ModelError> {
    let who = &ent(Kind::Part, part);
    let o = v
        .as_object()
        .ok_or_else(|| ModelError::at(who.clone(), P::ShapeNotObject))?;
    check_keys(
        o,
        &["polygon", "description"],
        &Entity::Shape {
            part: part.to_string(),
        },
    )?;
    if let Some(p) = o.get("polygon") {
        let pts = p
            .as_array()
            .ok_or_else(|| ModelError::at(who.clone(), P::PolygonNotList))?;
        if pts.len() < 3 {
            return Err(ModelError::at(
                who.clone(),
                P::PolygonTooShort { found: pts.len() },
            ));
        }
        let mut out = Vec::with_capacity(pts.len());
        for q in pts {
            let a = q
                .as_array()
                .filter(|a| a.len() == 2)
                .ok_or_else(|| ModelError::at(who.clone(), P::PolygonVertexShape))?;
            out.push([
                number(&a[0], who, ModelNumber::PolygonVertex)?,
                number(&a[1], who, ModelNumber::PolygonVertex)?,
            ]);
        }
        return Ok(PartShape::Polygon(out));
    }
    match o.get("description") {
        Some(Value::String(s)) => Ok(PartShape::Description(s.clone())),
        _ => Err(ModelError::at(who.clone(), P::ShapeWithoutContent)),
    }
}

fn parse_location(v: &Value, part: &str) -> Result<[[BigRational; 4]; 4], ModelError> {
    let who = &ent(Kind::Part, part);
    let shape = || ModelError::at(who.clone(), P::LocationShape);
    let rows = v.as_array().filter(|a| a.len() == 4).ok_or_else(shape)?;
    let mut m: [[BigRational; 4]; 4] = Default::default();
    for (i, r) in rows.iter().enumerate() {
        let r = r.as_array().filter(|a| a.len() == 4).ok_or_else(shape)?;
        for (j, x) in r.iter().enumerate() {
            m[i][j] = number(x, who, ModelNumber::Location)?;
        }
    }
    let z = BigRational::zero();
    let one = BigRational::one();
    if m[3][0] != z || m[3][1] != z || m[3][2] != z || m[3][3] != one {
        return Err(ModelError::at(who.clone(), P::LocationLastRow));
    }
    for i in 0..3 {
        for j in 0..3 {
            let d: BigRational = (0..3).map(|k| &m[i][k] * &m[j][k]).sum();
            if d != if i == j { one.clone() } else { z.clone() } {
                return Err(ModelError::at(who.clone(), P::LocationNotOrthonormal));
            }
        }
    }
    let det = &m[0][0] * (&m[1][1] * &m[2][2] - &m[1][2] * &m[2][1])
        - &m[0][1] * (&m[1][0] * &m[2][2] - &m[1][2] * &m[2][0])
        + &m[0][2] * (&m[1][0] * &m[2][1] - &m[1][1] * &m[2][0]);
    if det != one {
        return Err(ModelError::at(who.clone(), P::LocationReflection));
    }
    Ok(m)
}
