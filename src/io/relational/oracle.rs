//! The oracle file format: tables of answers that replace a predicate
//! ([`crate::relational::OracleFile`]), read against a model; its errors ([`OracleError`]).
//!
//! For a decomposition predicate:
//! `{"default": true, "decompositions": [{"sides": [["cap"], ["stick", "receptacle", "handle"]], "feasible": false}]}`;
//! for stability: `{"default": true, "subassemblies": [{"parts": ["stick", "receptacle"], "stable": false}]}`.
//! An oracle file holds any of `geometric`, `mechanical`, `stability`,
//! `feasibility` (the whole test), and a `comment`.

use crate::io::json::json_kind;
use crate::relational::{Model, OracleFile, OracleTable, StabilityTable, q};
use serde_json::Value;
use std::error::Error;
use std::fmt;
use std::sync::Arc;

use OracleProblem as P;

fn names_to_parts(model: &Model, v: &Value, who: &OracleAt) -> Result<Vec<usize>, OracleError> {
    let a = v.as_array().ok_or_else(|| err(who, P::SideNotList))?;
    let mut out = Vec::new();
    for x in a {
        let name = x.as_str().ok_or_else(|| {
            err(
                who,
                P::PartNameNotString {
                    found: json_kind(x),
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

/// Where in an oracle file a problem is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum OracleAt {
    /// The file's top-level object.
    File,
    /// A table (`geometric`, `mechanical`, `stability`, `feasibility`).
    Table(&'static str),
    /// An entry of a table (index 0-based, shown 1-based).
    Entry {
        /// The table.
        table: &'static str,
        /// The entry's index.
        index: usize,
    },
}

impl fmt::Display for OracleAt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OracleAt::File => f.write_str("the oracle file"),
            OracleAt::Table(t) => write!(f, "oracle '{t}'"),
            OracleAt::Entry { table, index } => write!(f, "oracle '{table}' entry #{}", index + 1),
        }
    }
}

/// A violation of the oracle file format ([`OracleError::Invalid`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum OracleProblem {
    /// Not a JSON object.
    NotAnObject,
    /// A field that is not allowed here.
    UnknownField {
        /// The field's key.
        field: String,
        /// The allowed keys (`comment` aside).
        expected: Vec<&'static str>,
    },
    /// `default` is not a boolean.
    DefaultNotBool,
    /// The table's list is not an array.
    ListNotArray {
        /// The list's key.
        key: &'static str,
    },
    /// A decomposition entry without two `sides`.
    NeedsSides,
    /// The two sides share a part.
    SidesShare,
    /// A decomposition entry without a boolean `feasible`.
    NeedsFeasible,
    /// A stability entry without a boolean `stable`.
    NeedsStable,
    /// A side (or `parts`) that is not a list.
    SideNotList,
    /// A part name that is not a string.
    PartNameNotString {
        /// The kind of value found ([`crate::io::json::json_kind`]).
        found: &'static str,
    },
    /// A name that is not a part of the model.
    NotAPart {
        /// The name.
        name: String,
    },
    /// A part listed twice.
    PartTwice {
        /// The name.
        name: String,
    },
    /// An empty side.
    EmptySide,
}

impl fmt::Display for OracleProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use OracleProblem as P;
        match self {
            P::NotAnObject => f.write_str("must be an object"),
            P::UnknownField { field, expected } => write!(
                f,
                "unknown field {} (expected {})",
                q(field),
                expected.join(", ")
            ),
            P::DefaultNotBool => f.write_str("\"default\" must be true or false"),
            P::ListNotArray { key } => write!(f, "\"{key}\" must be an array"),
            P::NeedsSides => f.write_str("needs \"sides\": [[…], […]]"),
            P::SidesShare => f.write_str("the two sides share a part"),
            P::NeedsFeasible => f.write_str("needs \"feasible\": true or false"),
            P::NeedsStable => f.write_str("needs \"stable\": true or false"),
            P::SideNotList => f.write_str("a side must be a list of part names"),
            P::PartNameNotString { found } => {
                write!(f, "a part name must be a string, found {found}")
            }
            P::NotAPart { name } => write!(f, "{} is not a part of the model", q(name)),
            P::PartTwice { name } => write!(f, "part {} is listed twice", q(name)),
            P::EmptySide => f.write_str("a side is empty"),
        }
    }
}

/// Why an oracle file was refused ([`parse_oracle_file`]).
#[derive(Clone, Debug)]
pub enum OracleError {
    /// The text is not JSON.
    Json(Arc<serde_json::Error>),
    /// A violation of the format.
    Invalid {
        /// Where.
        at: OracleAt,
        /// The problem.
        problem: OracleProblem,
    },
}

impl OracleError {
    /// The problem, unless the text is not JSON.
    pub fn problem(&self) -> Option<&OracleProblem> {
        match self {
            OracleError::Json(_) => None,
            OracleError::Invalid { problem, .. } => Some(problem),
        }
    }
}

impl fmt::Display for OracleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OracleError::Json(e) => write!(f, "not valid JSON: {e}"),
            OracleError::Invalid { at, problem } => write!(f, "{at}: {problem}"),
        }
    }
}

impl Error for OracleError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        match self {
            OracleError::Json(e) => Some(e.as_ref()),
            OracleError::Invalid { .. } => None,
        }
    }
}

impl From<serde_json::Error> for OracleError {
    fn from(e: serde_json::Error) -> OracleError {
        OracleError::Json(Arc::new(e))
    }
}
