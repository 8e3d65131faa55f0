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

use super::model::*;
use crate::cone::primitive_rational;
use crate::exact::text::{bare_list, quote_list, quote_with};
use crate::io::json::{check_grid, json_kind, number_from_json};
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use serde_json::{Map, Value};
use std::collections::{BTreeSet, HashMap};
use std::fmt;

/// A violation of the format or of the model's constraints, naming the entity.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelError {
    /// The entity (`contact 'C1'`), if the error concerns one.
    pub entity: Option<String>,
    /// The problem.
    pub message: String,
}

impl ModelError {
    fn at(entity: impl Into<String>, message: impl Into<String>) -> ModelError {
        ModelError {
            entity: Some(entity.into()),
            message: message.into(),
        }
    }
    fn top(message: impl Into<String>) -> ModelError {
        ModelError {
            entity: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.entity {
            Some(e) => write!(f, "{e}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for ModelError {}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Part,
    Contact,
    Attachment,
    Relationship,
}

impl Kind {
    fn word(self) -> &'static str {
        match self {
            Kind::Part => "part",
            Kind::Contact => "contact",
            Kind::Attachment => "attachment",
            Kind::Relationship => "relationship",
        }
    }
}

/// User text in the relational modules' messages: single-quoted, escaped and truncated
/// ([`quote_with`]).
pub(crate) fn q(text: &str) -> String {
    quote_with(text, '\'')
}

fn ent(kind: Kind, name: &str) -> String {
    format!("{} {}", kind.word(), q(name))
}

fn object<'a>(v: &'a Value, what: &str) -> Result<&'a Map<String, Value>, ModelError> {
    v.as_object().ok_or_else(|| {
        ModelError::top(format!(
            "{what}: expected an object, found {}",
            json_kind(v)
        ))
    })
}

fn check_keys(o: &Map<String, Value>, allowed: &[&str], who: &str) -> Result<(), ModelError> {
    for k in o.keys() {
        if !allowed.contains(&k.as_str()) {
            return Err(ModelError::at(
                who,
                format!(
                    "unknown field {} (expected one of: {})",
                    q(k),
                    allowed.join(", ")
                ),
            ));
        }
    }
    Ok(())
}

fn string(o: &Map<String, Value>, key: &str, who: &str) -> Result<Option<String>, ModelError> {
    match o.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(Value::String(s)) => Ok(Some(s.clone())),
        Some(v) => Err(ModelError::at(
            who,
            format!("'{key}' must be a string, found {}", json_kind(v)),
        )),
    }
}

fn strings(
    o: &Map<String, Value>,
    key: &str,
    who: &str,
) -> Result<Option<Vec<String>>, ModelError> {
    match o.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(Value::Array(a)) => a
            .iter()
            .map(|v| match v {
                Value::String(s) => Ok(s.clone()),
                _ => Err(ModelError::at(
                    who,
                    format!("'{key}' must be a list of names, found {}", json_kind(v)),
                )),
            })
            .collect::<Result<Vec<_>, _>>()
            .map(Some),
        Some(v) => Err(ModelError::at(
            who,
            format!("'{key}' must be a list of names, found {}", json_kind(v)),
        )),
    }
}

fn number(v: &Value, who: &str, what: &str) -> Result<BigRational, ModelError> {
    number_from_json(v).map_err(|e| ModelError::at(who, format!("{what}: {e}")))
}

fn vec3(v: &Value, who: &str, what: &str) -> Result<[BigRational; 3], ModelError> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 3)
        .ok_or_else(|| ModelError::at(who, format!("{what} must be a list of 3 numbers")))?;
    Ok([
        number(&a[0], who, what)?,
        number(&a[1], who, what)?,
        number(&a[2], who, what)?,
    ])
}

fn entries<'a>(root: &'a Map<String, Value>, key: &str) -> Result<&'a [Value], ModelError> {
    match root.get(key) {
        None | Some(Value::Null) => Ok(&[]),
        Some(Value::Array(a)) => Ok(a),
        Some(v) => Err(ModelError::top(format!(
            "'{key}' must be a list, found {}",
            json_kind(v)
        ))),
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
    let v: Value = serde_json::from_str(crate::exact::text::strip_bom(text))
        .map_err(|e| ModelError::top(format!("not valid JSON: {e}")))?;
    model_from_json(&v)
}

