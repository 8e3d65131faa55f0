//! Tests of the exact linear algebra, the LP with certificates and the central hyperplane
//! arrangements (issue 3, phase 1). Claims checked here are recorded in
//! `proofs/hyperplane_arrangement_counts.md`.

mod brute;
mod cli;
mod closed_forms;
mod degenerate;
mod fixtures;
mod kernels;
mod lp;
mod rowgen;
mod widening;
