//! The errors of contact models: [`ContactError`] (an invalid model,
//! [`ContactModel::new`](super::ContactModel::new)) and [`PolyhedralContactError`] (contacts
//! of an invalid polyhedral assembly); the JSON format's errors are in `io::contact`.
//!
//! Part names are kept as read and quoted, escaped and truncated when shown
//! ([`crate::exact::text`]).

use crate::exact::text::{number, quote};
use num_rational::BigRational;
use std::error::Error;
use std::fmt;

/// A vector of a contact, as messages name it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContactVector {
    /// The contact point (of a point contact, a cylinder or a thread).
    Point,
    /// The normal.
    Normal,
    /// The axis of a cylinder or a thread.
    Axis,
    /// A vertex of a polygon contact, by index.
    PolygonVertex(usize),
}

impl fmt::Display for ContactVector {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ContactVector::Point => f.write_str("the point"),
            ContactVector::Normal => f.write_str("the normal"),
            ContactVector::Axis => f.write_str("the axis"),
            ContactVector::PolygonVertex(i) => write!(f, "polygon vertex {i}"),
        }
    }
}

/// What is wrong with one contact between two named parts ([`ContactError::Contact`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ContactProblem {
    /// A vector whose length is not the model's dimension.
    Length {
        /// The vector.
        vector: ContactVector,
        /// Its number of coordinates.
        found: usize,
        /// The model's dimension.
        dimension: usize,
    },
    /// The normal is the zero vector.
    ZeroNormal,
    /// A polygon contact without vertices.
    NoPolygonVertex,
    /// A polygon vertex off the plane through vertex 0 perpendicular to the normal.
    NotInPlane {
        /// The vertex's index.
        vertex: usize,
        /// The vertex.
        point: Vec<BigRational>,
        /// The normal.
        normal: Vec<BigRational>,
    },
    /// A planar cylinder (a pin) given an axis.
    PinWithAxis,
    /// A spatial cylinder without an axis.
    CylinderWithoutAxis,
    /// The axis is the zero vector.
    ZeroAxis,
    /// A thread in a planar model.
    PlanarThread,
}

fn vec_text(v: &[BigRational]) -> String {
    let s: Vec<String> = v.iter().map(number).collect();
    format!("({})", s.join(", "))
}

impl fmt::Display for ContactProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ContactProblem::Length {
                vector,
                found,
                dimension,
            } => write!(
                f,
                "{vector} has {found} coordinates, the model has dimension {dimension}"
            ),
            ContactProblem::ZeroNormal => f.write_str("the normal is zero"),
            ContactProblem::NoPolygonVertex => f.write_str("the polygon has no vertex"),
            ContactProblem::NotInPlane {
                vertex,
                point,
                normal,
            } => write!(
                f,
                "polygon vertex {vertex} {} is not in the plane through vertex 0 perpendicular to the normal {}",
                vec_text(point),
                vec_text(normal)
            ),
            ContactProblem::PinWithAxis => {
                f.write_str("a planar cylinder (pin) has no axis: it is perpendicular to the plane")
            }
            ContactProblem::CylinderWithoutAxis => f.write_str("the cylinder needs an axis"),
            ContactProblem::ZeroAxis => f.write_str("the axis is zero"),
            ContactProblem::PlanarThread => f.write_str("threads exist only in space"),
        }
    }
}

