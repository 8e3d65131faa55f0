//! All locally free subassemblies by an exact branch-and-prune search over the parts.
//!
//! A subassembly `S` of `sub` is *locally free* when some nonzero twist satisfies every
//! constraint across the cut `{S, sub ∖ S}` (Wilson et al. 1995, Section 6). The search
//! assigns the parts one by one to the moving side `S` or the fixed side (the first part of
//! `sub` is always fixed, so each split is found once, with the moving convention of the
//! translation planners). The constraints between assigned parts on different sides are a
//! *partial cut*; its allowed set contains the allowed set of every completion (adding parts
//! only adds constraints), so a node whose partial cut allows only the zero twist is pruned,
//! and nothing else is: every locally free `S` is reached (complete) and every leaf is tested
//! exactly (sound). The test is [`Engine::find`]; a node first tries the twist that proved
//! its parent alive, so most nodes cost a few dot products. Parts are ordered by maximum
//! cardinality search on the contact graph (each next part has the most contacts with the
//! parts before it), so constraints accumulate, and blocked branches die, early.
//!
//! **Exponential outputs.** The number of locally free subassemblies can be exponential (30
//! blocks lying on a table: every nonempty subset lifts off). Listing stops at a cap;
//! counting goes on with a *universal* test: a node all of whose completions are free, shown
//! by one twist that satisfies every constraint any completion could put across the cut
//! (between an assigned and an unassigned part, oriented as if they were separated; between
//! two unassigned parts, both orientations), counts `2^(unassigned)` at once (by evaluating
//! known twists, and by an LP when the unassigned parts do not touch each other). Counting is
//! bounded by a node budget; beyond it the count is reported as a lower bound (counting the
//! free subassemblies is #P-hard already for one blocking graph).
//!
//! **Covers.** For the NDBG interface ([`crate::blocking::Ndbg::visit`]) the search collects
//! one witness twist per leaf or universal node, skipping every node a collected twist already
//! covers universally: the blocking graphs at these twists show every locally free `S`.
//!
//! Complexity: `O(nodes · (cut evaluation + occasionally one LP))`; the nodes are the free
//! subassemblies times the depth, plus the pruned branches. Not polynomial in the worst case
//! (the arrangement method of [`crate::plan::InfinitesimalNdbg`] is, at `O(m·c⁵)`), but output
//! sensitive in practice: blocked branches are pruned at the first part that blocks them.

use super::cone::{Engine, EngineError, EngineStats, Found, Group};
use crate::contact::PairConstraint;
use crate::exact::Sign;
use crate::exact::lp::{Constraint, Lp};
use crate::exact::row_kernel::{RowNum, RowTask};
use num_bigint::{BigInt, BigUint};
use num_rational::BigRational;
use num_traits::{One, Signed};

/// What the search is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Mode {
    /// Stop at the first locally free subassembly.
    First,
    /// List up to the cap, then (optionally) count.
    All,
    /// Collect covering witness twists.
    Cover,
}

/// The question.
pub(crate) struct Spec<'a> {
    pub sub: Vec<usize>,
    pub parts: usize,
    pub constraints: &'a [PairConstraint],
    pub mode: Mode,
    pub cap: usize,
    pub count: bool,
    pub node_budget: u64,
    pub verify: bool,
}

/// A split found, in the kernel's exact values.
#[derive(Clone, Debug)]
pub(crate) struct RawSplit {
    pub moving: Vec<usize>,
    pub twist: Vec<BigRational>,
    pub separating: bool,
}

/// The answer of the search.
#[derive(Clone, Debug, Default)]
pub(crate) struct RawOutput {
    pub splits: Vec<RawSplit>,
    pub truncated: bool,
    pub counted: BigUint,
    pub finished: bool,
    pub nodes: u64,
    pub stats: EngineStats,
    pub witnesses: Vec<Vec<BigRational>>,
    /// For each witness (cover mode), the ordered pairs `(i, j)` with `i` blocked by `j`.
    pub blocked: Vec<Vec<(usize, usize)>>,
    pub number_type: &'static str,
}

/// The search as a [`RowTask`]: rows are the model's rows followed by candidate twists.
pub(crate) struct SearchTask<'a> {
    pub spec: Spec<'a>,
    pub d: usize,
    pub model_rows: usize,
    pub progress: &'a mut dyn FnMut(u64, usize),
}

/// A bound for every LP the engine solves on these rows: the LP bound of all rows, an
/// entry-wise absolute sum row (bounding every sum row of a subset with signs) and the
/// candidates (see [`Lp::required_bits`]).
pub(crate) fn engine_bits(rows: &[Vec<BigInt>], model_rows: usize, d: usize) -> u64 {
    let mut all = rows.to_vec();
    let abs_sum: Vec<BigInt> = (0..d)
        .map(|k| rows[..model_rows].iter().map(|r| Signed::abs(&r[k])).sum())
        .collect();
    all.push(abs_sum);
    let pattern = vec![Constraint::NonNegative; all.len()];
    Lp {
        dimension: d,
        pattern: &pattern,
    }
    .required_bits(&all)
}

