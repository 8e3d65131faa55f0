//! The graph of connections and the subassembly predicate (Section 3.1, Definition 1).
//!
//! The graph of connections has one node per part and an edge for each pair
//! of parts with at least one contact (Bourjault's *graphe de liaisons
//! fonctionnelles*). A set of parts is a subassembly iff the subgraph it
//! induces is connected.

use super::bits::Bits;
use super::model::Model;
use std::collections::BTreeSet;

/// The graph of connections: for each part, the set of parts it touches.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Connections<B> {
    /// Number of parts.
    pub parts: usize,
    /// `adjacency[p]`: the parts sharing a contact with `p`.
    pub adjacency: Vec<B>,
}

impl<B: Bits> Connections<B> {
    /// The graph of connections of a model. Complexity O(|P| + |C|).
    pub fn of(model: &Model) -> Connections<B> {
        let n = model.parts.len();
        let mut adjacency = vec![B::empty(n); n];
        for c in &model.contacts {
            adjacency[c.parts[0]].insert(c.parts[1]);
            adjacency[c.parts[1]].insert(c.parts[0]);
        }
        Connections {
            parts: n,
            adjacency,
        }
    }

    /// The edges `(p, q)`, `p < q`, in increasing order.
    pub fn edges(&self) -> Vec<(usize, usize)> {
        let mut e = Vec::new();
        for p in 0..self.parts {
            for q in self.adjacency[p].to_vec() {
                if p < q {
                    e.push((p, q));
                }
            }
        }
        e
    }

    /// The component of `start` in the subgraph induced by `within` (`start ∈ within`).
    /// Complexity O(|component|) set operations.
    pub fn component(&self, within: &B, start: usize) -> B {
        let mut comp = B::singleton(self.parts, start);
        let mut frontier = comp.clone();
        while !frontier.is_empty() {
            let mut next = B::empty(self.parts);
            for v in frontier.to_vec() {
                next = next.union(&self.adjacency[v]);
            }
            next = next.intersection(within).difference(&comp);
            comp = comp.union(&next);
            frontier = next;
        }
        comp
    }

    /// The subassembly predicate `sa(θ)`: `θ` nonempty and its induced subgraph connected.
    ///
    /// ```
    /// use apart::io::relational::parse_model;
    /// use apart::relational::Connections;
    /// let m = parse_model(r#"{"parts": [{"name": "a"}, {"name": "b"}, {"name": "c"}],
    ///   "contacts": [{"name": "C1", "type": "planar", "normal": [0, 0, 1], "back": "a", "forward": "b"},
    ///                {"name": "C2", "type": "planar", "normal": [0, 0, 1], "back": "b", "forward": "c"}]}"#).unwrap();
    /// let g = Connections::<u64>::of(&m);
    /// assert!(g.is_subassembly(&0b011));
    /// assert!(!g.is_subassembly(&0b101));
    /// ```
    pub fn is_subassembly(&self, theta: &B) -> bool {
        match theta.first() {
            None => false,
            Some(s) => self.component(theta, s).len() == theta.len(),
        }
    }
}

/// The parts reachable from `start` through contacts (used by validation).
pub fn reachable_from(model: &Model, start: usize) -> BTreeSet<usize> {
    let mut seen = BTreeSet::from([start]);
    let mut stack = vec![start];
    while let Some(p) = stack.pop() {
        for &c in &model.part_contacts[p] {
            let q = model.contacts[c].other(p);
            if seen.insert(q) {
                stack.push(q);
            }
        }
    }
    seen
}
