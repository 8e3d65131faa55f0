//! Arrangements of the motion spaces: arcs on the circle S¹, great-circle arcs
//! on S², central hyperplanes in R^d (S⁵ for rigid motion).
//!
//! Depends on `exact` and the geometry modules.

pub mod hyperplane;
