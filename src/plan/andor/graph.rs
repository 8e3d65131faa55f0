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
use std::fmt;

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

/// The first invariant an AND/OR graph violates ([`AndOrGraph::sanity_check`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AndOrSanityError {
    /// The node and out-list counts differ (or there is no node).
    Counts,
    /// A node is not indexed under its set.
    NotIndexed {
        /// The node.
        node: usize,
    },
    /// A node is not a subassembly of the root.
    OutsideRoot {
        /// The node.
        node: usize,
    },
    /// A hyperarc refers to a missing node.
    MissingNode {
        /// The hyperarc.
        hyperarc: usize,
    },
    /// A hyperarc does not split its parent into two nonempty disjoint parts.
    NotASplit {
        /// The hyperarc.
        hyperarc: usize,
    },
    /// A hyperarc is missing from its parent's list.
    NotListed {
        /// The hyperarc.
        hyperarc: usize,
    },
}

impl fmt::Display for AndOrSanityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AndOrSanityError::Counts => write!(f, "node and out-list counts differ"),
            AndOrSanityError::NotIndexed { node } => {
                write!(f, "node {node} is not indexed under its set")
            }
            AndOrSanityError::OutsideRoot { node } => {
                write!(f, "node {node} is not a subassembly of the root")
            }
            AndOrSanityError::MissingNode { hyperarc } => {
                write!(f, "hyperarc {hyperarc} refers to a missing node")
            }
            AndOrSanityError::NotASplit { hyperarc } => {
                write!(
                    f,
                    "hyperarc {hyperarc} does not split its parent into two parts"
                )
            }
            AndOrSanityError::NotListed { hyperarc } => {
                write!(f, "hyperarc {hyperarc} is missing from its parent's list")
            }
        }
    }
}

