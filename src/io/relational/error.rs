//! The errors of the relational model format ([`ModelError`], from
//! [`parse_model`](super::parse_model) and [`model_from_json`](super::model_from_json)):
//! where in the model a problem is ([`Entity`]) and what it is ([`ModelProblem`], a
//! violation of the format or of the model's constraints).
//!
//! Names read from the file are kept as read and quoted, escaped and truncated when shown
//! (single quotes, [`crate::exact::text::quote_with`]).

use crate::exact::text::{bare_list, quote_list};
use crate::exact::{GridTooLarge, NumberError};
use crate::relational::{ContactKind, q};
use std::collections::BTreeSet;
use std::error::Error;
use std::fmt;
use std::sync::Arc;

/// The kind of a named entity of a relational model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EntityKind {
    /// A part.
    Part,
    /// A contact.
    Contact,
    /// An attachment.
    Attachment,
    /// A relationship.
    Relationship,
}

impl EntityKind {
    /// The word used in messages.
    pub fn word(self) -> &'static str {
        match self {
            EntityKind::Part => "part",
            EntityKind::Contact => "contact",
            EntityKind::Attachment => "attachment",
            EntityKind::Relationship => "relationship",
        }
    }
}

/// Where in a relational model a problem is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Entity {
    /// The model's top-level object.
    Model,
    /// An entity without a usable name, by kind and index in its list (shown 1-based:
    /// `part #2`).
    Numbered {
        /// Its kind.
        kind: EntityKind,
        /// Its index (0-based).
        index: usize,
    },
    /// A named entity (`contact 'C1'`).
    Named {
        /// Its kind.
        kind: EntityKind,
        /// Its name.
        name: String,
    },
    /// The axis object of a contact.
    Axis {
        /// The contact's name.
        contact: String,
    },
    /// The shape object of a part.
    Shape {
        /// The part's name.
        part: String,
    },
}

impl Entity {
    pub(crate) fn named(kind: EntityKind, name: &str) -> Entity {
        Entity::Named {
            kind,
            name: name.to_string(),
        }
    }
}

impl fmt::Display for Entity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Entity::Model => f.write_str("the model"),
            Entity::Numbered { kind, index } => write!(f, "{} #{}", kind.word(), index + 1),
            Entity::Named { kind, name } => write!(f, "{} {}", kind.word(), q(name)),
            Entity::Axis { contact } => write!(f, "contact {} axis", q(contact)),
            Entity::Shape { part } => write!(f, "part {} shape", q(part)),
        }
    }
}

/// A number (or a vector of three) of a relational model, as messages name it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelNumber {
    /// A planar contact's `normal`.
    Normal,
    /// The point of an axis.
    AxisPoint,
    /// The direction of an axis.
    AxisDirection,
    /// A threaded contact's `pitch`.
    Pitch,
    /// A vertex of a part's polygon.
    PolygonVertex,
    /// An entry of a part's `location`.
    Location,
}

impl fmt::Display for ModelNumber {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ModelNumber::Normal => "'normal'",
            ModelNumber::AxisPoint => "axis point",
            ModelNumber::AxisDirection => "axis direction",
            ModelNumber::Pitch => "'pitch'",
            ModelNumber::PolygonVertex => "polygon vertex",
            ModelNumber::Location => "location",
        })
    }
}

