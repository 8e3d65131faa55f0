//! Tests of the 3D planner against an independent oracle, and its regression tests.

mod regressions;
