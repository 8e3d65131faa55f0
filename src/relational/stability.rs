//! STABILITY (Section 4, Definition 4).
//!
//! The paper's implementation assumes every subassembly can be made stable
//! with jigs and fixtures (no predicate: [`super::FeasibilityTest::stability`]
//! `= None`). The alternative it describes is a threshold on the degrees of
//! freedom for relative motion between parts ([`MaxDof`]): the freedom of a
//! subassembly is the largest, over its decompositions, of the freedom the
//! decomposition's contacts leave — zero when an attachment present in the
//! subassembly fastens one of them, otherwise the dimension of the cone of
//! local translations (a screw motion counts one).

use super::bits::Bits;
use super::connections::Connections;
use super::cutsets::for_each_decomposition;
use super::feasibility::{Decomposition, FeasibilityError, SubassemblyPredicate};
use super::local::LocalAnalysis;
use super::model::{Agent, Model};
use num_bigint::BigInt;

/// The degrees of freedom of relative motion inside a subassembly (0 for one part).
pub fn degrees_of_freedom<B: Bits>(
    model: &Model,
    analysis: &LocalAnalysis<BigInt>,
    s: &B,
) -> usize {
    if s.len() <= 1 {
        return 0;
    }
    let g = Connections::<B>::of(model);
    let mut best = 0;
    for_each_decomposition(&g, s, |x, y| {
        if best == 3 {
            return;
        }
        let d = Decomposition {
            model,
            assembly: s,
            moving: x,
            fixed: y,
        };
        let cut = d.cut_contacts();
        let fastened = cut.iter().any(|&c| {
            model.contact_attachments[c].iter().any(|&a| {
                model.attachments[a].agents.iter().any(|g| match *g {
                    Agent::Part(p) => s.contains(p),
                    Agent::Contact(k) => {
                        let [p, q] = model.contacts[k].parts;
                        s.contains(p) && s.contains(q)
                    }
                })
            })
        });
        if !fastened {
            best = best.max(analysis.motion(model, x, &cut).dof());
        }
    });
    best
}

/// Stable iff the degrees of freedom of relative motion are at most `max_dof`.
pub struct MaxDof {
    /// The threshold.
    pub max_dof: usize,
    analysis: LocalAnalysis<BigInt>,
}

impl MaxDof {
    /// The predicate for a model.
    pub fn new(model: &Model, max_dof: usize) -> MaxDof {
        MaxDof {
            max_dof,
            analysis: LocalAnalysis::new(model).expect("big integers hold every vector"),
        }
    }
}

impl<B: Bits> SubassemblyPredicate<B> for MaxDof {
    fn holds(&mut self, model: &Model, s: &B) -> Result<bool, FeasibilityError> {
        Ok(degrees_of_freedom(model, &self.analysis, s) <= self.max_dof)
    }
    fn describe(&self) -> String {
        format!(
            "at most {} degrees of freedom of relative motion",
            self.max_dof
        )
    }
}
