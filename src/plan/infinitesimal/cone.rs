//! Nonzero points of cut cones: the exact test at the heart of infinitesimal partitioning.
//!
//! A *cut* is a list of groups `(c, s)`: the constraint `c` of the contact model with its
//! rows multiplied by `s = ±1` (the orientation of the moving side). Its allowed set is
//!
//! > `K = {x : every group has an alternative whose rows r satisfy s·r·x ≥ 0}`,
//!
//! a union of closed polyhedral cones (one per choice of alternatives). [`Engine::find`]
//! returns a nonzero point of `K` or proves there is none, optionally preferring a
//! *separating* point (some row of an alternative that holds is strictly positive).
//!
//! # Method
//!
//! For a convex system `R x ≥ 0` (the rows of the convex groups and of the alternatives
//! chosen so far): the LP `R x ≥ 0, (Σ R)·x > 0` ([`crate::exact::lp::simplex`], exact and
//! fraction-free) finds a separating point, or its Motzkin multipliers prove that every
//! point of the cone has `R x = 0`; then the cone is the null space of `R`, nonzero iff
//! `rank R < d` (fraction-free [`crate::exact::linalg::echelon`]). For `any_of` groups the
//! search is lazy: solve with the chosen alternatives only, and branch on the alternatives of
//! one group the point violates (every point of `K` satisfies one of them, so the branches
//! cover `K`: complete). When a separating point is wanted and the point found satisfies every
//! group without separating, the remaining groups are branched on in order until one choice
//! has a separating point or all choices are exhausted. A group one of whose alternatives
//! has all its rows among the convex rows (the same primitive row: a vertex-vertex contact
//! at the corner of a face contact) always holds and is dropped when any point will do.
//! Before any LP the engine evaluates its hints and candidate twists (axis translations,
//! suggested motions, axis rotations): most tests in a search are answered by the point of
//! the parent node.
//!
//! Complexity: one LP (`O(pivots·(d+1)²)` + pricing over the rows) and one elimination
//! (`O(|R|·d²)`) per node of the `any_of` branching, which is `1` for convex cuts and at most
//! `Π |alternatives|` in general.
//!
//! Paper: Wilson et al. 1995, Section 6 (a subassembly is locally free iff the cone of its
//! cut is not `{0}`).

use crate::contact::PairConstraint;
use crate::exact::certificate;
use crate::exact::linalg::echelon;
use crate::exact::lp::{Constraint, LpAnswer, RawAnswer, simplex};
use crate::exact::row_kernel::RowNum;
use crate::exact::{Sign, lp::LpError};
use std::collections::HashSet;

/// A constraint with an orientation: its rows are multiplied by the sign.
pub(crate) type Group = (u32, Sign);

/// A point found by [`Engine::find`].
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Found<N> {
    /// The point (nonzero, normalised).
    pub x: Vec<N>,
    /// Whether it is separating.
    pub separating: bool,
}

/// Why the engine could not answer.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum EngineError {
    /// The LP failed (float kernels only).
    Lp(LpError),
    /// An LP answer did not verify (checked runs only).
    Certificate(String),
}

/// Counters of the work done.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EngineStats {
    /// LPs solved.
    pub lps: u64,
    /// Simplex pivots.
    pub pivots: u64,
    /// Eliminations (rank and null space).
    pub eliminations: u64,
    /// LP answers checked by the independent certificate checker.
    pub certificates: u64,
    /// Tests answered by evaluating a known point.
    pub evaluations: u64,
}

/// The rows of a model in the kernel's number type, and the tests on them.
pub(crate) struct Engine<'a, N: RowNum> {
    pub d: usize,
    pub rows: Vec<Vec<N>>,
    pub candidates: Vec<Vec<N>>,
    pub constraints: &'a [PairConstraint],
    /// `key[i]`: the class of primitive row `i` (`2·class` for the class's direction,
    /// `2·class + 1` for its opposite), so that equal keys are equal half-spaces.
    key: Vec<usize>,
    pub verify: bool,
    pub stats: EngineStats,
}

fn neg_key(k: usize) -> usize {
    k ^ 1
}

