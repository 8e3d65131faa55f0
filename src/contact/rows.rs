//! A contact model compiled to rows of the twist space ([`ContactRows`], made by
//! [`ContactModel::rows`](super::ContactModel::rows)): the rows, one [`PairConstraint`] per
//! contact, the motions cylinders and threads suggest, and the exact checks of a twist
//! against them.

use super::model::primitive_bigints;
use crate::exact::{Exact, RowSet, Sign, linalg};
use num_bigint::BigInt;

/// A constraint between two parts from one contact: the twist `dX` of `parts[0]` relative
/// to `parts[1]` (`parts[0] < parts[1]`) is allowed iff for some alternative every row
/// `r` (an index into [`ContactRows::rows`]) has `r · dX ≥ 0`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PairConstraint {
    /// The two parts, lower index first.
    pub parts: [usize; 2],
    /// The alternatives (one for a convex contact), each a nonempty list of row indices.
    pub alternatives: Vec<Vec<usize>>,
    /// The contact it comes from.
    pub contact: usize,
}

/// A motion suggested by a non-planar contact (Wilson et al. 1995, Section 6: "a cylindrical
/// contact suggests pure rotation about its axis, and a threaded contact … a screwing
/// motion"): the twist of `parts[0]` relative to `parts[1]`, either sense.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Suggestion {
    /// The contact.
    pub contact: usize,
    /// The two parts.
    pub parts: [usize; 2],
    /// The twist, a primitive integer vector.
    pub twist: Vec<BigInt>,
    /// `"rotation"` or `"screw"`.
    pub motion: &'static str,
}

/// A contact model compiled to rows of the twist space.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactRows {
    /// 2 or 3.
    pub dimension: usize,
    /// Part names.
    pub parts: Vec<String>,
    /// Every row, exact; the twist space has dimension 3 (plane) or 6 (space).
    pub rows: RowSet,
    /// The contact each row comes from.
    pub row_contact: Vec<usize>,
    /// One constraint per contact, in the model's order.
    pub constraints: Vec<PairConstraint>,
    /// Motions suggested by cylindrical and threaded contacts.
    pub suggestions: Vec<Suggestion>,
}

/// What an exact twist does to the contacts across a split ([`ContactRows::check_twist`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TwistCheck {
    /// Every constraint across the split holds.
    pub allowed: bool,
    /// Some contact across breaks: a row of an alternative that holds is strictly positive.
    pub separating: bool,
    /// Number of constraints across the split.
    pub across: usize,
}

impl ContactRows {
    /// Number of parts.
    pub fn part_count(&self) -> usize {
        self.parts.len()
    }

    /// The dimension of the twist space (3 or 6).
    pub fn twist_dimension(&self) -> usize {
        self.rows.dimension()
    }

    /// The sign of row `i` at a twist (exact).
    pub fn row_sign(&self, i: usize, twist: &[BigInt]) -> Sign {
        let s: BigInt = self
            .rows
            .integer(i)
            .iter()
            .zip(twist)
            .map(|(a, b)| a * b)
            .sum();
        Sign::of(&s)
    }

    /// What an exact twist of the parts with `moving[i] = true` (relative to the others) does
    /// to every constraint across the split: whether all hold, and whether some contact
    /// breaks (a strictly positive row in an alternative that holds). Constraints within one
    /// side are ignored. Complexity: `O(rows · d)` big-integer operations.
    pub fn check_twist(&self, moving: &[bool], twist: &[BigInt]) -> TwistCheck {
        let rest: Vec<bool> = moving.iter().map(|m| !m).collect();
        self.check_split(moving, &rest, twist)
    }

    /// As [`ContactRows::check_twist`] for a split of a subassembly: the constraints between
    /// a part with `moving[i]` and a part with `rest[j]` (other parts are ignored).
    pub fn check_split(&self, moving: &[bool], rest: &[bool], twist: &[BigInt]) -> TwistCheck {
        let mut out = TwistCheck {
            allowed: true,
            separating: false,
            across: 0,
        };
        for c in &self.constraints {
            let [p, q] = c.parts;
            let (a, b) = (moving[p], moving[q]);
            let across = (a && rest[q]) || (b && rest[p]);
            if !across {
                continue;
            }
            out.across += 1;
            // the twist of parts[0] relative to parts[1] is +twist when parts[0] moves
            let orient = if a { Sign::Positive } else { Sign::Negative };
            let mut holds = false;
            for alt in &c.alternatives {
                let signs: Vec<Sign> = alt
                    .iter()
                    .map(|&r| self.row_sign(r, twist) * orient)
                    .collect();
                if signs.iter().all(|s| !s.is_negative()) {
                    holds = true;
                    if signs.iter().any(|s| s.is_positive()) {
                        out.separating = true;
                    }
                }
            }
            if !holds {
                out.allowed = false;
            }
        }
        if !out.allowed {
            out.separating = false;
        }
        out
    }

    /// The dimension of the space of twists of `moving` (relative to the others) along which
    /// every row of every contact across the split stays zero: contact-keeping (sliding)
    /// motions. Exact.
    pub fn sliding_dimension(&self, moving: &[bool]) -> usize {
        let ids: Vec<usize> = self
            .constraints
            .iter()
            .filter(|c| moving[c.parts[0]] != moving[c.parts[1]])
            .flat_map(|c| c.alternatives.iter().flatten().copied())
            .collect();
        let d = self.twist_dimension();
        d - linalg::rank::<Exact>(&self.rows.select(&ids)).expect("exact")
    }

    /// Whether `twist` is a positive multiple of a suggested motion of a contact across the
    /// split (either sense): that contact's index.
    pub fn suggested_by(&self, moving: &[bool], twist: &[BigInt]) -> Option<usize> {
        let p = primitive_bigints(twist);
        let neg: Vec<BigInt> = p.iter().map(|x| -x).collect();
        self.suggestions
            .iter()
            .find(|s| moving[s.parts[0]] != moving[s.parts[1]] && (s.twist == p || s.twist == neg))
            .map(|s| s.contact)
    }
}
