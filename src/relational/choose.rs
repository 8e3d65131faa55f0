//! Choosing an assembly sequence by simple stated criteria.
//!
//! - *Most parallel* (fewest operations in sequence): the assembly tree whose
//!   longest chain of dependent joins is shortest
//!   ([`crate::plan::AndOrGraph::min_depth_tree`]).
//! - *Fewest reorientations*: the side of a hyperarc holding the assembly's
//!   first part (`children[1]`, the base) stays in its fixture; the other side
//!   is brought in along a direction of the hyperarc's cone of local motion
//!   (reversed). Joining onto a base built by the previous operation on that
//!   fixture needs a reorientation when the two operations' cones share no
//!   nonzero direction (SOLVE on the union of their tangential
//!   representations is POINT). A hyperarc without local motion (accepted by an
//!   oracle against the local analysis) always counts one. The tree with the
//!   fewest reorientations is found exactly by dynamic programming
//!   ([`crate::plan::AndOrGraph::min_cost_tree`]).

use super::bits::Bits;
use super::feasibility::Decomposition;
use super::generate::Origin;
use super::local::{LocalMotion, local_motion};
use super::model::Model;
use crate::cone::{Cone, solve};
use crate::plan::{AndOrGraph, AssemblyTree};
use num_bigint::BigInt;

/// The local motion of the moving side (`children[0]`) of every hyperarc relative to its base.
pub fn hyperarc_motions(model: &Model, g: &AndOrGraph<Origin>) -> Vec<LocalMotion<BigInt>> {
    g.hyperarcs
        .iter()
        .map(|h| {
            let a: crate::blocking::PartSet = g.nodes[h.parent].clone();
            let x = g.nodes[h.children[0]].clone();
            let y = g.nodes[h.children[1]].clone();
            let d = Decomposition {
                model,
                assembly: &a,
                moving: &x,
                fixed: &y,
            };
            local_motion(model, &x, &d.cut_contacts())
        })
        .collect()
}

fn cone_of(m: &LocalMotion<BigInt>) -> Option<&Cone<BigInt>> {
    match m {
        LocalMotion::Translation(c) | LocalMotion::Screw(c) if c.is_nonzero() => Some(c),
        _ => None,
    }
}

/// Whether two motions share a nonzero direction.
pub fn share_direction(a: &LocalMotion<BigInt>, b: &LocalMotion<BigInt>) -> bool {
    match (cone_of(a), cone_of(b)) {
        (Some(x), Some(y)) => {
            let mut t = x.representations().tangent;
            t.extend(y.representations().tangent);
            solve(&t).cone.is_nonzero()
        }
        _ => false,
    }
}

/// The assembly tree with the fewest reorientations of the base, and their number.
pub fn fewest_reorientations(model: &Model, g: &AndOrGraph<Origin>) -> Option<(AssemblyTree, u64)> {
    let motions = hyperarc_motions(model, g);
    let link = |h: usize, slot: usize, k: usize| -> u64 {
        if slot == 1 && !share_direction(&motions[h], &motions[k]) {
            1
        } else {
            0
        }
    };
    let op = |h: usize| -> u64 { u64::from(cone_of(&motions[h]).is_none()) };
    g.min_cost_tree(&op, &link)
}

/// The base-side reorientations of a given tree (the criterion of [`fewest_reorientations`]).
pub fn reorientations(model: &Model, g: &AndOrGraph<Origin>, t: &AssemblyTree) -> u64 {
    let motions = hyperarc_motions(model, g);
    fn walk(t: &AssemblyTree, m: &[LocalMotion<BigInt>]) -> u64 {
        let Some(h) = t.hyperarc else { return 0 };
        let mut c = u64::from(cone_of(&m[h]).is_none());
        if let Some(k) = t.children[1].hyperarc {
            c += u64::from(!share_direction(&m[h], &m[k]));
        }
        c + t.children.iter().map(|x| walk(x, m)).sum::<u64>()
    }
    walk(t, &motions)
}

/// The parts of a node as names.
pub fn node_names<B: Bits>(model: &Model, s: &B) -> Vec<String> {
    model.part_names(s.to_vec())
}
