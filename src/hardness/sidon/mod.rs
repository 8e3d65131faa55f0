//! Integer sequences whose pairwise differences are all distinct (Sidon sequences).
//!
//! The Appendix of Wilson et al. (`000`) places the assignment rectangles at
//! `x_i = 8·a_i` for a sequence `a_0, …, a_n` in which all differences `a_i − a_j`
//! (`i ≠ j`) are distinct. Two constructions:
//! - [`erdos_turan`]: `a_k = 2pk + (k² mod p)` for the smallest prime `p ≥ n` — maximum
//!   below `2pn ≤ 4n²` (Bertrand's postulate gives `p < 2n`), so the gadget stays
//!   polynomial;
//! - [`powers_of_two`]: `a_k = 2^k − 1` — differences distinct by uniqueness of binary
//!   representations, but the maximum is exponential.
//!
//! [`sidon_violation`] checks the property in O(n²) expected time and returns a witness.
//! Depends on nothing else in the crate.

use std::collections::HashMap;

/// A sequence with its construction.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sidon {
    /// The terms, strictly increasing, starting at 0.
    pub terms: Vec<u64>,
    /// The prime of the Erdős–Turán construction (`None` for powers of two).
    pub prime: Option<u64>,
}

/// Which construction to use (the values of `apart gadget --sequence`, with their help).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum SidonKind {
    /// Erdős–Turán, maximum O(n²).
    #[default]
    #[value(help = "Erdős–Turán: a_k = 2pk + (k² mod p), maximum O(n²)")]
    ErdosTuran,
    /// `2^k − 1`, maximum exponential.
    #[value(help = "a_k = 2^k − 1: exponential")]
    PowersOfTwo,
}

impl SidonKind {
    /// The construction's name, as the command line and the gadget's JSON write it
    /// (`erdos-turan`, `powers-of-two`).
    pub fn name(self) -> &'static str {
        match self {
            SidonKind::ErdosTuran => "erdos-turan",
            SidonKind::PowersOfTwo => "powers-of-two",
        }
    }
}

/// Whether `p` is prime (trial division).
pub fn is_prime(p: u64) -> bool {
    if p < 2 {
        return false;
    }
    let mut d = 2u64;
    while d * d <= p {
        if p.is_multiple_of(d) {
            return false;
        }
        d += 1;
    }
    true
}

/// The smallest prime `≥ n`.
pub fn next_prime(n: u64) -> u64 {
    let mut p = n.max(2);
    while !is_prime(p) {
        p += 1;
    }
    p
}

/// The Erdős–Turán sequence of `n` terms: `a_k = 2pk + (k² mod p)`, `k = 0..n`, for the
/// smallest prime `p ≥ n`.
///
/// Why the differences are distinct: `a_i + a_j = a_k + a_l` forces `i + j = k + l`
/// (the residues are below `p`, so their sum is below `2p`) and then
/// `i² + j² ≡ k² + l² (mod p)`, hence `2(i − k)(i − l) ≡ 0`, so `{i, j} = {k, l}`
/// (`p` odd; `p = 2` has two terms). Maximum: `a_{n−1} ≤ 2p(n − 1) + p − 1 < 2pn`, and
/// `p < 2n` for `n ≥ 2` (Bertrand), so the maximum is below `4n² < 8n²`.
///
/// ```
/// use apart::hardness::sidon::{erdos_turan, sidon_violation};
/// let s = erdos_turan(5);
/// assert_eq!(s.prime, Some(5));
/// assert_eq!(s.terms, vec![0, 11, 24, 34, 41]);
/// assert_eq!(sidon_violation(&s.terms), None);
/// ```
pub fn erdos_turan(n: usize) -> Sidon {
    let p = next_prime(n as u64);
    let terms = (0..n as u64).map(|k| 2 * p * k + (k * k) % p).collect();
    Sidon {
        terms,
        prime: Some(p),
    }
}

/// `a_k = 2^k − 1`, `k = 0..n` (`n ≤ 63`; `None` beyond).
///
/// ```
/// use apart::hardness::sidon::powers_of_two;
/// assert_eq!(powers_of_two(4).unwrap().terms, vec![0, 1, 3, 7]);
/// assert!(powers_of_two(64).is_none());
/// ```
pub fn powers_of_two(n: usize) -> Option<Sidon> {
    if n > 63 {
        return None;
    }
    Some(Sidon {
        terms: (0..n as u32).map(|k| (1u64 << k) - 1).collect(),
        prime: None,
    })
}

/// The sequence of `n` terms of a construction (`None` when it does not fit 64 bits).
pub fn sidon(kind: SidonKind, n: usize) -> Option<Sidon> {
    match kind {
        SidonKind::ErdosTuran => Some(erdos_turan(n)),
        SidonKind::PowersOfTwo => powers_of_two(n),
    }
}

/// Two distinct ordered pairs `(i, j)`, `(k, l)` (`i ≠ j`, `k ≠ l`) with
/// `a_i − a_j = a_k − a_l`, or `None` when all differences are distinct.
///
/// Equal terms count as a violation (`a_i − a_j = 0 = a_j − a_i`). Complexity: O(n²)
/// expected (a hash map of the differences of unordered pairs).
pub fn sidon_violation(a: &[u64]) -> Option<((usize, usize), (usize, usize))> {
    let mut seen: HashMap<i128, (usize, usize)> = HashMap::with_capacity(a.len() * a.len() / 2);
    for i in 0..a.len() {
        for j in i + 1..a.len() {
            let d = a[j] as i128 - a[i] as i128;
            if d == 0 {
                return Some(((i, j), (j, i)));
            }
            // orient the pair so the difference is positive: (hi, lo)
            let (hi, lo, d) = if d > 0 { (j, i, d) } else { (i, j, -d) };
            if let Some(&other) = seen.get(&d) {
                return Some(((hi, lo), other));
            }
            seen.insert(d, (hi, lo));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primes() {
        let ps: Vec<u64> = (0..30).filter(|&p| is_prime(p)).collect();
        assert_eq!(ps, vec![2, 3, 5, 7, 11, 13, 17, 19, 23, 29]);
        assert_eq!(next_prime(24), 29);
        assert_eq!(next_prime(0), 2);
    }

    #[test]
    fn witness() {
        assert_eq!(sidon_violation(&[0, 1, 2]), Some(((2, 1), (1, 0))));
        assert!(sidon_violation(&[3, 3]).is_some());
        assert_eq!(sidon_violation(&[0, 1, 3, 7]), None);
    }
}
