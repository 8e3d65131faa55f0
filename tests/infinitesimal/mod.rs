//! Tests of infinitesimal rigid-motion partitioning (issue 3, items 4–6; issue 4, item 4).
//! Claims checked here are recorded in `proofs/infinitesimal_cells.md` and
//! `proofs/infinitesimal_float_kernels.md`.

mod cli;
mod common;
mod cuts3;
mod far_models;
mod fixtures;
mod float_rates;
mod geometry;
mod models;
mod props;
mod slots;
mod stops;
