//! The errors of contact models: [`ContactError`] (an invalid model,
//! [`ContactModel::new`](super::ContactModel::new)), [`ContactJsonError`] (the JSON format,
//! [`contact_model_from_json`](super::contact_model_from_json)) and
//! [`PolyhedralContactError`] (contacts of an invalid polyhedral assembly).
//!
//! Part names are kept as read and quoted, escaped and truncated when shown
//! ([`crate::exact::text`]).

use crate::exact::text::{number, quote, quote_inner};
use crate::exact::{GridTooLarge, NumberError};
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

/// A field of a contact in the JSON format, as messages name it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContactField {
    /// A top-level field of the contact (`"point"`, `"normal"`).
    Key(&'static str),
    /// A vertex of `"polygon"`, by index.
    PolygonVertex(usize),
    /// A field of a nested object (`"cylinder"."axis"`).
    Nested(&'static str, &'static str),
}

impl fmt::Display for ContactField {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ContactField::Key(k) => write!(f, "\"{k}\""),
            ContactField::PolygonVertex(i) => write!(f, "\"polygon\"[{i}]"),
            ContactField::Nested(o, k) => write!(f, "\"{o}\".\"{k}\""),
        }
    }
}

/// A format problem of a contact before its two parts are known
/// ([`ContactJsonError::Contact`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ContactJsonProblem {
    /// The contact is not an object.
    NotAnObject {
        /// The kind of value found ([`crate::io::json::json_kind`]).
        found: &'static str,
    },
    /// `any_of` nested more than 32 deep.
    AnyOfTooDeep,
    /// `"any_of"` is not an array.
    AnyOfNotArray {
        /// The kind of value found.
        found: &'static str,
    },
    /// Neither `"parts"` nor `"any_of"`.
    MissingParts,
    /// `"parts"` is not an array of two names.
    PartsNotPair {
        /// The kind of value found.
        found: &'static str,
    },
    /// An entry of `"parts"` is not a string.
    PartNotName {
        /// The entry's index (0 or 1).
        index: usize,
        /// The kind of value found.
        found: &'static str,
    },
    /// A part name that is not one of the model's parts.
    UnknownPart {
        /// The name.
        name: String,
    },
    /// Both parts are the same.
    SameParts {
        /// The part's name.
        name: String,
    },
}

impl fmt::Display for ContactJsonProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ContactJsonProblem as P;
        match self {
            P::NotAnObject { found } => write!(f, "must be an object, found {found}"),
            P::AnyOfTooDeep => f.write_str("any_of nested too deeply"),
            P::AnyOfNotArray { found } => write!(f, "\"any_of\" must be an array, found {found}"),
            P::MissingParts => f.write_str("missing \"parts\" (or \"any_of\")"),
            P::PartsNotPair { found } => write!(
                f,
                "\"parts\" must be an array of two part names, found {found}"
            ),
            P::PartNotName { index, found } => {
                write!(f, "\"parts\"[{index}] must be a name, found {found}")
            }
            P::UnknownPart { name } => write!(f, "unknown part {}", quote(name)),
            P::SameParts { name } => write!(f, "both parts are {}", quote(name)),
        }
    }
}

/// A format problem of a contact between two known parts ([`ContactJsonError::Pair`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ContactPairProblem {
    /// A missing field (`"normal"`).
    Missing {
        /// The field's key.
        key: &'static str,
    },
    /// `"polygon"` is not an array.
    PolygonNotArray {
        /// The kind of value found.
        found: &'static str,
    },
    /// `"cylinder"` or `"thread"` is not an object.
    NotAnObject {
        /// The key.
        key: &'static str,
        /// The kind of value found.
        found: &'static str,
    },
    /// A missing field of `"cylinder"` or `"thread"`.
    MissingNested {
        /// The outer key.
        outer: &'static str,
        /// The missing key.
        key: &'static str,
    },
    /// A vector field that is not an array.
    NotAVector {
        /// The field.
        field: ContactField,
        /// The kind of value found.
        found: &'static str,
    },
    /// A coordinate (or the pitch) that is not a JSON number or string.
    NotANumber {
        /// The field.
        field: ContactField,
        /// The coordinate's index (`None` for the pitch, a single number).
        index: Option<usize>,
        /// The kind of value found.
        found: &'static str,
    },
    /// A coordinate (or the pitch) whose text is not an exact number.
    Number {
        /// The field.
        field: ContactField,
        /// The coordinate's index (`None` for the pitch, a single number).
        index: Option<usize>,
        /// Why it is not a number.
        source: NumberError,
    },
    /// None of `"point"`, `"polygon"`, `"cylinder"`, `"thread"`.
    NoGeometry,
}

fn field_at(
    f: &mut fmt::Formatter<'_>,
    field: &ContactField,
    index: &Option<usize>,
) -> fmt::Result {
    match index {
        Some(i) => write!(f, "{field}[{i}]: "),
        None => write!(f, "{field}: "),
    }
}

