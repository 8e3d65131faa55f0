//! The blocked sets of a polyhedral assembly's part pairs, built once each from as few piece
//! pairs as exactness allows: the pieces of every part merged first, then the piece pairs
//! whose blocked region cannot change their pair's union dropped.
//!
//! Wilson et al. (`000`, §5) and Latombe, Wilson & Cazals (`002`, §3 and §7): the blocked set
//! of moving part `i` among fixed part `j` is the union, over the pieces `A` of `j` and `B` of
//! `i`, of the open convex regions `R(A, B) = {d : h · d > 0}` along which `B` sweeps into `A`
//! ([`blocked_cone`]). [`TranslationNdbg3`](super::TranslationNdbg3) hands one such union
//! per ordered pair of parts (the regions of `(j, i)` are the antipodal ones) to the S²
//! arrangement, which keeps only the boundary of each union.
//!
//! [`prepare_regions`] computes these unions with two reductions, each leaving every union —
//! and so the arrangement's boundaries and every answer — unchanged:
//!
//! 1. **Merging** ([`merge_pieces`]): a part's pieces are replaced by fewer convex pieces with
//!    the same union (voxels into boxes). The blocked set of two parts depends on their point
//!    sets only (see [`crate::geom3::merge_pieces`]), so it is the same union computed from
//!    other pieces.
//! 2. **Pruning contained regions**: a region `R(x)` inside another region `R(y)` of the same
//!    part pair adds nothing to their union, `R(x) ∪ R(y) = R(y)`. Containment is decided
//!    exactly: the closure of `R(x)` is the cone spanned by the vertices `w` of its Minkowski
//!    difference, so `R(x) ⊆ R(y)` iff `h · w ≥ 0` for every normal `h` of `R(y)` and every
//!    `w` (then `cone(w) ⊆ cl R(y)`, and the interior of the one is inside the interior of the
//!    other, `R(y)` being open and convex). Regions are tested against the regions still kept,
//!    so every dropped region lies in a kept one (a chain of containments ends at a kept
//!    region: a dropped region is never a container again), and the union of the kept regions
//!    is the union of all. Repeated regions (the same normals) are dropped first, as before.
//!
//! The arrangement itself receives the kept regions of each part pair once.

use crate::arrangement::SphericalRegion;
use crate::exact::{Kernel3, KernelError, Sign};
use crate::geom3::{
    Assembly3, Blocked3, Hull, P3, Piece, blocked_cone, blocked_cone_of_hull, box_extent,
    merge_pieces,
};
use std::collections::HashSet;

/// Which reductions [`prepare_regions`] applies (both, by default; without them it computes the
/// blocked sets from every pair of the parts' pieces as given).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PiecePreparation {
    /// Merge each part's convex pieces first ([`merge_pieces`]).
    pub merge: bool,
    /// Drop regions contained in another region of their part pair.
    pub prune: bool,
}

impl Default for PiecePreparation {
    fn default() -> PiecePreparation {
        PiecePreparation {
            merge: true,
            prune: true,
        }
    }
}

/// What [`prepare_regions`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PreparationCounts {
    /// Convex pieces of the assembly as given.
    pub pieces_before: usize,
    /// Convex pieces after merging.
    pub pieces_after: usize,
    /// Pairs of pieces of different parts examined (after merging).
    pub piece_pairs: usize,
    /// Distinct blocked regions of those pairs (one direction of each part pair).
    pub regions_distinct: usize,
    /// Regions kept after pruning.
    pub regions_kept: usize,
}

/// The blocked sets of an assembly's part pairs, ready for the S² arrangement.
#[derive(Clone, Debug)]
pub struct PreparedRegions<D> {
    /// One blocked set per ordered pair of parts with a region, labelled `i·n + j` (`i`
    /// moving, `j` fixed), the two directions of a pair side by side.
    pub regions: Vec<SphericalRegion<D>>,
    /// Ordered pairs blocked in every direction (float kernels only, for valid assemblies).
    pub full: Vec<(u32, u32)>,
    /// What was done.
    pub counts: PreparationCounts,
}

