//! MECHANICAL-FEASIBILITY by inspection of the relational model (Section 4,
//! Figures 6, 8, 9, 10).
//!
//! The attachments acting on the contacts of a decomposition of `S` must be
//! releasable in `S`:
//! - an attachment whose agents are all absent from `S` (agent part not in `S`,
//!   agent contact not between two parts of `S`) is not in the subassembly's
//!   model and does not act;
//! - access to it must not be blocked: none of its blocking parts is in `S`
//!   (Figure 6: part A blocks the bolts of B and C);
//! - a present agent part must be separated from what it holds: every target
//!   contact of the decomposition must involve the agent part itself (Figure 9:
//!   the clip can leave the box and the cover, but the cover cannot leave while
//!   the clip stays on the box);
//! - a present agent contact must be a contact of the decomposition (the
//!   thread is undone by the separation itself), not a contact kept inside
//!   either side.
//!
//! The predicate is monotone: removing the same side from fewer parts can only
//! drop blocking parts and attached contacts.

use super::bits::Bits;
use super::error::q;
use super::feasibility::{Decomposition, DecompositionPredicate, FeasibilityError};
use super::model::{Agent, Model};

/// Why an attachment keeps a decomposition from being done, if it does.
pub fn mechanical_obstacle<B: Bits>(d: &Decomposition<'_, B>) -> Option<String> {
    let m: &Model = d.model;
    let s = d.assembly;
    let cut = d.cut_contacts();
    let mut seen: Vec<usize> = Vec::new();
    for &c in &cut {
        for &a in &m.contact_attachments[c] {
            if seen.contains(&a) {
                continue;
            }
            seen.push(a);
            let att = &m.attachments[a];
            let present = |g: &Agent| match *g {
                Agent::Part(p) => s.contains(p),
                Agent::Contact(k) => {
                    let [p, q] = m.contacts[k].parts;
                    s.contains(p) && s.contains(q)
                }
            };
            if !att.agents.iter().any(present) {
                continue;
            }
            if let Some(&p) = att.blocking.iter().find(|&&p| s.contains(p)) {
                return Some(format!(
                    "access to attachment {} is blocked by part {}",
                    q(&att.name),
                    q(&m.parts[p].name)
                ));
            }
            for g in att.agents.iter().filter(|g| present(g)) {
                match *g {
                    Agent::Part(p) => {
                        if let Some(&t) = att.targets.iter().find(|t| {
                            cut.binary_search(t).is_ok() && !m.contacts[**t].parts.contains(&p)
                        }) {
                            return Some(format!(
                                "contact {} stays fastened by attachment {} while its agent {} is present",
                                q(&m.contacts[t].name),
                                q(&att.name),
                                q(&m.parts[p].name)
                            ));
                        }
                    }
                    Agent::Contact(k) => {
                        if cut.binary_search(&k).is_err() {
                            return Some(format!(
                                "the agent contact {} of attachment {} is kept inside a subassembly",
                                q(&m.contacts[k].name),
                                q(&att.name)
                            ));
                        }
                    }
                }
            }
        }
    }
    None
}

/// MECHANICAL-FEASIBILITY as a predicate.
#[derive(Clone, Copy, Debug, Default)]
pub struct MechanicalInspection;

impl<B: Bits> DecompositionPredicate<B> for MechanicalInspection {
    fn holds(&mut self, d: &Decomposition<'_, B>) -> Result<bool, FeasibilityError> {
        Ok(mechanical_obstacle(d).is_none())
    }
    fn describe(&self) -> String {
        "inspection of attachments (blocked access, agents)".into()
    }
}