/// A violation of the relational model format or of the model's constraints
/// ([`ModelError::Invalid`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ModelProblem {
    /// Not a JSON object.
    NotAnObject {
        /// The kind of value found ([`crate::io::json::json_kind`]).
        found: &'static str,
    },
    /// A field that is not allowed here.
    UnknownField {
        /// The field's key.
        field: String,
        /// The allowed keys.
        allowed: &'static [&'static str],
    },
    /// A field that must be a string.
    NotAString {
        /// The field's key.
        key: &'static str,
        /// The kind of value found.
        found: &'static str,
    },
    /// A field that must be a list of names (or an entry of it that is not a name).
    NotANameList {
        /// The field's key.
        key: &'static str,
        /// The kind of value found.
        found: &'static str,
    },
    /// A top-level list field that is not a list.
    NotAList {
        /// The field's key.
        key: &'static str,
        /// The kind of value found.
        found: &'static str,
    },
    /// A number that is not exact.
    Number {
        /// Which number.
        what: ModelNumber,
        /// Why it is not a number.
        source: NumberError,
    },
    /// A vector that is not a list of 3 numbers.
    NotAVector3 {
        /// Which vector.
        what: ModelNumber,
    },
    /// An empty name.
    EmptyName,
    /// A name already given to another entity.
    NameUsed {
        /// The kind of the entity that has the name.
        by: EntityKind,
    },
    /// No `name`.
    MissingName,
    /// No parts at all.
    NoParts,
    /// No `type`.
    MissingType,
    /// A contact type that is not known.
    UnknownContactType {
        /// The type as read.
        found: String,
    },
    /// An axis object without `point` or `direction`.
    AxisMissing {
        /// The missing key.
        key: &'static str,
    },
    /// An `axis` of neither accepted form.
    AxisShape,
    /// A planar contact with an `axis` or a `pitch`.
    PlanarWithAxis,
    /// A planar contact without `normal`.
    PlanarWithoutNormal,
    /// A zero normal.
    ZeroNormal,
    /// A planar contact without `back` or `forward`.
    PlanarWithoutSides,
    /// An axial contact with a `normal`, `back` or `forward`.
    AxialWithNormal {
        /// The contact's kind.
        kind: ContactKind,
    },
    /// An axial contact without `axis`.
    AxialWithoutAxis {
        /// The contact's kind.
        kind: ContactKind,
    },
    /// A zero axis direction.
    ZeroAxis,
    /// A `pitch` on a contact that is not threaded.
    PitchNotThreaded,
    /// A zero pitch.
    ZeroPitch,
    /// A contact's shorthand `parts` naming one part twice.
    SelfContact {
        /// The part's name.
        part: String,
    },
    /// An attachment type that is not known.
    UnknownAttachmentType {
        /// The type as read.
        found: String,
    },
    /// A relationship field naming an entity of the wrong kind.
    WrongKind {
        /// The field's key.
        field: &'static str,
        /// The kind of the entity named.
        found: EntityKind,
        /// The name.
        name: String,
        /// The kinds accepted.
        expected: &'static [EntityKind],
    },
    /// A relationship field naming nothing defined.
    Undefined {
        /// The field's key.
        field: &'static str,
        /// The name.
        name: String,
    },
    /// A relationship without a field its type needs.
    RelationshipNeeds {
        /// The relationship's type.
        kind: String,
        /// The field's key.
        field: &'static str,
    },
    /// A relationship type that is not known.
    UnknownRelationshipType {
        /// The type as read.
        found: String,
    },
    /// A relationship with a field its type does not have.
    RelationshipHasNo {
        /// The relationship's type.
        kind: String,
        /// The field's key.
        field: &'static str,
    },
    /// A relationship equal to an earlier one.
    DuplicateRelationship {
        /// The earlier relationship's name.
        of: String,
    },
    /// A contact without exactly two part-contact relationships.
    PartContactCount {
        /// The names of its part-contact relationships.
        found: Vec<String>,
    },
    /// A contact whose two part-contact relationships relate it to one part.
    SamePart {
        /// The part's name.
        part: String,
    },
    /// `back` or `forward` naming a relationship that is not one of the contact's.
    SideNotOwnRelationship {
        /// `back` or `forward`.
        role: &'static str,
        /// The name.
        name: String,
    },
    /// `back` or `forward` naming a part that is not one of the contact's two.
    SideNotOwnPart {
        /// `back` or `forward`.
        role: &'static str,
        /// The name.
        name: String,
    },
    /// `back` or `forward` naming neither a part nor a relationship.
    SideUnknown {
        /// `back` or `forward`.
        role: &'static str,
        /// The name.
        name: String,
    },
    /// `back` and `forward` are the same part.
    SameSides,
    /// An attachment without a target-attachment relationship.
    NoTarget,
    /// An attachment without an agent-attachment relationship.
    NoAgent,
    /// A part without a part-contact relationship (in an assembly of two or more parts).
    NoPartContact,
    /// A redundant attribute list that disagrees with the relationships.
    ListMismatch {
        /// The attribute's key.
        attribute: &'static str,
        /// The names it lists.
        given: BTreeSet<String>,
        /// The names the relationships give.
        derived: BTreeSet<String>,
    },
    /// The graph of connections is not connected.
    NotConnected {
        /// The first part's name.
        first: String,
        /// The parts it does not reach.
        missing: Vec<String>,
    },
    /// The placed polygons' common grid is beyond [`crate::exact::max_grid_bits`].
    Grid(GridTooLarge),
    /// A `shape` that is not an object.
    ShapeNotObject,
    /// A `polygon` that is not a list.
    PolygonNotList,
    /// A polygon with fewer than 3 vertices.
    PolygonTooShort {
        /// The vertices found.
        found: usize,
    },
    /// A polygon vertex that is not `[x, y]`.
    PolygonVertexShape,
    /// A `shape` with neither `polygon` nor a `description` string.
    ShapeWithoutContent,
    /// A `location` that is not a 4×4 matrix.
    LocationShape,
    /// A `location` whose last row is not `0 0 0 1`.
    LocationLastRow,
    /// A `location` whose 3×3 block is not orthonormal.
    LocationNotOrthonormal,
    /// A `location` that is a reflection.
    LocationReflection,
}

