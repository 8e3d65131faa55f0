//! Procedure GENERATE-AND-OR-GRAPH (Figure 14) with GET-FEASIBLE-DECOMPOSITIONS
//! (Figure 12), counting the decompositions analysed, and the additional test
//! of Sections 5 and 6.5 that infers feasibility from decompositions already
//! analysed.
//!
//! `open` is a FIFO list of subassemblies; each is moved to `closed`, its
//! cut-sets are enumerated ([`super::cutsets`]) and each decomposition is
//! passed to FEASIBILITY-TEST; a feasible one becomes a hyperarc and its new
//! subassemblies join `open`.
//!
//! Pruning (`prune`): removing a side `X` from `W` being geometrically and
//! mechanically feasible, removing `X` from any `Y ⊆ W` is too (fewer
//! obstacles, fewer fastened contacts); so a decomposition `{X, Y}` is feasible
//! without a test when `X` was already removed from a superset of `Y` (or `Y`
//! from a superset of `X`) and the other side is known stable — it is a node of
//! the graph already, i.e. a side of a feasible decomposition, or one part
//! (hyperarcs 4, 5 and 10 of Figure 15). Symmetrically, a decomposition is
//! infeasible without a test when the same side could not be removed (for a
//! geometric, mechanical or oracle reason) from a subset of the other side.
//! Both inferences assume the predicates monotone, as the paper's argument
//! does; the local analysis and the mechanical inspection are.

use super::bits::Bits;
use super::connections::Connections;
use super::cutsets::try_for_each_decomposition;
use super::feasibility::{Decomposition, FeasibilityError, FeasibilityTest, Verdict};
use super::model::Model;
use crate::plan::AndOrGraph;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::ops::ControlFlow;

/// How a hyperarc's feasibility was established.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Origin {
    /// FEASIBILITY-TEST said so.
    Analysed,
    /// Inferred from decompositions already analysed (pruning).
    Inferred,
}

/// Options of the generator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GenerateOptions {
    /// Infer feasibility and infeasibility from decompositions already analysed.
    pub prune: bool,
    /// Stop with an error beyond this many decompositions (analysed or inferred): the
    /// number grows as `3^N` for `N` parts, and the graph's memory with it.
    pub max_decompositions: u64,
}

impl Default for GenerateOptions {
    fn default() -> GenerateOptions {
        GenerateOptions {
            prune: false,
            max_decompositions: u64::MAX,
        }
    }
}

/// What GENERATE-AND-OR-GRAPH returns, with its counts.
#[derive(Clone, Debug)]
pub struct Generated {
    /// The AND/OR graph (`closed` and `hyperarcs`); node 0 is the whole assembly,
    /// `children[0]` of a hyperarc the side without the first part of its parent.
    pub graph: AndOrGraph<Origin>,
    /// Decompositions passed to FEASIBILITY-TEST.
    pub analysed: u64,
    /// Decompositions found feasible without a test.
    pub inferred_feasible: u64,
    /// Decompositions found infeasible without a test.
    pub inferred_infeasible: u64,
}

impl Generated {
    /// All cut-sets enumerated (analysed or inferred).
    pub fn cut_sets(&self) -> u64 {
        self.analysed + self.inferred_feasible + self.inferred_infeasible
    }
}

/// A multiplicative hasher for set keys (the sets are not adversarial).
#[derive(Default, Clone, Copy)]
pub struct SetHasher(u64);

impl Hasher for SetHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0.rotate_left(5) ^ b as u64).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
        }
    }
    fn write_u64(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn write_usize(&mut self, x: usize) {
        self.write_u64(x as u64)
    }
}

type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<SetHasher>>;

/// Keeps only maximal (`keep_max`) or minimal sets of a family.
fn add_extremal<B: Bits>(list: &mut Vec<B>, w: B, keep_max: bool) {
    let dominated = |a: &B, b: &B| {
        if keep_max {
            a.is_subset(b)
        } else {
            b.is_subset(a)
        }
    };
    if list.iter().any(|x| dominated(&w, x)) {
        return;
    }
    list.retain(|x| !dominated(x, &w));
    list.push(w);
}

