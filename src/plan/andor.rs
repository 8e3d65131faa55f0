//! The AND/OR graph of assembly sequences and the assembly trees it encodes.
//!
//! Homem de Mello & Sanderson (`001_a124ce9673c39761.txt`, Section 2 and
//! Figure 2): a node is a subassembly; a hyperarc joins a node to the two
//! subassemblies one operation separates it into. An *assembly tree* picks,
//! from the root, one hyperarc at every non-leaf node it reaches; two trees
//! differ when some chosen split differs (whatever motion the split uses).
//! This module holds the graph, whichever planner built it (translation NDBG,
//! relational model …); each hyperarc carries that planner's label `M`.

use crate::blocking::PartSet;
use num_bigint::BigUint;
use num_traits::{One, Zero};
use std::collections::HashMap;
use std::fmt::Write;

/// A hyperarc: `parent` splits into `children`, with the planner's label.
#[derive(Clone, Debug)]
pub struct Hyperarc<M> {
    /// Index of the node split.
    pub parent: usize,
    /// The two resulting subassemblies (node indices), `children[0]` the moving side.
    pub children: [usize; 2],
    /// What the planner attached (a direction, a decomposition …).
    pub label: M,
}

/// An AND/OR graph over the subassemblies of an assembly of `parts` parts.
#[derive(Clone, Debug)]
pub struct AndOrGraph<M> {
    /// Universe size (number of parts of the assembly).
    pub parts: usize,
    /// The nodes; node 0 is the root (the whole assembly).
    pub nodes: Vec<PartSet>,
    /// The hyperarcs.
    pub hyperarcs: Vec<Hyperarc<M>>,
    /// Hyperarc indices leaving each node.
    pub out: Vec<Vec<usize>>,
    index: HashMap<PartSet, usize>,
}

/// One assembly tree: the hyperarc chosen at each node it reaches.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AssemblyTree {
    /// The node this subtree disassembles.
    pub node: usize,
    /// The hyperarc chosen (none for a single part).
    pub hyperarc: Option<usize>,
    /// The subtrees of the two children.
    pub children: Vec<AssemblyTree>,
}

impl<M> AndOrGraph<M> {
    /// A graph with only the root.
    pub fn new(root: PartSet) -> AndOrGraph<M> {
        let parts = root.universe();
        let mut index = HashMap::new();
        index.insert(root.clone(), 0);
        AndOrGraph {
            parts,
            nodes: vec![root],
            hyperarcs: Vec::new(),
            out: vec![Vec::new()],
            index,
        }
    }

    /// The node of a subassembly, added if new; returns `(index, was_new)`.
    pub fn node(&mut self, set: PartSet) -> (usize, bool) {
        if let Some(&i) = self.index.get(&set) {
            return (i, false);
        }
        let i = self.nodes.len();
        self.index.insert(set.clone(), i);
        self.nodes.push(set);
        self.out.push(Vec::new());
        (i, true)
    }

    /// The node of a subassembly, if present.
    pub fn find(&self, set: &PartSet) -> Option<usize> {
        self.index.get(set).copied()
    }

    /// Adds a hyperarc from `parent` to the two children; returns its index.
    pub fn add_hyperarc(&mut self, parent: usize, children: [usize; 2], label: M) -> usize {
        let h = self.hyperarcs.len();
        self.hyperarcs.push(Hyperarc {
            parent,
            children,
            label,
        });
        self.out[parent].push(h);
        h
    }

    /// Nodes in order of increasing size (children before parents).
    fn bottom_up(&self) -> Vec<usize> {
        let mut order: Vec<usize> = (0..self.nodes.len()).collect();
        order.sort_by_key(|&i| self.nodes[i].len());
        order
    }

    /// The exact number of assembly trees below every node (a single part has one tree;
    /// a larger node without hyperarcs has none).
    ///
    /// Complexity: O(nodes + hyperarcs) big-integer multiplications.
    pub fn tree_counts(&self) -> Vec<BigUint> {
        let mut count = vec![BigUint::zero(); self.nodes.len()];
        for i in self.bottom_up() {
            if self.nodes[i].len() <= 1 {
                count[i] = BigUint::one();
                continue;
            }
            let mut c = BigUint::zero();
            for &h in &self.out[i] {
                let [a, b] = self.hyperarcs[h].children;
                c += &count[a] * &count[b];
            }
            count[i] = c;
        }
        count
    }

    /// The exact number of assembly trees of the root.
    ///
    /// ```
    /// use apart::blocking::PartSet;
    /// use apart::plan::AndOrGraph;
    /// // three parts, every split feasible: 3 trees
    /// let mut g: AndOrGraph<()> = AndOrGraph::new(PartSet::full(3));
    /// for moving in [0usize, 1, 2] {
    ///     let one = PartSet::from_indices(3, [moving]);
    ///     let rest = PartSet::full(3).difference(&one);
    ///     let (a, _) = g.node(one);
    ///     let (b, _) = g.node(rest.clone());
    ///     g.add_hyperarc(0, [a, b], ());
    ///     let parts = rest.to_vec();
    ///     let (x, _) = g.node(PartSet::from_indices(3, [parts[0]]));
    ///     let (y, _) = g.node(PartSet::from_indices(3, [parts[1]]));
    ///     if g.out[b].is_empty() { g.add_hyperarc(b, [x, y], ()); }
    /// }
    /// assert_eq!(g.count_trees(), 3u32.into());
    /// ```
    pub fn count_trees(&self) -> BigUint {
        self.tree_counts().swap_remove(0)
    }

