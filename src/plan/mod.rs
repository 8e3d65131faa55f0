//! Partitioning, sequencing and motion planning.
//!
//! Partitioners (translation in 2D and 3D, infinitesimal rigid motion) and
//! sequencing on top of them: recursive disassembly, the AND/OR graph of all
//! disassemblies, counting assembly trees — written against the
//! [`crate::blocking::Ndbg`] abstraction so every motion space shares one code
//! path; the planar free space of a rigid set (000 §4.1) is [`crate::motion`].
//! May depend on `exact`, `geom2`/`geom3`, `arrangement`, `blocking`, `contact`.

mod andor;
mod disassemble;
mod infinitesimal;
mod partition;
mod translation;

pub use andor::{
    AndOrError, AndOrGraph, AndOrLimits, AndOrSanityError, AssemblyTree, Hyperarc, LimitExceeded,
    and_or_graph,
};
pub use disassemble::{Disassembly, Step, Stuck, disassemble};
pub use infinitesimal::{
    CutCone, DEFAULT_MAX_LINES, EngineStats, FirstFree, FreeSplit, Infinitesimal,
    InfinitesimalError, InfinitesimalNdbg, LocallyFree, MotionKind, RayCell, RaysError,
    SearchOptions, TwistCell,
};
pub use partition::{AllSplits, CellSplit, partition_all, partition_one};
pub use translation::{
    FreeCell3, FreeDirections, PiecePreparation, PreparationCounts, PreparedRegions, S1Cell,
    S1FreeSet, S2Cell, S2FreeSet, TranslationNdbg2, TranslationNdbg3, prepare_regions,
};
