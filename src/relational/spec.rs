//! Which predicates FEASIBILITY-TEST uses: validated settings from which a
//! [`FeasibilityTest`] is built for any set representation.

use super::bits::Bits;
use super::feasibility::FeasibilityTest;
use super::global::{GlobalTranslation, LocalThenGlobal, SeparationPlanner};
use super::local::local_predicate;
use super::mechanical::MechanicalInspection;
use super::model::Model;
use super::oracle::{
    OracleFile, OracleTable, ShapeOracle, StabilityTable, StabilityTablePredicate, TablePredicate,
    TreeShape,
};
use super::stability::MaxDof;
use std::sync::Arc;

/// The geometric predicate.
#[derive(Clone)]
pub enum GeometricSpec {
    /// Switched off.
    Off,
    /// Local analysis (Section 4).
    Local,
    /// Local analysis, then a global planner on the model's planar geometry.
    LocalThenGlobal(Arc<dyn SeparationPlanner>),
    /// A table of answers.
    Table(OracleTable),
}

/// The mechanical predicate.
#[derive(Clone, Debug)]
pub enum MechanicalSpec {
    /// Switched off.
    Off,
    /// Inspection of the attachments (Section 4).
    Inspection,
    /// A table of answers.
    Table(OracleTable),
}

/// The stability predicate.
#[derive(Clone, Debug)]
pub enum StabilitySpec {
    /// Every subassembly made stable with fixtures (the paper's implementation).
    Fixtures,
    /// At most this many degrees of freedom of relative motion.
    MaxDof(usize),
    /// A table of answers.
    Table(StabilityTable),
}

/// An oracle answering FEASIBILITY-TEST as a whole.
#[derive(Clone, Debug)]
pub enum WholeSpec {
    /// A table of answers.
    Table(OracleTable),
    /// The oracle of a resulting AND/OR graph shape (Section 6.5).
    Shape(TreeShape),
}

/// An oracle file with a table listing individual decompositions, given with pruning: the
/// inference of pruning (Sections 5, 6.5) carries verdicts over to larger or smaller sides,
/// which holds for the geometric and mechanical predicates (monotone) and for a constant
/// table, not for a table that lists individual decompositions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ListedTablesWithPrune;

impl std::fmt::Display for ListedTablesWithPrune {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("--prune infers verdicts from decompositions already analysed, which assumes monotone predicates; a table listing individual decompositions need not be: drop --prune or the table's entries")
    }
}

impl std::error::Error for ListedTablesWithPrune {}

/// The settings of FEASIBILITY-TEST.
#[derive(Clone)]
pub struct FeasibilitySpec {
    /// GEOMETRIC-FEASIBILITY.
    pub geometric: GeometricSpec,
    /// STABILITY.
    pub stability: StabilitySpec,
    /// MECHANICAL-FEASIBILITY.
    pub mechanical: MechanicalSpec,
    /// When set, answers alone.
    pub whole: Option<WholeSpec>,
}

impl Default for FeasibilitySpec {
    /// The paper's implementation: local geometric analysis, stability by fixtures,
    /// mechanical inspection.
    fn default() -> Self {
        FeasibilitySpec {
            geometric: GeometricSpec::Local,
            stability: StabilitySpec::Fixtures,
            mechanical: MechanicalSpec::Inspection,
            whole: None,
        }
    }
}

impl FeasibilitySpec {
    /// These settings with the predicates an oracle file has tables for replaced by them
    /// (its `feasibility` table answers FEASIBILITY-TEST alone); with `prune`, a table listing
    /// individual decompositions is refused ([`ListedTablesWithPrune`]).
    pub fn with_oracle(
        mut self,
        file: OracleFile,
        prune: bool,
    ) -> Result<FeasibilitySpec, ListedTablesWithPrune> {
        let listed = [&file.geometric, &file.mechanical, &file.feasibility]
            .iter()
            .any(|t| t.as_ref().is_some_and(|t| !t.entries.is_empty()));
        if prune && listed {
            return Err(ListedTablesWithPrune);
        }
        if let Some(t) = file.geometric {
            self.geometric = GeometricSpec::Table(t);
        }
        if let Some(t) = file.mechanical {
            self.mechanical = MechanicalSpec::Table(t);
        }
        if let Some(t) = file.stability {
            self.stability = StabilitySpec::Table(t);
        }
        if let Some(t) = file.feasibility {
            self.whole = Some(WholeSpec::Table(t));
        }
        Ok(self)
    }
}

impl FeasibilitySpec {
    /// A whole-test oracle of a graph shape.
    pub fn shape(s: TreeShape) -> FeasibilitySpec {
        FeasibilitySpec {
            whole: Some(WholeSpec::Shape(s)),
            ..FeasibilitySpec::default()
        }
    }

    /// The test for a model, on the set representation `B`.
    pub fn build<'a, B: Bits>(&self, model: &Model) -> FeasibilityTest<'a, B> {
        let n = model.parts.len();
        let mut t = FeasibilityTest::all_feasible();
        t.geometric = match &self.geometric {
            GeometricSpec::Off => None,
            GeometricSpec::Local => Some(local_predicate(model)),
            GeometricSpec::LocalThenGlobal(p) => Some(Box::new(LocalThenGlobal {
                local: local_predicate(model),
                global: Box::new(GlobalTranslation { planner: p.clone() }),
            })),
            GeometricSpec::Table(tab) => Some(Box::new(TablePredicate::<B>::new(n, tab))),
        };
        t.mechanical = match &self.mechanical {
            MechanicalSpec::Off => None,
            MechanicalSpec::Inspection => Some(Box::new(MechanicalInspection)),
            MechanicalSpec::Table(tab) => Some(Box::new(TablePredicate::<B>::new(n, tab))),
        };
        t.stability = match &self.stability {
            StabilitySpec::Fixtures => None,
            StabilitySpec::MaxDof(k) => Some(Box::new(MaxDof::new(model, *k))),
            StabilitySpec::Table(tab) => Some(Box::new(StabilityTablePredicate::<B>::new(n, tab))),
        };
        t.oracle = match &self.whole {
            None => None,
            Some(WholeSpec::Table(tab)) => Some(Box::new(TablePredicate::<B>::new(n, tab))),
            Some(WholeSpec::Shape(s)) => Some(Box::new(ShapeOracle(*s))),
        };
        t
    }
}
