//! The errors of the assembly readers: one enum per format ([`Assembly2JsonError`],
//! [`Assembly3JsonError`], [`ObjError`]) and [`InputError`], what every reader returns: a
//! format error, a JSON syntax error, a grid beyond the limit, or an invalid assembly.
//!
//! The messages name the part (quoted and truncated, [`crate::exact::text::quote`]), the
//! polygon or piece, the vertex, and for OBJ the line (1-based); the caller adds the file.

use crate::exact::text::quote;
use crate::exact::{GridTooLarge, NumberError};
use crate::geom2::AssemblyError;
use crate::geom3::Assembly3Error;
use std::error::Error;
use std::fmt;
use std::sync::Arc;

/// An input problem: the format's own error, or the error of a layer below it.
#[derive(Clone, Debug)]
pub enum InputError {
    /// The text is not JSON (`serde_json`'s error, with its line and column).
    Json(Arc<serde_json::Error>),
    /// The planar JSON format.
    Assembly2Json(Assembly2JsonError),
    /// The polyhedral JSON format.
    Assembly3Json(Assembly3JsonError),
    /// The OBJ format.
    Obj(ObjError),
    /// The model's common grid is beyond [`crate::exact::max_grid_bits`].
    Grid(GridTooLarge),
    /// The planar assembly is invalid ([`crate::geom2::Assembly2::new`]).
    Assembly2(AssemblyError),
    /// The polyhedral assembly is invalid ([`crate::geom3::Assembly3::new`]).
    Assembly3(Assembly3Error),
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InputError::Json(e) => write!(f, "invalid JSON: {e}"),
            InputError::Assembly2Json(e) => e.fmt(f),
            InputError::Assembly3Json(e) => e.fmt(f),
            InputError::Obj(e) => e.fmt(f),
            InputError::Grid(e) => e.fmt(f),
            InputError::Assembly2(e) => e.fmt(f),
            InputError::Assembly3(e) => e.fmt(f),
        }
    }
}

impl Error for InputError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            InputError::Json(e) => Some(e.as_ref()),
            // transparent: the inner error's message is this one's
            InputError::Assembly2Json(e) => e.source(),
            InputError::Assembly3Json(e) => e.source(),
            InputError::Obj(e) => e.source(),
            InputError::Grid(e) => e.source(),
            InputError::Assembly2(e) => e.source(),
            InputError::Assembly3(e) => e.source(),
        }
    }
}

impl From<serde_json::Error> for InputError {
    fn from(e: serde_json::Error) -> InputError {
        InputError::Json(Arc::new(e))
    }
}

impl From<Assembly2JsonError> for InputError {
    fn from(e: Assembly2JsonError) -> InputError {
        InputError::Assembly2Json(e)
    }
}

impl From<Assembly3JsonError> for InputError {
    fn from(e: Assembly3JsonError) -> InputError {
        InputError::Assembly3Json(e)
    }
}

impl From<ObjError> for InputError {
    fn from(e: ObjError) -> InputError {
        InputError::Obj(e)
    }
}

impl From<GridTooLarge> for InputError {
    fn from(e: GridTooLarge) -> InputError {
        InputError::Grid(e)
    }
}

impl From<AssemblyError> for InputError {
    fn from(e: AssemblyError) -> InputError {
        InputError::Assembly2(e)
    }
}

impl From<Assembly3Error> for InputError {
    fn from(e: Assembly3Error) -> InputError {
        InputError::Assembly3(e)
    }
}

/// A vertex in a JSON assembly: the part's name, the polygon (or piece) and the vertex.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VertexAt {
    /// The part's name.
    pub part: String,
    /// The polygon (or, in the polyhedral format, the piece), by index in the part.
    pub ring: usize,
    /// The vertex, by index in the polygon or piece.
    pub vertex: usize,
}

/// A violation of the planar JSON format ([`crate::io::parts_from_json`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Assembly2JsonError {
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
    /// No `"parts"`.
    MissingParts,
    /// `"parts"` is not an array.
    PartsNotArray {
        /// The kind of value found.
        found: &'static str,
    },
    /// A part is not an object.
    PartNotObject {
        /// The part's index.
        part: usize,
        /// The kind of value found.
        found: &'static str,
    },
    /// A part's `"name"` is not a string.
    PartNameNotString {
        /// The part's index.
        part: usize,
        /// The kind of value found.
        found: &'static str,
    },
    /// A part without `"name"`.
    PartWithoutName {
        /// The part's index.
        part: usize,
    },
    /// A part's `"polygons"` is not an array.
    PolygonsNotArray {
        /// The part's name.
        part: String,
        /// The kind of value found.
        found: &'static str,
    },
    /// A part with both `"polygon"` and `"polygons"`.
    BothPolygonKeys {
        /// The part's name.
        part: String,
    },
    /// A part with neither `"polygon"` nor `"polygons"`.
    NoPolygonKey {
        /// The part's name.
        part: String,
    },
    /// A polygon that is not an array of vertices.
    PolygonNotArray {
        /// The part's name.
        part: String,
        /// The polygon's index in the part.
        polygon: usize,
        /// The kind of value found.
        found: &'static str,
    },
    /// A vertex that is not a point.
    Vertex(VertexError),
}

