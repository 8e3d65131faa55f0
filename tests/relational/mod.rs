//! Integration tests of the relational model, the cone module and the AND/OR
//! generator (Homem de Mello & Sanderson, `001_a124ce9673c39761.txt`).

mod cli;
mod cone_props;
mod global;
mod paper_examples;
mod props;
mod validation;
