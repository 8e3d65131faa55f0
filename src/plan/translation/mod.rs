//! Partitioning by a single translation (Wilson et al., `000` §5; Latombe et al., `002` §3):
//! the NDBG on the circle of directions S¹ for planar assemblies (`planar/`) and on the
//! sphere S² for polyhedral ones (`spatial.rs`).

mod planar;
mod spatial;

pub use planar::{FreeDirections, S1Cell, S1FreeSet, TranslationNdbg2};
pub use spatial::{FreeCell3, S2Cell, S2FreeSet, TranslationNdbg3};
