//! The relational model's constraints (Section 3), checked on a model as read
//! ([`Raw`]): relationships resolved by name and kind, exactly two part-contact
//! relationships per contact (to two different parts, `back` and `forward` among them),
//! a target and an agent per attachment, a part-contact relationship per part (unless the
//! assembly has one part), the redundant attribute lists equal to the sets the
//! relationships define, the graph of connections connected, and the placed polygons'
//! common grid within [`crate::exact::max_grid_bits`].

use super::error::{Entity, EntityKind as Kind, ModelError, ModelProblem as P};
use super::read::{Raw, ent};
use crate::cone::primitive_rational;
use crate::io::json::check_grid;
use crate::relational::connections::reachable_from;
use crate::relational::*;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use std::collections::BTreeSet;

/// The validated model of a model as read.
pub(super) fn validate(name: Option<String>, mut raw: Raw) -> Result<Model, ModelError> {
    let mut all_rels = std::mem::take(&mut raw.explicit);
    all_rels.append(&mut raw.shorthand);
    for (i, r) in all_rels.iter().enumerate() {
        raw.register(&r.name, Kind::Relationship, i)?;
    }
    let Raw {
        names,
        parts,
        part_lists,
        contacts: raw_contacts,
        attachments: raw_attachments,
        ..
    } = raw;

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
        // the entity a field names, of one of the kinds it wants
        let field = |f: &'static str, want: &'static [Kind]| lookup(need(f)?, want, &who, f);
        let (kind, used): (RelationshipKind, &[&str]) = match r.kind.as_str() {
            "part-contact" => (
                RelationshipKind::PartContact {
                    part: field("part", &[Kind::Part])?.1,
                    contact: field("contact", &[Kind::Contact])?.1,
                },
                &["part", "contact"],
            ),
            "target-attachment" => (
                RelationshipKind::TargetAttachment {
                    attachment: field("attachment", &[Kind::Attachment])?.1,
                    target: field("target", &[Kind::Contact])?.1,
                },
                &["attachment", "target"],
            ),
            "agent-attachment" => {
                let (k, i) = field("agent", &[Kind::Part, Kind::Contact])?;
                (
                    RelationshipKind::AgentAttachment {
                        attachment: field("attachment", &[Kind::Attachment])?.1,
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
                    attachment: field("attachment", &[Kind::Attachment])?.1,
                    part: field("blocking_part", &[Kind::Part])?.1,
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
    let reach = reachable_from(&model, 0);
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
