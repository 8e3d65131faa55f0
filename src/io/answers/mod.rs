//! The answers of the planners as JSON and text: `partition` (translations and infinitesimal
//! motions), `sequence`, `andor` and `arrangement`, each a function from a typed result to a
//! JSON value or a `String`; the command line only prints them. `locally_free` runs the
//! infinitesimal planners to the pieces of their answer.
//!
//! The JSON field names are a contract (the commands' module docs list them).

pub mod andor;
pub mod arrangement;
pub mod infinitesimal;
pub mod locally_free;
pub mod partition;
pub mod sequence;
pub mod stats;
pub mod translation;

use crate::blocking::PartSet;
use crate::plan::{FreeCell3, FreeDirections};
use num_bigint::BigInt;
use serde_json::{Value, json};

/// The kernel an answer was computed on, as printed.
#[derive(Clone, Copy, Debug)]
pub struct Kernel<'a> {
    /// As printed in text (`exact (i64)`, …).
    pub label: &'a str,
    /// The kernel's name.
    pub name: &'a str,
    /// Whether the kernel is exact.
    pub exact: bool,
}

/// Part names of a set.
pub fn names_of(names: &[String], set: &PartSet) -> Vec<String> {
    set.iter().map(|i| names[i].clone()).collect()
}

/// Part names of a set for text output: `a, b, c`, abbreviated beyond 12 names.
pub fn names_text(names: &[String], set: &PartSet) -> String {
    let n = set.len();
    if n <= 12 {
        return names_of(names, set).join(", ");
    }
    let head: Vec<String> = set.iter().take(8).map(|i| names[i].clone()).collect();
    format!("{}, … ({} parts)", head.join(", "), n)
}

/// An integer vector as JSON.
pub fn vec_json(v: &[BigInt]) -> Value {
    super::json::ints_json(v)
}

/// A vector as `(x, y)` text.
pub fn vec_text(v: &[BigInt]) -> String {
    let s: Vec<String> = v.iter().map(|x| x.to_string()).collect();
    format!("({})", s.join(", "))
}

/// Free directions as JSON: `{"at": [x, y]}` or `{"from": [..], "to": [..]}`.
pub fn free_json(d: &FreeDirections) -> Value {
    match d {
        FreeDirections::At(v) => json!({"at": vec_json(v)}),
        FreeDirections::Arc { from, to } => json!({"from": vec_json(from), "to": vec_json(to)}),
        FreeDirections::Circle => json!({"circle": true}),
    }
}

/// Free directions as text.
pub fn free_text(d: &FreeDirections) -> String {
    match d {
        FreeDirections::At(v) => format!("exactly {}", vec_text(v)),
        FreeDirections::Arc { from, to } => format!(
            "closed arc {} → {} (counter-clockwise)",
            vec_text(from),
            vec_text(to)
        ),
        FreeDirections::Circle => "every direction".to_string(),
    }
}

/// A free cell of S² as JSON.
pub fn free3_json(c: &FreeCell3) -> Value {
    match c {
        FreeCell3::At(v) => json!({"kind": "vertex", "at": vec_json(v)}),
        FreeCell3::Arc { from, to, normal } => {
            json!({"kind": "arc", "from": vec_json(from), "to": vec_json(to), "normal": vec_json(normal)})
        }
        FreeCell3::Circle { normal } => json!({"kind": "circle", "normal": vec_json(normal)}),
        FreeCell3::Face { interior } => json!({"kind": "face", "interior": vec_json(interior)}),
    }
}

/// A free cell of S² as text.
pub fn free3_text(c: &FreeCell3) -> String {
    match c {
        FreeCell3::At(v) => format!("exactly {}", vec_text(v)),
        FreeCell3::Arc { from, to, normal } => {
            format!(
                "arc {} → {} of the great circle ⟂ {} (counter-clockwise about it)",
                vec_text(from),
                vec_text(to),
                vec_text(normal)
            )
        }
        FreeCell3::Circle { normal } => format!("the whole great circle ⟂ {}", vec_text(normal)),
        FreeCell3::Face { interior } => format!(
            "a face (region) of directions around {}",
            vec_text(interior)
        ),
    }
}

/// What the answers need to print an NDBG's free sets and motions, in either dimension.
pub trait Describe: crate::blocking::Ndbg {
    /// Free cells as JSON entries.
    fn free_entries(&self, free: &Self::FreeSet) -> Vec<Value>;
    /// Free cells as text lines.
    fn free_lines(&self, free: &Self::FreeSet) -> Vec<String>;
    /// A motion as JSON.
    fn motion_json(&self, m: &Self::Motion) -> Value;
    /// A motion as text.
    fn motion_text(&self, m: &Self::Motion) -> String;
    /// Extra JSON fields describing the arrangement.
    fn stats(&self) -> serde_json::Map<String, Value>;
}

impl<K: crate::exact::Kernel> Describe for crate::plan::TranslationNdbg2<K> {
    fn free_entries(&self, free: &Self::FreeSet) -> Vec<Value> {
        self.describe(free).iter().map(free_json).collect()
    }
    fn free_lines(&self, free: &Self::FreeSet) -> Vec<String> {
        self.describe(free).iter().map(free_text).collect()
    }
    fn motion_json(&self, m: &[BigInt; 2]) -> Value {
        vec_json(m)
    }
    fn motion_text(&self, m: &[BigInt; 2]) -> String {
        vec_text(m)
    }
    fn stats(&self) -> serde_json::Map<String, Value> {
        let mut o = serde_json::Map::new();
        o.insert("dimension".into(), json!(2));
        o.insert("critical_directions".into(), json!(self.directions().len()));
        o.insert("piece_pairs".into(), json!(self.piece_pairs));
        o
    }
}

impl<K: crate::exact::Kernel3> Describe for crate::plan::TranslationNdbg3<K> {
    fn free_entries(&self, free: &Self::FreeSet) -> Vec<Value> {
        self.describe(free).iter().map(free3_json).collect()
    }
    fn free_lines(&self, free: &Self::FreeSet) -> Vec<String> {
        self.describe(free).iter().map(free3_text).collect()
    }
    fn motion_json(&self, m: &[BigInt; 3]) -> Value {
        vec_json(m)
    }
    fn motion_text(&self, m: &[BigInt; 3]) -> String {
        vec_text(m)
    }
    fn stats(&self) -> serde_json::Map<String, Value> {
        let (v, e, f) = self.arrangement.cell_counts();
        let mut o = serde_json::Map::new();
        o.insert("dimension".into(), json!(3));
        o.insert("arrangement".into(), json!({"vertices": v, "edges": e, "faces": f, "circles": self.arrangement.circles.len()}));
        o.insert("piece_pairs".into(), json!(self.piece_pairs));
        o
    }
}

/// A JSON value pretty-printed, with a final newline (how every command prints JSON).
pub fn pretty(v: &Value) -> String {
    serde_json::to_string_pretty(v).expect("a JSON value serialises") + "\n"
}

/// An answer as pretty JSON ([`pretty`]) when `json`, as text otherwise; only the form asked
/// for is built.
pub fn json_or_text(
    json: bool,
    value: impl FnOnce() -> Value,
    text: impl FnOnce() -> String,
) -> String {
    if json { pretty(&value()) } else { text() }
}
