//! Procedure FEASIBILITY-TEST (Figure 11) and the predicate interfaces.
//!
//! A decomposition `{X, Y}` of a subassembly `S` is feasible when the
//! geometric, stability and mechanical predicates all hold (Definitions 2–4).
//! Each predicate is a trait object, so it can be switched off (`None`: always
//! true), replaced by a table of answers (an oracle, [`super::oracle`]), or by
//! another implementation — the local cone analysis of Section 4
//! ([`super::local`]), a global planner ([`super::global`]), a closure
//! ([`FnPredicate`]). A whole-test oracle replaces all three (that is how the
//! complexity tables of Section 6.5 are reproduced).

use super::bits::Bits;
use super::model::Model;
use std::collections::HashMap;

/// A decomposition under test: `assembly = moving ∪ fixed`, disjoint, both subassemblies.
#[derive(Clone, Copy, Debug)]
pub struct Decomposition<'a, B> {
    /// The model.
    pub model: &'a Model,
    /// The subassembly decomposed.
    pub assembly: &'a B,
    /// The side without the first part of `assembly`.
    pub moving: &'a B,
    /// The side with the first part of `assembly`.
    pub fixed: &'a B,
}

impl<B: Bits> Decomposition<'_, B> {
    /// The contacts of the decomposition (between a part of `moving` and one of
    /// `fixed`), in increasing order. Complexity O(contacts of the moving side).
    pub fn cut_contacts(&self) -> Vec<usize> {
        let mut cut = Vec::new();
        for p in self.moving.to_vec() {
            for &c in &self.model.part_contacts[p] {
                if self.fixed.contains(self.model.contacts[c].other(p)) {
                    cut.push(c);
                }
            }
        }
        cut.sort_unstable();
        cut
    }
}

pub use super::error::FeasibilityError;

/// A predicate on decompositions (GEOMETRIC-FEASIBILITY, MECHANICAL-FEASIBILITY, an oracle …).
pub trait DecompositionPredicate<B: Bits> {
    /// Whether the predicate holds for `d`.
    fn holds(&mut self, d: &Decomposition<'_, B>) -> Result<bool, FeasibilityError>;
    /// A short description (for reports).
    fn describe(&self) -> String;
}

/// A predicate on subassemblies (STABILITY, Definition 4).
pub trait SubassemblyPredicate<B: Bits> {
    /// Whether the subassembly `s` of `model` is stable.
    fn holds(&mut self, model: &Model, s: &B) -> Result<bool, FeasibilityError>;
    /// A short description.
    fn describe(&self) -> String;
}

/// A closure as a decomposition predicate.
pub struct FnPredicate<F> {
    /// The closure.
    pub f: F,
    /// Its description.
    pub name: String,
}

impl<B: Bits, F: FnMut(&Decomposition<'_, B>) -> bool> DecompositionPredicate<B>
    for FnPredicate<F>
{
    fn holds(&mut self, d: &Decomposition<'_, B>) -> Result<bool, FeasibilityError> {
        Ok((self.f)(d))
    }
    fn describe(&self) -> String {
        self.name.clone()
    }
}

/// Which predicate rejected a decomposition.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Reason {
    /// GEOMETRIC-FEASIBILITY.
    Geometric,
    /// STABILITY of one side.
    Stability,
    /// MECHANICAL-FEASIBILITY.
    Mechanical,
    /// A whole-test oracle.
    Oracle,
}

impl Reason {
    /// Whether a failure for this reason carries over to every decomposition
    /// that removes the same side from more parts (true for the geometric and
    /// mechanical predicates and, by assumption, for oracles; not for stability).
    pub fn is_monotone(self) -> bool {
        !matches!(self, Reason::Stability)
    }
}

/// The answer of FEASIBILITY-TEST.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// All predicates hold.
    Feasible,
    /// The first predicate (in the order of Figure 11) that does not.
    Infeasible(Reason),
}

impl Verdict {
    /// Whether feasible.
    pub fn is_feasible(self) -> bool {
        self == Verdict::Feasible
    }
}

