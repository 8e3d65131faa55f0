//! The 3-SAT → planar partitioning reduction and its tools (proof: `proofs/np_hardness.md`).

mod cli;
mod cnf;
mod gadget;
mod motion2;
mod sidon;
pub mod strategies;
