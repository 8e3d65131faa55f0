//! NP-hardness of planar partitioning (Wilson et al., `000`, Section 3 and the Appendix).
//!
//! [`cnf`]: CNF formulas (DIMACS input and output, a seeded random 3-SAT generator, a
//! complete DPLL solver and model counter); [`sidon`]: integer sequences with distinct
//! differences (Erdős–Turán, powers of two) and their checker; [`gadget`]: the 3-SAT →
//! planar partitioning reduction (the assembly, its picture, and its exact verification
//! with the translational motion planner [`crate::motion::FreeSpace2`]).
//!
//! May depend on `exact`, `geom2`, `plan`, `blocking`; nothing here prints.

pub mod cnf;
pub mod gadget;
pub mod sidon;