    /// Up to `limit` assembly trees of the root, in a deterministic order.
    pub fn trees(&self, limit: usize) -> Vec<AssemblyTree> {
        let counts = self.tree_counts();
        let mut memo: HashMap<usize, Vec<AssemblyTree>> = HashMap::new();
        self.trees_of(0, limit, &counts, &mut memo)
    }

    fn trees_of(
        &self,
        node: usize,
        limit: usize,
        counts: &[BigUint],
        memo: &mut HashMap<usize, Vec<AssemblyTree>>,
    ) -> Vec<AssemblyTree> {
        if let Some(t) = memo.get(&node) {
            if t.len() >= limit || BigUint::from(t.len()) == counts[node] {
                return t.iter().take(limit).cloned().collect();
            }
        }
        let mut result = Vec::new();
        if self.nodes[node].len() <= 1 {
            result.push(AssemblyTree {
                node,
                hyperarc: None,
                children: Vec::new(),
            });
        } else {
            'outer: for &h in &self.out[node] {
                let [a, b] = self.hyperarcs[h].children;
                if counts[a].is_zero() || counts[b].is_zero() {
                    continue;
                }
                let left = self.trees_of(a, limit, counts, memo);
                let right = self.trees_of(b, limit, counts, memo);
                for l in &left {
                    for r in &right {
                        if result.len() >= limit {
                            break 'outer;
                        }
                        result.push(AssemblyTree {
                            node,
                            hyperarc: Some(h),
                            children: vec![l.clone(), r.clone()],
                        });
                    }
                }
            }
        }
        memo.insert(node, result.clone());
        result
    }

    /// The graph in Graphviz DOT: subassembly nodes (boxes) and hyperarcs (points joining a
    /// parent to its two children). `name` gives a part's name, `label` a hyperarc's label.
    pub fn to_dot(&self, name: &dyn Fn(usize) -> String, label: &dyn Fn(&M) -> String) -> String {
        let mut s = String::from(
            "digraph andor {\n  rankdir=TB;\n  node [shape=box, fontname=\"Helvetica\"];\n",
        );
        for (i, set) in self.nodes.iter().enumerate() {
            let names: Vec<String> = set.iter().map(name).collect();
            let _ = writeln!(s, "  n{i} [label=\"{}\"];", dot_escape(&names.join(" ")));
        }
        for (k, h) in self.hyperarcs.iter().enumerate() {
            let _ = writeln!(
                s,
                "  h{k} [shape=point, width=0.08, xlabel=\"{}\"];\n  n{} -> h{k} [arrowhead=none];\n  h{k} -> n{};\n  h{k} -> n{};",
                dot_escape(&label(&h.label)),
                h.parent,
                h.children[0],
                h.children[1]
            );
        }
        s.push_str("}\n");
        s
    }
}

/// Escapes a string for a double-quoted DOT label.
pub fn dot_escape(s: &str) -> String {
    s.replace('\\', "\\\\")
        .replace('"', "\\\"")
        .replace('\n', "\\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The AND/OR graph where every split of every subset is feasible.
    fn complete(n: usize) -> AndOrGraph<()> {
        let mut g = AndOrGraph::new(PartSet::full(n));
        let mut stack = vec![0usize];
        while let Some(v) = stack.pop() {
            let set = g.nodes[v].clone();
            let items = set.to_vec();
            if items.len() < 2 {
                continue;
            }
            let first = items[0];
            let rest: Vec<usize> = items[1..].to_vec();
            for mask in 1u64..(1 << rest.len()) {
                let moving = PartSet::from_indices(
                    n,
                    rest.iter()
                        .enumerate()
                        .filter(|(k, _)| mask >> k & 1 == 1)
                        .map(|(_, &p)| p),
                );
                let stay = set.difference(&moving);
                let _ = first;
                let (a, na) = g.node(moving);
                let (b, nb) = g.node(stay);
                g.add_hyperarc(v, [a, b], ());
                if na {
                    stack.push(a);
                }
                if nb {
                    stack.push(b);
                }
            }
        }
        g
    }

    #[test]
    fn counts_match_the_closed_form() {
        // number of binary hierarchies (unordered, labelled leaves): (2n-3)!!
        let expected = [1u64, 1, 3, 15, 105, 945];
        for n in 1..=6 {
            assert_eq!(
                complete(n).count_trees(),
                BigUint::from(expected[n - 1]),
                "n = {n}"
            );
        }
        let g = complete(4);
        assert_eq!(g.trees(1000).len(), 15);
        assert_eq!(g.trees(7).len(), 7);
        assert!(
            g.to_dot(&|i| format!("P{i}"), &|_| String::new())
                .contains("digraph")
        );
    }

    #[test]
    fn dead_ends_count_zero() {
        let mut g: AndOrGraph<()> = AndOrGraph::new(PartSet::full(3));
        let (a, _) = g.node(PartSet::from_indices(3, [0]));
        let (b, _) = g.node(PartSet::from_indices(3, [1, 2]));
        g.add_hyperarc(0, [a, b], ());
        assert_eq!(g.count_trees(), BigUint::zero());
        assert!(g.trees(10).is_empty());
    }
}
