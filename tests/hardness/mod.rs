//! The 3-SAT → planar partitioning reduction and its tools (proof: `proofs/np_hardness.md`).

mod cnf;
mod motion2;
mod sidon;
pub mod strategies;