/// Why a contact model is invalid ([`ContactModel::new`](super::ContactModel::new)): the
/// model as a whole, or contact `contact` (its index in the model's list).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ContactError {
    /// A dimension other than 2 or 3.
    Dimension {
        /// The dimension given.
        found: usize,
    },
    /// Fewer than two parts.
    TooFewParts {
        /// The number of parts.
        found: usize,
    },
    /// A part whose name is empty.
    EmptyPartName {
        /// The part's index.
        part: usize,
    },
    /// Two parts with one name.
    DuplicatePartName {
        /// The name.
        name: String,
    },
    /// A contact naming a part index beyond the model's parts.
    UnknownPart {
        /// The contact.
        contact: usize,
    },
    /// A contact between a part and itself.
    SameParts {
        /// The contact.
        contact: usize,
        /// The part's name.
        part: String,
    },
    /// An `any_of` contact without alternatives.
    EmptyAnyOf {
        /// The contact.
        contact: usize,
    },
    /// An `any_of` alternative that is not a point or polygon contact.
    AlternativeKind {
        /// The contact.
        contact: usize,
        /// The alternative's index (nested `any_of` flattened).
        alternative: usize,
    },
    /// An `any_of` alternative between other parts than alternative 0.
    AlternativeParts {
        /// The contact.
        contact: usize,
        /// The alternative's index (nested `any_of` flattened).
        alternative: usize,
        /// Its two parts' names.
        parts: [String; 2],
        /// The two parts' names of alternative 0.
        first: [String; 2],
    },
    /// A problem of a contact between two parts.
    Contact {
        /// The contact.
        contact: usize,
        /// Its two parts' names.
        parts: [String; 2],
        /// The problem.
        problem: ContactProblem,
    },
}

fn pair_text(p: &[String; 2]) -> String {
    format!("({}, {})", quote(&p[0]), quote(&p[1]))
}

impl fmt::Display for ContactError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ContactError as E;
        match self {
            E::Dimension { found } => write!(f, "\"dimension\" must be 2 or 3, found {found}"),
            E::TooFewParts { found } => write!(
                f,
                "a contact model needs at least 2 parts, this one has {found}"
            ),
            E::EmptyPartName { part } => write!(f, "part {part} has an empty name"),
            E::DuplicatePartName { name } => write!(f, "two parts are named {}", quote(name)),
            E::UnknownPart { contact } => {
                write!(f, "contact {contact}: names a part that does not exist")
            }
            E::SameParts { contact, part } => {
                write!(f, "contact {contact}: both parts are {}", quote(part))
            }
            E::EmptyAnyOf { contact } => write!(f, "contact {contact}: any_of has no alternative"),
            E::AlternativeKind {
                contact,
                alternative,
            } => write!(
                f,
                "contact {contact}: any_of alternative {alternative} must be a point or polygon contact"
            ),
            E::AlternativeParts {
                contact,
                alternative,
                parts,
                first,
            } => write!(
                f,
                "contact {contact}: any_of alternative {alternative} is between {}, alternative 0 between {}: alternatives must be between the same two parts",
                pair_text(parts),
                pair_text(first)
            ),
            E::Contact {
                contact,
                parts,
                problem,
            } => write!(f, "contact {contact} {}: {problem}", pair_text(parts)),
        }
    }
}

impl Error for ContactError {}

/// Why contacts could not be computed (only for inputs that are not valid assemblies).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PolyhedralContactError {
    /// A piece whose vertices are coplanar.
    FlatPiece {
        /// The part's name.
        part: String,
        /// The piece's name.
        piece: String,
    },
    /// Two pieces of two parts overlap.
    Overlap {
        /// The two parts' names.
        parts: [String; 2],
        /// The two pieces' names.
        pieces: [String; 2],
    },
    /// The contacts found do not make a valid model.
    Model(ContactError),
}

impl fmt::Display for PolyhedralContactError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PolyhedralContactError::FlatPiece { part, piece } => {
                write!(f, "part {}: piece {} is flat", quote(part), quote(piece))
            }
            PolyhedralContactError::Overlap { parts, pieces } => write!(
                f,
                "parts {} and {} overlap (pieces {} and {})",
                quote(&parts[0]),
                quote(&parts[1]),
                quote(&pieces[0]),
                quote(&pieces[1])
            ),
            PolyhedralContactError::Model(e) => e.fmt(f),
        }
    }
}

impl Error for PolyhedralContactError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            // transparent: the inner error's message is this one's
            PolyhedralContactError::Model(e) => e.source(),
            _ => None,
        }
    }
}

impl From<ContactError> for PolyhedralContactError {
    fn from(e: ContactError) -> PolyhedralContactError {
        PolyhedralContactError::Model(e)
    }
}