impl std::error::Error for AndOrSanityError {}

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

    /// Checks the graph's invariants: node 0 is the root; every hyperarc splits its parent
    /// into two nonempty disjoint children whose union is the parent; the node index is a
    /// bijection. Returns a description of the first violation.
    pub fn sanity_check(&self) -> Result<(), AndOrSanityError> {
        use AndOrSanityError as E;
        if self.nodes.is_empty() || self.out.len() != self.nodes.len() {
            return Err(E::Counts);
        }
        for (i, set) in self.nodes.iter().enumerate() {
            if self.index.get(set) != Some(&i) {
                return Err(E::NotIndexed { node: i });
            }
            if i > 0 && !set.is_subset(&self.nodes[0]) {
                return Err(E::OutsideRoot { node: i });
            }
        }
        for (h, arc) in self.hyperarcs.iter().enumerate() {
            let [a, b] = arc.children;
            if arc.parent >= self.nodes.len() || a >= self.nodes.len() || b >= self.nodes.len() {
                return Err(E::MissingNode { hyperarc: h });
            }
            let (p, x, y) = (&self.nodes[arc.parent], &self.nodes[a], &self.nodes[b]);
            if x.is_empty() || y.is_empty() || !x.is_disjoint(y) || x.union(y) != *p {
                return Err(E::NotASplit { hyperarc: h });
            }
            if !self.out[arc.parent].contains(&h) {
                return Err(E::NotListed { hyperarc: h });
            }
        }
        Ok(())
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
        self.counts_bottom_up(|count, [a, b]| &count[a] * &count[b])
    }

    /// A count for every node, bottom up: one for a single part, otherwise the sum over the
    /// node's hyperarcs of `term(count, children)` (the children's counts already known).
    fn counts_bottom_up(&self, term: impl Fn(&[BigUint], [usize; 2]) -> BigUint) -> Vec<BigUint> {
        let mut count = vec![BigUint::zero(); self.nodes.len()];
        for i in self.bottom_up() {
            if self.nodes[i].len() <= 1 {
                count[i] = BigUint::one();
                continue;
            }
            let mut c = BigUint::zero();
            for &h in &self.out[i] {
                c += term(&count, self.hyperarcs[h].children);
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
        if let Some(t) = memo.get(&node)
            && (t.len() >= limit || BigUint::from(t.len()) == counts[node])
        {
            return t.iter().take(limit).cloned().collect();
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
}

impl AssemblyTree {
    /// The hyperarcs of the tree, children before parents (a post-order).
    pub fn operations(&self) -> Vec<usize> {
        let mut out = Vec::new();
        self.post_order(&mut out);
        out
    }

    fn post_order(&self, out: &mut Vec<usize>) {
        for c in &self.children {
            c.post_order(out);
        }
        if let Some(h) = self.hyperarc {
            out.push(h);
        }
    }

    /// The number of operations (joins); `n − 1` for a tree of `n` parts.
    pub fn len(&self) -> usize {
        usize::from(self.hyperarc.is_some())
            + self.children.iter().map(AssemblyTree::len).sum::<usize>()
    }

    /// Whether the tree has no operation (a single part).
    pub fn is_empty(&self) -> bool {
        self.hyperarc.is_none()
    }

    /// The number of operations on the longest chain of dependent joins: the
    /// steps of the assembly when joins of disjoint subassemblies run in parallel.
    pub fn depth(&self) -> usize {
        usize::from(self.hyperarc.is_some())
            + self
                .children
                .iter()
                .map(AssemblyTree::depth)
                .max()
                .unwrap_or(0)
    }

    /// The exact number of linear orders of the tree's operations in which each
    /// join comes after the joins that built its two subassemblies (linear
    /// extensions; hook-length formula `n! / Π subtree sizes`).
    ///
    /// Complexity: O(n) big-integer operations.
    pub fn count_linear_orders(&self) -> BigUint {
        fn walk(t: &AssemblyTree, sizes: &mut Vec<usize>) -> usize {
            let mut n = usize::from(t.hyperarc.is_some());
            for c in &t.children {
                n += walk(c, sizes);
            }
            if t.hyperarc.is_some() {
                sizes.push(n);
            }
            n
        }
        let mut sizes = Vec::new();
        let n = walk(self, &mut sizes);
        let mut num = BigUint::one();
        for k in 2..=n {
            num *= BigUint::from(k);
        }
        let mut den = BigUint::one();
        for s in sizes {
            den *= BigUint::from(s);
        }
        num / den
    }

    /// Up to `limit` linear orders of the operations (hyperarc indices, first join first),
    /// in a deterministic order.
    pub fn linear_orders(&self, limit: usize) -> Vec<Vec<usize>> {
        if limit == 0 {
            return Vec::new();
        }
        let Some(h) = self.hyperarc else {
            return vec![Vec::new()];
        };
        let left = self.children[0].linear_orders(limit);
        let right = self.children[1].linear_orders(limit);
        let mut out = Vec::new();
        for l in &left {
            for r in &right {
                interleave(
                    l,
                    r,
                    &mut Vec::with_capacity(l.len() + r.len() + 1),
                    &mut out,
                    limit,
                );
                if out.len() >= limit {
                    break;
                }
            }
            if out.len() >= limit {
                break;
            }
        }
        for o in &mut out {
            o.push(h);
        }
        out
    }
}

/// All interleavings of `a` and `b` (each keeping its order), up to `limit` in `out`.
fn interleave(
    a: &[usize],
    b: &[usize],
    cur: &mut Vec<usize>,
    out: &mut Vec<Vec<usize>>,
    limit: usize,
) {
    if out.len() >= limit {
        return;
    }
    if a.is_empty() || b.is_empty() {
        let mut v = cur.clone();
        v.extend_from_slice(a);
        v.extend_from_slice(b);
        out.push(v);
        return;
    }
    cur.push(a[0]);
    interleave(&a[1..], b, cur, out, limit);
    cur.pop();
    cur.push(b[0]);
    interleave(a, &b[1..], cur, out, limit);
    cur.pop();
}

/// The least cost of a tree starting with a hyperarc, and the hyperarcs chosen for its children.
type Best = Option<(u64, [Option<usize>; 2])>;

fn binomial(n: usize, k: usize) -> BigUint {
    let mut r = BigUint::one();
    for i in 0..k {
        r = r * BigUint::from(n - i) / BigUint::from(i + 1);
    }
    r
}

impl<M> AndOrGraph<M> {
    /// The exact number of linear assembly sequences below every node: the sum
    /// over its assembly trees of their linear orders. Computed without listing
    /// trees: `S(v) = Σ_h C(|a|−1 + |b|−1, |a|−1)·S(a)·S(b)` over hyperarcs `h = (v; a, b)`.
    ///
    /// Complexity: O(nodes + hyperarcs) big-integer operations, plus `O(n)` for the binomial
    /// coefficient of each hyperarc (`n` parts).
    pub fn sequence_counts(&self) -> Vec<BigUint> {
        self.counts_bottom_up(|count, [a, b]| {
            let (oa, ob) = (self.nodes[a].len() - 1, self.nodes[b].len() - 1);
            binomial(oa + ob, oa) * &count[a] * &count[b]
        })
    }

    /// The exact number of linear assembly sequences of the root.
    pub fn count_sequences(&self) -> BigUint {
        self.sequence_counts().swap_remove(0)
    }

    fn tree_from_choice(&self, node: usize, choice: &[Option<usize>]) -> AssemblyTree {
        match choice[node] {
            None => AssemblyTree {
                node,
                hyperarc: None,
                children: Vec::new(),
            },
            Some(h) => AssemblyTree {
                node,
                hyperarc: Some(h),
                children: self.hyperarcs[h]
                    .children
                    .iter()
                    .map(|&c| self.tree_from_choice(c, choice))
                    .collect(),
            },
        }
    }

    /// An assembly tree of least [`AssemblyTree::depth`] (most parallel joins,
    /// fewest operations in sequence), ties broken by the first hyperarc; `None` when
    /// the root has no tree.
    ///
    /// Complexity: O(nodes + hyperarcs).
    pub fn min_depth_tree(&self) -> Option<(AssemblyTree, usize)> {
        let mut depth: Vec<Option<usize>> = vec![None; self.nodes.len()];
        let mut choice: Vec<Option<usize>> = vec![None; self.nodes.len()];
        for i in self.bottom_up() {
            if self.nodes[i].len() <= 1 {
                depth[i] = Some(0);
                continue;
            }
            for &h in &self.out[i] {
                let [a, b] = self.hyperarcs[h].children;
                if let (Some(x), Some(y)) = (depth[a], depth[b]) {
                    let d = 1 + x.max(y);
                    if depth[i].is_none_or(|e| d < e) {
                        depth[i] = Some(d);
                        choice[i] = Some(h);
                    }
                }
            }
        }
        let d = depth[0]?;
        Some((self.tree_from_choice(0, &choice), d))
    }

    /// An assembly tree of least total cost, where choosing hyperarc `h` costs
    /// `op_cost(h)`, and building the child in `slot` (0 or 1) of `h` by hyperarc
    /// `g` costs `link_cost(h, slot, g)` more (a transition between two operations,
    /// e.g. a reorientation of the subassembly held in a fixture). Ties go to the
    /// first hyperarc. `None` when the root has no tree.
    ///
    /// Complexity: O(Σ over hyperarcs of the hyperarcs of their children).
    pub fn min_cost_tree(
        &self,
        op_cost: &dyn Fn(usize) -> u64,
        link_cost: &dyn Fn(usize, usize, usize) -> u64,
    ) -> Option<(AssemblyTree, u64)> {
        // best[h]: least cost of a tree of h's parent that starts with h, and the child choices.
        let mut best: Vec<Best> = vec![None; self.hyperarcs.len()];
        for i in self.bottom_up() {
            for &h in &self.out[i] {
                let mut total = op_cost(h);
                let mut picks = [None, None];
                let mut ok = true;
                for (slot, &c) in self.hyperarcs[h].children.iter().enumerate() {
                    if self.nodes[c].len() <= 1 {
                        continue;
                    }
                    let mut b: Option<(u64, usize)> = None;
                    for &g in &self.out[c] {
                        if let Some((fc, _)) = best[g] {
                            let v = fc + link_cost(h, slot, g);
                            if b.is_none_or(|(e, _)| v < e) {
                                b = Some((v, g));
                            }
                        }
                    }
                    match b {
                        Some((v, g)) => {
                            total += v;
                            picks[slot] = Some(g);
                        }
                        None => ok = false,
                    }
                }
                if ok {
                    best[h] = Some((total, picks));
                }
            }
        }
        if self.nodes[0].len() <= 1 {
            return Some((self.tree_from_choice(0, &vec![None; self.nodes.len()]), 0));
        }
        let (cost, h0) = self.out[0]
            .iter()
            .filter_map(|&h| best[h].map(|(c, _)| (c, h)))
            .min_by_key(|&(c, h)| (c, h))?;
        fn build<M>(g: &AndOrGraph<M>, h: usize, best: &[Best]) -> AssemblyTree {
            let (_, picks) = best[h].expect("chosen hyperarcs have a cost");
            let children = g.hyperarcs[h]
                .children
                .iter()
                .enumerate()
                .map(|(slot, &c)| match picks[slot] {
                    Some(gh) => build(g, gh, best),
                    None => AssemblyTree {
                        node: c,
                        hyperarc: None,
                        children: Vec::new(),
                    },
                })
                .collect();
            AssemblyTree {
                node: g.hyperarcs[h].parent,
                hyperarc: Some(h),
                children,
            }
        }
        Some((build(self, h0, &best), cost))
    }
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
            // the moving side never holds the first part: each split once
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
        assert_eq!(g.sanity_check(), Ok(()));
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

    #[test]
    fn linear_orders_and_sequences() {
        let g = complete(4);
        // every tree of 4 parts: a chain (3 ops in order: 1 linear order) or two pairs
        // then a join (2 linear orders); 12 chains + 3 balanced = 18 sequences
        let total: BigUint = g.trees(100).iter().map(|t| t.count_linear_orders()).sum();
        assert_eq!(total, BigUint::from(18u32));
        assert_eq!(g.count_sequences(), BigUint::from(18u32));
        for t in g.trees(100) {
            let orders = t.linear_orders(100);
            assert_eq!(BigUint::from(orders.len()), t.count_linear_orders());
            for o in &orders {
                assert_eq!(o.len(), 3);
                // the last operation is the root's
                assert_eq!(o[2], t.hyperarc.unwrap());
            }
            assert_eq!(t.operations().len(), t.len());
        }
        let (t, d) = g.min_depth_tree().unwrap();
        assert_eq!((d, t.depth()), (2, 2));
        // cost: prefer hyperarcs whose first child is a single part
        let cost = |h: usize| {
            if g.nodes[g.hyperarcs[h].children[0]].len() == 1 {
                0
            } else {
                1
            }
        };
        let (t, c) = g.min_cost_tree(&cost, &|_, _, _| 0).unwrap();
        assert_eq!(c, 0);
        assert_eq!(t.depth(), 3);
        // a cost on building a three-part child forces the balanced tree
        let big =
            |_: usize, _: usize, k: usize| u64::from(g.nodes[g.hyperarcs[k].parent].len() >= 3);
        let (t, c) = g.min_cost_tree(&|_| 0, &big).unwrap();
        assert_eq!((c, t.depth()), (0, 2));
        let mut dead: AndOrGraph<()> = AndOrGraph::new(PartSet::full(2));
        assert!(dead.min_depth_tree().is_none());
        assert!(dead.min_cost_tree(&|_| 0, &|_, _, _| 0).is_none());
        let (a, _) = dead.node(PartSet::from_indices(2, [0]));
        let (b, _) = dead.node(PartSet::from_indices(2, [1]));
        dead.add_hyperarc(0, [a, b], ());
        assert_eq!(dead.count_sequences(), BigUint::one());
    }
}
