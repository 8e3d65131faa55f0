//! All free subassemblies of a blocking graph, and their exact number.
//!
//! Wilson et al. (`000`, Section 4.2, "the reduced graph of strong components
//! can be analyzed … to identify all free subassemblies"): the free
//! subassemblies are the proper, nonempty unions of strong components closed
//! under successors (if `i` is in, so is every part blocking `i`) — not only
//! the sink components. Their number can be exponential; enumeration takes a
//! cap, and the exact count comes from a separate counting algorithm (counting
//! down-sets of a DAG is #P-complete in general, so it takes a budget too).

use super::dbg::Components;
use fixedbitset::FixedBitSet;
use num_bigint::BigUint;
use num_traits::{One, Zero};
use std::collections::HashMap;

/// Free subassemblies found, as sorted local node lists.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FreeSets {
    /// The subassemblies (at most the cap).
    pub sets: Vec<Vec<usize>>,
    /// Whether the cap stopped the enumeration.
    pub truncated: bool,
}

/// Enumerates up to `cap` free subassemblies: proper, nonempty, successor-closed unions of
/// strong components. Each is listed once.
///
/// Complexity: O(n) per subassembly listed (the branching never reaches a dead end).
///
/// ```
/// use apart::blocking::{Dbg, free_subassemblies};
/// // a chain 0 → 1 → 2 (0 is blocked by 1, 1 by 2): free sets {1, 2}, {2}
/// let mut g = Dbg::new(vec![0, 1, 2]);
/// g.add_arc(0, 1); g.add_arc(1, 2);
/// let f = free_subassemblies(&g.components(), 100);
/// assert_eq!(f.sets, vec![vec![1, 2], vec![2]]);
/// ```
pub fn free_subassemblies(c: &Components, cap: usize) -> FreeSets {
    let mut it = FreeSubassemblies::new(c);
    let sets: Vec<Vec<usize>> = it.by_ref().take(cap).collect();
    let truncated = sets.len() == cap && it.next().is_some();
    FreeSets { sets, truncated }
}

/// The free subassemblies of a DBG, lazily (see [`free_subassemblies`]).
pub struct FreeSubassemblies<'a> {
    c: &'a Components,
    included: Vec<bool>,
    count_in: usize,
    /// (component index, state): 0 = try include, 1 = try exclude, 2 = done
    stack: Vec<(usize, u8)>,
}

impl<'a> FreeSubassemblies<'a> {
    /// Starts the enumeration.
    pub fn new(c: &'a Components) -> FreeSubassemblies<'a> {
        let r = c.members.len();
        let stack = if r <= 1 { Vec::new() } else { vec![(0, 0)] };
        FreeSubassemblies {
            c,
            included: vec![false; r],
            count_in: 0,
            stack,
        }
    }
}

impl Iterator for FreeSubassemblies<'_> {
    type Item = Vec<usize>;

    fn next(&mut self) -> Option<Vec<usize>> {
        let r = self.c.members.len();
        while let Some(top) = self.stack.last_mut() {
            let (i, state) = *top;
            if i == r {
                self.stack.pop();
                if self.count_in > 0 && self.count_in < r {
                    // the nodes in increasing order, without sorting
                    let s: Vec<usize> = (0..self.c.component_of.len())
                        .filter(|&v| self.included[self.c.component_of[v]])
                        .collect();
                    return Some(s);
                }
                continue;
            }
            match state {
                0 => {
                    top.1 = 1;
                    if self.c.successors[i].iter().all(|&s| self.included[s]) {
                        self.included[i] = true;
                        self.count_in += 1;
                        self.stack.push((i + 1, 0));
                    }
                }
                1 => {
                    top.1 = 2;
                    if self.included[i] {
                        self.included[i] = false;
                        self.count_in -= 1;
                    }
                    self.stack.push((i + 1, 0));
                }
                _ => {
                    self.stack.pop();
                }
            }
        }
        None
    }
}

/// The exact number of free subassemblies (proper, nonempty, successor-closed unions of
/// strong components), or `None` if counting needs more than `budget` memoised subproblems.
///
/// Method: a closed set either excludes a component `v` (then excludes everything that
/// reaches `v`) or includes it (then includes everything `v` reaches); independent
/// (weakly disconnected) parts multiply; subproblems are memoised by their node set.
pub fn count_free_subassemblies(c: &Components, budget: usize) -> Option<BigUint> {
    let r = c.members.len();
    if r <= 1 {
        return Some(BigUint::zero());
    }
    let mut pred = vec![Vec::new(); r];
    for (a, s) in c.successors.iter().enumerate() {
        for &b in s {
            pred[b].push(a);
        }
    }
    let mut counter = Counter {
        succ: &c.successors,
        pred: &pred,
        memo: HashMap::new(),
        budget,
    };
    let mut all = FixedBitSet::with_capacity(r);
    all.insert_range(..);
    let total = counter.count(all)?;
    Some(total - BigUint::from(2u32))
}