/// A candidate region: its normals and the generators of its closure.
struct Cone<D> {
    normals: Vec<D>,
    generators: Vec<D>,
}

/// Whether the closed cone spanned by `inner`'s generators lies in the closure of `outer`:
/// then the open region of `inner` is inside the open region of `outer`.
fn contained<K: Kernel3>(inner: &Cone<K::Dir>, outer: &Cone<K::Dir>) -> bool {
    outer.normals.iter().all(|h| {
        inner
            .generators
            .iter()
            .all(|w| K::dot3(h, w) != Sign::Negative)
    })
}

/// Indices of the cones to keep: each other cone lies in a kept one.
///
/// Complexity: O(r²) containment tests for r cones, each O(normals · generators) with an
/// early exit at the first negative sign.
fn prune<K: Kernel3>(cones: &[Cone<K::Dir>]) -> Vec<bool> {
    let r = cones.len();
    let mut keep = vec![true; r];
    // containers first where they are wide (few normals: hemispheres, lunes, corners); the
    // narrow cones of distant pieces are tested first for being inside one
    let mut order: Vec<usize> = (0..r).collect();
    order.sort_by_key(|&x| (cones[x].normals.len(), x));
    for &x in order.iter().rev() {
        for &y in &order {
            if y != x && keep[y] && contained::<K>(&cones[x], &cones[y]) {
                keep[x] = false;
                break;
            }
        }
    }
    keep
}

/// A piece in kernel coordinates, with its extent when it is an axis-aligned box.
struct KPiece<K: Kernel3> {
    vertices: Vec<P3<K>>,
    extent: Option<(P3<K>, P3<K>)>,
}

/// For two boxes, the eight corners of their Minkowski difference `fixed ⊖ moving`, the box
/// `[lo_f − hi_m, hi_f − lo_m]` (corner `k` high on axis `t` iff bit `t` of `k` is set, as
/// [`Hull::of_box`] takes them); `None` unless both are boxes.
fn difference<K: Kernel3>(fixed: &KPiece<K>, moving: &KPiece<K>) -> Option<Vec<P3<K>>> {
    let ((flo, fhi), (mlo, mhi)) = (fixed.extent.as_ref()?, moving.extent.as_ref()?);
    let lo: P3<K> = [0, 1, 2].map(|t| K::sub(&flo[t], &mhi[t]));
    let hi: P3<K> = [0, 1, 2].map(|t| K::sub(&fhi[t], &mlo[t]));
    Some(
        (0..8)
            .map(|k: usize| {
                [0, 1, 2].map(|t| {
                    if k >> t & 1 == 0 {
                        lo[t].clone()
                    } else {
                        hi[t].clone()
                    }
                })
            })
            .collect(),
    )
}

/// The pieces of every part (`[part][piece]`).
type PartPieces<K> = Vec<Vec<KPiece<K>>>;

/// The pieces of every part in kernel coordinates, merged first when `merge` is set, and their
/// number.
fn pieces_of<K: Kernel3>(
    asm: &Assembly3,
    merge: bool,
) -> Result<(PartPieces<K>, usize), KernelError> {
    let mut after = 0;
    let mut out = Vec::with_capacity(asm.parts.len());
    for part in &asm.parts {
        let pieces: Vec<Piece> = if merge {
            merge_pieces(&part.pieces).0
        } else {
            part.pieces.clone()
        };
        after += pieces.len();
        let point = |p: &[num_bigint::BigInt; 3]| -> Result<P3<K>, KernelError> {
            let r = asm.rational(p);
            Ok([
                K::coord(&p[0], &r[0])?,
                K::coord(&p[1], &r[1])?,
                K::coord(&p[2], &r[2])?,
            ])
        };
        let converted = pieces
            .iter()
            .map(|piece| {
                let extent = match box_extent(piece) {
                    Some((lo, hi)) => Some((point(&lo)?, point(&hi)?)),
                    None => None,
                };
                Ok(KPiece {
                    vertices: piece.iter().map(point).collect::<Result<Vec<_>, _>>()?,
                    extent,
                })
            })
            .collect::<Result<Vec<_>, KernelError>>()?;
        out.push(converted);
    }
    Ok((out, after))
}

