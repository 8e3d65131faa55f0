//! Directional blocking graphs and what they say.
//!
//! Subassemblies as [`PartSet`]s; directional blocking graphs ([`Dbg`]) with
//! incremental arc updates; strong components (petgraph); all free
//! subassemblies of a DBG ([`free_subassemblies`], [`count_free_subassemblies`]);
//! the [`Ndbg`] abstraction over motion spaces (cells of S¹, S², S⁵ …) that
//! partitioning and sequencing are written against. Depends on `exact` only.

mod dbg;
mod free;
mod ndbg;
mod partset;

pub use dbg::{Components, Dbg};
pub use free::{FreeSets, FreeSubassemblies, count_free_subassemblies, free_subassemblies};
pub use ndbg::Ndbg;
pub use partset::PartSet;
