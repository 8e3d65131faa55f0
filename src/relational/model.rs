//! The relational model ⟨P, C, A, R, attribute functions⟩ of an assembly
//! (Homem de Mello & Sanderson, Section 3).
//!
//! Parts, contacts and attachments are entities; relationships link them
//! (part-contact, target-attachment, agent-attachment,
//! blocking-part-attachment). A validated [`Model`] has every name resolved to
//! an index and satisfies the paper's consistency and syntactic constraints
//! (checked by the reader, `io::relational`); the derived tables (contacts of a part,
//! attachments acting on a contact) are built once.

use crate::cone::V3;
use num_bigint::BigInt;
use num_rational::BigRational;

/// The type of a contact (the paper's `contact-types`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ContactKind {
    /// A planar surface against a planar surface.
    Planar,
    /// A cylindrical shaft in a cylindrical hole.
    Cylindrical,
    /// A polyhedral shaft in a polyhedral hole (the paper's `slot`).
    Slot,
    /// A threaded cylindrical shaft in a threaded hole.
    ThreadedCylindrical,
}

impl ContactKind {
    /// The name in the JSON format.
    pub fn name(self) -> &'static str {
        match self {
            ContactKind::Planar => "planar",
            ContactKind::Cylindrical => "cylindrical",
            ContactKind::Slot => "slot",
            ContactKind::ThreadedCylindrical => "threaded-cylindrical",
        }
    }
}

/// The type of an attachment (the paper's `attachment-types`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AttachmentKind {
    /// A clip.
    Clip,
    /// A pressure fit.
    Pressure,
    /// A screw.
    Screw,
    /// Glue.
    Glue,
}

impl AttachmentKind {
    /// The name in the JSON format.
    pub fn name(self) -> &'static str {
        match self {
            AttachmentKind::Clip => "clip",
            AttachmentKind::Pressure => "pressure",
            AttachmentKind::Screw => "screw",
            AttachmentKind::Glue => "glue",
        }
    }
}

/// A part's shape (the paper's `shape` attribute), optional.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PartShape {
    /// A simple polygon in the part's frame (planar geometry, counter-clockwise or not).
    Polygon(Vec<[BigRational; 2]>),
    /// A free-text description (no geometry).
    Description(String),
}

/// A part.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Part {
    /// Its name.
    pub name: String,
    /// Its shape, if given.
    pub shape: Option<PartShape>,
    /// Its location: a 4×4 homogeneous rigid transform from the part's frame to the
    /// assembly's frame (the paper's `location`), if given.
    pub location: Option<[[BigRational; 4]; 4]>,
}

/// The geometry of a contact (few per model: the size difference of the variants does not matter).
#[derive(Clone, Debug, PartialEq, Eq)]
#[allow(clippy::large_enum_variant)]
pub enum ContactGeometry {
    /// A planar contact: the normal points from the back part towards the forward part.
    Planar {
        /// The normal as given.
        normal: [BigRational; 3],
        /// The normal as a primitive integer vector (a positive multiple).
        normal_int: V3<BigInt>,
        /// The relationship (part-contact) relating the contact to its back part.
        back: usize,
        /// The relationship relating the contact to its forward part.
        forward: usize,
    },
    /// A cylindrical, slot or threaded contact: the common axis of shaft and hole.
    Axial {
        /// A point of the axis.
        point: [BigRational; 3],
        /// The direction of the axis as given.
        direction: [BigRational; 3],
        /// The direction as a primitive integer vector, first nonzero coordinate positive.
        direction_int: V3<BigInt>,
        /// The moment `point × direction_int` (with the direction, the Plücker
        /// coordinates of the axis line: equal for two contacts on one line).
        moment: [BigRational; 3],
        /// Threaded contacts: the lead per turn, positive for a right-hand thread.
        pitch: Option<BigRational>,
    },
}

/// A contact between two parts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Contact {
    /// Its name.
    pub name: String,
    /// Its type.
    pub kind: ContactKind,
    /// Its two part-contact relationships.
    pub relationships: [usize; 2],
    /// The two parts (for a planar contact: back, forward).
    pub parts: [usize; 2],
    /// The geometry.
    pub geometry: ContactGeometry,
}

