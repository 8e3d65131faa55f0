//! The cut-sets of a graph of connections: every decomposition of a
//! (sub)assembly into two subassemblies, each exactly once (Section 5).
//!
//! A decomposition `{X, Y}` of a subassembly `S` corresponds to a cut-set of
//! the graph of connections of `S` (Section 4): both sides induce connected
//! subgraphs. The paper enumerates connected subgraphs of at most `|S|/2`
//! parts and tests the complement; here the connected sets `Y` containing the
//! first part `r` of `S` are enumerated by the classical extension scheme
//! (each connected set once: grow by a candidate neighbour, then forbid it for
//! the later siblings), and `X = S ∖ Y` is kept when connected. A branch is cut
//! as soon as its forbidden parts — which all end up in `X` — fall into two
//! components of `S ∖ Y`, since growing `Y` can only split them further.

use super::bits::Bits;
use super::connections::Connections;
use std::ops::ControlFlow;

/// Calls `f(x, y)` for every decomposition `{X, Y}` of the subassembly `s`,
/// once each: `y` is the side containing the first part of `s`, `x` the other
/// (the *moving* side). `s` must be a subassembly of at least two parts.
///
/// Complexity: O(N) set operations per connected set containing the first part
/// that is not cut, N = |s|; for a chain O(N²) in all, for the complete graph
/// O(N·2^N).
///
/// ```
/// use apart::io::relational::parse_model;
/// use apart::relational::{Connections, for_each_decomposition};
/// let m = parse_model(r#"{"parts": [{"name": "a"}, {"name": "b"}, {"name": "c"}],
///   "contacts": [{"name": "C1", "type": "planar", "normal": [0, 0, 1], "back": "a", "forward": "b"},
///                {"name": "C2", "type": "planar", "normal": [0, 0, 1], "back": "b", "forward": "c"}]}"#).unwrap();
/// let g = Connections::<u64>::of(&m);
/// let mut cuts = Vec::new();
/// for_each_decomposition(&g, &0b111u64, |x, y| cuts.push((*x, *y)));
/// assert_eq!(cuts, vec![(0b110, 0b001), (0b100, 0b011)]);
/// ```
pub fn for_each_decomposition<B: Bits>(g: &Connections<B>, s: &B, mut f: impl FnMut(&B, &B)) {
    let _ = try_for_each_decomposition(g, s, |x, y| {
        f(x, y);
        ControlFlow::Continue(())
    });
}

/// [`for_each_decomposition`] that stops as soon as `f` returns [`ControlFlow::Break`]
/// (returned then): a caller with a budget stops the enumeration at once instead of
/// letting it run through the `O(2^N)` remaining cut-sets.
///
/// ```
/// use apart::relational::{Connections, complete_model, try_for_each_decomposition};
/// use std::ops::ControlFlow;
/// let m = complete_model(20);
/// let g = Connections::<u64>::of(&m);
/// let mut seen = 0;
/// let r = try_for_each_decomposition(&g, &((1u64 << 20) - 1), |_, _| {
///     seen += 1;
///     if seen == 5 { ControlFlow::Break(()) } else { ControlFlow::Continue(()) }
/// });
/// assert!(r.is_break() && seen == 5);
/// ```
pub fn try_for_each_decomposition<B: Bits>(
    g: &Connections<B>,
    s: &B,
    mut f: impl FnMut(&B, &B) -> ControlFlow<()>,
) -> ControlFlow<()> {
    let Some(r) = s.first() else {
        return ControlFlow::Continue(());
    };
    let y = B::singleton(g.parts, r);
    let cand = g.adjacency[r].intersection(s);
    grow(g, s, y, cand, B::empty(g.parts), &mut f)
}

fn grow<B: Bits>(
    g: &Connections<B>,
    s: &B,
    y: B,
    cand: B,
    forb: B,
    f: &mut impl FnMut(&B, &B) -> ControlFlow<()>,
) -> ControlFlow<()> {
    let rest = s.difference(&y);
    if rest.is_empty() {
        return ControlFlow::Continue(());
    }
    match forb.first() {
        Some(v) => {
            let comp = g.component(&rest, v);
            if !forb.is_subset(&comp) {
                return ControlFlow::Continue(());
            }
            if comp.len() == rest.len() {
                f(&rest, &y)?;
            }
        }
        None => {
            if g.is_subassembly(&rest) {
                f(&rest, &y)?;
            }
        }
    }
    let mut forb_local = forb;
    for v in cand.to_vec() {
        let mut y2 = y.clone();
        y2.insert(v);
        let cand2 = cand
            .union(&g.adjacency[v])
            .intersection(s)
            .difference(&y2)
            .difference(&forb_local);
        grow(g, s, y2, cand2, forb_local.clone(), f)?;
        forb_local.insert(v);
    }
    ControlFlow::Continue(())
}

/// All decompositions of `s` as `(moving, fixed)` pairs, in the order of [`for_each_decomposition`].
pub fn decompositions<B: Bits>(g: &Connections<B>, s: &B) -> Vec<(B, B)> {
    let mut out = Vec::new();
    for_each_decomposition(g, s, |x, y| out.push((x.clone(), y.clone())));
    out
}