impl fmt::Display for ContactPairProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ContactPairProblem as P;
        match self {
            P::Missing { key } => write!(f, "missing \"{key}\""),
            P::PolygonNotArray { found } => {
                write!(f, "\"polygon\" must be an array of points, found {found}")
            }
            P::NotAnObject { key, found } => {
                write!(f, "\"{key}\" must be an object, found {found}")
            }
            P::MissingNested { outer, key } => write!(f, "\"{outer}\" needs \"{key}\""),
            P::NotAVector { field, found } => {
                write!(f, "{field} must be an array of numbers, found {found}")
            }
            P::NotANumber {
                field,
                index,
                found,
            } => {
                field_at(f, field, index)?;
                write!(f, "expected a number, found {found}")
            }
            P::Number {
                field,
                index,
                source,
            } => {
                field_at(f, field, index)?;
                write!(f, "{source}")
            }
            P::NoGeometry => {
                f.write_str("needs \"point\", \"polygon\", \"cylinder\" or \"thread\"")
            }
        }
    }
}

impl Error for ContactPairProblem {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            ContactPairProblem::Number { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// The value found where `"dimension"` should be 2 or 3.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DimensionFound {
    /// A number other than 2 or 3, as written.
    Number(String),
    /// A value that is not a number, by kind.
    Kind(&'static str),
}

/// A violation of the contact model JSON format
/// ([`contact_model_from_json`](super::contact_model_from_json)), or of the model it
/// describes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ContactJsonError {
    /// The document is not an object.
    NotAnObject {
        /// The kind of value found ([`crate::io::json::json_kind`]).
        found: &'static str,
    },
    /// `"name"` is not a string.
    NameNotString {
        /// The kind of value found.
        found: &'static str,
    },
    /// No `"dimension"`.
    MissingDimension,
    /// `"dimension"` is not 2 or 3.
    Dimension {
        /// What was found.
        found: DimensionFound,
    },
    /// No `"parts"`.
    MissingParts,
    /// `"parts"` is not an array.
    PartsNotArray {
        /// The kind of value found.
        found: &'static str,
    },
    /// A part given as an object without a `"name"` string.
    PartWithoutName {
        /// The part's index.
        part: usize,
    },
    /// A part that is neither a name nor an object.
    PartNotName {
        /// The part's index.
        part: usize,
        /// The kind of value found.
        found: &'static str,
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
    /// No `"contacts"`.
    MissingContacts,
    /// `"contacts"` is not an array.
    ContactsNotArray {
        /// The kind of value found.
        found: &'static str,
    },
    /// A contact's problem, before its parts are known.
    Contact {
        /// The contact's index.
        contact: usize,
        /// The problem.
        problem: ContactJsonProblem,
    },
    /// A contact's problem, naming its two parts.
    Pair {
        /// The contact's index.
        contact: usize,
        /// Its two parts' names.
        parts: [String; 2],
        /// The problem.
        problem: ContactPairProblem,
    },
    /// The common grid of the model's numbers is beyond [`crate::exact::max_grid_bits`].
    Grid(GridTooLarge),
    /// The model described is invalid.
    Model(ContactError),
}

impl fmt::Display for ContactJsonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ContactJsonError as E;
        match self {
            E::NotAnObject { found } => write!(f, "the document must be an object, found {found}"),
            E::NameNotString { found } => write!(f, "\"name\" must be a string, found {found}"),
            E::MissingDimension => f.write_str("missing \"dimension\" (2 or 3)"),
            E::Dimension { found } => {
                f.write_str("\"dimension\" must be 2 or 3, found ")?;
                match found {
                    DimensionFound::Number(n) => f.write_str(&quote(n)),
                    DimensionFound::Kind(k) => f.write_str(k),
                }
            }
            E::MissingParts => f.write_str("missing \"parts\""),
            E::PartsNotArray { found } => {
                write!(f, "\"parts\" must be an array of names, found {found}")
            }
            E::PartWithoutName { part } => write!(f, "part {part} has no \"name\""),
            E::PartNotName { part, found } => {
                write!(f, "part {part} must be a name, found {found}")
            }
            E::EmptyPartName { part } => write!(f, "part {part} has an empty name"),
            E::DuplicatePartName { name } => write!(f, "two parts are named {}", quote(name)),
            E::MissingContacts => f.write_str("missing \"contacts\""),
            E::ContactsNotArray { found } => {
                write!(f, "\"contacts\" must be an array, found {found}")
            }
            E::Contact { contact, problem } => write!(f, "contact {contact}: {problem}"),
            // the names are escaped twice here (as the format reader has always written
            // them): `quote` of the name escaped without its quotes
            E::Pair {
                contact,
                parts,
                problem,
            } => write!(
                f,
                "contact {contact} ({}, {}): {problem}",
                quote(&quote_inner(&parts[0], '"')),
                quote(&quote_inner(&parts[1], '"'))
            ),
            E::Grid(e) => e.fmt(f),
            E::Model(e) => e.fmt(f),
        }
    }
}

impl Error for ContactJsonError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            ContactJsonError::Pair { problem, .. } => problem.source(),
            // transparent: the inner error's message is this one's
            ContactJsonError::Grid(e) => e.source(),
            ContactJsonError::Model(e) => e.source(),
            _ => None,
        }
    }
}

impl From<ContactError> for ContactJsonError {
    fn from(e: ContactError) -> ContactJsonError {
        ContactJsonError::Model(e)
    }
}

impl From<GridTooLarge> for ContactJsonError {
    fn from(e: GridTooLarge) -> ContactJsonError {
        ContactJsonError::Grid(e)
    }
}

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
