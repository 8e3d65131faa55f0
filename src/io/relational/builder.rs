//! Building relational models in code (the shorthand JSON form, validated by
//! the same code as files).

use super::{ModelError, model_from_json};
use crate::relational::Model;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::relational::{chain_model, complete_model};

    /// The synthetic assemblies, built directly by `relational`, are the models their
    /// shorthand JSON reads to.
    #[test]
    fn synthetic_models_are_their_shorthand() {
        for n in 1..=6 {
            let mut chain = ModelBuilder::new();
            let mut complete = ModelBuilder::new();
            for i in 1..=n {
                chain.part(&format!("p{i}"));
                complete.part(&format!("p{i}"));
            }
            for i in 1..n {
                let (a, b) = (format!("p{i}"), format!("p{}", i + 1));
                chain.planar(&format!("c{i}"), &a, &b, [0, 0, 1]);
            }
            for i in 1..=n {
                for j in i + 1..=n {
                    let (a, b) = (format!("p{i}"), format!("p{j}"));
                    complete.planar(&format!("c{i}_{j}"), &a, &b, [0, 0, 1]);
                }
            }
            let debug = |m: &Model| format!("{m:?}");
            assert_eq!(debug(&chain.build().unwrap()), debug(&chain_model(n)));
            assert_eq!(debug(&complete.build().unwrap()), debug(&complete_model(n)));
        }
    }
}
