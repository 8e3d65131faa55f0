//! Partitioning, sequencing and motion planning.
//!
//! Partitioners (translation in 2D and 3D, infinitesimal rigid motion) and
//! sequencing on top of them: recursive disassembly, the AND/OR graph of all
//! disassemblies, counting assembly trees — written against the
//! [`crate::blocking::Ndbg`] abstraction so every motion space shares one code
//! path; and exact translational motion planning in the plane (`motion2*`: the
//! free space of a rigid set among fixed polygons, the first piece of the
//! interference diagram). May depend on `exact`, `geom2`/`geom3`,
//! `arrangement`, `blocking`, `contact`.

mod andor;
mod andor_build;
mod disassemble;
mod infinitesimal;
mod infinitesimal_cone;
mod infinitesimal_rays;
mod infinitesimal_search;
mod motion2;
mod motion2_check;
mod motion2_graph;
mod motion2_index;
mod motion2_num;
mod motion2_prune;
mod motion2_trap;
mod partition;
mod translate2;
mod translate3;

pub use andor::{AndOrGraph, AssemblyTree, Hyperarc, dot_escape};
pub use andor_build::{AndOrLimits, LimitExceeded, and_or_graph};
pub use disassemble::{Step, Stuck, disassemble};
pub use infinitesimal::{
    CutCone, FreeSplit, Infinitesimal, InfinitesimalError, LocallyFree, MotionKind, SearchOptions,
    TwistCell,
};
pub use infinitesimal_cone::EngineStats;
pub use infinitesimal_rays::{DEFAULT_MAX_LINES, InfinitesimalNdbg, RayCell, RaysError};
pub use motion2::{
    CObstacle2, FreeCell, FreeSpace2, FreeSpaceError, FreeSpaceStats, NotFree, RatPoint2,
    c_obstacles, is_convex_ccw_polygon, translation_obstacles,
};
pub use motion2_check::{
    MotionViolation, check_rotation_clearance, check_translation_path, dist2_to_convex,
    interiors_disjoint, rotate90,
};
pub use motion2_num::I128_MAX_BITS;
pub use partition::{AllSplits, CellSplit, partition_all, partition_one};
pub use translate2::{FreeDirections, S1Cell, S1FreeSet, TranslationNdbg2};
pub use translate3::{FreeCell3, S2Cell, S2FreeSet, TranslationNdbg3};
