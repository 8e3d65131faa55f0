//! Proptest strategies for the hardness generators, for any test module of this binary.
//!
//! - [`arb_cnf`]: a random CNF formula (the seeded generator of `apart`, so a failing case
//!   is named by `(n, m, k, seed)`);
//! - [`arb_gadget_formula`]: small formulas whose gadgets are cheap to plan in, for
//!   degenerate-contact tests of planar planners;
//! - [`arb_rect_scene`]: a few axis-parallel moving and fixed rectangles on a small grid,
//!   full of shared edges, touching corners and zero-width corridors.

use apart::families::random_ksat;
use apart::hardness::cnf::Cnf;
use num_bigint::BigInt;
use proptest::prelude::*;

/// A random k-SAT formula with `1..=max_vars` variables and `0..=max_clauses` clauses.
pub fn arb_cnf(max_vars: usize, max_clauses: usize, k: usize) -> impl Strategy<Value = Cnf> {
    (1..=max_vars, 0..=max_clauses, any::<u64>())
        .prop_map(move |(n, m, seed)| random_ksat(n, m, k, seed))
}

/// Small 3-SAT formulas (`1..=max_vars` variables, `1..=max_clauses` clauses) for gadgets.
pub fn arb_gadget_formula(max_vars: usize, max_clauses: usize) -> impl Strategy<Value = Cnf> {
    (1..=max_vars, 1..=max_clauses, any::<u64>())
        .prop_map(|(n, m, seed)| random_ksat(n, m, 3, seed))
}

/// An axis-parallel rectangle `[x0, x1] × [y0, y1]` as a counter-clockwise polygon.
pub fn rect(x0: i64, y0: i64, x1: i64, y1: i64) -> Vec<[BigInt; 2]> {
    vec![
        [x0.into(), y0.into()],
        [x1.into(), y0.into()],
        [x1.into(), y1.into()],
        [x0.into(), y1.into()],
    ]
}

fn arb_rect(span: i64, max_side: i64) -> impl Strategy<Value = [i64; 4]> {
    (0..span, 0..span, 1..=max_side, 1..=max_side).prop_map(|(x, y, w, h)| [x, y, x + w, y + h])
}

/// Moving and fixed rectangles on a `span × span` grid (fixed ones may overlap each other:
/// the planner does not care; they are obstacles).
pub fn arb_rect_scene(
    span: i64,
    max_moving: usize,
    max_fixed: usize,
) -> impl Strategy<Value = (Vec<[i64; 4]>, Vec<[i64; 4]>)> {
    (
        prop::collection::vec(arb_rect(span, 3), 1..=max_moving),
        prop::collection::vec(arb_rect(span, 4), 0..=max_fixed),
    )
}
