//! Directional blocking graphs and what they say.
//!
//! Subassemblies as [`PartSet`]s; directional blocking graphs (DBGs) with
//! incremental arc updates; strong components (petgraph); all free
//! subassemblies of a DBG; the [`Ndbg`] abstraction over motion spaces (cells
//! of S¹, S², S⁵ …) that partitioning and sequencing are written against.
//! Depends on `exact` only.

mod partset;

pub use partset::PartSet;