fn names_text(s: &BTreeSet<String>) -> String {
    bare_list(s.iter().map(|x| x.as_str()))
}

impl fmt::Display for ModelProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ModelProblem as P;
        match self {
            P::NotAnObject { found } => write!(f, "expected an object, found {found}"),
            P::UnknownField { field, allowed } => write!(
                f,
                "unknown field {} (expected one of: {})",
                q(field),
                allowed.join(", ")
            ),
            P::NotAString { key, found } => write!(f, "'{key}' must be a string, found {found}"),
            P::NotANameList { key, found } => {
                write!(f, "'{key}' must be a list of names, found {found}")
            }
            P::NotAList { key, found } => write!(f, "'{key}' must be a list, found {found}"),
            P::Number { what, source } => write!(f, "{what}: {source}"),
            P::NotAVector3 { what } => write!(f, "{what} must be a list of 3 numbers"),
            P::EmptyName => f.write_str("empty name"),
            P::NameUsed { by } => write!(f, "name already used by a {}", by.word()),
            P::MissingName => f.write_str("missing 'name'"),
            P::NoParts => f.write_str("the model has no parts"),
            P::MissingType => f.write_str("missing 'type'"),
            P::UnknownContactType { found } => write!(
                f,
                "unknown contact type {} (expected planar, cylindrical, slot, threaded-cylindrical)",
                q(found)
            ),
            P::AxisMissing { key } => write!(f, "axis: missing '{key}'"),
            P::AxisShape => f.write_str(
                "'axis' must be [point, direction] or {\"point\": …, \"direction\": …}",
            ),
            P::PlanarWithAxis => {
                f.write_str("a planar contact has a 'normal', not an 'axis' or 'pitch'")
            }
            P::PlanarWithoutNormal => f.write_str("a planar contact needs a 'normal'"),
            P::ZeroNormal => f.write_str("the normal is the zero vector"),
            P::PlanarWithoutSides => f.write_str("a planar contact needs 'back' and 'forward'"),
            P::AxialWithNormal { kind } => write!(
                f,
                "a {} contact has an 'axis', not a 'normal', 'back' or 'forward'",
                kind.name()
            ),
            P::AxialWithoutAxis { kind } => write!(f, "a {} contact needs an 'axis'", kind.name()),
            P::ZeroAxis => f.write_str("the axis direction is the zero vector"),
            P::PitchNotThreaded => f.write_str("only a threaded contact has a 'pitch'"),
            P::ZeroPitch => f.write_str("the pitch is zero"),
            P::SelfContact { part } => write!(
                f,
                "a contact joins two different parts, not {} with itself",
                q(part)
            ),
            P::UnknownAttachmentType { found } => write!(
                f,
                "unknown attachment type {} (expected clip, pressure, screw, glue)",
                q(found)
            ),
            P::WrongKind {
                field,
                found,
                name,
                expected,
            } => write!(
                f,
                "'{field}' names {} {}, expected a {}",
                found.word(),
                q(name),
                expected
                    .iter()
                    .map(|k| k.word())
                    .collect::<Vec<_>>()
                    .join(" or ")
            ),
            P::Undefined { field, name } => {
                write!(f, "'{field}' names {}, which is not defined", q(name))
            }
            P::RelationshipNeeds { kind, field } => {
                write!(f, "a {kind} relationship needs '{field}'")
            }
            P::UnknownRelationshipType { found } => write!(
                f,
                "unknown relationship type {} (expected part-contact, target-attachment, agent-attachment, blocking-part-attachment)",
                q(found)
            ),
            P::RelationshipHasNo { kind, field } => {
                write!(f, "a {kind} relationship has no '{field}'")
            }
            P::DuplicateRelationship { of } => write!(f, "duplicates relationship {}", q(of)),
            P::PartContactCount { found } => {
                let list = bare_list(found.iter().map(|s| s.as_str()));
                write!(
                    f,
                    "has {} part-contact relationships ({}), expected exactly two",
                    found.len(),
                    if list.is_empty() { "none" } else { &list }
                )
            }
            P::SamePart { part } => write!(
                f,
                "both part-contact relationships relate it to part {}",
                q(part)
            ),
            P::SideNotOwnRelationship { role, name } => write!(
                f,
                "'{role}' names relationship {}, which is not one of its part-contact relationships",
                q(name)
            ),
            P::SideNotOwnPart { role, name } => write!(
                f,
                "'{role}' names part {}, which is not one of its two parts",
                q(name)
            ),
            P::SideUnknown { role, name } => write!(
                f,
                "'{role}' names {}, which is neither a part nor a relationship",
                q(name)
            ),
            P::SameSides => f.write_str("'back' and 'forward' are the same part"),
            P::NoTarget => f.write_str(
                "has no target-attachment relationship (at least one is required)",
            ),
            P::NoAgent => {
                f.write_str("has no agent-attachment relationship (at least one is required)")
            }
            P::NoPartContact => f.write_str(
                "has no part-contact relationship (every part of an assembly of two or more parts needs one)",
            ),
            P::ListMismatch {
                attribute,
                given,
                derived,
            } => write!(
                f,
                "'{attribute}' lists ({}) but the relationships give ({})",
                names_text(given),
                names_text(derived)
            ),
            P::NotConnected { first, missing } => write!(
                f,
                "the graph of connections is not connected: no contact path from part {} to {}",
                q(first),
                quote_list(missing.iter().map(|s| s.as_str()), '\'')
            ),
            P::Grid(e) => write!(f, "the parts' polygons: {e}"),
            P::ShapeNotObject => {
                f.write_str("'shape' must be {\"polygon\": …} or {\"description\": …}")
            }
            P::PolygonNotList => f.write_str("'polygon' must be a list of [x, y] points"),
            P::PolygonTooShort { .. } => f.write_str("a polygon needs at least 3 vertices"),
            P::PolygonVertexShape => f.write_str("a polygon vertex must be [x, y]"),
            P::ShapeWithoutContent => {
                f.write_str("'shape' must be {\"polygon\": …} or {\"description\": \"…\"}")
            }
            P::LocationShape => {
                f.write_str("'location' must be a 4×4 matrix (4 rows of 4 numbers)")
            }
            P::LocationLastRow => f.write_str("the last row of 'location' must be 0 0 0 1"),
            P::LocationNotOrthonormal => f.write_str(
                "'location' is not a rigid motion (its 3×3 block is not orthonormal)",
            ),
            P::LocationReflection => {
                f.write_str("'location' is a reflection (determinant −1), not a rigid motion")
            }
        }
    }
}

