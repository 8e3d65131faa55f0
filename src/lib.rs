//! # apart — exact assembly partitioning and sequencing
pub mod arrangement;
pub mod blocking;
pub mod cli;
pub mod cone;
pub mod contact;
pub mod exact;
pub mod geom2;
pub mod geom3;
pub mod hardness;
pub mod io;
pub mod motion;
pub mod plan;
pub mod relational;