/// A vertex of either JSON format that is not a point: where it is, how many coordinates a
/// vertex has there, and what is wrong (the [`Assembly2JsonError::Vertex`] and
/// [`Assembly3JsonError::Vertex`] variants; the one reader is `io::json::vertex_from_json`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VertexError {
    /// The vertex.
    pub at: VertexAt,
    /// The coordinates a vertex has here: 2 in a polygon of a planar part, 3 in a piece of a
    /// polyhedral one.
    pub dim: usize,
    /// What is wrong.
    pub problem: VertexProblem,
}

/// What is wrong with a vertex ([`VertexError`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum VertexProblem {
    /// Not an array.
    NotArray {
        /// The kind of value found ([`crate::io::json::json_kind`]).
        found: &'static str,
    },
    /// An array of another length than [`VertexError::dim`].
    Length {
        /// The number of coordinates found.
        found: usize,
    },
    /// A coordinate that is not an exact number.
    Coordinate(NumberError),
}

impl fmt::Display for VertexError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (ring, xyz) = if self.dim == 2 {
            ("polygon", "[x, y]")
        } else {
            ("piece", "[x, y, z]")
        };
        let (part, i, v) = (quote(&self.at.part), self.at.ring, self.at.vertex);
        write!(f, "part {part}: {ring} {i} vertex {v}: ")?;
        match &self.problem {
            VertexProblem::NotArray { found } => write!(f, "a vertex must be {xyz}, found {found}"),
            VertexProblem::Length { found } => {
                write!(
                    f,
                    "a vertex must have {} coordinates, found {found}",
                    self.dim
                )
            }
            VertexProblem::Coordinate(source) => write!(f, "{source}"),
        }
    }
}

impl Error for VertexError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match &self.problem {
            VertexProblem::Coordinate(source) => Some(source),
            _ => None,
        }
    }
}

impl fmt::Display for Assembly2JsonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use Assembly2JsonError as E;
        match self {
            E::NotAnObject { found } => {
                write!(f, "the document must be an object, found {found}")
            }
            E::NameNotString { found } => write!(f, "\"name\" must be a string, found {found}"),
            E::MissingParts => f.write_str("missing \"parts\""),
            E::PartsNotArray { found } => write!(f, "\"parts\" must be an array, found {found}"),
            E::PartNotObject { part, found } => {
                write!(f, "part {part} must be an object, found {found}")
            }
            E::PartNameNotString { part, found } => {
                write!(f, "part {part}: \"name\" must be a string, found {found}")
            }
            E::PartWithoutName { part } => write!(f, "part {part} has no \"name\""),
            E::PolygonsNotArray { part, found } => write!(
                f,
                "part {}: \"polygons\" must be an array of polygons, found {found}",
                quote(part)
            ),
            E::BothPolygonKeys { part } => write!(
                f,
                "part {} has both \"polygon\" and \"polygons\"",
                quote(part)
            ),
            E::NoPolygonKey { part } => write!(
                f,
                "part {} has neither \"polygon\" nor \"polygons\"",
                quote(part)
            ),
            E::PolygonNotArray {
                part,
                polygon,
                found,
            } => write!(
                f,
                "part {}: polygon {polygon} must be an array of vertices, found {found}",
                quote(part)
            ),
            E::Vertex(e) => e.fmt(f),
        }
    }
}

impl Error for Assembly2JsonError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            Assembly2JsonError::Vertex(e) => e.source(),
            _ => None,
        }
    }
}

/// A violation of the polyhedral JSON format ([`crate::io::parts3_from_json`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Assembly3JsonError {
    /// The document is not an object.
    NotAnObject {
        /// The kind of value found ([`crate::io::json::json_kind`]).
        found: &'static str,
    },
    /// No `"parts"` array.
    MissingParts,
    /// A part without a `"name"` string.
    PartWithoutName {
        /// The part's index.
        part: usize,
    },
    /// A part whose `"pieces"` is missing or not an array.
    PiecesNotArray {
        /// The part's name.
        part: String,
    },
    /// A piece without a `"vertices"` array.
    PieceWithoutVertices {
        /// The part's name.
        part: String,
        /// The piece's index in the part.
        piece: usize,
    },
    /// A vertex that is not a point (`at.ring` is the piece).
    Vertex(VertexError),
}