/// GENERATE-AND-OR-GRAPH on the set representation `B` (at most `B::MAX_UNIVERSE` parts).
///
/// Arguments: the model, the feasibility test, the options. Returns the AND/OR
/// graph of all assembly sequences and the counts. Complexity: one
/// FEASIBILITY-TEST per cut-set of every node (Section 6.5), fewer with pruning.
pub fn generate_and_or_graph_with<B: Bits>(
    model: &Model,
    test: &mut FeasibilityTest<'_, B>,
    opts: GenerateOptions,
) -> Result<Generated, FeasibilityError> {
    let n = model.parts.len();
    assert!(
        n <= B::MAX_UNIVERSE,
        "too many parts for this set representation"
    );
    let g = Connections::<B>::of(model);
    let mut root = B::empty(n);
    for p in 0..n {
        root.insert(p);
    }
    let mut graph: AndOrGraph<Origin> = AndOrGraph::new(root.to_part_set(n));
    let mut ids: FastMap<B, usize> = FastMap::default();
    ids.insert(root.clone(), 0);
    let mut sets: Vec<B> = vec![root];
    let mut open = std::collections::VecDeque::from([0usize]);
    // How many subassemblies of each size wait in `open`: an infeasibility
    // found in `S'` can only serve a later, strictly larger subassembly.
    let mut open_sizes = vec![0usize; n + 1];
    let mut removable: FastMap<B, Vec<B>> = FastMap::default();
    let mut blocked: FastMap<B, Vec<B>> = FastMap::default();
    let assumed = test.stability_assumed();
    let mut out = Generated {
        graph: AndOrGraph::new(crate::blocking::PartSet::empty(0)),
        analysed: 0,
        inferred_feasible: 0,
        inferred_infeasible: 0,
    };
    let mut error: Option<FeasibilityError> = None;
    while let Some(v) = open.pop_front() {
        if error.is_some() {
            break;
        }
        if v != 0 {
            open_sizes[sets[v].len()] -= 1;
        }
        let s = sets[v].clone();
        if s.len() < 2 {
            continue;
        }
        let larger_pending = open_sizes[s.len() + 1..].iter().any(|&c| c > 0);
        let _ = try_for_each_decomposition(&g, &s, |x, y| {
            let seen = out.analysed + out.inferred_feasible + out.inferred_infeasible;
            if seen >= opts.max_decompositions {
                error = Some(FeasibilityError::TooManyDecompositions {
                    limit: opts.max_decompositions,
                });
                return ControlFlow::Break(());
            }
            let mut verdict = None;
            if opts.prune {
                let known_stable = |z: &B| assumed || z.len() == 1 || ids.contains_key(z);
                let from = |a: &B, b: &B| {
                    removable
                        .get(a)
                        .is_some_and(|ws| ws.iter().any(|w| b.is_subset(w)))
                };
                if (from(x, y) && known_stable(y)) || (from(y, x) && known_stable(x)) {
                    verdict = Some((Verdict::Feasible, true));
                } else {
                    let stuck = |a: &B, b: &B| {
                        blocked
                            .get(a)
                            .is_some_and(|ws| ws.iter().any(|w| w.is_subset(b)))
                    };
                    if stuck(x, y) || stuck(y, x) {
                        verdict = Some((
                            Verdict::Infeasible(super::feasibility::Reason::Oracle),
                            true,
                        ));
                    }
                }
            }
            let (verdict, inferred) = match verdict {
                Some(v) => v,
                None => {
                    out.analysed += 1;
                    let d = Decomposition {
                        model,
                        assembly: &s,
                        moving: x,
                        fixed: y,
                    };
                    match test.test(&d) {
                        Ok(t) => (t, false),
                        Err(e) => {
                            error = Some(e);
                            return ControlFlow::Break(());
                        }
                    }
                }
            };
            match verdict {
                Verdict::Feasible => {
                    if inferred {
                        out.inferred_feasible += 1;
                    }
                    if opts.prune {
                        add_extremal(removable.entry(x.clone()).or_default(), y.clone(), true);
                        add_extremal(removable.entry(y.clone()).or_default(), x.clone(), true);
                    }
                    let mut child = |z: &B| -> usize {
                        if let Some(&i) = ids.get(z) {
                            return i;
                        }
                        let (i, _) = graph.node(z.to_part_set(n));
                        ids.insert(z.clone(), i);
                        sets.push(z.clone());
                        open_sizes[z.len()] += 1;
                        open.push_back(i);
                        i
                    };
                    let a = child(x);
                    let b = child(y);
                    graph.add_hyperarc(
                        v,
                        [a, b],
                        if inferred {
                            Origin::Inferred
                        } else {
                            Origin::Analysed
                        },
                    );
                }
                Verdict::Infeasible(reason) => {
                    if inferred {
                        out.inferred_infeasible += 1;
                    }
                    if opts.prune && reason.is_monotone() && larger_pending {
                        add_extremal(blocked.entry(x.clone()).or_default(), y.clone(), false);
                        add_extremal(blocked.entry(y.clone()).or_default(), x.clone(), false);
                    }
                }
            }
            ControlFlow::Continue(())
        });
    }
    if let Some(e) = error {
        return Err(e);
    }
    out.graph = graph;
    Ok(out)
}

/// GENERATE-AND-OR-GRAPH with the settings `spec`: on `u64` sets up to 64 parts,
/// on [`crate::blocking::PartSet`] beyond.
///
/// ```
/// use apart::relational::{FeasibilitySpec, GenerateOptions, TreeShape, complete_model, generate_and_or_graph};
/// let m = complete_model(4);
/// let r = generate_and_or_graph(&m, &FeasibilitySpec::shape(TreeShape::Network), GenerateOptions::default()).unwrap();
/// assert_eq!(r.analysed, 25); // Table 3, N = 4
/// assert_eq!(r.graph.count_trees(), 15u32.into());
/// ```
pub fn generate_and_or_graph(
    model: &Model,
    spec: &super::spec::FeasibilitySpec,
    opts: GenerateOptions,
) -> Result<Generated, FeasibilityError> {
    if model.parts.len() <= 64 {
        let mut t = spec.build::<u64>(model);
        generate_and_or_graph_with(model, &mut t, opts)
    } else {
        let mut t = spec.build::<crate::blocking::PartSet>(model);
        generate_and_or_graph_with(model, &mut t, opts)
    }
}
