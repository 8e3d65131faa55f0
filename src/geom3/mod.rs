//! Three-dimensional geometry: exact convex hulls, parts made of convex pieces,
//! blocked regions of directions on S², deterministic generators of assemblies.
//!
//! Generic over [`crate::exact::Kernel3`]; validation runs on an exact kernel.
//! Depends on `exact` only.

mod assembly;
mod blocked;
mod generate;
mod hull;

pub use assembly::{
    Assembly3, Assembly3Error, FaceProblem, Part3, PartInput3, PieceInput, RatPoint3,
    interior_witness3,
};
pub use blocked::{
    Blocked3, OriginPosition3, blocked_region, minkowski_points, origin, region_contains,
};
pub use generate::{
    BoxGridParams, GridBox, box_stack, brick_wall, cube_slab, is_axis_permutation,
    parts_from_boxes, quaternion_matrix, random_box_assembly, random_box_layout, random_quaternion,
    scale_parts, transform_parts,
};
pub use hull::{Hull, HullError, HullFacet, P3};
