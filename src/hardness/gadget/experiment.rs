//! Partitionability of a gadget decided by brute force over subsets (the hardness
//! experiment of `proofs/np_hardness.md`).
//!
//! Every nonempty set `S` of movable parts (key and rectangles; the frame stays fixed —
//! a split is symmetric, so the side without the frame moves) is tried in turn, and
//! [`removable`] decides whether `S` comes out: by one translation path to above the box,
//! or by a translation path to the rotation position in the cavity, the 90° turn (clearance
//! disk) and a translation path of the turned `S` to above the box — each path found by
//! the exact planner. This decides removal by translations plus the designed turn; that no
//! other rigid motion removes a subassembly of the gadget is the argued part of the
//! reduction (`proofs/np_hardness.md`). The number of tries is `2^(2n+1) − 1`: exponential,
//! which is the point of the experiment.

use super::layout::Gadget;
use super::verify::split_pieces;
use crate::geom2::Assembly2;
use crate::motion::{FreeSpace2, RatPoint2, check_rotation_clearance, rotate90};
use num_bigint::BigInt;
use num_rational::BigRational;

/// How a subassembly leaves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Removal {
    /// By translations alone.
    Translation,
    /// By translations, the 90° turn in the cavity, translations.
    TurnInCavity,
}

fn point(t: [BigInt; 2]) -> RatPoint2 {
    [
        BigRational::from_integer(t[0].clone()),
        BigRational::from_integer(t[1].clone()),
    ]
}

fn above_box(g: &Gadget, pieces: &[Vec<[BigInt; 2]>]) -> [BigInt; 2] {
    let low = pieces
        .iter()
        .flatten()
        .map(|v| v[1].clone())
        .min()
        .unwrap_or_default();
    [BigInt::from(0), BigInt::from(g.bounding_box.y1 + 1) - low]
}

/// Whether the parts `subset` can be removed from the gadget (see the module docs), and how.
pub fn removable(g: &Gadget, asm: &Assembly2, subset: &[usize]) -> Option<Removal> {
    let (mv, fx) = split_pieces(asm, subset);
    let origin = point([BigInt::from(0), BigInt::from(0)]);
    let fs = FreeSpace2::translating(&mv, &fx).expect("pieces of a valid assembly are convex");
    if fs
        .connected(&origin, &point(above_box(g, &mv)))
        .unwrap_or(false)
    {
        return Some(Removal::Translation);
    }
    let t = [
        BigInt::from(g.rotation_translation[0]),
        BigInt::from(g.rotation_translation[1]),
    ];
    if !fs.connected(&origin, &point(t.clone())).unwrap_or(false) {
        return None;
    }
    let placed: Vec<Vec<[BigInt; 2]>> = mv
        .iter()
        .map(|p| p.iter().map(|v| [&v[0] + &t[0], &v[1] + &t[1]]).collect())
        .collect();
    let c = [
        BigInt::from(g.rotation_center[0]),
        BigInt::from(g.rotation_center[1]),
    ];
    check_rotation_clearance(&placed, &fx, &c).ok()?;
    let turned = rotate90(&placed, &c);
    let fs2 = FreeSpace2::translating(&turned, &fx).expect("pieces of a valid assembly are convex");
    fs2.connected(&origin, &point(above_box(g, &turned)))
        .unwrap_or(false)
        .then_some(Removal::TurnInCavity)
}

/// The outcome of [`brute_force_partition`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BruteForce {
    /// Whether some subassembly is removable (`None`: interrupted before deciding).
    pub partitionable: Option<bool>,
    /// Subsets tried.
    pub tried: u64,
    /// Subsets there are (`2^(parts − 1) − 1`).
    pub total: u64,
    /// The removable subsets found (part indices) and how they leave.
    pub removable: Vec<(Vec<usize>, Removal)>,
}

/// Tries the subsets of movable parts in increasing bit order (bit `k` = part `k + 1`),
/// stopping at the first removable one unless `all`; `keep_going(tried, total)` can
/// interrupt (return `false`). Beyond 31 variables (`2^63` subsets) nothing is tried and
/// the outcome is undecided.
pub fn brute_force_partition(
    g: &Gadget,
    asm: &Assembly2,
    all: bool,
    keep_going: &mut dyn FnMut(u64, u64) -> bool,
) -> BruteForce {
    let movable = asm.parts.len() - 1;
    if movable > 63 {
        return BruteForce {
            partitionable: None,
            tried: 0,
            total: u64::MAX,
            removable: Vec::new(),
        };
    }
    let total = ((1u128 << movable) - 1) as u64;
    let mut out = BruteForce {
        partitionable: None,
        tried: 0,
        total,
        removable: Vec::new(),
    };
    for mask in 1..=total {
        if !keep_going(out.tried, total) {
            return out;
        }
        let subset: Vec<usize> = (0..movable)
            .filter(|k| mask >> k & 1 == 1)
            .map(|k| k + 1)
            .collect();
        out.tried += 1;
        if let Some(how) = removable(g, asm, &subset) {
            out.removable.push((subset, how));
            if !all {
                out.partitionable = Some(true);
                return out;
            }
        }
    }
    out.partitionable = Some(!out.removable.is_empty());
    out
}