impl Error for ModelProblem {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            ModelProblem::Number { source, .. } => Some(source),
            ModelProblem::Grid(e) => Some(e),
            _ => None,
        }
    }
}

/// Why a relational model was refused ([`super::parse_model`], [`super::model_from_json`]).
#[derive(Clone, Debug)]
pub enum ModelError {
    /// The text is not JSON.
    Json(Arc<serde_json::Error>),
    /// A violation of the format or of the model's constraints, naming the entity (when the
    /// problem concerns one).
    Invalid {
        /// Where the problem is.
        entity: Option<Entity>,
        /// The problem.
        problem: ModelProblem,
    },
}

impl ModelError {
    pub(crate) fn at(entity: Entity, problem: ModelProblem) -> ModelError {
        ModelError::Invalid {
            entity: Some(entity),
            problem,
        }
    }

    pub(crate) fn top(problem: ModelProblem) -> ModelError {
        ModelError::Invalid {
            entity: None,
            problem,
        }
    }

    /// The problem, unless the text is not JSON.
    pub fn problem(&self) -> Option<&ModelProblem> {
        match self {
            ModelError::Json(_) => None,
            ModelError::Invalid { problem, .. } => Some(problem),
        }
    }

    /// The entity the problem concerns, if any.
    pub fn entity(&self) -> Option<&Entity> {
        match self {
            ModelError::Json(_) => None,
            ModelError::Invalid { entity, .. } => entity.as_ref(),
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Json(e) => write!(f, "not valid JSON: {e}"),
            ModelError::Invalid {
                entity: Some(e),
                problem,
            } => write!(f, "{e}: {problem}"),
            ModelError::Invalid {
                entity: None,
                problem,
            } => problem.fmt(f),
        }
    }
}

impl Error for ModelError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            ModelError::Json(e) => Some(e.as_ref()),
            ModelError::Invalid { problem, .. } => problem.source(),
        }
    }
}

impl From<serde_json::Error> for ModelError {
    fn from(e: serde_json::Error) -> ModelError {
        ModelError::Json(Arc::new(e))
    }
}
