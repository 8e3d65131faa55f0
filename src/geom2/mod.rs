//! Planar geometry: polygons, convex decomposition, Minkowski differences,
//! blocked arcs of directions, planar assemblies.
//!
//! Everything is generic over a [`crate::exact::Kernel`]; validation and
//! decomposition run on an exact kernel. Depends on `exact` only.

mod assembly;
mod blocked;
mod clip;
mod convex;
mod minkowski;
mod polygon;
mod triangulate;

pub use assembly::{Assembly2, AssemblyError, Part2, PartInput};
pub use blocked::{Blocked, OpenArc, OriginPosition, blocked_arc};
pub use clip::{RatPoint, convex_intersection, interior_witness};
pub use convex::convex_pieces;
pub use minkowski::{MinkowskiVertex, minkowski_difference};
pub use polygon::{
    P2, PolygonError, drop_straight, is_convex_ccw, lowest_leftmost, normalize_ring, segments_meet,
};
pub use triangulate::{NoEar, triangulate};