struct Counter<'a> {
    succ: &'a [Vec<usize>],
    pred: &'a [Vec<usize>],
    memo: HashMap<FixedBitSet, BigUint>,
    budget: usize,
}

impl Counter<'_> {
    /// Nodes of `set` reachable from `v` (inclusive) along `adj`, staying in `set`.
    fn reach(&self, set: &FixedBitSet, v: usize, adj: &[Vec<usize>]) -> FixedBitSet {
        let mut seen = FixedBitSet::with_capacity(set.len());
        seen.insert(v);
        let mut stack = vec![v];
        while let Some(x) = stack.pop() {
            for &y in &adj[x] {
                if set.contains(y) && !seen.contains(y) {
                    seen.insert(y);
                    stack.push(y);
                }
            }
        }
        seen
    }

    /// Number of closed sets (including empty and full) of the subgraph induced on `set`.
    fn count(&mut self, set: FixedBitSet) -> Option<BigUint> {
        let first = match set.ones().next() {
            None => return Some(BigUint::one()),
            Some(f) => f,
        };
        if let Some(v) = self.memo.get(&set) {
            return Some(v.clone());
        }
        if self.memo.len() >= self.budget {
            return None;
        }
        // weakly connected component of `first`
        let mut comp = FixedBitSet::with_capacity(set.len());
        comp.insert(first);
        let mut stack = vec![first];
        while let Some(x) = stack.pop() {
            for &y in self.succ[x].iter().chain(self.pred[x].iter()) {
                if set.contains(y) && !comp.contains(y) {
                    comp.insert(y);
                    stack.push(y);
                }
            }
        }
        let result = if comp.count_ones(..) < set.count_ones(..) {
            let mut rest = set.clone();
            rest.difference_with(&comp);
            let a = self.count(comp)?;
            let b = self.count(rest)?;
            a * b
        } else {
            // branch on the node with the most neighbours inside the set
            let v = set
                .ones()
                .max_by_key(|&x| {
                    self.succ[x]
                        .iter()
                        .chain(self.pred[x].iter())
                        .filter(|&&y| set.contains(y))
                        .count()
                })
                .unwrap_or(first);
            let mut without = set.clone();
            without.difference_with(&self.reach(&set, v, self.pred));
            let mut with = set.clone();
            with.difference_with(&self.reach(&set, v, self.succ));
            let a = self.count(without)?;
            let b = self.count(with)?;
            a + b
        };
        self.memo.insert(set, result.clone());
        Some(result)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blocking::Dbg;

    /// Brute force: every proper nonempty subset closed under successors.
    fn brute(g: &Dbg) -> usize {
        let n = g.len();
        (1u64..(1 << n) - 1)
            .filter(|&m| {
                (0..n).all(|i| m >> i & 1 == 0 || g.successors(i).all(|j| m >> j & 1 == 1))
            })
            .count()
    }

    #[test]
    fn enumeration_and_count_match_brute_force() {
        // deterministic pseudo-random graphs
        let mut seed = 12345u64;
        let mut rnd = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        for trial in 0..300 {
            let n = 1 + (trial % 9);
            let mut g = Dbg::new((0..n).collect());
            let density = rnd() % 5;
            for i in 0..n {
                for j in 0..n {
                    if i != j && rnd() % 10 < density {
                        g.add_arc(i, j);
                    }
                }
            }
            let c = g.components();
            let f = free_subassemblies(&c, usize::MAX);
            let b = brute(&g);
            assert_eq!(f.sets.len(), b, "trial {trial}");
            let mut uniq = f.sets.clone();
            uniq.sort();
            uniq.dedup();
            assert_eq!(uniq.len(), f.sets.len());
            for s in &f.sets {
                assert!(s.iter().all(|&i| g.successors(i).all(|j| s.contains(&j))));
            }
            assert_eq!(
                count_free_subassemblies(&c, 1 << 20),
                Some(BigUint::from(b))
            );
            assert_eq!(g.is_strongly_connected(), b == 0 || n == 1);
            let capped = free_subassemblies(&c, 2);
            assert_eq!(capped.truncated, b > 2);
        }
    }

    #[test]
    fn count_of_an_antichain_is_exponential_but_exact() {
        let g = Dbg::new((0..200).collect());
        let c = g.components();
        let expected = (BigUint::one() << 200usize) - BigUint::from(2u32);
        assert_eq!(count_free_subassemblies(&c, 1000), Some(expected));
        let f = free_subassemblies(&c, 10);
        assert!(f.truncated && f.sets.len() == 10);
    }
}
