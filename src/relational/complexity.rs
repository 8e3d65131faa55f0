//! Section 6.5: the number of decompositions GENERATE-AND-OR-GRAPH analyses
//! for weakly (chain) and strongly (complete graph) connected assemblies, as
//! closed forms and as printed in Tables 2 and 3, and runs of the generator
//! itself with the oracles of [`super::oracle::TreeShape`].

use super::builder::{chain_model, complete_model};
use super::generate::{GenerateOptions, Generated, generate_and_or_graph};
use super::oracle::TreeShape;
use super::spec::FeasibilitySpec;
use num_bigint::BigUint;
use num_traits::{One, Zero};

/// How the parts are interconnected.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Connectivity {
    /// Weakly connected: a chain of N − 1 connections (Table 2).
    Chain,
    /// Strongly connected: every pair connected (Table 3).
    Complete,
}

fn pow2(k: usize) -> BigUint {
    BigUint::one() << k
}

fn ilog2(n: usize) -> usize {
    (usize::BITS - 1 - n.leading_zeros()) as usize
}

/// The closed form of Section 6.5 for `N ≥ 2` parts.
///
/// ```
/// use apart::relational::complexity::{Connectivity, closed_form};
/// use apart::relational::TreeShape;
/// assert_eq!(closed_form(Connectivity::Complete, TreeShape::Network, 30).to_string(), "102944492305501");
/// assert_eq!(closed_form(Connectivity::Chain, TreeShape::Balanced, 30).to_string(), "119");
/// ```
pub fn closed_form(c: Connectivity, shape: TreeShape, n: usize) -> BigUint {
    let nn = BigUint::from(n);
    match (c, shape) {
        (Connectivity::Chain, TreeShape::Balanced) => {
            let l = ilog2(n);
            &nn * BigUint::from(l + 1) + BigUint::one() - pow2(l + 1)
        }
        (Connectivity::Chain, TreeShape::OnePartAtATime) => &nn * (&nn - 1u32) / 2u32,
        (Connectivity::Chain, TreeShape::Network) => (&nn + 1u32) * &nn * (&nn - 1u32) / 6u32,
        (Connectivity::Complete, TreeShape::Balanced) => {
            let mut d = BigUint::zero();
            for i in 0..=ilog2(n) {
                for j in 0..(1usize << i) {
                    d += pow2((n - j - 1) >> i) - 1u32;
                }
            }
            d
        }
        (Connectivity::Complete, TreeShape::OnePartAtATime) => pow2(n) - &nn - 1u32,
        (Connectivity::Complete, TreeShape::Network) => {
            (num_traits::pow(BigUint::from(3u32), n) + 1u32) / 2u32 - pow2(n)
        }
    }
}

/// The closed form with the pruning test: unchanged for trees; `2^(N−1) − 1` for
/// the network of the complete graph (Section 6.5). `None` where the paper states none
/// (the chain network).
pub fn closed_form_pruned(c: Connectivity, shape: TreeShape, n: usize) -> Option<BigUint> {
    match (c, shape) {
        (Connectivity::Complete, TreeShape::Network) => Some(pow2(n - 1) - 1u32),
        (Connectivity::Chain, TreeShape::Network) => None,
        _ => Some(closed_form(c, shape, n)),
    }
}

/// The N of the paper's rows.
pub const PAPER_N: [usize; 13] = [2, 3, 4, 5, 6, 7, 8, 9, 10, 15, 20, 25, 30];

/// The numbers printed in Table 2 (chain) or Table 3 (complete graph), per row of
/// [`PAPER_N`]: (balanced, one-part-at-a-time, network).
pub fn paper_table(c: Connectivity) -> [(u64, u64, u64); 13] {
    match c {
        Connectivity::Chain => [
            (1, 1, 1),
            (3, 3, 4),
            (5, 6, 10),
            (8, 10, 20),
            (11, 15, 35),
            (14, 21, 56),
            (17, 28, 84),
            (21, 36, 120),
            (25, 45, 165),
            (45, 105, 560),
            (69, 190, 1330),
            (94, 300, 2600),
            (119, 435, 4495),
        ],
        Connectivity::Complete => [
            (1, 1, 1),
            (4, 4, 6),
            (9, 11, 25),
            (20, 26, 90),
            (39, 57, 301),
            (76, 120, 966),
            (145, 247, 3025),
            (284, 502, 9330),
            (551, 1013, 28501),
            (16604, 32752, 7141686),
            (525389, 1048555, 1742343625),
            (16783550, 33554406, 423610750290),
            (536904119, 1073741793, 102944492305501),
        ],
    }
}

/// The assembly of `n` parts with this connectivity.
pub fn model(c: Connectivity, n: usize) -> super::model::Model {
    match c {
        Connectivity::Chain => chain_model(n),
        Connectivity::Complete => complete_model(n),
    }
}

/// Runs GENERATE-AND-OR-GRAPH on the assembly of `n` parts with the oracle of `shape`.
///
/// ```
/// use apart::relational::complexity::{Connectivity, run};
/// use apart::relational::TreeShape;
/// assert_eq!(run(Connectivity::Chain, TreeShape::Network, 5, false).analysed, 20);
/// assert_eq!(run(Connectivity::Complete, TreeShape::Network, 5, true).analysed, 15);
/// ```
pub fn run(c: Connectivity, shape: TreeShape, n: usize, prune: bool) -> Generated {
    let m = model(c, n);
    generate_and_or_graph(
        &m,
        &FeasibilitySpec::shape(shape),
        GenerateOptions {
            prune,
            ..GenerateOptions::default()
        },
    )
    .expect("oracles never fail")
}
