//! Oracles: tables of answers that replace a predicate, and the synthetic
//! oracles that make the AND/OR graph a balanced tree, a one-part-at-a-time
//! tree or a network (Section 6.5).
//!
//! An oracle file ([`OracleFile`], read by `io::relational::parse_oracle_file`) holds any
//! of `geometric`, `mechanical`, `stability`, `feasibility` (the whole test); each one
//! given replaces that predicate.

use super::bits::Bits;
use super::feasibility::{
    Decomposition, DecompositionPredicate, FeasibilityError, SubassemblyPredicate,
};
use super::model::Model;
use std::collections::HashMap;

/// A table of answers for decompositions (sides as sorted part indices).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct OracleTable {
    /// The answer for a decomposition not in the table.
    pub default: bool,
    /// `(side, other side, answer)`.
    pub entries: Vec<(Vec<usize>, Vec<usize>, bool)>,
}

/// A table of answers for subassemblies.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct StabilityTable {
    /// The answer for a subassembly not in the table.
    pub default: bool,
    /// `(parts, stable)`.
    pub entries: Vec<(Vec<usize>, bool)>,
}

/// The tables of an oracle file.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct OracleFile {
    /// Replaces GEOMETRIC-FEASIBILITY.
    pub geometric: Option<OracleTable>,
    /// Replaces MECHANICAL-FEASIBILITY.
    pub mechanical: Option<OracleTable>,
    /// Replaces STABILITY.
    pub stability: Option<StabilityTable>,
    /// Replaces FEASIBILITY-TEST as a whole.
    pub feasibility: Option<OracleTable>,
}

fn to_bits<B: Bits>(n: usize, v: &[usize]) -> B {
    let mut b = B::empty(n);
    for &i in v {
        b.insert(i);
    }
    b
}

/// A decomposition table as a predicate.
pub struct TablePredicate<B> {
    map: HashMap<(B, B), bool>,
    default: bool,
}

impl<B: Bits> TablePredicate<B> {
    /// The predicate of a table over a universe of `n` parts.
    pub fn new(n: usize, t: &OracleTable) -> TablePredicate<B> {
        let mut map = HashMap::new();
        for (a, b, ans) in &t.entries {
            let (a, b): (B, B) = (to_bits(n, a), to_bits(n, b));
            let key = if a <= b { (a, b) } else { (b, a) };
            map.insert(key, *ans);
        }
        TablePredicate {
            map,
            default: t.default,
        }
    }
}

impl<B: Bits> DecompositionPredicate<B> for TablePredicate<B> {
    fn holds(&mut self, d: &Decomposition<'_, B>) -> Result<bool, FeasibilityError> {
        let key = if d.moving <= d.fixed {
            (d.moving.clone(), d.fixed.clone())
        } else {
            (d.fixed.clone(), d.moving.clone())
        };
        Ok(*self.map.get(&key).unwrap_or(&self.default))
    }
    fn describe(&self) -> String {
        format!(
            "table of {} answers (default {})",
            self.map.len(),
            self.default
        )
    }
}

/// A stability table as a predicate.
pub struct StabilityTablePredicate<B> {
    map: HashMap<B, bool>,
    default: bool,
}

impl<B: Bits> StabilityTablePredicate<B> {
    /// The predicate of a table over a universe of `n` parts.
    pub fn new(n: usize, t: &StabilityTable) -> StabilityTablePredicate<B> {
        StabilityTablePredicate {
            map: t.entries.iter().map(|(p, a)| (to_bits(n, p), *a)).collect(),
            default: t.default,
        }
    }
}

impl<B: Bits> SubassemblyPredicate<B> for StabilityTablePredicate<B> {
    fn holds(&mut self, _: &Model, s: &B) -> Result<bool, FeasibilityError> {
        Ok(*self.map.get(s).unwrap_or(&self.default))
    }
    fn describe(&self) -> String {
        format!(
            "table of {} stability answers (default {})",
            self.map.len(),
            self.default
        )
    }
}

/// The three kinds of resulting AND/OR graph of Section 6.5.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TreeShape {
    /// At most one hyperarc per node, into two halves whose sizes differ by at most one:
    /// feasible iff one side is the first ⌈|S|/2⌉ parts of `S` (by index).
    Balanced,
    /// At most one hyperarc per node, one child a single part: feasible iff one side is
    /// the last part of `S` (by index) alone.
    OnePartAtATime,
    /// Every decomposition of every subassembly feasible.
    Network,
}

impl TreeShape {
    /// All three, in the column order of Tables 2 and 3.
    pub const ALL: [TreeShape; 3] = [
        TreeShape::Balanced,
        TreeShape::OnePartAtATime,
        TreeShape::Network,
    ];

    /// The column name (`balanced`, `one_part`, `network`).
    pub fn key(self) -> &'static str {
        match self {
            TreeShape::Balanced => "balanced",
            TreeShape::OnePartAtATime => "one_part",
            TreeShape::Network => "network",
        }
    }
}

/// The oracle making the AND/OR graph of a chain or of a complete graph the given shape.
///
/// ```
/// use apart::relational::{Decomposition, DecompositionPredicate, ShapeOracle, TreeShape, chain_model};
/// let m = chain_model(4);
/// let mut o = ShapeOracle(TreeShape::Balanced);
/// let d = Decomposition { model: &m, assembly: &0b1111u64, moving: &0b1100, fixed: &0b0011 };
/// assert!(o.holds(&d).unwrap());
/// ```
#[derive(Clone, Copy, Debug)]
pub struct ShapeOracle(pub TreeShape);

impl<B: Bits> DecompositionPredicate<B> for ShapeOracle {
    fn holds(&mut self, d: &Decomposition<'_, B>) -> Result<bool, FeasibilityError> {
        Ok(match self.0 {
            TreeShape::Network => true,
            TreeShape::OnePartAtATime => {
                let last = d.assembly.last().expect("nonempty");
                (d.moving.len() == 1 && d.moving.contains(last))
                    || (d.fixed.len() == 1 && d.fixed.contains(last))
            }
            TreeShape::Balanced => {
                // The side with the first part must be exactly the first ⌈m/2⌉ parts.
                let m = d.assembly.len();
                let h = m.div_ceil(2);
                let first: Vec<usize> = d.assembly.to_vec().into_iter().take(h).collect();
                d.fixed.len() == h && first.iter().all(|&p| d.fixed.contains(p))
            }
        })
    }
    fn describe(&self) -> String {
        format!("oracle making a {} AND/OR graph", self.0.key())
    }
}
