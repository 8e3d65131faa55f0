//! Our numbers beside the papers' (the library side of `apart reproduce`): Homem de
//! Mello & Sanderson, Section 6.5 Tables 2 and 3, and Appendix I.5 Figure 22.
//!
//! For the tables, GENERATE-AND-OR-GRAPH itself runs on the chain (Table 2) or the
//! complete graph (Table 3) of N parts with the oracles that make the AND/OR graph a
//! balanced tree, a one-part-at-a-time tree or a network
//! ([`crate::relational::complexity`]), and the decompositions it analysed are reported.
//! An entry is run when its number of cut-sets (the closed form without pruning, which
//! bounds the work and the graph's size) is at most the budget; the closed form is kept
//! beside every entry. For Figure 22, procedure SOLVE ([`crate::cone::solve`]) runs on the
//! figure's seven normals and each iteration's cone is compared with the paper's.

use crate::cone::{Cone, solve};
use crate::relational::TreeShape;
use crate::relational::complexity::{
    Connectivity, PAPER_N, closed_form, closed_form_pruned, paper_table, run as run_table,
};
use num_bigint::{BigInt, BigUint};

/// The normals of Figure 22 and the paper's cone after each iteration (Section I.5).
pub const FIG22: [([i64; 3], &str); 7] = [
    ([1, 0, 0], "(HALFSPACE (1 0 0))"),
    ([0, 0, 1], "(QUADRANT (1 0 0) (0 0 1))"),
    (
        [0, 2, 1],
        "(POLYGONAL ((1 0 0) (0 0 1) (0 2 1)) ((0 1 0) (1 0 0) (0 -1 2)))",
    ),
    (
        [0, -2, 1],
        "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
    ),
    (
        [0, 1, 1],
        "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
    ),
    (
        [0, -1, 1],
        "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
    ),
    (
        [0, 0, 1],
        "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
    ),
];

/// One iteration of SOLVE on the normals of Figure 22.
#[derive(Clone, Debug)]
pub struct Fig22Step {
    /// The iteration, from 1.
    pub iteration: usize,
    /// The normal added.
    pub normal: [i64; 3],
    /// Our cone after it, in the paper's form (empty when SOLVE stopped before).
    pub ours: String,
    /// The paper's cone.
    pub paper: &'static str,
    /// Whether they are the same.
    pub matches: bool,
}

/// SOLVE on Figure 22, step by step beside the paper.
#[derive(Clone, Debug)]
pub struct Fig22Report {
    /// The seven iterations.
    pub steps: Vec<Fig22Step>,
    /// The final cone.
    pub cone: Cone<BigInt>,
    /// Whether every iteration is as in the paper.
    pub all_match: bool,
}

/// Runs SOLVE on the normals of Figure 22 (Section I.5).
pub fn fig22() -> Fig22Report {
    let normals: Vec<[BigInt; 3]> = FIG22.iter().map(|(n, _)| n.map(BigInt::from)).collect();
    let sol = solve(&normals);
    let mut all_match = sol.steps.len() == FIG22.len();
    let mut steps = Vec::new();
    for (i, (n, paper)) in FIG22.iter().enumerate() {
        let ours = sol.steps.get(i).map(|c| c.paper_form()).unwrap_or_default();
        let matches = ours == *paper;
        all_match &= matches;
        steps.push(Fig22Step {
            iteration: i + 1,
            normal: *n,
            ours,
            paper,
            matches,
        });
    }
    Fig22Report {
        steps,
        cone: sol.cone,
        all_match,
    }
}

/// What to run of Table 2 or 3.
#[derive(Clone, Copy, Debug)]
pub struct TableSettings {
    /// Table 2 (chain) or Table 3 (complete graph).
    pub connectivity: Connectivity,
    /// With the pruning test of Sections 5 and 6.5.
    pub prune: bool,
    /// Run an entry only if it has at most this many cut-sets.
    pub budget: u64,
}

/// One entry of a table: a number of parts and a tree shape.
#[derive(Clone, Debug)]
pub struct TableEntry {
    /// The shape of the AND/OR graph.
    pub shape: TreeShape,
    /// The decompositions analysed, when run (within the budget).
    pub analysed: Option<u64>,
    /// The paper's number (with pruning the paper states only the complete network's).
    pub paper: Option<BigUint>,
    /// The closed form (pruned, when pruning; `None` where it is not known).
    pub closed_form: Option<BigUint>,
    /// Whether the run equals the paper's number (`None`: not run).
    pub matches: Option<bool>,
}

/// One row of a table: N parts.
#[derive(Clone, Debug)]
pub struct TableRow {
    /// The number of parts.
    pub n: usize,
    /// The entries in the order of [`TreeShape::ALL`].
    pub entries: Vec<TableEntry>,
}

/// Table 2 or 3, ours beside the paper's.
#[derive(Clone, Debug)]
pub struct TableReport {
    /// What was run.
    pub settings: TableSettings,
    /// The rows, for the paper's numbers of parts.
    pub rows: Vec<TableRow>,
    /// Whether every entry run equals the paper's.
    pub all_match: bool,
}

impl TableReport {
    /// The table's title.
    pub fn name(&self) -> &'static str {
        match self.settings.connectivity {
            Connectivity::Chain => "Table 2 (weakly connected: chain)",
            Connectivity::Complete => "Table 3 (strongly connected: complete graph)",
        }
    }
}

/// Runs Table 2 or 3 (Section 6.5); `on_run(n, shape)` is called before each entry run.
pub fn table(settings: TableSettings, on_run: &mut dyn FnMut(usize, TreeShape)) -> TableReport {
    let c = settings.connectivity;
    let paper = paper_table(c);
    let mut rows = Vec::new();
    let mut all_match = true;
    for (k, &n) in PAPER_N.iter().enumerate() {
        let (pb, po, pn) = paper[k];
        let printed = [pb, po, pn];
        let mut entries = Vec::new();
        for (j, shape) in TreeShape::ALL.into_iter().enumerate() {
            let work = closed_form(c, shape, n);
            let expected = if settings.prune {
                closed_form_pruned(c, shape, n)
            } else {
                Some(work.clone())
            };
            let paper_entry: Option<BigUint> = if settings.prune {
                // The paper states the pruned count only for the complete network, and
                // its Tables 2/3 for the trees (pruning infers nothing there).
                match (c, shape) {
                    (Connectivity::Complete, TreeShape::Network) => expected.clone(),
                    (_, TreeShape::Network) => None,
                    _ => Some(BigUint::from(printed[j])),
                }
            } else {
                Some(BigUint::from(printed[j]))
            };
            let (analysed, matches) = if work <= BigUint::from(settings.budget) {
                on_run(n, shape);
                let r = run_table(c, shape, n, settings.prune);
                let ok = paper_entry
                    .as_ref()
                    .is_none_or(|p| *p == BigUint::from(r.analysed));
                all_match &= ok;
                (Some(r.analysed), Some(ok))
            } else {
                (None, None)
            };
            entries.push(TableEntry {
                shape,
                analysed,
                paper: paper_entry,
                closed_form: expected,
                matches,
            });
        }
        rows.push(TableRow { n, entries });
    }
    TableReport {
        settings,
        rows,
        all_match,
    }
}
