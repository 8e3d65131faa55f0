//! Building relational models in code (the shorthand JSON form, validated by
//! the same code as files), and the synthetic assemblies of Section 6.5.

use super::format::{ModelError, model_from_json};
use super::model::Model;
use serde_json::{Value, json};

/// A relational model under construction.
#[derive(Clone, Debug, Default)]
pub struct ModelBuilder {
    parts: Vec<Value>,
    contacts: Vec<Value>,
    attachments: Vec<Value>,
}

impl ModelBuilder {
    /// An empty model.
    pub fn new() -> ModelBuilder {
        ModelBuilder::default()
    }

    /// Adds a part.
    pub fn part(&mut self, name: &str) -> &mut Self {
        self.parts.push(json!({ "name": name }));
        self
    }

    /// Adds a planar contact; `normal` points from `back` to `forward`.
    pub fn planar(&mut self, name: &str, back: &str, forward: &str, normal: [i64; 3]) -> &mut Self {
        self.contacts.push(json!({
            "name": name, "type": "planar", "normal": normal, "back": back, "forward": forward
        }));
        self
    }

    /// Adds a cylindrical, slot or threaded contact (`kind` as in the JSON format).
    pub fn axial(
        &mut self,
        name: &str,
        kind: &str,
        parts: [&str; 2],
        point: [i64; 3],
        direction: [i64; 3],
        pitch: Option<i64>,
    ) -> &mut Self {
        let mut c = json!({
            "name": name, "type": kind, "parts": parts, "axis": [point, direction]
        });
        if let Some(p) = pitch {
            c["pitch"] = json!(p);
        }
        self.contacts.push(c);
        self
    }

    /// Adds an attachment (`kind`: clip, pressure, screw, glue); agents name parts or contacts.
    pub fn attachment(
        &mut self,
        name: &str,
        kind: &str,
        targets: &[&str],
        agents: &[&str],
        blocked_by: &[&str],
    ) -> &mut Self {
        self.attachments.push(json!({
            "name": name, "type": kind, "targets": targets, "agents": agents, "blocked_by": blocked_by
        }));
        self
    }

    /// The model as JSON (the shorthand form).
    pub fn to_json(&self) -> Value {
        json!({ "parts": self.parts, "contacts": self.contacts, "attachments": self.attachments })
    }

    /// Validates and returns the model.
    pub fn build(&self) -> Result<Model, ModelError> {
        model_from_json(&self.to_json())
    }
}

/// The weakly connected assembly of Section 6.5: `n` parts `p1 … pn`, contact
/// `i` between parts `i` and `i+1` (planar, normal `(0 0 1)`).
pub fn chain_model(n: usize) -> Model {
    let mut b = ModelBuilder::new();
    for i in 1..=n {
        b.part(&format!("p{i}"));
    }
    for i in 1..n {
        b.planar(
            &format!("c{i}"),
            &format!("p{i}"),
            &format!("p{}", i + 1),
            [0, 0, 1],
        );
    }
    b.build().expect("a chain is a valid model")
}

/// The strongly connected assembly of Section 6.5: `n` parts, every pair in contact.
pub fn complete_model(n: usize) -> Model {
    let mut b = ModelBuilder::new();
    for i in 1..=n {
        b.part(&format!("p{i}"));
    }
    for i in 1..=n {
        for j in i + 1..=n {
            b.planar(
                &format!("c{i}_{j}"),
                &format!("p{i}"),
                &format!("p{j}"),
                [0, 0, 1],
            );
        }
    }
    b.build().expect("a complete graph is a valid model")
}
