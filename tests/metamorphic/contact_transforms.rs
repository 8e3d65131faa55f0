//! Exact transforms of contact models: a similarity of their dimension (points by the map,
//! normals and axes by its linear part `M`, a thread's pitch scaled by `s` and negated by a
//! reflection, which turns a right-handed thread into a left-handed one), renaming and
//! reordering parts, contacts and alternatives, swapping the two parts of a contact (normal
//! negated), rotating, reversing and refining the points of a contact region, splitting a
//! region into two contacts.

use super::transforms::{Q, Sim2, Sim3, q};
use apart::contact::{Contact, ContactModel};
use num_bigint::BigInt;

fn vec_sim(s: &Sim2OrSim3, v: &[Q]) -> Vec<Q> {
    match s {
        Sim2OrSim3::Two(s) => s.linear(v).to_vec(),
        Sim2OrSim3::Three(s) => s.linear(v).to_vec(),
    }
}

fn point_sim(s: &Sim2OrSim3, v: &[Q]) -> Vec<Q> {
    match s {
        Sim2OrSim3::Two(s) => s.apply(v).to_vec(),
        Sim2OrSim3::Three(s) => s.apply(v).to_vec(),
    }
}

/// A similarity of the plane or of space, for contact models of either dimension.
#[derive(Clone, Debug)]
pub enum Sim2OrSim3 {
    /// Planar.
    Two(Sim2),
    /// Spatial.
    Three(Sim3),
}

impl Sim2OrSim3 {
    /// The image of a twist.
    pub fn twist(&self, t: &[BigInt]) -> Vec<BigInt> {
        match self {
            Sim2OrSim3::Two(s) => s.twist(t),
            Sim2OrSim3::Three(s) => s.twist(t),
        }
    }

    /// What it is.
    pub fn label(&self) -> &str {
        match self {
            Sim2OrSim3::Two(s) => &s.label,
            Sim2OrSim3::Three(s) => &s.label,
        }
    }
}

fn sim_contact(c: &Contact, s: &Sim2OrSim3) -> Contact {
    match c {
        Contact::Point {
            parts,
            point,
            normal,
        } => Contact::Point {
            parts: *parts,
            point: point_sim(s, point),
            normal: vec_sim(s, normal),
        },
        Contact::Polygon {
            parts,
            points,
            normal,
        } => Contact::Polygon {
            parts: *parts,
            points: points.iter().map(|p| point_sim(s, p)).collect(),
            normal: vec_sim(s, normal),
        },
        Contact::AnyOf(alts) => Contact::AnyOf(alts.iter().map(|a| sim_contact(a, s)).collect()),
        Contact::Cylinder { parts, point, axis } => Contact::Cylinder {
            parts: *parts,
            point: point_sim(s, point),
            axis: axis.as_ref().map(|a| vec_sim(s, a)),
        },
        Contact::Thread {
            parts,
            point,
            axis,
            pitch,
        } => {
            let Sim2OrSim3::Three(s3) = s else {
                panic!("a thread in a planar model")
            };
            let p = pitch * &s3.scale;
            Contact::Thread {
                parts: *parts,
                point: point_sim(s, point),
                axis: vec_sim(s, axis),
                pitch: if s3.reflects { -p } else { p },
            }
        }
    }
}

/// A contact model moved by a similarity of its dimension.
pub fn sim_model(m: &ContactModel, s: &Sim2OrSim3) -> ContactModel {
    rebuild(
        m,
        m.parts.clone(),
        m.contacts.iter().map(|c| sim_contact(c, s)).collect(),
    )
}

/// A model with new parts and contacts, validated (a transform must keep it valid).
pub fn rebuild(m: &ContactModel, parts: Vec<String>, contacts: Vec<Contact>) -> ContactModel {
    ContactModel::new(m.name.clone(), m.dimension, parts, contacts)
        .unwrap_or_else(|e| panic!("a transformed model must stay valid: {e}"))
}

fn reindex(c: &Contact, map: &[usize]) -> Contact {
    let r = |p: &[usize; 2]| [map[p[0]], map[p[1]]];
    match c {
        Contact::Point {
            parts,
            point,
            normal,
        } => Contact::Point {
            parts: r(parts),
            point: point.clone(),
            normal: normal.clone(),
        },
        Contact::Polygon {
            parts,
            points,
            normal,
        } => Contact::Polygon {
            parts: r(parts),
            points: points.clone(),
            normal: normal.clone(),
        },
        Contact::AnyOf(alts) => Contact::AnyOf(alts.iter().map(|a| reindex(a, map)).collect()),
        Contact::Cylinder { parts, point, axis } => Contact::Cylinder {
            parts: r(parts),
            point: point.clone(),
            axis: axis.clone(),
        },
        Contact::Thread {
            parts,
            point,
            axis,
            pitch,
        } => Contact::Thread {
            parts: r(parts),
            point: point.clone(),
            axis: axis.clone(),
            pitch: pitch.clone(),
        },
    }
}