impl RowTask for SearchTask<'_> {
    type Output = Result<RawOutput, EngineError>;
    fn required_bits(&self, rows: &[Vec<BigInt>]) -> u64 {
        engine_bits(rows, self.model_rows, self.d)
    }
    fn run<N: RowNum>(self, mut rows: Vec<Vec<N>>, _scales: &[BigRational]) -> Self::Output {
        let candidates = rows.split_off(self.model_rows);
        let engine = Engine::new(
            self.d,
            rows,
            candidates,
            self.spec.constraints,
            self.spec.verify,
        );
        let mut s = Search::new(engine, self.spec, self.progress);
        s.run()?;
        s.out.number_type = N::NAME;
        Ok(s.out)
    }
}

struct Search<'a, 'p, N: RowNum> {
    engine: Engine<'a, N>,
    spec: Spec<'a>,
    progress: &'p mut dyn FnMut(u64, usize),
    order: Vec<usize>,
    side: Vec<i8>,
    incident: Vec<Vec<u32>>,
    active: Vec<u32>,
    cut: Vec<Group>,
    in_count: usize,
    /// Active constraints between two unassigned parts.
    open_pairs: usize,
    counting: bool,
    stop: bool,
    aborted: bool,
    covers: Vec<Vec<N>>,
    out: RawOutput,
}

/// The orientation of constraint `c` when `moving_first` says whether its first part moves.
fn orient(moving_first: bool) -> Sign {
    if moving_first {
        Sign::Positive
    } else {
        Sign::Negative
    }
}

impl<'a, 'p, N: RowNum> Search<'a, 'p, N> {
    fn new(
        engine: Engine<'a, N>,
        spec: Spec<'a>,
        progress: &'p mut dyn FnMut(u64, usize),
    ) -> Search<'a, 'p, N> {
        let mut in_sub = vec![false; spec.parts];
        for &p in &spec.sub {
            in_sub[p] = true;
        }
        let mut incident = vec![Vec::new(); spec.parts];
        let mut active = Vec::new();
        for (k, c) in spec.constraints.iter().enumerate() {
            let [a, b] = c.parts;
            if in_sub[a] && in_sub[b] {
                incident[a].push(k as u32);
                incident[b].push(k as u32);
                active.push(k as u32);
            }
        }
        // maximum cardinality search from the first part
        let mut order = Vec::with_capacity(spec.sub.len());
        let mut placed = vec![false; spec.parts];
        let mut weight = vec![0usize; spec.parts];
        let mut next = spec.sub.first().copied();
        while let Some(u) = next {
            placed[u] = true;
            order.push(u);
            for &k in &incident[u] {
                let [a, b] = spec.constraints[k as usize].parts;
                let o = if a == u { b } else { a };
                if !placed[o] {
                    weight[o] += 1;
                }
            }
            next = spec
                .sub
                .iter()
                .copied()
                .filter(|&p| !placed[p])
                .max_by(|&x, &y| weight[x].cmp(&weight[y]).then(y.cmp(&x)));
        }
        Search {
            engine,
            progress,
            order,
            side: vec![0; spec.parts],
            incident,
            active,
            cut: Vec::new(),
            in_count: 0,
            open_pairs: 0,
            counting: false,
            stop: false,
            aborted: false,
            covers: Vec::new(),
            out: RawOutput::default(),
            spec,
        }
    }

    fn run(&mut self) -> Result<(), EngineError> {
        if self.order.len() >= 2 {
            let first = self.order[0];
            self.side[first] = -1;
            self.open_pairs = self
                .active
                .iter()
                .filter(|&&k| !self.spec.constraints[k as usize].parts.contains(&first))
                .count();
            let mut e = vec![N::zero(); self.engine.d];
            e[0] = N::one();
            self.dfs(1, &e)?;
        }
        self.out.nodes = self.out.nodes.max(1);
        self.out.finished = !self.aborted && !self.stop;
        self.out.stats = self.engine.stats;
        self.out.witnesses = self
            .covers
            .iter()
            .map(|w| w.iter().map(RowNum::to_rational).collect())
            .collect();
        let covers = std::mem::take(&mut self.covers);
        self.out.blocked = covers.iter().map(|w| self.blocked_at(w)).collect();
        Ok(())
    }

    /// The arcs of the blocking graph at a twist: `(i, j)` when moving `i` by the twist
    /// relative to `j` violates a constraint between them (both in the subassembly).
    fn blocked_at(&self, w: &[N]) -> Vec<(usize, usize)> {
        let mut arcs = Vec::new();
        for &k in &self.active {
            let [a, b] = self.spec.constraints[k as usize].parts;
            if !self.engine.group_status((k, Sign::Positive), w).0 {
                arcs.push((a, b));
            }
            if !self.engine.group_status((k, Sign::Negative), w).0 {
                arcs.push((b, a));
            }
        }
        arcs.sort_unstable();
        arcs.dedup();
        arcs
    }

