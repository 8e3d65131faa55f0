//! Directional blocking graphs.
//!
//! Wilson & Latombe; Wilson et al. (`000`, Section 4.2): a directed graph with a
//! node per part and an arc `i → j` when `j` blocks `i` (moving `i` along the
//! motion, `j` fixed, makes their interiors meet). A subassembly `S` can move
//! iff no arc leaves `S`; such `S` exist iff the graph is not strongly
//! connected, and they are exactly the successor-closed unions of strong
//! components.
//!
//! Arcs are bit matrices (rows and columns), updated in O(1) as a sweep crosses
//! cell boundaries; strong connectivity is tested with bitset reachability in
//! O(n²/64) per search, and the strong components come from petgraph's Tarjan.

use petgraph::algo::tarjan_scc;
use petgraph::graph::DiGraph;

/// A directional blocking graph on local nodes `0..n`, each standing for a part of the
/// assembly (`parts[k]` is the global index of node `k`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Dbg {
    parts: Vec<usize>,
    words: usize,
    out: Vec<u64>,
    inn: Vec<u64>,
}

/// The strong components of a DBG, in reverse topological order: every arc between
/// components goes from a later component to an earlier one, so component 0 is a sink
/// (free to move) and each prefix of the order is a free subassembly.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Components {
    /// Local nodes of each component.
    pub members: Vec<Vec<usize>>,
    /// Component of each local node.
    pub component_of: Vec<usize>,
    /// Successors of each component in the condensation (deduplicated, sorted).
    pub successors: Vec<Vec<usize>>,
}

impl Dbg {
    /// The graph without arcs on the given parts (global indices).
    pub fn new(parts: Vec<usize>) -> Dbg {
        let n = parts.len();
        let words = n.div_ceil(64).max(1);
        Dbg {
            parts,
            words,
            out: vec![0; n * words],
            inn: vec![0; n * words],
        }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.parts.len()
    }

    /// Whether the graph has no node.
    pub fn is_empty(&self) -> bool {
        self.parts.is_empty()
    }

    /// Global part index of each local node.
    pub fn parts(&self) -> &[usize] {
        &self.parts
    }

    /// Adds the arc `i → j` (`j` blocks `i`).
    #[inline]
    pub fn add_arc(&mut self, i: usize, j: usize) {
        self.out[i * self.words + j / 64] |= 1 << (j % 64);
        self.inn[j * self.words + i / 64] |= 1 << (i % 64);
    }

    /// Removes the arc `i → j`.
    #[inline]
    pub fn remove_arc(&mut self, i: usize, j: usize) {
        self.out[i * self.words + j / 64] &= !(1 << (j % 64));
        self.inn[j * self.words + i / 64] &= !(1 << (i % 64));
    }

    /// Whether `j` blocks `i`.
    #[inline]
    pub fn has_arc(&self, i: usize, j: usize) -> bool {
        self.out[i * self.words + j / 64] >> (j % 64) & 1 == 1
    }

    /// Number of arcs.
    pub fn arc_count(&self) -> usize {
        self.out.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// The successors (blockers) of `i`.
    pub fn successors(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        bits(&self.out[i * self.words..(i + 1) * self.words])
    }

    fn reaches_all(&self, rows: &[u64]) -> bool {
        let n = self.len();
        let w = self.words;
        let mut seen = vec![0u64; w];
        seen[0] = 1;
        let mut stack = vec![0usize];
        let mut count = 1;
        while let Some(v) = stack.pop() {
            let row = &rows[v * w..(v + 1) * w];
            for k in 0..w {
                let mut fresh = row[k] & !seen[k];
                seen[k] |= fresh;
                while fresh != 0 {
                    let b = fresh.trailing_zeros() as usize;
                    fresh &= fresh - 1;
                    stack.push(k * 64 + b);
                    count += 1;
                }
            }
        }
        count == n
    }

    /// Whether every node reaches every other (no proper subassembly is free).
    /// A graph with one node counts as strongly connected.
    ///
    /// Complexity: O(n²/64).
    pub fn is_strongly_connected(&self) -> bool {
        self.len() <= 1 || (self.reaches_all(&self.out) && self.reaches_all(&self.inn))
    }

    /// The strong components (petgraph's Tarjan), sinks first.
    ///
    /// ```
    /// use apart::blocking::Dbg;
    /// let mut g = Dbg::new(vec![10, 11, 12]);
    /// g.add_arc(0, 1); g.add_arc(1, 0); g.add_arc(2, 0); // 2 is blocked by the pair {0, 1}
    /// let c = g.components();
    /// assert_eq!(c.members.len(), 2);
    /// assert_eq!(c.component_of[0], c.component_of[1]);
    /// assert_eq!(c.component_of[0], 0); // the pair is the sink: free to move
    /// ```
    pub fn components(&self) -> Components {
        let n = self.len();
        let mut g: DiGraph<(), ()> = DiGraph::with_capacity(n, 0);
        let nodes: Vec<_> = (0..n).map(|_| g.add_node(())).collect();
        for i in 0..n {
            for j in self.successors(i) {
                g.add_edge(nodes[i], nodes[j], ());
            }
        }
        let sccs = tarjan_scc(&g);
        let mut component_of = vec![0usize; n];
        let members: Vec<Vec<usize>> = sccs
            .iter()
            .enumerate()
            .map(|(c, scc)| {
                let mut m: Vec<usize> = scc.iter().map(|v| v.index()).collect();
                m.sort_unstable();
                for &v in &m {
                    component_of[v] = c;
                }
                m
            })
            .collect();
        let mut successors = vec![Vec::new(); members.len()];
        for i in 0..n {
            for j in self.successors(i) {
                let (a, b) = (component_of[i], component_of[j]);
                if a != b {
                    successors[a].push(b);
                }
            }
        }
        for s in successors.iter_mut() {
            s.sort_unstable();
            s.dedup();
        }
        debug_assert!(
            successors
                .iter()
                .enumerate()
                .all(|(a, s)| s.iter().all(|&b| b < a)),
            "Tarjan order is reverse topological"
        );
        Components {
            members,
            component_of,
            successors,
        }
    }
}

fn bits(words: &[u64]) -> impl Iterator<Item = usize> + '_ {
    words.iter().enumerate().flat_map(|(k, &w)| {
        let mut w = w;
        std::iter::from_fn(move || {
            if w == 0 {
                None
            } else {
                let b = w.trailing_zeros() as usize;
                w &= w - 1;
                Some(k * 64 + b)
            }
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strong_connectivity() {
        let mut g = Dbg::new((0..130).collect());
        for i in 0..130 {
            g.add_arc(i, (i + 1) % 130);
        }
        assert!(g.is_strongly_connected());
        assert_eq!(g.arc_count(), 130);
        g.remove_arc(129, 0);
        assert!(!g.is_strongly_connected());
        let c = g.components();
        assert_eq!(c.members.len(), 130);
        assert_eq!(c.members[0], vec![129]); // the end of the chain is blocked by nobody
        assert!(g.has_arc(5, 6) && !g.has_arc(6, 5));
        assert!(Dbg::new(vec![3]).is_strongly_connected());
    }
}
