//! Seeded random k-SAT formulas (the fixed-clause-length model).
//!
//! Each of the `m` clauses picks `min(k, n)` distinct variables uniformly and negates
//! each with probability 1/2. The generator is SplitMix64 (Steele, Lea & Flood 2014),
//! implemented here so that a seed names the same formula in every version of `apart`.

use super::Cnf;

/// The SplitMix64 generator: 64-bit state, one multiply-xorshift output per step.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform integer in `0..bound` (`bound > 0`; rejection sampling, no modulo bias).
    pub fn below(&mut self, bound: u64) -> u64 {
        let zone = u64::MAX - u64::MAX % bound;
        loop {
            let x = self.next_u64();
            if x < zone {
                return x % bound;
            }
        }
    }
}

/// A random formula with `n` variables and `m` clauses of `min(k, n)` distinct variables.
///
/// Complexity: O(m·k) expected.
///
/// ```
/// use apart::hardness::cnf::random_ksat;
/// let f = random_ksat(5, 8, 3, 42);
/// assert_eq!((f.num_vars, f.clauses.len()), (5, 8));
/// assert!(f.clauses.iter().all(|c| c.len() == 3));
/// assert_eq!(f, random_ksat(5, 8, 3, 42)); // the seed names the formula
/// ```
pub fn random_ksat(n: usize, m: usize, k: usize, seed: u64) -> Cnf {
    let mut rng = SplitMix64(seed);
    let k = k.min(n);
    let mut clauses = Vec::with_capacity(m);
    for _ in 0..m {
        let mut c: Vec<i32> = Vec::with_capacity(k);
        while c.len() < k {
            let v = 1 + rng.below(n as u64) as i32;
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