impl fmt::Display for Assembly3JsonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use Assembly3JsonError as E;
        match self {
            E::NotAnObject { found } => {
                write!(f, "the document must be an object, found {found}")
            }
            E::MissingParts => f.write_str("missing \"parts\" array"),
            E::PartWithoutName { part } => write!(f, "part {part} has no \"name\" string"),
            E::PiecesNotArray { part } => write!(
                f,
                "part {}: \"pieces\" must be an array of pieces",
                quote(part)
            ),
            E::PieceWithoutVertices { part, piece } => write!(
                f,
                "part {}: piece {piece} has no \"vertices\" array",
                quote(part)
            ),
            E::Vertex(e) => e.fmt(f),
        }
    }
}

impl Error for Assembly3JsonError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            Assembly3JsonError::Vertex(e) => e.source(),
            _ => None,
        }
    }
}

/// A violation of the OBJ format ([`crate::io::parts3_from_obj`]); `line` is 1-based.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ObjError {
    /// `o` without a name.
    PartWithoutName {
        /// The line.
        line: usize,
    },
    /// `g` before any part.
    GroupBeforePart {
        /// The line.
        line: usize,
    },
    /// A `v` statement without 3, 4 or 6 numbers.
    VertexArity {
        /// The line.
        line: usize,
        /// The numbers found.
        found: usize,
    },
    /// A number that is not an exact number.
    Number {
        /// The line.
        line: usize,
        /// Why it is not a number.
        source: NumberError,
    },
    /// A homogeneous vertex weight other than 1.
    Weight {
        /// The line.
        line: usize,
    },
    /// A face index that is not an integer.
    BadFaceIndex {
        /// The line.
        line: usize,
        /// The token as read.
        token: String,
    },
    /// A face index that refers to no vertex read so far.
    FaceIndexOutOfRange {
        /// The line.
        line: usize,
        /// The index as written (1-based, or negative from the end).
        index: i64,
    },
    /// A face with fewer than three vertices.
    ShortFace {
        /// The line.
        line: usize,
        /// The vertices found.
        found: usize,
    },
    /// A free-form geometry statement ([`crate::io::OBJ_FREE_FORM`]).
    FreeForm {
        /// The line.
        line: usize,
        /// The statement's keyword.
        keyword: String,
    },
    /// A statement that is neither read nor ignored.
    UnknownStatement {
        /// The line.
        line: usize,
        /// The statement (comment removed, trimmed).
        statement: String,
    },
    /// A part without vertices.
    PartWithoutVertices {
        /// The part's name.
        part: String,
    },
}

impl fmt::Display for ObjError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ObjError as E;
        match self {
            E::PartWithoutName { line } => write!(f, "line {line}: 'o' needs a name"),
            E::GroupBeforePart { line } => write!(f, "line {line}: 'g' before any part"),
            E::VertexArity { line, found } => write!(
                f,
                "line {line}: a vertex is 'v x y z', 'v x y z w' or 'v x y z r g b', found {found} numbers"
            ),
            E::Number { line, source } => write!(f, "line {line}: {source}"),
            E::Weight { line } => write!(
                f,
                "line {line}: homogeneous vertex weights other than 1 are not supported"
            ),
            E::BadFaceIndex { line, token } => {
                write!(f, "line {line}: bad face index {}", quote(token))
            }
            E::FaceIndexOutOfRange { line, index } => {
                write!(f, "line {line}: face index {index} refers to no vertex")
            }
            E::ShortFace { line, found } => write!(
                f,
                "line {line}: a face needs at least 3 vertices, found {found}"
            ),
            E::FreeForm { line, keyword } => write!(
                f,
                "line {line}: free-form geometry ({}) is not supported: give the pieces as vertices and faces",
                quote(keyword)
            ),
            E::UnknownStatement { line, statement } => write!(
                f,
                "line {line}: unknown OBJ statement {} (expected o, g, v, f, or one that is ignored: {})",
                quote(statement),
                super::OBJ_IGNORED.join(" ")
            ),
            E::PartWithoutVertices { part } => write!(f, "part {} has no vertices", quote(part)),
        }
    }
}

impl Error for ObjError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            ObjError::Number { source, .. } => Some(source),
            _ => None,
        }
    }
}
