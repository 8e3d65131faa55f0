//! Graphviz DOT: the one writer of graphs (the AND/OR graph of `andor` and `sequence
//! --count`, the disassembly tree of `sequence --dot`). Nodes are boxes labelled with the
//! part names of a subassembly; every label is escaped ([`escape`]).

use crate::blocking::PartSet;
use crate::plan::AndOrGraph;
use std::collections::HashMap;
use std::fmt::Write;

/// Escapes a string for a double-quoted DOT label.
pub fn escape(s: &str) -> String {
    s.replace('\\', "\\\\")
        .replace('"', "\\\"")
        .replace('\n', "\\n")
}

/// A DOT digraph being written: a header, lines, and the closing brace.
struct Digraph {
    text: String,
}

impl Digraph {
    /// `digraph NAME {` and the attribute lines (each without indentation or `;`).
    fn new(name: &str, attributes: &[&str]) -> Digraph {
        let mut text = format!("digraph {name} {{\n");
        for a in attributes {
            let _ = writeln!(text, "  {a};");
        }
        Digraph { text }
    }
    /// A subassembly node `n{id}` labelled with its part names.
    fn node(&mut self, id: usize, set: &PartSet, name: &dyn Fn(usize) -> String) {
        let names: Vec<String> = set.iter().map(name).collect();
        let _ = writeln!(
            self.text,
            "  n{id} [label=\"{}\"];",
            escape(&names.join(" "))
        );
    }
    /// The text, closed.
    fn finish(mut self) -> String {
        self.text.push_str("}\n");
        self.text
    }
}

/// An AND/OR graph: subassembly nodes (boxes) and hyperarcs (points joining a parent to its
/// two children). `name` gives a part's name, `label` a hyperarc's label.
pub fn and_or_graph<M>(
    g: &AndOrGraph<M>,
    name: &dyn Fn(usize) -> String,
    label: &dyn Fn(&M) -> String,
) -> String {
    let mut d = Digraph::new(
        "andor",
        &["rankdir=TB", "node [shape=box, fontname=\"Helvetica\"]"],
    );
    for (i, set) in g.nodes.iter().enumerate() {
        d.node(i, set, name);
    }
    for (k, h) in g.hyperarcs.iter().enumerate() {
        let _ = writeln!(
            d.text,
            "  h{k} [shape=point, width=0.08, xlabel=\"{}\"];\n  n{} -> h{k} [arrowhead=none];\n  h{k} -> n{};\n  h{k} -> n{};",
            escape(&label(&h.label)),
            h.parent,
            h.children[0],
            h.children[1]
        );
    }
    d.finish()
}

/// A disassembly tree: from `root`, each step `(moving, rest, motion)` splits the node of
/// `moving ∪ rest` into its two sides (a solid edge labelled with the motion to the moving
/// side, a dashed one to the rest); each subassembly is one node.
pub fn disassembly_tree(
    root: &PartSet,
    steps: &[(PartSet, PartSet, String)],
    name: &dyn Fn(usize) -> String,
) -> String {
    let mut d = Digraph::new("disassembly", &["node [shape=box, fontname=\"Helvetica\"]"]);
    let mut ids: HashMap<PartSet, usize> = HashMap::new();
    let mut node = |set: &PartSet, d: &mut Digraph| -> usize {
        if let Some(&id) = ids.get(set) {
            return id;
        }
        let id = ids.len();
        ids.insert(set.clone(), id);
        d.node(id, set, name);
        id
    };
    node(root, &mut d);
    for (moving, rest, motion) in steps {
        let p = node(&moving.union(rest), &mut d);
        let a = node(moving, &mut d);
        let b = node(rest, &mut d);
        let _ = writeln!(
            d.text,
            "  n{p} -> n{a} [label=\"{}\"];\n  n{p} -> n{b} [style=dashed];",
            escape(motion)
        );
    }
    d.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_and_writes_both_graphs() {
        assert_eq!(escape("a\"b\\c\nd"), "a\\\"b\\\\c\\nd");
        let mut g: AndOrGraph<()> = AndOrGraph::new(PartSet::full(2));
        let (a, _) = g.node(PartSet::from_indices(2, [0]));
        let (b, _) = g.node(PartSet::from_indices(2, [1]));
        g.add_hyperarc(0, [a, b], ());
        let dot = and_or_graph(&g, &|i| format!("P{i}"), &|_| String::new());
        assert!(dot.starts_with("digraph andor {\n  rankdir=TB;\n"));
        assert!(dot.contains("  n0 [label=\"P0 P1\"];\n"));
        assert!(dot.contains("  h0 -> n2;\n}\n"));
        let steps = [(
            PartSet::from_indices(2, [1]),
            PartSet::from_indices(2, [0]),
            "(0, 1)".to_string(),
        )];
        let tree = disassembly_tree(&PartSet::full(2), &steps, &|i| format!("P{i}"));
        assert_eq!(
            tree,
            "digraph disassembly {\n  node [shape=box, fontname=\"Helvetica\"];\n  n0 [label=\"P0 P1\"];\n  n1 [label=\"P1\"];\n  n2 [label=\"P0\"];\n  n0 -> n1 [label=\"(0, 1)\"];\n  n0 -> n2 [style=dashed];\n}\n"
        );
    }
}
