//! Partitioning and sequencing.
//!
//! Partitioners (translation in 2D and 3D, infinitesimal rigid motion) and
//! sequencing on top of them: recursive disassembly, the AND/OR graph of all
//! disassemblies, counting assembly trees. Written against the
//! [`crate::blocking`] abstractions so every motion space shares one code path.

mod andor;

pub use andor::{AndOrGraph, AssemblyTree, Hyperarc, dot_escape};
