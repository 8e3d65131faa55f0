//! Seeded random k-SAT formulas (the fixed-clause-length model).
//!
//! Each of the `m` clauses picks `min(k, n)` distinct variables uniformly and negates
//! each with probability 1/2. The generator is [`SplitMix64`](super::SplitMix64), so that a seed names
//! the same formula in every version of `apart`.

use super::rng::SplitMix64;
use crate::hardness::cnf::Cnf;

/// A random formula with `n` variables and `m` clauses of `min(k, n)` distinct variables.
///
/// Complexity: O(m·k) expected.
///
/// ```
/// use apart::families::random_ksat;
/// let f = random_ksat(5, 8, 3, 42);
/// assert_eq!((f.num_vars, f.clauses.len()), (5, 8));
/// assert!(f.clauses.iter().all(|c| c.len() == 3));
/// assert_eq!(f, random_ksat(5, 8, 3, 42)); // the seed names the formula
/// ```
pub fn random_ksat(n: usize, m: usize, k: usize, seed: u64) -> Cnf {
    let mut rng = SplitMix64::new(seed);
    let k = k.min(n);
    let mut clauses = Vec::with_capacity(m);
    for _ in 0..m {
        let mut c: Vec<i32> = Vec::with_capacity(k);
        while c.len() < k {
            let v = 1 + rng.below_by_zone(n as u64) as i32;
            if c.iter().any(|l| l.abs() == v) {
                continue;
            }
            c.push(if rng.next_u64() & 1 == 1 { -v } else { v });
        }
        clauses.push(c);
    }
    Cnf {
        num_vars: n,
        clauses,
    }
}