/// The blocked sets of every pair of parts (see the module docs), reporting
/// `(part pairs done, part pairs)`.
///
/// Complexity: one blocked region per pair of (merged) pieces of different parts (an exact hull
/// of their Minkowski difference), plus O(r²) containment tests per part pair with r distinct
/// regions.
///
/// ```
/// use apart::families::random_polycube;
/// use apart::exact::Exact;
/// use apart::geom3::Assembly3;
/// use apart::plan::{PiecePreparation, prepare_regions};
/// let asm = Assembly3::new(None, random_polycube(3, 3, 1).parts_input()).unwrap();
/// let all = prepare_regions::<Exact>(&asm, PiecePreparation::default(), &mut |_, _| {}).unwrap();
/// let none = PiecePreparation { merge: false, prune: false };
/// let raw = prepare_regions::<Exact>(&asm, none, &mut |_, _| {}).unwrap();
/// assert_eq!(raw.counts.pieces_before, 27);
/// assert!(all.counts.pieces_after < 27);
/// assert!(all.counts.regions_kept < raw.counts.regions_kept);
/// ```
pub fn prepare_regions<K: Kernel3>(
    asm: &Assembly3,
    prep: PiecePreparation,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<PreparedRegions<K::Dir>, KernelError> {
    let (pieces, pieces_after) = pieces_of::<K>(asm, prep.merge)?;
    let n = pieces.len();
    let total = n * (n - 1) / 2;
    let mut counts = PreparationCounts {
        pieces_before: asm.piece_count(),
        pieces_after,
        ..PreparationCounts::default()
    };
    let mut regions: Vec<SphericalRegion<K::Dir>> = Vec::new();
    let mut full = Vec::new();
    let mut done = 0;
    for i in 0..n {
        for j in i + 1..n {
            let mut is_full = false;
            let mut cones: Vec<Cone<K::Dir>> = Vec::new();
            // a blocked region repeated (pieces repeated in a part) adds nothing to the
            // union: kept once, or 300 copies of a piece made 4,800 pairs of one
            // arrangement (175 s; fuzz) where 16 distinct ones take milliseconds
            let mut distinct = HashSet::new();
            for pa in &pieces[i] {
                for pb in &pieces[j] {
                    counts.piece_pairs += 1;
                    let cone = match difference(pb, pa) {
                        Some(corners) => blocked_cone_of_hull::<K>(&Hull::of_box(corners)),
                        None => blocked_cone::<K>(&pb.vertices, &pa.vertices),
                    };
                    match cone {
                        (_, Blocked3::Region(h), generators) => {
                            let mut key: Vec<K::DirKey> = h.iter().map(K::key3).collect();
                            key.sort_unstable();
                            if !distinct.insert(key) {
                                continue;
                            }
                            cones.push(Cone {
                                normals: h,
                                generators,
                            });
                        }
                        (_, Blocked3::Full, _) => is_full = true,
                    }
                }
            }
            counts.regions_distinct += cones.len();
            let keep = if prep.prune {
                prune::<K>(&cones)
            } else {
                vec![true; cones.len()]
            };
            let mut fwd = SphericalRegion {
                label: (i * n + j) as u32,
                regions: Vec::new(),
            };
            let mut back = SphericalRegion {
                label: (j * n + i) as u32,
                regions: Vec::new(),
            };
            for (c, k) in cones.into_iter().zip(keep) {
                if k {
                    back.regions
                        .push(c.normals.iter().map(|x| K::neg3(x)).collect());
                    fwd.regions.push(c.normals);
                }
            }
            counts.regions_kept += fwd.regions.len();
            if !fwd.regions.is_empty() {
                regions.push(fwd);
                regions.push(back);
            }
            if is_full {
                full.push((i as u32, j as u32));
                full.push((j as u32, i as u32));
            }
            done += 1;
            progress(done, total);
        }
    }
    Ok(PreparedRegions {
        regions,
        full,
        counts,
    })
}
