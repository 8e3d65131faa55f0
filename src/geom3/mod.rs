//! Three-dimensional geometry: exact convex hulls, parts made of convex pieces, merging a
//! part's pieces into fewer convex pieces (`merge.rs`), blocked regions of directions on S²
//! (generated assemblies are in [`crate::families`]).
//!
//! Generic over [`crate::exact::Kernel3`]; validation runs on an exact kernel.
//! Depends on `exact` only.

mod assembly;
mod blocked;
mod hull;
mod merge;

pub use assembly::{
    Assembly3, Assembly3Error, FaceProblem, Part3, PartInput3, PieceInput, RatPoint3,
    interior_witness3,
};
pub use blocked::{
    Blocked3, OriginPosition3, blocked_cone, blocked_cone_of, blocked_cone_of_hull, blocked_region,
    minkowski_points, origin, region_contains,
};
pub use hull::{Hull, HullError, HullFacet, P3};
pub use merge::{MAX_GENERAL_TESTS, MergeCounts, Piece, box_extent, merge_pieces};
