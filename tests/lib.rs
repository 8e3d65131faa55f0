//! The integration tests of `apart`: one binary, one module per area.

mod cli;
mod fixtures2d;
mod fixtures3d;
mod hyperplane;
mod infinitesimal;
mod props2d;
mod relational;
