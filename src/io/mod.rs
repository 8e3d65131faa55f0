//! Input and output formats: JSON models, exact numbers in JSON, SVG and DOT.
//!
//! May depend on every module below it; nothing here prints.

pub mod json;