impl<'a, N: RowNum> Engine<'a, N> {
    /// An engine on `rows` (the model's rows in the kernel's number type) and candidate
    /// twists.
    pub fn new(
        d: usize,
        mut rows: Vec<Vec<N>>,
        mut candidates: Vec<Vec<N>>,
        constraints: &'a [PairConstraint],
        verify: bool,
    ) -> Engine<'a, N> {
        for r in rows.iter_mut() {
            N::normalize(r);
        }
        candidates.retain_mut(|c| N::normalize(c));
        let refs: Vec<&[N]> = rows.iter().map(|r| r.as_slice()).collect();
        let classes = N::group_parallel(&refs);
        let key = (0..rows.len())
            .map(|i| 2 * classes.class[i] + usize::from(classes.orientation[i].is_negative()))
            .collect();
        Engine {
            d,
            rows,
            candidates,
            constraints,
            key,
            verify,
            stats: EngineStats::default(),
        }
    }

    /// `sign(s · row_i · x)`.
    #[inline]
    pub fn row_sign(&self, i: usize, s: Sign, x: &[N]) -> Sign {
        N::dot(&self.rows[i], x).sign() * s
    }

    /// Whether group `g` holds at `x`, and whether it breaks (a holding alternative with a
    /// strictly positive row).
    pub fn group_status(&self, g: Group, x: &[N]) -> (bool, bool) {
        let mut holds = false;
        let mut breaks = false;
        for alt in &self.constraints[g.0 as usize].alternatives {
            let mut ok = true;
            let mut pos = false;
            for &r in alt {
                match self.row_sign(r, g.1, x) {
                    Sign::Negative => {
                        ok = false;
                        break;
                    }
                    Sign::Positive => pos = true,
                    Sign::Zero => {}
                }
            }
            if ok {
                holds = true;
                breaks |= pos;
            }
        }
        (holds, breaks)
    }

    /// `None` if some group fails at `x`, else whether `x` is separating.
    pub fn check(&mut self, groups: &[Group], x: &[N]) -> Option<bool> {
        self.stats.evaluations += 1;
        let mut sep = false;
        for &g in groups {
            let (holds, breaks) = self.group_status(g, x);
            if !holds {
                return None;
            }
            sep |= breaks;
        }
        Some(sep)
    }

    /// A nonzero point of the cut's allowed set, or `None` if it is `{0}`.
    ///
    /// `hints` are tried (by evaluation) before the candidate twists unless
    /// `candidates_first`; with `want_separating` the answer is separating whenever a
    /// separating point exists.
    pub fn find(
        &mut self,
        groups: &[Group],
        hints: &[&[N]],
        candidates_first: bool,
        want_separating: bool,
    ) -> Result<Option<Found<N>>, EngineError> {
        let mut fallback: Option<Vec<N>> = None;
        let cands = std::mem::take(&mut self.candidates);
        let mut quick: Option<Found<N>> = None;
        {
            let c = cands.iter().map(|c| c.as_slice());
            let h = hints.iter().copied();
            let order: Box<dyn Iterator<Item = &[N]>> = if candidates_first {
                Box::new(c.chain(h))
            } else {
                Box::new(h.chain(c))
            };
            for x in order {
                if let Some(sep) = self.check(groups, x) {
                    if sep || !want_separating {
                        quick = Some(Found {
                            x: x.to_vec(),
                            separating: sep,
                        });
                        break;
                    }
                    if fallback.is_none() {
                        fallback = Some(x.to_vec());
                    }
                }
            }
        }
        self.candidates = cands;
        if quick.is_some() {
            return Ok(quick);
        }
        let mut convex: Vec<(usize, Sign)> = Vec::new();
        let mut disj: Vec<Group> = Vec::new();
        for &g in groups {
            let alts = &self.constraints[g.0 as usize].alternatives;
            if alts.len() == 1 {
                convex.extend(alts[0].iter().map(|&r| (r, g.1)));
            } else {
                disj.push(g);
            }
        }
        if !want_separating && !disj.is_empty() {
            let keys: HashSet<usize> = convex
                .iter()
                .map(|&(r, s)| self.oriented_key(r, s))
                .collect();
            disj.retain(|&g| {
                !self.constraints[g.0 as usize]
                    .alternatives
                    .iter()
                    .any(|alt| {
                        alt.iter()
                            .all(|&r| keys.contains(&self.oriented_key(r, g.1)))
                    })
            });
        }
        let mut chosen: Vec<(usize, usize)> = Vec::new();
        let found = self.branch(
            groups,
            &convex,
            &disj,
            &mut chosen,
            want_separating,
            &mut fallback,
        )?;
        Ok(found.or_else(|| {
            fallback.map(|x| Found {
                x,
                separating: false,
            })
        }))
    }

    fn oriented_key(&self, r: usize, s: Sign) -> usize {
        if s.is_negative() {
            neg_key(self.key[r])
        } else {
            self.key[r]
        }
    }

    fn branch(
        &mut self,
        groups: &[Group],
        convex: &[(usize, Sign)],
        disj: &[Group],
        chosen: &mut Vec<(usize, usize)>,
        want_separating: bool,
        fallback: &mut Option<Vec<N>>,
    ) -> Result<Option<Found<N>>, EngineError> {
        let mut rows: Vec<(usize, Sign)> = convex.to_vec();
        for &(gi, a) in chosen.iter() {
            let g = disj[gi];
            rows.extend(
                self.constraints[g.0 as usize].alternatives[a]
                    .iter()
                    .map(|&r| (r, g.1)),
            );
        }
        let Some((x, _)) = self.cone_point(&rows, want_separating)? else {
            return Ok(None);
        };
        let is_chosen = |gi: usize, chosen: &[(usize, usize)]| chosen.iter().any(|c| c.0 == gi);
        let violated = (0..disj.len())
            .find(|&gi| !is_chosen(gi, chosen) && !self.group_status(disj[gi], &x).0);
        let next = match violated {
            Some(gi) => gi,
            None => {
                let Some(sep) = self.check(groups, &x) else {
                    // only a float kernel's inconsistent signs get here: a group dropped as
                    // implied does not hold at a point of the convex rows
                    debug_assert!(!N::EXACT, "an implied group fails");
                    return Ok(None);
                };
                if sep || !want_separating {
                    return Ok(Some(Found { x, separating: sep }));
                }
                if fallback.is_none() {
                    *fallback = Some(x);
                }
                // a separating point needs a strictly positive row of an alternative not
                // yet chosen: branch on the next group in order
                match (0..disj.len()).find(|&gi| !is_chosen(gi, chosen)) {
                    Some(gi) => gi,
                    None => return Ok(None),
                }
            }
        };
        let n_alts = self.constraints[disj[next].0 as usize].alternatives.len();
        for a in 0..n_alts {
            chosen.push((next, a));
            let r = self.branch(groups, convex, disj, chosen, want_separating, fallback)?;
            chosen.pop();
            if let Some(f) = r
                && (f.separating || !want_separating)
            {
                return Ok(Some(f));
            }
        }
        Ok(None)
    }

    /// A nonzero point of `{x : s·r·x ≥ 0 for every (r, s)}`: separating (`true`) when one
    /// exists and `want_separating`, else any.
    fn cone_point(
        &mut self,
        rows: &[(usize, Sign)],
        want_separating: bool,
    ) -> Result<Option<(Vec<N>, bool)>, EngineError> {
        let d = self.d;
        if rows.is_empty() {
            let mut e = vec![N::zero(); d];
            e[0] = N::one();
            return Ok(Some((e, false)));
        }
        let m: Vec<Vec<N>> = rows
            .iter()
            .map(|&(r, s)| {
                if s.is_negative() {
                    self.rows[r].iter().map(RowNum::neg).collect()
                } else {
                    self.rows[r].clone()
                }
            })
            .collect();
        if !want_separating && let Some(x) = self.null_point(&m) {
            return Ok(Some((x, false)));
        }
        if let Some(x) = self.separating_point(&m)? {
            return Ok(Some((x, true)));
        }
        if want_separating {
            return Ok(self.null_point(&m).map(|x| (x, false)));
        }
        Ok(None)
    }

    fn null_point(&mut self, m: &[Vec<N>]) -> Option<Vec<N>> {
        self.stats.eliminations += 1;
        let e = echelon(m.to_vec(), self.d);
        if e.rank() == self.d {
            return None;
        }
        e.null_space().into_iter().next()
    }

    /// The LP `M x ≥ 0, (Σ M)·x > 0`.
    fn separating_point(&mut self, m: &[Vec<N>]) -> Result<Option<Vec<N>>, EngineError> {
        let d = self.d;
        let mut lp_rows = m.to_vec();
        let mut sum = vec![N::zero(); d];
        for r in m {
            for (s, x) in sum.iter_mut().zip(r) {
                *s = s.add(x);
            }
        }
        lp_rows.push(sum);
        let mut pattern = vec![Constraint::NonNegative; m.len()];
        pattern.push(Constraint::Positive);
        self.stats.lps += 1;
        let (answer, pivots) = simplex(&lp_rows, d, &pattern).map_err(EngineError::Lp)?;
        self.stats.pivots += pivots as u64;
        if self.verify {
            self.stats.certificates += 1;
            let rat: Vec<Vec<_>> = lp_rows
                .iter()
                .map(|r| r.iter().map(RowNum::to_rational).collect())
                .collect();
            let a = match &answer {
                RawAnswer::Feasible(x) => LpAnswer::Feasible {
                    point: x.iter().map(RowNum::to_rational).collect(),
                },
                RawAnswer::Infeasible(l) => LpAnswer::Infeasible {
                    multipliers: l.iter().map(RowNum::to_rational).collect(),
                },
            };
            certificate::check(&rat, &pattern, &a)
                .map_err(|e| EngineError::Certificate(e.to_string()))?;
        }
        Ok(match answer {
            RawAnswer::Feasible(mut x) => N::normalize(&mut x).then_some(x),
            RawAnswer::Infeasible(_) => None,
        })
    }
}
