//! Property tests of the planar single-translation planner against a brute-force oracle,
//! on random degenerate assemblies (`apart::families::random_assembly`).

mod compare;
mod generators;
mod incremental;
mod oracle;
mod planner;
