//! Arrangements of the motion spaces: arcs on the circle S¹, great-circle arcs
//! on S², central hyperplanes in R^d (S⁵ for rigid motion).
//!
//! Depends on `exact` and the geometry modules.

mod s1;

pub use s1::{IndexArc, S1Arrangement, ccw_cmp_from, covers_open, covers_point, in_closed_arc};
