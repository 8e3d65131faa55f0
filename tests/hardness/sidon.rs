//! Sidon sequences: the checker against brute force, the constructions, the bound.

use apart::hardness::sidon::{erdos_turan, is_prime, next_prime, powers_of_two, sidon_violation};
use proptest::prelude::*;

/// All differences distinct, by comparing every pair of ordered pairs.
fn brute_force_sidon(a: &[u64]) -> bool {
    let n = a.len();
    let mut pairs = Vec::new();
    for i in 0..n {
        for j in 0..n {
            if i != j {
                pairs.push((i, j));
            }
        }
    }
    for (x, &(i, j)) in pairs.iter().enumerate() {
        for &(k, l) in &pairs[x + 1..] {
            if a[i] as i128 - a[j] as i128 == a[k] as i128 - a[l] as i128 {
                return false;
            }
        }
    }
    true
}

proptest! {
    #![proptest_config(crate::prop_config(512))]
    #[test]
    fn checker_agrees_with_brute_force(a in prop::collection::vec(0u64..60, 0..9)) {
        let v = sidon_violation(&a);
        prop_assert_eq!(v.is_none(), brute_force_sidon(&a));
        if let Some(((i, j), (k, l))) = v {
            prop_assert!(i != j && k != l && (i, j) != (k, l));
            prop_assert_eq!(a[i] as i128 - a[j] as i128, a[k] as i128 - a[l] as i128);
        }
    }

    #[test]
    fn perturbed_erdos_turan(n in 3usize..20, k in 0usize..20, delta in 1u64..5) {
        // moving one term of a Sidon set may or may not break it: the checker decides as brute force does
        let mut a = erdos_turan(n).terms;
        let k = k % n;
        a[k] += delta;
        prop_assert_eq!(sidon_violation(&a).is_none(), brute_force_sidon(&a));
    }
}

#[test]
fn constructions_are_sidon() {
    for n in 0..=60 {
        let et = erdos_turan(n);
        assert_eq!(et.terms.len(), n);
        assert_eq!(sidon_violation(&et.terms), None, "Erdős–Turán n = {n}");
        assert!(et.terms.windows(2).all(|w| w[0] < w[1]));
        if n <= 12 {
            assert!(brute_force_sidon(&et.terms));
        }
    }
    for n in 0..=63 {
        assert_eq!(sidon_violation(&powers_of_two(n).unwrap().terms), None);
    }
}

/// The Erdős–Turán maximum stays below 8n² — in fact below 2pn ≤ 4n²: the last term is
/// `2p(n − 1) + ((n − 1)² mod p) ≤ 2p(n − 1) + p − 1 < 2pn`, and the smallest prime
/// `p ≥ n` is below `2n` for `n ≥ 2` (Bertrand's postulate).
#[test]
fn erdos_turan_maximum_below_8n2() {
    for n in 1..=2000u64 {
        let et = erdos_turan(n as usize);
        let p = et.prime.unwrap();
        assert!(is_prime(p) && p >= n && (n < 2 || p < 2 * n));
        let max = *et.terms.last().unwrap();
        assert!(max < 2 * p * n, "n = {n}");
        assert!(max < 8 * n * n, "n = {n}");
        if n >= 2 {
            assert!(max < 4 * n * n, "n = {n}");
        }
    }
    assert_eq!(next_prime(2000), 2003);
}
