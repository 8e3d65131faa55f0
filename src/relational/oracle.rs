//! Oracles: tables of answers that replace a predicate, and the synthetic
//! oracles that make the AND/OR graph a balanced tree, a one-part-at-a-time
//! tree or a network (Section 6.5).
//!
//! Table format (JSON), for a decomposition predicate:
//! `{"default": true, "decompositions": [{"sides": [["cap"], ["stick", "receptacle", "handle"]], "feasible": false}]}`;
//! for stability: `{"default": true, "subassemblies": [{"parts": ["stick", "receptacle"], "stable": false}]}`.
//! An oracle file holds any of `geometric`, `mechanical`, `stability`,
//! `feasibility` (the whole test); each one given replaces that predicate.

use super::bits::Bits;
use super::error::{OracleAt, OracleError, OracleProblem as P};
use super::feasibility::{
    Decomposition, DecompositionPredicate, FeasibilityError, SubassemblyPredicate,
};
use super::model::Model;
use serde_json::Value;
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

fn names_to_parts(model: &Model, v: &Value, who: &OracleAt) -> Result<Vec<usize>, OracleError> {
    let a = v.as_array().ok_or_else(|| err(who, P::SideNotList))?;
    let mut out = Vec::new();
    for x in a {
        let name = x.as_str().ok_or_else(|| {
            err(
                who,
                P::PartNameNotString {
                    found: crate::io::json::json_kind(x),
                },
            )
        })?;
        let p = model.part_index(name).ok_or_else(|| {
            err(
                who,
                P::NotAPart {
                    name: name.to_string(),
                },
            )
        })?;
        if out.contains(&p) {
            return Err(err(
                who,
                P::PartTwice {
                    name: name.to_string(),
                },
            ));
        }
        out.push(p);
    }
    if out.is_empty() {
        return Err(err(who, P::EmptySide));
    }
    out.sort_unstable();
    Ok(out)
}

fn err(who: &OracleAt, problem: P) -> OracleError {
    OracleError::Invalid {
        at: who.clone(),
        problem,
    }
}

/// A table object's fields, strictly: only `default` (a boolean, `true` when absent),
/// `list` (an array, empty when absent) and `comment`.
fn table_fields<'a>(
    v: &'a Value,
    who: &OracleAt,
    list: &'static str,
) -> Result<(bool, &'a [Value]), OracleError> {
    let o = v.as_object().ok_or_else(|| err(who, P::NotAnObject))?;
    if let Some(k) = o
        .keys()
        .find(|k| !["default", list, "comment"].contains(&k.as_str()))
    {
        return Err(err(
            who,
            P::UnknownField {
                field: k.clone(),
                expected: vec!["default", list],
            },
        ));
    }
    let default = match o.get("default") {
        None => true,
        Some(Value::Bool(b)) => *b,
        Some(_) => return Err(err(who, P::DefaultNotBool)),
    };
    let entries = match o.get(list) {
        None => &[][..],
        Some(Value::Array(a)) => a.as_slice(),
        Some(_) => return Err(err(who, P::ListNotArray { key: list })),
    };
    Ok((default, entries))
}

fn decomposition_table(
    model: &Model,
    v: &Value,
    key: &'static str,
) -> Result<OracleTable, OracleError> {
    let (default, list) = table_fields(v, &OracleAt::Table(key), "decompositions")?;
    let mut entries = Vec::new();
    for (i, e) in list.iter().enumerate() {
        let w = OracleAt::Entry {
            table: key,
            index: i,
        };
        let sides = e
            .get("sides")
            .and_then(Value::as_array)
            .filter(|s| s.len() == 2)
            .ok_or_else(|| err(&w, P::NeedsSides))?;
        let a = names_to_parts(model, &sides[0], &w)?;
        let b = names_to_parts(model, &sides[1], &w)?;
        if a.iter().any(|p| b.contains(p)) {
            return Err(err(&w, P::SidesShare));
        }
        let ans = e
            .get("feasible")
            .and_then(Value::as_bool)
            .ok_or_else(|| err(&w, P::NeedsFeasible))?;
        entries.push((a, b, ans));
    }
    Ok(OracleTable { default, entries })
}

/// Reads an oracle file for a model.
pub fn parse_oracle_file(model: &Model, text: &str) -> Result<OracleFile, OracleError> {
    let v: Value = serde_json::from_str(crate::exact::text::strip_bom(text))?;
    let o = v
        .as_object()
        .ok_or_else(|| err(&OracleAt::File, P::NotAnObject))?;
    for k in o.keys() {
        if ![
            "geometric",
            "mechanical",
            "stability",
            "feasibility",
            "comment",
        ]
        .contains(&k.as_str())
        {
            return Err(err(
                &OracleAt::File,
                P::UnknownField {
                    field: k.clone(),
                    expected: vec!["geometric", "mechanical", "stability", "feasibility"],
                },
            ));
        }
    }
    let mut f = OracleFile::default();
    if let Some(t) = o.get("geometric") {
        f.geometric = Some(decomposition_table(model, t, "geometric")?);
    }
    if let Some(t) = o.get("mechanical") {
        f.mechanical = Some(decomposition_table(model, t, "mechanical")?);
    }
    if let Some(t) = o.get("feasibility") {
        f.feasibility = Some(decomposition_table(model, t, "feasibility")?);
    }
    if let Some(t) = o.get("stability") {
        let (default, list) = table_fields(t, &OracleAt::Table("stability"), "subassemblies")?;
        let mut entries = Vec::new();
        for (i, e) in list.iter().enumerate() {
            let w = OracleAt::Entry {
                table: "stability",
                index: i,
            };
            let parts = names_to_parts(model, e.get("parts").unwrap_or(&Value::Null), &w)?;
            let ans = e
                .get("stable")
                .and_then(Value::as_bool)
                .ok_or_else(|| err(&w, P::NeedsStable))?;
            entries.push((parts, ans));
        }
        f.stability = Some(StabilityTable { default, entries });
    }
    Ok(f)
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