/// How many times each predicate was evaluated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TestCounts {
    /// FEASIBILITY-TEST calls.
    pub tests: u64,
    /// Geometric predicate evaluations.
    pub geometric: u64,
    /// Stability evaluations (after the per-subassembly cache).
    pub stability: u64,
    /// Mechanical predicate evaluations.
    pub mechanical: u64,
}

/// FEASIBILITY-TEST (Figure 11): `AND(GEOMETRIC-FEASIBILITY, STABILITY, MECHANICAL-FEASIBILITY)`,
/// evaluated in that order with short-circuit.
pub struct FeasibilityTest<'a, B: Bits> {
    /// The geometric predicate; `None` is switched off (always true).
    pub geometric: Option<Box<dyn DecompositionPredicate<B> + 'a>>,
    /// The stability predicate on each side; `None`: all subassemblies assumed
    /// stable with fixtures (the paper's implementation).
    pub stability: Option<Box<dyn SubassemblyPredicate<B> + 'a>>,
    /// The mechanical predicate; `None` is switched off.
    pub mechanical: Option<Box<dyn DecompositionPredicate<B> + 'a>>,
    /// A whole-test oracle: when set, it alone answers.
    pub oracle: Option<Box<dyn DecompositionPredicate<B> + 'a>>,
    /// Evaluation counts.
    pub counts: TestCounts,
    stable: HashMap<B, bool>,
}

impl<'a, B: Bits> FeasibilityTest<'a, B> {
    /// A test with every predicate switched off (every decomposition feasible).
    pub fn all_feasible() -> FeasibilityTest<'a, B> {
        FeasibilityTest {
            geometric: None,
            stability: None,
            mechanical: None,
            oracle: None,
            counts: TestCounts::default(),
            stable: HashMap::new(),
        }
    }

    /// A test answered by one oracle.
    pub fn with_oracle(oracle: Box<dyn DecompositionPredicate<B> + 'a>) -> FeasibilityTest<'a, B> {
        let mut t = FeasibilityTest::all_feasible();
        t.oracle = Some(oracle);
        t
    }

    /// Whether stability is assumed (no predicate): then every subassembly is stable.
    pub fn stability_assumed(&self) -> bool {
        self.stability.is_none() && self.oracle.is_none()
    }

    /// Runs the test on a decomposition.
    pub fn test(&mut self, d: &Decomposition<'_, B>) -> Result<Verdict, FeasibilityError> {
        self.counts.tests += 1;
        if let Some(o) = self.oracle.as_mut() {
            return Ok(if o.holds(d)? {
                Verdict::Feasible
            } else {
                Verdict::Infeasible(Reason::Oracle)
            });
        }
        if let Some(g) = self.geometric.as_mut() {
            self.counts.geometric += 1;
            if !g.holds(d)? {
                return Ok(Verdict::Infeasible(Reason::Geometric));
            }
        }
        if self.stability.is_some() {
            for side in [d.moving, d.fixed] {
                if !self.is_stable(d.model, side)? {
                    return Ok(Verdict::Infeasible(Reason::Stability));
                }
            }
        }
        if let Some(m) = self.mechanical.as_mut() {
            self.counts.mechanical += 1;
            if !m.holds(d)? {
                return Ok(Verdict::Infeasible(Reason::Mechanical));
            }
        }
        Ok(Verdict::Feasible)
    }

    /// STABILITY of one subassembly, cached (single parts are stable).
    pub fn is_stable(&mut self, model: &Model, s: &B) -> Result<bool, FeasibilityError> {
        if s.len() <= 1 {
            return Ok(true);
        }
        let Some(st) = self.stability.as_mut() else {
            return Ok(true);
        };
        if let Some(&v) = self.stable.get(s) {
            return Ok(v);
        }
        self.counts.stability += 1;
        let v = st.holds(model, s)?;
        self.stable.insert(s.clone(), v);
        Ok(v)
    }
}
