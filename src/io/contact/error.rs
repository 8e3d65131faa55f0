//! The errors of the contact-model JSON format ([`ContactJsonError`]): the contact (by
//! index), its parts (quoted, escaped and truncated: [`crate::exact::text`]), the field and
//! the problem; a valid format describing an invalid model is a [`ContactError`].

use crate::contact::ContactError;
use crate::exact::text::{quote, quote_inner};
use crate::exact::{GridTooLarge, NumberError};
use std::error::Error;
use std::fmt;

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
