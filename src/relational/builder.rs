//! The synthetic assemblies of Section 6.5, built directly as validated models (a chain
//! and a complete graph of planar contacts; `io::relational::ModelBuilder` builds the same
//! models from their JSON shorthand, and a test there checks that both agree).

use super::model::*;
use crate::cone::primitive_rational;
use num_rational::BigRational;

/// The model of `n` parts `p1 … pn` with a planar contact of normal `(0 0 1)` named
/// `name(i, j)` from part `i` (back) to part `j` (forward) for each pair of `pairs`
/// (1-based), with the relationships the JSON shorthand gives them (`c/pi`, `c/pj`).
fn planar_model(
    n: usize,
    pairs: impl IntoIterator<Item = (usize, usize)>,
    name: impl Fn(usize, usize) -> String,
) -> Model {
    let parts: Vec<Part> = (1..=n)
        .map(|i| Part {
            name: format!("p{i}"),
            shape: None,
            location: None,
        })
        .collect();
    let normal = [0, 0, 1].map(|x: i64| BigRational::from_integer(x.into()));
    let mut contacts = Vec::new();
    let mut relationships = Vec::new();
    let mut part_contacts = vec![Vec::new(); n];
    for (i, j) in pairs {
        let (c, r) = (contacts.len(), relationships.len());
        let cname = name(i, j);
        for p in [i, j] {
            relationships.push(Relationship {
                name: format!("{cname}/p{p}"),
                kind: RelationshipKind::PartContact {
                    part: p - 1,
                    contact: c,
                },
            });
            part_contacts[p - 1].push(c);
        }
        contacts.push(Contact {
            name: cname,
            kind: ContactKind::Planar,
            relationships: [r, r + 1],
            parts: [i - 1, j - 1],
            geometry: ContactGeometry::Planar {
                normal: normal.clone(),
                normal_int: primitive_rational(&normal),
                back: r,
                forward: r + 1,
            },
        });
    }
    Model {
        name: None,
        parts,
        contact_attachments: vec![Vec::new(); contacts.len()],
        contacts,
        attachments: Vec::new(),
        relationships,
        part_contacts,
    }
}

/// The weakly connected assembly of Section 6.5: `n` parts `p1 … pn`, contact
/// `i` between parts `i` and `i+1` (planar, normal `(0 0 1)`).
pub fn chain_model(n: usize) -> Model {
    planar_model(n, (1..n).map(|i| (i, i + 1)), |i, _| format!("c{i}"))
}

/// The strongly connected assembly of Section 6.5: `n` parts, every pair in contact.
pub fn complete_model(n: usize) -> Model {
    planar_model(
        n,
        (1..=n).flat_map(|i| (i + 1..=n).map(move |j| (i, j))),
        |i, j| format!("c{i}_{j}"),
    )
}
