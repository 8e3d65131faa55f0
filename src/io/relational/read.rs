//! Reading the relational model's JSON: the typed readers of one field (strict keys, exact
//! numbers through [`number_from_json`]) and the four named lists (parts, contacts,
//! attachments, relationships), read in file order into a [`Raw`] model whose names are
//! registered as they are met; [`super::validate`] then resolves and checks it.

use super::error::{Entity, EntityKind as Kind, ModelError, ModelNumber, ModelProblem as P};
use crate::io::json::{json_kind, number_from_json};
use crate::relational::{AttachmentKind, ContactKind, Part, PartShape};
use num_rational::BigRational;
use num_traits::{One, Zero};
use serde_json::{Map, Value};
use std::collections::HashMap;

pub(super) fn ent(kind: Kind, name: &str) -> Entity {
    Entity::named(kind, name)
}

fn numbered(kind: Kind, index: usize) -> Entity {
    Entity::Numbered { kind, index }
}

pub(super) fn object<'a>(v: &'a Value, who: &Entity) -> Result<&'a Map<String, Value>, ModelError> {
    v.as_object().ok_or_else(|| {
        ModelError::at(
            who.clone(),
            P::NotAnObject {
                found: json_kind(v),
            },
        )
    })
}

pub(super) fn check_keys(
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

pub(super) fn string(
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

/// An entry's `type` (required).
fn type_of(o: &Map<String, Value>, who: &Entity) -> Result<String, ModelError> {
    string(o, "type", who)?.ok_or_else(|| ModelError::at(who.clone(), P::MissingType))
}

fn strings(
    o: &Map<String, Value>,
    key: &'static str,
    who: &Entity,
) -> Result<NameList, ModelError> {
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

/// The redundant attribute lists of an entry, each optional, in the order given.
fn lists<const N: usize>(
    o: &Map<String, Value>,
    keys: [&'static str; N],
    who: &Entity,
) -> Result<[NameList; N], ModelError> {
    let mut out: [NameList; N] = std::array::from_fn(|_| None);
    for (slot, key) in out.iter_mut().zip(keys) {
        *slot = strings(o, key, who)?;
    }
    Ok(out)
}

/// An optional field (absent or `null`: `None`), read by `read`.
fn optional<T>(
    o: &Map<String, Value>,
    key: &str,
    read: impl FnOnce(&Value) -> Result<T, ModelError>,
) -> Result<Option<T>, ModelError> {
    match o.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(v) => read(v).map(Some),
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

/// Each entry of one of the model's named lists (absent or `null`: none), with its object,
/// its name and the entity it is (for messages), its keys checked — in this order, so that
/// the first problem of an entry is the one reported.
fn each_named(
    root: &Map<String, Value>,
    key: &'static str,
    kind: Kind,
    keys: &'static [&'static str],
    mut read: impl FnMut(usize, &Map<String, Value>, String, Entity) -> Result<(), ModelError>,
) -> Result<(), ModelError> {
    let list: &[Value] = match root.get(key) {
        None | Some(Value::Null) => &[],
        Some(Value::Array(a)) => a,
        Some(v) => {
            return Err(ModelError::top(P::NotAList {
                key,
                found: json_kind(v),
            }));
        }
    };
    for (i, v) in list.iter().enumerate() {
        let o = object(v, &numbered(kind, i))?;
        let name = string(o, "name", &numbered(kind, i))?
            .ok_or_else(|| ModelError::at(numbered(kind, i), P::MissingName))?;
        let who = ent(kind, &name);
        check_keys(o, keys, &who)?;
        read(i, o, name, who)?;
    }
    Ok(())
}

/// An optional list of names (the redundant attribute lists).
pub(super) type NameList = Option<Vec<String>>;

/// A relationship by names, as read or as expanded from a shorthand.
pub(super) struct RawRel {
    pub name: String,
    pub kind: String,
    pub fields: HashMap<&'static str, String>,
}

/// A contact with its geometry read (and checked), its relationships still by name.
pub(super) struct RawContact {
    pub name: String,
    pub kind: ContactKind,
    pub normal: Option<[BigRational; 3]>,
    pub back: Option<String>,
    pub forward: Option<String>,
    pub axis: Option<([BigRational; 3], [BigRational; 3])>,
    pub pitch: Option<BigRational>,
    pub lists: [NameList; 3],
}

/// The model as read: entities in file order, names registered, relationships by name.
#[derive(Default)]
pub(super) struct Raw {
    /// Every name, with its entity's kind and index.
    pub names: HashMap<String, (Kind, usize)>,
    pub parts: Vec<Part>,
    /// A part's `part_contact_relationships` and `agent_attachment_relationships`.
    pub part_lists: Vec<[NameList; 2]>,
    pub contacts: Vec<RawContact>,
    pub attachments: Vec<(String, AttachmentKind, [NameList; 3])>,
    /// The `relationships` list.
    pub explicit: Vec<RawRel>,
    /// The relationships of the shorthand (`parts`, `targets`, `agents`, `blocked_by`).
    pub shorthand: Vec<RawRel>,
}

impl Raw {
    /// Registers a name (nonempty, not used before).
    pub fn register(&mut self, n: &str, k: Kind, i: usize) -> Result<(), ModelError> {
        if n.is_empty() {
            return Err(ModelError::at(numbered(k, i), P::EmptyName));
        }
        if let Some((k0, _)) = self.names.get(n) {
            return Err(ModelError::at(ent(k, n), P::NameUsed { by: *k0 }));
        }
        self.names.insert(n.to_string(), (k, i));
        Ok(())
    }

    pub fn read_parts(&mut self, root: &Map<String, Value>) -> Result<(), ModelError> {
        const KEYS: &[&str] = &[
            "name",
            "shape",
            "location",
            "part_contact_relationships",
            "agent_attachment_relationships",
        ];
        each_named(root, "parts", Kind::Part, KEYS, |i, o, name, who| {
            self.register(&name, Kind::Part, i)?;
            let shape = optional(o, "shape", |s| parse_shape(s, &name))?;
            let location = optional(o, "location", |l| parse_location(l, &name))?;
            self.part_lists.push(lists(
                o,
                [
                    "part_contact_relationships",
                    "agent_attachment_relationships",
                ],
                &who,
            )?);
            self.parts.push(Part {
                name,
                shape,
                location,
            });
            Ok(())
        })?;
        if self.parts.is_empty() {
            return Err(ModelError::top(P::NoParts));
        }
        Ok(())
    }

    /// Contacts: geometry read and checked now, relationships resolved later.
    pub fn read_contacts(&mut self, root: &Map<String, Value>) -> Result<(), ModelError> {
        const KEYS: &[&str] = &[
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
        ];
        each_named(root, "contacts", Kind::Contact, KEYS, |i, o, cname, who| {
            self.register(&cname, Kind::Contact, i)?;
            let kind = match type_of(o, &who)?.as_str() {
                "planar" => ContactKind::Planar,
                "cylindrical" => ContactKind::Cylindrical,
                "slot" | "polyhedral-shaft" => ContactKind::Slot,
                "threaded-cylindrical" | "threaded" => ContactKind::ThreadedCylindrical,
                other => {
                    return Err(ModelError::at(
                        who,
                        P::UnknownContactType {
                            found: other.to_string(),
                        },
                    ));
                }
            };
            let normal = optional(o, "normal", |n| vec3(n, &who, ModelNumber::Normal))?;
            let axis = optional(o, "axis", |a| axis(a, &cname, &who))?;
            let pitch = optional(o, "pitch", |p| number(p, &who, ModelNumber::Pitch))?;
            let back = string(o, "back", &who)?;
            let forward = string(o, "forward", &who)?;
            let c = RawContact {
                name: cname,
                kind,
                normal,
                back,
                forward,
                axis,
                pitch,
                lists: [None, None, None],
            };
            check_contact(&c, &who)?;
            // Shorthand part-contact relationships.
            let short_parts = match strings(o, "parts", &who)? {
                Some(ps) => Some(ps),
                None if kind == ContactKind::Planar => {
                    let b = c.back.clone().unwrap_or_default();
                    let f = c.forward.clone().unwrap_or_default();
                    let is_part = |n: &str| self.parts.iter().any(|p| p.name == n);
                    (is_part(&b) && is_part(&f)).then(|| vec![b, f])
                }
                None => None,
            };
            if let Some(ps) = short_parts {
                if ps.len() == 2 && ps[0] == ps[1] {
                    return Err(ModelError::at(
                        who,
                        P::SelfContact {
                            part: ps[0].clone(),
                        },
                    ));
                }
                for p in ps {
                    self.shorthand.push(RawRel {
                        name: format!("{}/{p}", c.name),
                        kind: "part-contact".into(),
                        fields: HashMap::from([("part", p), ("contact", c.name.clone())]),
                    });
                }
            }
            let lists = lists(
                o,
                [
                    "part_contact_relationships",
                    "target_attachment_relationships",
                    "agent_attachment_relationships",
                ],
                &who,
            )?;
            self.contacts.push(RawContact { lists, ..c });
            Ok(())
        })
    }

    pub fn read_attachments(&mut self, root: &Map<String, Value>) -> Result<(), ModelError> {
        const KEYS: &[&str] = &[
            "name",
            "type",
            "targets",
            "agents",
            "blocked_by",
            "target_attachment_relationships",
            "agent_attachment_relationships",
            "blocking_part_attachment_relationships",
        ];
        each_named(
            root,
            "attachments",
            Kind::Attachment,
            KEYS,
            |i, o, aname, who| {
                self.register(&aname, Kind::Attachment, i)?;
                let kind = match type_of(o, &who)?.as_str() {
                    "clip" => AttachmentKind::Clip,
                    "pressure" | "pressure-fit" => AttachmentKind::Pressure,
                    "screw" => AttachmentKind::Screw,
                    "glue" => AttachmentKind::Glue,
                    other => {
                        return Err(ModelError::at(
                            who,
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
                        self.shorthand.push(RawRel {
                            name: format!("{aname}/{tag}/{x}"),
                            kind: rkind.into(),
                            fields: HashMap::from([("attachment", aname.clone()), (field, x)]),
                        });
                    }
                }
                let lists = lists(
                    o,
                    [
                        "target_attachment_relationships",
                        "agent_attachment_relationships",
                        "blocking_part_attachment_relationships",
                    ],
                    &who,
                )?;
                self.attachments.push((aname, kind, lists));
                Ok(())
            },
        )
    }

    /// Explicit relationships (registered with the shorthand's by [`super::validate`]).
    pub fn read_relationships(&mut self, root: &Map<String, Value>) -> Result<(), ModelError> {
        const FIELDS: [&str; 6] = [
            "part",
            "contact",
            "attachment",
            "target",
            "agent",
            "blocking_part",
        ];
        const KEYS: &[&str] = &[
            "name",
            "type",
            "part",
            "contact",
            "attachment",
            "target",
            "agent",
            "blocking_part",
        ];
        each_named(
            root,
            "relationships",
            Kind::Relationship,
            KEYS,
            |_, o, name, who| {
                let kind = type_of(o, &who)?;
                let mut fields = HashMap::new();
                for f in FIELDS {
                    if let Some(s) = string(o, f, &who)? {
                        fields.insert(f, s);
                    }
                }
                self.explicit.push(RawRel { name, kind, fields });
                Ok(())
            },
        )
    }
}

/// An `axis`: `[point, direction]` or `{"point": …, "direction": …}`.
fn axis(
    v: &Value,
    contact: &str,
    who: &Entity,
) -> Result<([BigRational; 3], [BigRational; 3]), ModelError> {
    let (p, d) = match v {
        Value::Array(a) if a.len() == 2 => (&a[0], &a[1]),
        Value::Object(a) => {
            check_keys(
                a,
                &["point", "direction"],
                &Entity::Axis {
                    contact: contact.to_string(),
                },
            )?;
            let missing = |key| ModelError::at(who.clone(), P::AxisMissing { key });
            (
                a.get("point").ok_or_else(|| missing("point"))?,
                a.get("direction").ok_or_else(|| missing("direction"))?,
            )
        }
        _ => return Err(ModelError::at(who.clone(), P::AxisShape)),
    };
    Ok((
        vec3(p, who, ModelNumber::AxisPoint)?,
        vec3(d, who, ModelNumber::AxisDirection)?,
    ))
}

/// A contact's geometry against its kind: a planar contact has a nonzero `normal`, `back`
/// and `forward`; the others a nonzero axis and, threaded ones only, a nonzero `pitch`.
fn check_contact(c: &RawContact, who: &Entity) -> Result<(), ModelError> {
    let fail = |p| Err(ModelError::at(who.clone(), p));
    match c.kind {
        ContactKind::Planar => {
            if c.axis.is_some() || c.pitch.is_some() {
                return fail(P::PlanarWithAxis);
            }
            let Some(n) = &c.normal else {
                return fail(P::PlanarWithoutNormal);
            };
            if n.iter().all(|x| x.is_zero()) {
                return fail(P::ZeroNormal);
            }
            if c.back.is_none() || c.forward.is_none() {
                return fail(P::PlanarWithoutSides);
            }
        }
        kind => {
            if c.normal.is_some() || c.back.is_some() || c.forward.is_some() {
                return fail(P::AxialWithNormal { kind });
            }
            let Some((_, d)) = &c.axis else {
                return fail(P::AxialWithoutAxis { kind });
            };
            if d.iter().all(|x| x.is_zero()) {
                return fail(P::ZeroAxis);
            }
            if c.pitch.is_some() && kind != ContactKind::ThreadedCylindrical {
                return fail(P::PitchNotThreaded);
            }
            if c.pitch.as_ref().is_some_and(|p| p.is_zero()) {
                return fail(P::ZeroPitch);
            }
        }
    }
    Ok(())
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
