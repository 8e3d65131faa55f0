//! Arrangements of the motion spaces: arcs on the circle S¹, great-circle arcs
//! on S², central hyperplanes in R^d (S⁵ for rigid motion).
//!
//! Depends on `exact` and the geometry modules.

pub mod hyperplane;
mod s1;
mod s2;
mod sort;

pub use s1::{
    IndexArc, S1Arrangement, S1SanityError, ccw_cmp_from, covers_open, covers_point, in_closed_arc,
};
pub use s2::{
    CircleArc, S2Arrangement, S2Edge, S2SanityError, S2Vertex, SphericalRegion, TrueEdge, TrueFace,
    arc_midpoint, ccw_cmp_on_circle, in_region, in_set, on_arc,
};
pub use sort::merge_sort_by;
