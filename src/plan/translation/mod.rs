//! Partitioning by a single translation (Wilson et al., `000` §5; Latombe et al., `002` §3):
//! the NDBG on the circle of directions S¹ for planar assemblies (`planar/`) and on the
//! sphere S² for polyhedral ones (`spatial.rs`), whose blocked sets are built from merged
//! and pruned piece pairs (`pieces.rs`).

mod pieces;
mod planar;
mod spatial;

pub use pieces::{PiecePreparation, PreparationCounts, PreparedRegions, prepare_regions};
pub use planar::{FreeDirections, S1Cell, S1FreeSet, TranslationNdbg2};
pub use spatial::{FreeCell3, S2Cell, S2FreeSet, TranslationNdbg3};