/// The parts listed in `order` (new part `k` is old part `order[k]`) and renamed by
/// `name(old index, old name)`; contacts refer to the same parts.
pub fn permute_model_parts(
    m: &ContactModel,
    order: &[usize],
    name: impl Fn(usize, &str) -> String,
) -> ContactModel {
    let mut map = vec![0; order.len()];
    for (k, &old) in order.iter().enumerate() {
        map[old] = k;
    }
    let parts = order.iter().map(|&old| name(old, &m.parts[old])).collect();
    let contacts = m.contacts.iter().map(|c| reindex(c, &map)).collect();
    rebuild(m, parts, contacts)
}

/// Swaps the two parts of a point or region contact and negates its normal: a point of `B`
/// on a face of `A` with normal `−n` gives the row `−r` on the twist `−dX` (the same
/// constraint); cylinders and threads constrain a linear space of twists, the same for
/// `−dX`; `any_of` swaps every alternative.
pub fn swap_contact(c: &Contact) -> Contact {
    let sw = |p: &[usize; 2]| [p[1], p[0]];
    let neg = |v: &[Q]| v.iter().map(|x| -x).collect::<Vec<_>>();
    match c {
        Contact::Point {
            parts,
            point,
            normal,
        } => Contact::Point {
            parts: sw(parts),
            point: point.clone(),
            normal: neg(normal),
        },
        Contact::Polygon {
            parts,
            points,
            normal,
        } => Contact::Polygon {
            parts: sw(parts),
            points: points.clone(),
            normal: neg(normal),
        },
        Contact::AnyOf(alts) => Contact::AnyOf(alts.iter().map(swap_contact).collect()),
        Contact::Cylinder { parts, point, axis } => Contact::Cylinder {
            parts: sw(parts),
            point: point.clone(),
            axis: axis.clone(),
        },
        Contact::Thread {
            parts,
            point,
            axis,
            pitch,
        } => Contact::Thread {
            parts: sw(parts),
            point: point.clone(),
            axis: axis.clone(),
            pitch: pitch.clone(),
        },
    }
}

/// The region points of polygon contacts (also inside `any_of`) rewritten by `f`.
pub fn map_regions(c: &Contact, f: &mut dyn FnMut(&[Vec<Q>]) -> Vec<Vec<Q>>) -> Contact {
    match c {
        Contact::Polygon {
            parts,
            points,
            normal,
        } => Contact::Polygon {
            parts: *parts,
            points: f(points),
            normal: normal.clone(),
        },
        Contact::AnyOf(alts) => Contact::AnyOf(alts.iter().map(|a| map_regions(a, f)).collect()),
        other => other.clone(),
    }
}

/// The midpoint of every pair of consecutive points inserted (points inside a contact region
/// add only implied rows).
pub fn refine_region(points: &[Vec<Q>]) -> Vec<Vec<Q>> {
    let n = points.len();
    let mut out = Vec::with_capacity(2 * n);
    for i in 0..n {
        out.push(points[i].clone());
        if n > 1 {
            let j = (i + 1) % n;
            out.push(
                points[i]
                    .iter()
                    .zip(&points[j])
                    .map(|(a, b)| (a + b) / q(2))
                    .collect(),
            );
        }
    }
    out
}

/// A top-level region contact of `k ≥ 2` points split into two region contacts whose points
/// cover its points (a conjunction of the same rows).
pub fn split_region(c: &Contact, at: usize) -> Vec<Contact> {
    match c {
        Contact::Polygon {
            parts,
            points,
            normal,
        } if points.len() >= 2 => {
            let cut = 1 + at % (points.len() - 1);
            vec![
                Contact::Polygon {
                    parts: *parts,
                    points: points[..cut].to_vec(),
                    normal: normal.clone(),
                },
                Contact::Polygon {
                    parts: *parts,
                    points: points[cut - 1..].to_vec(),
                    normal: normal.clone(),
                },
            ]
        }
        other => vec![other.clone()],
    }
}
