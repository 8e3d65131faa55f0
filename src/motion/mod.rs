//! Exact translational motion planning in the plane (Wilson et al., `000` §4.1): the free
//! space of a rigid set of polygons translating among fixed ones ([`FreeSpace2`], built in
//! `free_space.rs` from `prune.rs` → `graph.rs` → `trap.rs`), its labelled C-obstacles (the first
//! piece of the interference diagram), and exact swept checks of paths and rotations that
//! never look at the free space (`check.rs`). The arithmetic of the construction is in
//! `num.rs`, the box hierarchy that keeps it output-sensitive in `index.rs`.
//!
//! May depend on `exact`, `geom2` and `blocking`.

mod check;
mod free_space;
mod graph;
mod index;
mod num;
mod obstacles;
mod prune;
mod trap;

pub use check::{
    MotionViolation, check_rotation_clearance, check_translation_path, dist2_to_convex,
    interiors_disjoint, rotate90,
};
pub use free_space::{
    FreeCell, FreeSpace2, FreeSpaceError, FreeSpaceStats, NotFree, RatPoint2, is_convex_ccw_polygon,
};
pub use obstacles::{CObstacle2, c_obstacles, translation_obstacles};
