//! Polyhedral convex cones in R³: the ten shapes of Table 4 and procedures
//! SOLVE / INTER (Homem de Mello & Sanderson, Appendix I, Figures 18–22).
//!
//! The cone of incremental translations left free by planar contacts with
//! inner normals `nᵢ` is `{x : x·nᵢ ≥ 0}`; [`solve`] builds it one halfspace
//! at a time and returns its shape with minimal tangential and point
//! representations. Everything is exact on integer vectors of the number layer
//! ([`crate::exact::num`]: `i128` within the bound
//! [`CONE_I128_BITS`](crate::exact::num::bounds::CONE_I128_BITS), big integers beyond),
//! with its vector helpers (re-exported here). Depends on `exact` only.

mod inter;
mod shape;
mod solve;

pub use crate::exact::num::vec::{
    V3, convert, cross, dot, dot_sign, is_zero, neg, orient, parallel, perp_basis, primitive,
    primitive_rational, to_big, triple_sign,
};
pub use inter::inter;
pub use shape::{Cone, Representations, Shape};
pub use solve::{Solution, fits_small, solve, solve_in, solve_steps_in};