    fn dfs(&mut self, depth: usize, w: &[N]) -> Result<(), EngineError> {
        if self.stop || self.aborted {
            return Ok(());
        }
        self.out.nodes += 1;
        if self.out.nodes > self.spec.node_budget {
            self.aborted = true;
            return Ok(());
        }
        if self.out.nodes.is_multiple_of(1024) {
            (self.progress)(self.out.nodes, self.out.splits.len());
        }
        if depth == self.order.len() {
            if self.in_count > 0 {
                self.leaf(w)?;
            }
            return Ok(());
        }
        if (self.counting || self.spec.mode == Mode::Cover)
            && self.order.len() - depth >= 2
            && self.universal(depth, w)?
        {
            return Ok(());
        }
        let u = self.order[depth];
        let opened = self.incident[u]
            .iter()
            .filter(|&&k| {
                let [a, b] = self.spec.constraints[k as usize].parts;
                self.side[if a == u { b } else { a }] == 0
            })
            .count();
        self.open_pairs -= opened;
        for side in [-1i8, 1] {
            self.side[u] = side;
            if side == 1 {
                self.in_count += 1;
            }
            let base = self.cut.len();
            for &k in &self.incident[u] {
                let [a, b] = self.spec.constraints[k as usize].parts;
                let other = if a == u { b } else { a };
                if self.side[other] == -side {
                    self.cut.push((k, orient(self.side[a] == 1)));
                }
            }
            let child = if self.engine.check(&self.cut[base..], w).is_some() {
                Some(w.to_vec())
            } else {
                let cut = self.cut.clone();
                self.engine.find(&cut, &[], false, false)?.map(|f| f.x)
            };
            if let Some(cw) = child {
                self.dfs(depth + 1, &cw)?;
            }
            self.cut.truncate(base);
            if side == 1 {
                self.in_count -= 1;
            }
            self.side[u] = 0;
            if self.stop || self.aborted {
                break;
            }
        }
        self.open_pairs += opened;
        Ok(())
    }

    fn leaf(&mut self, w: &[N]) -> Result<(), EngineError> {
        self.out.counted += 1u32;
        match self.spec.mode {
            Mode::Cover => {
                self.covers.push(w.to_vec());
                return Ok(());
            }
            _ if self.counting => return Ok(()),
            _ => {}
        }
        if self.out.splits.len() == self.spec.cap {
            // listing is over: count the rest, or stop
            self.out.truncated = true;
            if self.spec.count && self.spec.mode == Mode::All {
                self.counting = true;
            } else {
                self.stop = true;
            }
            return Ok(());
        }
        let cut = self.cut.clone();
        // the leaf's own twist holds; a float kernel may still fail to re-verify it
        let best = self
            .engine
            .find(&cut, &[w], true, true)?
            .unwrap_or_else(|| Found {
                x: w.to_vec(),
                separating: false,
            });
        let moving: Vec<usize> = self
            .spec
            .sub
            .iter()
            .copied()
            .filter(|&p| self.side[p] == 1)
            .collect();
        self.out.splits.push(RawSplit {
            moving,
            twist: best.x.iter().map(RowNum::to_rational).collect(),
            separating: best.separating,
        });
        if self.spec.mode == Mode::First {
            self.stop = true;
        }
        Ok(())
    }

    /// Whether every completion of the node is free (shown by one twist); counts them.
    fn universal(&mut self, depth: usize, w: &[N]) -> Result<bool, EngineError> {
        let mut groups: Vec<Group> = self.cut.clone();
        for &k in &self.active {
            let [a, b] = self.spec.constraints[k as usize].parts;
            let (sa, sb) = (self.side[a], self.side[b]);
            match (sa, sb) {
                (0, 0) => {
                    groups.push((k, Sign::Positive));
                    groups.push((k, Sign::Negative));
                }
                // a unassigned, b assigned: a on the other side of b
                (0, _) => groups.push((k, orient(sb == -1))),
                (_, 0) => groups.push((k, orient(sa == 1))),
                _ => {}
            }
        }
        let mut witness = None;
        if self.engine.check(&groups, w).is_some() {
            witness = Some(w.to_vec());
        } else {
            for c in &self.covers {
                if self.engine.check(&groups, c).is_some() {
                    // already covered: nothing to count or collect again
                    if self.spec.mode == Mode::Cover {
                        return Ok(true);
                    }
                    witness = Some(c.clone());
                    break;
                }
            }
        }
        // the LP only when the unassigned parts do not touch each other (their contacts
        // would have to be kept both ways, which seldom holds): independent loose parts
        if witness.is_none() && self.open_pairs == 0 {
            witness = self.engine.find(&groups, &[], false, false)?.map(|f| f.x);
        }
        let Some(x) = witness else {
            return Ok(false);
        };
        let rem = self.order.len() - depth;
        let mut add = BigUint::one() << rem;
        if self.in_count == 0 {
            add -= 1u32;
        }
        self.out.counted += add;
        if self.spec.mode == Mode::Cover {
            self.covers.push(x);
        }
        Ok(true)
    }
}
