//! Blocked directions of one convex piece translating to infinity among another, on S².
//!
//! Wilson et al. (`000`, Section 5) and Latombe, Wilson & Cazals (`002`,
//! Section 7): the C-obstacle `M = Q ⊖ P` projected from the origin onto S² is
//! a region bounded by great-circle arcs: the directions `d` whose ray meets
//! `int(M)`. It is the interior of the cone spanned by `M`, an open convex
//! spherical polygon `{d : hₖ · d > 0 ∀k}`. Every facet of that cone is a plane
//! through the origin and an edge of `M` supporting `M`; testing the edges of
//! `M`'s exact hull finds them all, in every contact case: origin outside `M`
//! (a polygon), on a facet (an open hemisphere), on an edge (a lune), at a
//! vertex (the interior of the vertex's tangent cone). Directions are never
//! normalised.

use super::hull::{Hull, P3};
use crate::exact::{Kernel3, Sign};
use std::collections::HashSet;

/// Where the origin lies relative to a convex C-obstacle in R³.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OriginPosition3 {
    /// Strictly outside: no contact.
    Outside,
    /// On the boundary: a contact (facet, edge or vertex of `M`).
    Boundary,
    /// Strictly inside: the pieces overlap.
    Inside,
}

/// The blocked directions of a moving piece among a fixed one.
#[derive(Clone, Debug)]
pub enum Blocked3<D> {
    /// The open cone `{d : h · d > 0 for every h}` (irredundant normals, at least one).
    Region(Vec<D>),
    /// Every direction.
    Full,
}

/// The points `q − p` of `fixed ⊖ moving` (a superset of its hull's vertices; duplicates are
/// harmless to the hull).
pub fn minkowski_points<K: Kernel3>(fixed: &[P3<K>], moving: &[P3<K>]) -> Vec<P3<K>> {
    let mut out: Vec<P3<K>> = Vec::with_capacity(fixed.len() * moving.len());
    for q in fixed {
        for p in moving {
            out.push([
                K::sub(&q[0], &p[0]),
                K::sub(&q[1], &p[1]),
                K::sub(&q[2], &p[2]),
            ]);
        }
    }
    out
}

/// The origin in kernel coordinates.
pub fn origin<K: Kernel3>() -> P3<K> {
    let z = K::coord(
        &0.into(),
        &num_rational::BigRational::from_integer(0.into()),
    )
    .expect("zero is representable");
    [z.clone(), z.clone(), z]
}

/// The blocked region of `moving` translating among `fixed` (convex pieces given by their
/// vertices), and where the origin lies relative to `fixed ⊖ moving`.
///
/// Complexity: the hull of at most |fixed|·|moving| points, plus O(E·V) for its E edges
/// and V vertices.
///
/// ```
/// use apart::exact::Exact;
/// use apart::geom3::{blocked_region, Blocked3, OriginPosition3};
/// let cube = |x: i64, y: i64, z: i64| {
///     let mut v = vec![];
///     for dx in [0, 1] { for dy in [0, 1] { for dz in [0, 1] { v.push([x + dx, y + dy, z + dz]); } } }
///     v
/// };
/// // a cube resting on another: blocked exactly in the open lower hemisphere
/// let (pos, b) = blocked_region::<Exact>(&cube(0, 0, 0), &cube(0, 0, 1));
/// assert_eq!(pos, OriginPosition3::Boundary);
/// let Blocked3::Region(h) = b else { panic!() };
/// assert_eq!(h.len(), 1);
/// assert_eq!(h[0].to_big(), [0.into(), 0.into(), (-1).into()]);
/// ```
pub fn blocked_region<K: Kernel3>(
    fixed: &[P3<K>],
    moving: &[P3<K>],
) -> (OriginPosition3, Blocked3<K::Dir>) {
    let (pos, blocked, _) = blocked_cone::<K>(fixed, moving);
    (pos, blocked)
}

/// [`blocked_region`] and the generators of its closure: the vertices `w` of
/// `fixed ⊖ moving` as directions, so that the closed cone `{Σ λ·w, λ ≥ 0}` is the closure of
/// the region (empty when the region is [`Blocked3::Full`]).
///
/// A region `{h · d > 0}` of another pair contains this one iff `h · w ≥ 0` for all its `h`
/// and all these `w` (the cone is full-dimensional, so a linear form non-negative on it is
/// positive on its interior unless it vanishes on the whole cone, which it cannot).
///
/// Complexity: as [`blocked_region`].
pub fn blocked_cone<K: Kernel3>(
    fixed: &[P3<K>],
    moving: &[P3<K>],
) -> (OriginPosition3, Blocked3<K::Dir>, Vec<K::Dir>) {
    blocked_cone_of::<K>(minkowski_points::<K>(fixed, moving))
}

