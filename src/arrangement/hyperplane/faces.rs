//! All faces of a central arrangement, from its lattice of flats, without arithmetic.
//!
//! # Method
//!
//! Let `X` be a face in the flat `V` (its zero set is `Z(V)`). Near a point of `X` only the
//! hyperplanes through `V` matter, so the faces having `X` in their closure are the faces of
//! the *localisation* `{H_j : j ∈ Z(V)}` composed with `X`. Those of one dimension more
//! lie in the flats `W` covering `V`; inside `W` all the hyperplanes of `Z(V) ∖ Z(W)`
//! restrict to the same hyperplane `V` of `W`, so there are exactly two of them,
//! `X ∘ τ` and `X ∘ (−τ)`, where `τ` is the sign vector (on `Z(V) ∖ Z(W)`) of the points
//! of `W` on one side of `V`. The flat search records `τ` for every cover (it is the
//! orientation of the parallel class that defines `V` inside `W`).
//!
//! Every face above the minimal one (`L`, sign vector 0) has a facet, so starting from `L`
//! and going up one dimension at a time through all covers yields every face; a face is
//! produced once per facet and deduplicated by hashing. No LP and no determinant is
//! needed: the arithmetic was all done, exactly, by the flat search.
//!
//! Complexity: `O(Σ_faces #covers(flat of the face) · m/64)` word operations plus hashing;
//! memory `O(#faces · m/64)`.
//!
//! Paper: Wilson et al. 1995, Section 6 (regions of dimension 0 … 5 of the arrangement
//! on S⁵, each of which carries one blocking graph).

use super::flats::Lattice;
use super::signs::SignVector;
use std::collections::HashSet;

/// A face over hyperplanes: sign vector, dimension, flat.
pub(crate) struct RawFace {
    pub signs: SignVector,
    pub dim: usize,
}

/// Every face, in order of dimension, or `Err(limit)` when there are more than `limit`.
pub(crate) fn enumerate(lattice: &Lattice, limit: usize) -> Result<Vec<RawFace>, usize> {
    let m = lattice.hyperplane_rep.len();
    let Some(bottom) = lattice.flats.len().checked_sub(1) else {
        return Ok(Vec::new());
    };
    let mut all = vec![RawFace {
        signs: SignVector::zero(m),
        dim: lattice.flats[bottom].dim,
    }];
    let mut level: Vec<(SignVector, usize)> = vec![(SignVector::zero(m), bottom)];
    while !level.is_empty() {
        let mut seen: HashSet<SignVector> = HashSet::new();
        let mut next = Vec::new();
        for (x, v) in &level {
            for (w, tau) in &lattice.flats[*v].upper {
                for t in [tau.clone(), -tau] {
                    let y = x.compose(&t);
                    if seen.insert(y.clone()) {
                        if all.len() + next.len() >= limit {
                            return Err(limit);
                        }
                        next.push((y, *w));
                    }
                }
            }
        }
        for (y, w) in &next {
            all.push(RawFace {
                signs: y.clone(),
                dim: lattice.flats[*w].dim,
            });
        }
        level = next;
    }
    Ok(all)
}