/// Reads and validates a relational model from a JSON value.
pub fn model_from_json(v: &Value) -> Result<Model, ModelError> {
    let root = object(v, "the model")?;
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
        "the model",
    )?;
    let name = string(root, "name", "the model")?;
    let mut names: HashMap<String, (Kind, usize)> = HashMap::new();
    let mut register = |n: &str, k: Kind, i: usize| -> Result<(), ModelError> {
        if n.is_empty() {
            return Err(ModelError::at(
                format!("{} #{}", k.word(), i + 1),
                "empty name",
            ));
        }
        if let Some((k0, _)) = names.get(n) {
            return Err(ModelError::at(
                ent(k, n),
                format!("name already used by a {}", k0.word()),
            ));
        }
        names.insert(n.to_string(), (k, i));
        Ok(())
    };

    // Parts.
    let mut parts = Vec::new();
    let mut part_lists: Vec<[NameList; 2]> = Vec::new();
    for (i, pv) in entries(root, "parts")?.iter().enumerate() {
        let o = object(pv, &format!("part #{}", i + 1))?;
        let pname = string(o, "name", &format!("part #{}", i + 1))?
            .ok_or_else(|| ModelError::at(format!("part #{}", i + 1), "missing 'name'"))?;
        let who = ent(Kind::Part, &pname);
        check_keys(
            o,
            &[
                "name",
                "shape",
                "location",
                "part_contact_relationships",
                "agent_attachment_relationships",
            ],
            &who,
        )?;
        register(&pname, Kind::Part, i)?;
        let shape = match o.get("shape") {
            None | Some(Value::Null) => None,
            Some(s) => Some(parse_shape(s, &who)?),
        };
        let location = match o.get("location") {
            None | Some(Value::Null) => None,
            Some(l) => Some(parse_location(l, &who)?),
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
        return Err(ModelError::top("the model has no parts"));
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
        let o = object(cv, &format!("contact #{}", i + 1))?;
        let cname = string(o, "name", &format!("contact #{}", i + 1))?
            .ok_or_else(|| ModelError::at(format!("contact #{}", i + 1), "missing 'name'"))?;
        let who = ent(Kind::Contact, &cname);
        check_keys(
            o,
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
            &who,
        )?;
        register(&cname, Kind::Contact, i)?;
        let t = string(o, "type", &who)?.ok_or_else(|| ModelError::at(&who, "missing 'type'"))?;
        let kind = match t.as_str() {
            "planar" => ContactKind::Planar,
            "cylindrical" => ContactKind::Cylindrical,
            "slot" | "polyhedral-shaft" => ContactKind::Slot,
            "threaded-cylindrical" | "threaded" => ContactKind::ThreadedCylindrical,
            other => {
                return Err(ModelError::at(
                    &who,
                    format!(
                        "unknown contact type {} (expected planar, cylindrical, slot, threaded-cylindrical)",
                        q(other)
                    ),
                ));
            }
        };
        let normal = match o.get("normal") {
            None | Some(Value::Null) => None,
            Some(n) => Some(vec3(n, &who, "'normal'")?),
        };
        let axis = match o.get("axis") {
            None | Some(Value::Null) => None,
            Some(Value::Array(a)) if a.len() == 2 => Some((
                vec3(&a[0], &who, "axis point")?,
                vec3(&a[1], &who, "axis direction")?,
            )),
            Some(Value::Object(a)) => {
                check_keys(a, &["point", "direction"], &format!("{who} axis"))?;
                let p = a
                    .get("point")
                    .ok_or_else(|| ModelError::at(&who, "axis: missing 'point'"))?;
                let d = a
                    .get("direction")
                    .ok_or_else(|| ModelError::at(&who, "axis: missing 'direction'"))?;
                Some((
                    vec3(p, &who, "axis point")?,
                    vec3(d, &who, "axis direction")?,
                ))
            }
            Some(_) => {
                return Err(ModelError::at(
                    &who,
                    "'axis' must be [point, direction] or {\"point\": …, \"direction\": …}",
                ));
            }
        };
        let pitch = match o.get("pitch") {
            None | Some(Value::Null) => None,
            Some(p) => Some(number(p, &who, "'pitch'")?),
        };
        let back = string(o, "back", &who)?;
        let forward = string(o, "forward", &who)?;
        match kind {
            ContactKind::Planar => {
                if axis.is_some() || pitch.is_some() {
                    return Err(ModelError::at(
                        &who,
                        "a planar contact has a 'normal', not an 'axis' or 'pitch'",
                    ));
                }
                let n = normal
                    .as_ref()
                    .ok_or_else(|| ModelError::at(&who, "a planar contact needs a 'normal'"))?;
                if n.iter().all(|x| x.is_zero()) {
                    return Err(ModelError::at(&who, "the normal is the zero vector"));
                }
                if back.is_none() || forward.is_none() {
                    return Err(ModelError::at(
                        &who,
                        "a planar contact needs 'back' and 'forward'",
                    ));
                }
            }
            _ => {
                if normal.is_some() || back.is_some() || forward.is_some() {
                    return Err(ModelError::at(
                        &who,
                        format!(
                            "a {} contact has an 'axis', not a 'normal', 'back' or 'forward'",
                            kind.name()
                        ),
                    ));
                }
                let (_, d) = axis.as_ref().ok_or_else(|| {
                    ModelError::at(&who, format!("a {} contact needs an 'axis'", kind.name()))
                })?;
                if d.iter().all(|x| x.is_zero()) {
                    return Err(ModelError::at(
                        &who,
                        "the axis direction is the zero vector",
                    ));
                }
                if pitch.is_some() && kind != ContactKind::ThreadedCylindrical {
                    return Err(ModelError::at(
                        &who,
                        "only a threaded contact has a 'pitch'",
                    ));
                }
                if pitch.as_ref().is_some_and(|p| p.is_zero()) {
                    return Err(ModelError::at(&who, "the pitch is zero"));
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
                    &who,
                    &format!(
                        "a contact joins two different parts, not {} with itself",
                        q(&ps[0])
                    ),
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
        let o = object(av, &format!("attachment #{}", i + 1))?;
        let aname = string(o, "name", &format!("attachment #{}", i + 1))?
            .ok_or_else(|| ModelError::at(format!("attachment #{}", i + 1), "missing 'name'"))?;
        let who = ent(Kind::Attachment, &aname);
        check_keys(
            o,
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
            &who,
        )?;
        register(&aname, Kind::Attachment, i)?;
        let t = string(o, "type", &who)?.ok_or_else(|| ModelError::at(&who, "missing 'type'"))?;
        let kind = match t.as_str() {
            "clip" => AttachmentKind::Clip,
            "pressure" | "pressure-fit" => AttachmentKind::Pressure,
            "screw" => AttachmentKind::Screw,
            "glue" => AttachmentKind::Glue,
            other => {
                return Err(ModelError::at(
                    &who,
                    format!(
                        "unknown attachment type {} (expected clip, pressure, screw, glue)",
                        q(other)
                    ),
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
        let o = object(rv, &format!("relationship #{}", i + 1))?;
        let rname = string(o, "name", &format!("relationship #{}", i + 1))?
            .ok_or_else(|| ModelError::at(format!("relationship #{}", i + 1), "missing 'name'"))?;
        let who = ent(Kind::Relationship, &rname);
        check_keys(
            o,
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
            &who,
        )?;
        let t = string(o, "type", &who)?.ok_or_else(|| ModelError::at(&who, "missing 'type'"))?;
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
    let lookup =
        |n: &str, want: &[Kind], who: &str, field: &str| -> Result<(Kind, usize), ModelError> {
            match names.get(n) {
                Some(&(k, i)) if want.contains(&k) => Ok((k, i)),
                Some(&(k, _)) => Err(ModelError::at(
                    who,
                    format!(
                        "'{field}' names {} {}, expected a {}",
                        k.word(),
                        q(n),
                        want.iter()
                            .map(|k| k.word())
                            .collect::<Vec<_>>()
                            .join(" or ")
                    ),
                )),
                None => Err(ModelError::at(
                    who,
                    format!("'{field}' names {}, which is not defined", q(n)),
                )),
            }
        };
    let mut rels = Vec::with_capacity(all_rels.len());
    for r in &all_rels {
        let who = ent(Kind::Relationship, &r.name);
        let need = |f: &'static str| -> Result<&String, ModelError> {
            r.fields.get(f).ok_or_else(|| {
                ModelError::at(&who, format!("a {} relationship needs '{f}'", r.kind))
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
                    &who,
                    format!(
                        "unknown relationship type {} (expected part-contact, target-attachment, agent-attachment, blocking-part-attachment)",
                        q(other)
                    ),
                ));
            }
        };
        for f in r.fields.keys() {
            if !used.contains(f) {
                return Err(ModelError::at(
                    &who,
                    format!("a {} relationship has no '{f}'", r.kind),
                ));
            }
        }
        if let Some(j) = rels.iter().position(|x: &Relationship| x.kind == kind) {
            return Err(ModelError::at(
                &who,
                format!("duplicates relationship {}", q(&rels[j].name)),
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
            let list = bare_list(pcs.iter().map(|&r| rels[r].name.as_str()));
            return Err(ModelError::at(
                &who,
                format!(
                    "has {} part-contact relationships ({}), expected exactly two",
                    pcs.len(),
                    if list.is_empty() { "none" } else { &list }
                ),
            ));
        }
        let part_of = |r: usize| match rels[r].kind {
            RelationshipKind::PartContact { part, .. } => part,
            _ => unreachable!("filtered part-contact"),
        };
        let (p0, p1) = (part_of(pcs[0]), part_of(pcs[1]));
        if p0 == p1 {
            return Err(ModelError::at(
                &who,
                format!(
                    "both part-contact relationships relate it to part {}",
                    q(&parts[p0].name)
                ),
            ));
        }
        let (relationships, geometry) = match rc.kind {
            ContactKind::Planar => {
                let resolve = |n: &str, role: &str| -> Result<usize, ModelError> {
                    if let Some(&(Kind::Relationship, r)) = names.get(n) {
                        if pcs.contains(&r) {
                            return Ok(r);
                        }
                        return Err(ModelError::at(
                            &who,
                            format!(
                                "'{role}' names relationship {}, which is not one of its part-contact relationships",
                                q(n)
                            ),
                        ));
                    }
                    if let Some(&(Kind::Part, p)) = names.get(n) {
                        return pcs
                            .iter()
                            .copied()
                            .find(|&r| part_of(r) == p)
                            .ok_or_else(|| {
                                ModelError::at(
                                    &who,
                                    format!(
                                        "'{role}' names part {}, which is not one of its two parts",
                                        q(n)
                                    ),
                                )
                            });
                    }
                    Err(ModelError::at(
                        &who,
                        format!(
                            "'{role}' names {}, which is neither a part nor a relationship",
                            q(n)
                        ),
                    ))
                };
                let back = resolve(rc.back.as_deref().unwrap_or(""), "back")?;
                let forward = resolve(rc.forward.as_deref().unwrap_or(""), "forward")?;
                if back == forward {
                    return Err(ModelError::at(
                        &who,
                        "'back' and 'forward' are the same part",
                    ));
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
            return Err(ModelError::at(
                &who,
                "has no target-attachment relationship (at least one is required)",
            ));
        }
        if agents.is_empty() {
            return Err(ModelError::at(
                &who,
                "has no agent-attachment relationship (at least one is required)",
            ));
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
                    "has no part-contact relationship (every part of an assembly of two or more parts needs one)",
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
    let check_list = |who: String,
                      attr: &str,
                      given: &Option<Vec<String>>,
                      want: BTreeSet<String>|
     -> Result<(), ModelError> {
        if let Some(g) = given {
            let g: BTreeSet<String> = g.iter().cloned().collect();
            if g != want {
                let fmt = |s: &BTreeSet<String>| bare_list(s.iter().map(|x| x.as_str()));
                return Err(ModelError::at(
                    who,
                    format!(
                        "'{attr}' lists ({}) but the relationships give ({})",
                        fmt(&g),
                        fmt(&want)
                    ),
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
        let missing = quote_list(
            (0..model.parts.len())
                .filter(|p| !reach.contains(p))
                .map(|p| model.parts[p].name.as_str()),
            '\'',
        );
        return Err(ModelError::top(format!(
            "the graph of connections is not connected: no contact path from part {} to {}",
            q(&model.parts[0].name),
            missing
        )));
    }
    // The placed polygons are the planar assembly of the global planner: their common grid
    // must stay within the limit, as for every assembly read.
    let placed: Vec<Vec<[BigRational; 2]>> = (0..model.parts.len())
        .filter_map(|p| model.placed_polygon(p))
        .collect();
    check_grid(placed.iter().flatten().flatten())
        .map_err(|e| ModelError::top(format!("the parts' polygons: {e}")))?;
    Ok(model)
}

fn parse_shape(v: &Value, who: &str) -> Result<PartShape, ModelError> {
    let o = v.as_object().ok_or_else(|| {
        ModelError::at(
            who,
            "'shape' must be {\"polygon\": …} or {\"description\": …}",
        )
    })?;
    check_keys(o, &["polygon", "description"], &format!("{who} shape"))?;
    if let Some(p) = o.get("polygon") {
        let pts = p
            .as_array()
            .ok_or_else(|| ModelError::at(who, "'polygon' must be a list of [x, y] points"))?;
        if pts.len() < 3 {
            return Err(ModelError::at(who, "a polygon needs at least 3 vertices"));
        }
        let mut out = Vec::with_capacity(pts.len());
        for q in pts {
            let a = q
                .as_array()
                .filter(|a| a.len() == 2)
                .ok_or_else(|| ModelError::at(who, "a polygon vertex must be [x, y]"))?;
            out.push([
                number(&a[0], who, "polygon vertex")?,
                number(&a[1], who, "polygon vertex")?,
            ]);
        }
        return Ok(PartShape::Polygon(out));
    }
    match o.get("description") {
        Some(Value::String(s)) => Ok(PartShape::Description(s.clone())),
        _ => Err(ModelError::at(
            who,
            "'shape' must be {\"polygon\": …} or {\"description\": \"…\"}",
        )),
    }
}

fn parse_location(v: &Value, who: &str) -> Result<[[BigRational; 4]; 4], ModelError> {
    let rows = v.as_array().filter(|a| a.len() == 4).ok_or_else(|| {
        ModelError::at(who, "'location' must be a 4×4 matrix (4 rows of 4 numbers)")
    })?;
    let mut m: [[BigRational; 4]; 4] = Default::default();
    for (i, r) in rows.iter().enumerate() {
        let r = r.as_array().filter(|a| a.len() == 4).ok_or_else(|| {
            ModelError::at(who, "'location' must be a 4×4 matrix (4 rows of 4 numbers)")
        })?;
        for (j, x) in r.iter().enumerate() {
            m[i][j] = number(x, who, "location")?;
        }
    }
    let z = BigRational::zero();
    let one = BigRational::one();
    if m[3][0] != z || m[3][1] != z || m[3][2] != z || m[3][3] != one {
        return Err(ModelError::at(
            who,
            "the last row of 'location' must be 0 0 0 1",
        ));
    }
    for i in 0..3 {
        for j in 0..3 {
            let d: BigRational = (0..3).map(|k| &m[i][k] * &m[j][k]).sum();
            if d != if i == j { one.clone() } else { z.clone() } {
                return Err(ModelError::at(
                    who,
                    "'location' is not a rigid motion (its 3×3 block is not orthonormal)",
                ));
            }
        }
    }
    let det = &m[0][0] * (&m[1][1] * &m[2][2] - &m[1][2] * &m[2][1])
        - &m[0][1] * (&m[1][0] * &m[2][2] - &m[1][2] * &m[2][0])
        + &m[0][2] * (&m[1][0] * &m[2][1] - &m[1][1] * &m[2][0]);
    if det != one {
        return Err(ModelError::at(
            who,
            "'location' is a reflection (determinant −1), not a rigid motion",
        ));
    }
    Ok(m)
}