impl Contact {
    /// The other part of the contact.
    pub fn other(&self, p: usize) -> usize {
        if self.parts[0] == p {
            self.parts[1]
        } else {
            self.parts[0]
        }
    }
}

/// The agent of an attachment: a part or a contact.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Agent {
    /// A part (a clip, a screw as a separate part …).
    Part(usize),
    /// A contact (a thread, a pressure fit …); often the attached contact itself.
    Contact(usize),
}

/// An attachment acting on a set of contacts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Attachment {
    /// Its name.
    pub name: String,
    /// Its type.
    pub kind: AttachmentKind,
    /// The contacts it attaches (targets), at least one.
    pub targets: Vec<usize>,
    /// Its agents, at least one.
    pub agents: Vec<Agent>,
    /// The parts blocking access to it.
    pub blocking: Vec<usize>,
}

/// What a relationship relates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RelationshipKind {
    /// A part and one of its contacts.
    PartContact {
        /// The part.
        part: usize,
        /// The contact.
        contact: usize,
    },
    /// An attachment and a contact it attaches.
    TargetAttachment {
        /// The attachment.
        attachment: usize,
        /// The contact.
        target: usize,
    },
    /// An attachment and its agent.
    AgentAttachment {
        /// The attachment.
        attachment: usize,
        /// The agent.
        agent: Agent,
    },
    /// An attachment and a part blocking access to it.
    BlockingPartAttachment {
        /// The attachment.
        attachment: usize,
        /// The blocking part.
        part: usize,
    },
}

impl RelationshipKind {
    /// The name in the JSON format.
    pub fn name(&self) -> &'static str {
        match self {
            RelationshipKind::PartContact { .. } => "part-contact",
            RelationshipKind::TargetAttachment { .. } => "target-attachment",
            RelationshipKind::AgentAttachment { .. } => "agent-attachment",
            RelationshipKind::BlockingPartAttachment { .. } => "blocking-part-attachment",
        }
    }
}

/// A relationship.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Relationship {
    /// Its name (`R1` …; generated names for the shorthand contain `/`).
    pub name: String,
    /// What it relates.
    pub kind: RelationshipKind,
}

/// A validated relational model.
#[derive(Clone, Debug)]
pub struct Model {
    /// The model's name, if given.
    pub name: Option<String>,
    /// P.
    pub parts: Vec<Part>,
    /// C.
    pub contacts: Vec<Contact>,
    /// A.
    pub attachments: Vec<Attachment>,
    /// R.
    pub relationships: Vec<Relationship>,
    /// The contacts of each part.
    pub part_contacts: Vec<Vec<usize>>,
    /// The attachments targeting each contact.
    pub contact_attachments: Vec<Vec<usize>>,
}

impl Model {
    /// The number of parts.
    pub fn len(&self) -> usize {
        self.parts.len()
    }

    /// Whether the model has no part (never true for a validated model).
    pub fn is_empty(&self) -> bool {
        self.parts.is_empty()
    }

    /// The index of the part with this name.
    pub fn part_index(&self, name: &str) -> Option<usize> {
        self.parts.iter().position(|p| p.name == name)
    }

    /// The part names of a list of indices.
    pub fn part_names(&self, parts: impl IntoIterator<Item = usize>) -> Vec<String> {
        parts
            .into_iter()
            .map(|i| self.parts[i].name.clone())
            .collect()
    }

    /// Whether every part has a polygon (the model carries planar geometry).
    pub fn has_planar_geometry(&self) -> bool {
        self.parts
            .iter()
            .all(|p| matches!(p.shape, Some(PartShape::Polygon(_))))
    }

    /// A part's polygon placed in the assembly frame (its location applied to
    /// the plane z = 0), if it has one. Exact.
    pub fn placed_polygon(&self, part: usize) -> Option<Vec<[BigRational; 2]>> {
        let p = &self.parts[part];
        let Some(PartShape::Polygon(pts)) = &p.shape else {
            return None;
        };
        Some(match &p.location {
            None => pts.clone(),
            Some(m) => pts
                .iter()
                .map(|[x, y]| {
                    [
                        &m[0][0] * x + &m[0][1] * y + &m[0][3],
                        &m[1][0] * x + &m[1][1] * y + &m[1][3],
                    ]
                })
                .collect(),
        })
    }
}
