//! Partitioning and sequencing.
//!
//! Partitioners (translation in 2D and 3D, infinitesimal rigid motion) and
//! sequencing on top of them: recursive disassembly, the AND/OR graph of all
//! disassemblies, counting assembly trees. Written against the
//! [`crate::blocking::Ndbg`] abstraction so every motion space shares one code
//! path. May depend on `exact`, `geom2`/`geom3`, `arrangement`, `blocking`.

mod andor;
mod andor_build;
mod disassemble;
mod infinitesimal;
mod infinitesimal_cone;
mod infinitesimal_rays;
mod infinitesimal_search;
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
pub use infinitesimal_rays::{InfinitesimalNdbg, RayCell, RaysError};
pub use partition::{AllSplits, CellSplit, partition_all, partition_one};
pub use translate2::{FreeDirections, S1Cell, S1FreeSet, TranslationNdbg2};
pub use translate3::{FreeCell3, S2Cell, S2FreeSet, TranslationNdbg3};