/// [`blocked_cone`] from points whose hull is the Minkowski difference `fixed ⊖ moving`
/// (for two boxes, the eight corners of the box `[lo_f − hi_m, hi_f − lo_m]`, instead of the
/// 64 differences of their corners).
///
/// Complexity: the hull of the points, plus O(E·V) for its E edges and V vertices.
pub fn blocked_cone_of<K: Kernel3>(
    pts: Vec<P3<K>>,
) -> (OriginPosition3, Blocked3<K::Dir>, Vec<K::Dir>) {
    match Hull::<K>::new(pts) {
        Ok(h) => blocked_cone_of_hull(&h),
        Err(_) => (OriginPosition3::Inside, Blocked3::Full, Vec::new()),
    }
}

/// [`blocked_cone`] from the exact hull of `fixed ⊖ moving` (for two boxes,
/// [`Hull::of_box`] of the difference box, which needs no hull construction).
///
/// Complexity: O(F + E·V) for its F facets, E edges and V vertices.
pub fn blocked_cone_of_hull<K: Kernel3>(
    hull: &Hull<K>,
) -> (OriginPosition3, Blocked3<K::Dir>, Vec<K::Dir>) {
    let o = origin::<K>();
    let mut outside = false;
    let mut boundary = false;
    for f in &hull.facets {
        let v = &f.vertices;
        match K::orient3d(
            &hull.points[v[0]],
            &hull.points[v[1]],
            &hull.points[v[2]],
            &o,
        ) {
            Sign::Positive => outside = true,
            Sign::Zero => boundary = true,
            Sign::Negative => {}
        }
    }
    if !outside && !boundary {
        return (OriginPosition3::Inside, Blocked3::Full, Vec::new());
    }
    let verts: Vec<K::Dir> = hull
        .vertices
        .iter()
        .map(|&i| K::dir_between(&o, &hull.points[i]))
        .collect();
    let mut normals: Vec<K::Dir> = Vec::new();
    let mut keys = HashSet::new();
    for (a, b) in hull.edges() {
        let h = K::reduce3(&K::cross3(
            &K::dir_between(&o, &hull.points[a]),
            &K::dir_between(&o, &hull.points[b]),
        ));
        if K::is_zero3(&h) {
            continue;
        }
        let mut pos = false;
        let mut neg = false;
        for v in &verts {
            match K::dot3(&h, v) {
                Sign::Positive => pos = true,
                Sign::Negative => neg = true,
                Sign::Zero => {}
            }
            if pos && neg {
                break;
            }
        }
        let h = match (pos, neg) {
            (true, false) => h,
            (false, true) => K::neg3(&h),
            _ => continue,
        };
        if keys.insert(K::key3(&h)) {
            normals.push(h);
        }
    }
    if normals.is_empty() {
        return (OriginPosition3::Inside, Blocked3::Full, Vec::new());
    }
    let pos = if outside {
        OriginPosition3::Outside
    } else {
        OriginPosition3::Boundary
    };
    (pos, Blocked3::Region(normals), verts)
}

/// Whether direction `d` is in the open region `{h · d > 0}`.
pub fn region_contains<K: Kernel3>(normals: &[K::Dir], d: &K::Dir) -> bool {
    normals.iter().all(|h| K::dot3(h, d) == Sign::Positive)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{Exact, IntVec3};

    fn cube(x: i64, y: i64, z: i64, s: i64) -> Vec<[i64; 3]> {
        let mut v = vec![];
        for dx in [0, s] {
            for dy in [0, s] {
                for dz in [0, s] {
                    v.push([x + dx, y + dy, z + dz]);
                }
            }
        }
        v
    }

    #[test]
    fn contact_cases() {
        // edge contact: a lune of two normals
        let (p, b) = blocked_region::<Exact>(&cube(1, 1, 0, 1), &cube(0, 0, 0, 1));
        let Blocked3::Region(h) = b else { panic!() };
        assert_eq!(p, OriginPosition3::Boundary);
        assert_eq!(h.len(), 2);
        // vertex contact: a corner cone of three normals
        let (_, b) = blocked_region::<Exact>(&cube(1, 1, 1, 1), &cube(0, 0, 0, 1));
        let Blocked3::Region(h) = b else { panic!() };
        assert_eq!(h.len(), 3);
        assert!(region_contains::<Exact>(
            &h,
            &IntVec3::from_i64_exact([1, 1, 1])
        ));
        assert!(!region_contains::<Exact>(
            &h,
            &IntVec3::from_i64_exact([1, 1, 0])
        ));
        // far: a small cone around the direction towards the other piece
        let (p, b) = blocked_region::<Exact>(&cube(10, 0, 0, 1), &cube(0, 0, 0, 1));
        let Blocked3::Region(h) = b else { panic!() };
        assert_eq!(p, OriginPosition3::Outside);
        assert!(h.len() >= 3);
        assert!(region_contains::<Exact>(
            &h,
            &IntVec3::from_i64_exact([1, 0, 0])
        ));
        assert!(!region_contains::<Exact>(
            &h,
            &IntVec3::from_i64_exact([0, 0, 1])
        ));
        // overlap
        let (p, _) = blocked_region::<Exact>(&cube(0, 0, 0, 2), &cube(1, 1, 1, 2));
        assert_eq!(p, OriginPosition3::Inside);
    }
}
