//! Generated inputs for tests, benches and experiments, all driven by one random-number
//! generator ([`SplitMix64`], `rng.rs`) so that a seed names the same input on every
//! platform and in every version:
//!
//! - `planar.rs`: running-bond walls and random degenerate planar assemblies in four
//!   [`Family`]s, each keeping the convex cells it was built from (an independent convex
//!   decomposition for brute-force oracles); `placement.rs`: exact rotations from
//!   Pythagorean triples and similarities;
//! - `spatial.rs`: random box grids, exact quaternion rotations, box stacks, slabs, brick
//!   walls;
//! - `contacts.rs`: random contact models (degenerate on purpose), cube grids, boxes with
//!   holes, exact rigid motions of a model; `engine.rs`: the 40-part engine, as boxes and as
//!   a contact model (both committed as fixtures and checked against these generators);
//! - `sticks.rs`: the SGAL stick maze with round pins of any number of segments, SGAL's
//!   15-digit decimals reproduced exactly (`sticks/float.rs`) or exactly rational circles
//!   (`sticks/rational_circle.rs`);
//! - `cnf.rs`: seeded random k-SAT formulas;
//! - `bounded.rs`: the planar generators of `apart generate` within their bounds;
//! - `voxels.rs`: voxel puzzles (random polycube partitions of a cube, six-piece burrs) and
//!   `apart generate polycube` / `burr` within their bounds.
//!
//! May depend on `exact`, `geom2`, `geom3`, `contact`, `hardness::cnf`; nothing here prints.

mod bounded;
mod cnf;
mod contacts;
mod engine;
mod placement;
mod planar;
mod rng;
mod spatial;
pub mod sticks;
mod voxels;

pub use bounded::{BoundsError, MAX_RANDOM_PARTS, MAX_WALL_BRICKS, bounded_random, bounded_wall};
pub use cnf::random_ksat;
pub use contacts::{
    box_piece, box_with_holes, cube_grid, moved, random_contact_model, random_point_contacts,
};
pub use engine::{engine, engine_model};
pub use placement::{PYTHAGOREAN_TRIPLES, Placement, Rotation};
pub use planar::{Family, GenerateError, Generated, random_assembly, wall};
pub use rng::{SplitMix64, series_seed};
pub use spatial::{
    BoxGridParams, GridBox, box_stack, brick_wall, cube_slab, is_axis_permutation,
    parts_from_boxes, quaternion_matrix, random_box_assembly, random_box_layout, random_quaternion,
    scale_parts, transform_parts,
};
pub use voxels::{
    BURR_DESIGNS, BurrDesign, BurrError, MAX_BURR_DRAWS, MAX_POLYCUBE_SIDE, UNIT_CUBE_FACES,
    VoxelBoundsError, VoxelPart, VoxelPuzzle, bounded_burr, bounded_polycube, burr6,
    random_polycube, unit_cube_piece,
};
