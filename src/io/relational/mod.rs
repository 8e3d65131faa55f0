//! The relational model's JSON format and its validation ([`parse_model`],
//! [`model_from_json`]: `read.rs` then `validate.rs`), oracle files ([`parse_oracle_file`]), and
//! [`ModelBuilder`], which builds models in code through the same reader.
//!
//! ```json
//! {
//!   "name": "Figure 3",
//!   "parts": [{"name": "cap"}, {"name": "stick"}],
//!   "contacts": [{"name": "C1", "type": "planar", "normal": [0, 1, 0],
//!                 "back": "R1", "forward": "R2"}],
//!   "attachments": [],
//!   "relationships": [
//!     {"name": "R1", "type": "part-contact", "part": "cap", "contact": "C1"},
//!     {"name": "R2", "type": "part-contact", "part": "stick", "contact": "C1"}]
//! }
//! ```
//!
//! Entities: `parts` (`name`, optional `shape` — `{"polygon": [[x, y], …]}` or
//! `{"description": "…"}` — and optional `location`, a 4×4 rigid homogeneous
//! matrix); `contacts` (`type` one of `planar`, `cylindrical`, `slot` (alias
//! `polyhedral-shaft`), `threaded-cylindrical` (alias `threaded`); planar:
//! `normal` pointing from the back part to the forward part, `back`,
//! `forward`; the others: `axis` as `[point, direction]` or
//! `{"point": …, "direction": …}`, threaded ones an optional `pitch`);
//! `attachments` (`type` one of `clip`, `pressure`, `screw`, `glue`);
//! `relationships` (`part-contact` with `part`, `contact`; `target-attachment`
//! with `attachment`, `target`; `agent-attachment` with `attachment`, `agent`
//! (a part or a contact); `blocking-part-attachment` with `attachment`,
//! `blocking_part`). Numbers are exact (integers, `"p/q"`, decimals).
//!
//! Shorthand, expanded into relationships named `X/…`: a contact's
//! `"parts": [p, q]` (for a planar contact, or `back`/`forward` naming parts
//! when `parts` is absent); an attachment's `targets`, `agents`, `blocked_by`.
//! `back`/`forward` may name a part-contact relationship of the contact (the
//! formal definition) or its part (as Table 1 writes them).
//!
//! The paper's redundant attribute lists (`part_contact_relationships`,
//! `target_attachment_relationships`, `agent_attachment_relationships`,
//! `blocking_part_attachment_relationships`) may be given on entities; each must
//! then be exactly the set the relationships define (the consistency constraint).
//!
//! Syntactic constraints checked (Section 3): every contact has exactly two
//! part-contact relationships, to two different parts; every part has at least
//! one unless the assembly has one part; every attachment has at least one
//! target-attachment and one agent-attachment relationship; `back` and `forward`
//! are the contact's two part-contact relationships; normals and axis
//! directions are nonzero; the graph of connections is connected. Each
//! violation is a [`ModelError`] naming the entity (names quoted, escaped and truncated).
//! A leading UTF-8 byte-order mark is skipped; numbers have at most
//! [`crate::exact::max_digits`] digits, and the placed polygons a common grid within
//! [`crate::exact::max_grid_bits`].

mod builder;
mod error;
mod oracle;
mod read;
mod validate;

pub use builder::ModelBuilder;
pub use error::{Entity, EntityKind, ModelError, ModelNumber, ModelProblem};
pub use oracle::{OracleAt, OracleError, OracleProblem, parse_oracle_file};

use crate::relational::Model;
use read::{Raw, check_keys, object, string};
use serde_json::Value;

/// Reads and validates a relational model from JSON text.
pub fn parse_model(text: &str) -> Result<Model, ModelError> {
    let v: Value = serde_json::from_str(crate::exact::text::strip_bom(text))?;
    model_from_json(&v)
}

/// Reads and validates a relational model from a JSON value.
pub fn model_from_json(v: &Value) -> Result<Model, ModelError> {
    let root = object(v, &Entity::Model)?;
    check_keys(
        root,
        &[
            "name",
            "comment",
            "parts",
            "contacts",
            "attachments",
            "relationships",
        ],
        &Entity::Model,
    )?;
    let name = string(root, "name", &Entity::Model)?;
    let mut raw = Raw::default();
    raw.read_parts(root)?;
    raw.read_contacts(root)?;
    raw.read_attachments(root)?;
    raw.read_relationships(root)?;
    validate::validate(name, raw)
}
