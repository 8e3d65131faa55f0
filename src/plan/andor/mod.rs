//! Sequencing by the AND/OR graph of all disassemblies (Homem de Mello & Sanderson, `001`,
//! GENERATE-AND-OR-GRAPH; Wilson et al., `000` §2): the graph and its assembly trees
//! (`graph.rs`), and its construction on any [`crate::blocking::Ndbg`] (`build.rs`).

mod build;
mod graph;

pub use build::{AndOrError, AndOrLimits, LimitExceeded, and_or_graph};
pub use graph::{AndOrGraph, AndOrSanityError, AssemblyTree, Hyperarc};
