//! The integration tests of `apart`: one binary, one module per area.

mod cli;
mod fixtures2d;
mod hardness;
