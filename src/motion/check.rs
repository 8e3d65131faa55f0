//! Independent exact checks of planned motions: translation paths by swept regions, and
//! rotations by a clearance disk.
//!
//! These never look at the free-space arrangement ([`super::FreeSpace2`]) nor at
//! Minkowski differences, so they can certify its answers.
//!
//! **Translation.** Translating a convex piece `A` along a segment `[p, q]` sweeps
//! `A ⊕ [p, q] = conv((A + p) ∪ (A + q))`, and the interiors of the moving and a fixed
//! convex piece `B` meet at some moment iff the interior of that swept hull meets the
//! interior of `B` (the interior of a convex body plus a segment is the interior of the
//! body plus the segment). Two convex polygons have disjoint interiors iff some edge line
//! of one of them weakly separates them. Everything is computed exactly on integers (the
//! segment's endpoints brought to a common denominator).
//!
//! **Rotation.** Rotating a rigid set about a centre `c` keeps every point at its distance
//! from `c`, so the swept region lies in the closed disk of radius `R` = the largest
//! distance from `c` to a moving vertex. If every fixed piece is at distance at least `R`
//! from `c`, no interior meets any fixed piece during the whole rotation (by any angle).
//! Distances are compared squared, exactly.
//!
//! Complexity: per path segment, O(|A| log |A|) for the hull and O(|A| + |B|) per fixed
//! piece whose box meets the swept box.

use super::free_space::RatPoint2;
use super::index::{Bvh, IBox};
use crate::exact::num::Int;
use crate::exact::num::vec::{cross2, sub2};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::fmt;

/// Why a planned motion is not free.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MotionViolation {
    /// The path has no point.
    EmptyPath,
    /// Along segment `segment` (from point `segment` to `segment + 1`), moving piece
    /// `moving` sweeps into the interior of fixed piece `fixed`.
    Collision {
        /// Index of the segment.
        segment: usize,
        /// Index of the moving piece.
        moving: usize,
        /// Index of the fixed piece.
        fixed: usize,
    },
    /// A fixed piece is closer to the rotation centre than the farthest moving vertex.
    Clearance {
        /// Index of the fixed piece.
        fixed: usize,
    },
}

impl fmt::Display for MotionViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MotionViolation::EmptyPath => write!(f, "the path is empty"),
            MotionViolation::Collision {
                segment,
                moving,
                fixed,
            } => write!(
                f,
                "segment {segment}: moving piece {moving} sweeps into fixed piece {fixed}"
            ),
            MotionViolation::Clearance { fixed } => {
                write!(
                    f,
                    "fixed piece {fixed} is inside the rotation's clearance disk"
                )
            }
        }
    }
}

impl std::error::Error for MotionViolation {}

/// `(a − o) × (b − o)`.
fn cross(o: &[BigInt; 2], a: &[BigInt; 2], b: &[BigInt; 2]) -> BigInt {
    cross2(&sub2(a, o), &sub2(b, o))
}

/// Strictly convex counter-clockwise hull (Andrew's monotone chain), exact.
fn hull(mut pts: Vec<[BigInt; 2]>) -> Vec<[BigInt; 2]> {
    pts.sort();
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut lower: Vec<[BigInt; 2]> = Vec::new();
    for p in &pts {
        while lower.len() >= 2
            && !cross(&lower[lower.len() - 2], &lower[lower.len() - 1], p).is_positive()
        {
            lower.pop();
        }
        lower.push(p.clone());
    }
    let mut upper: Vec<[BigInt; 2]> = Vec::new();
    for p in pts.iter().rev() {
        while upper.len() >= 2
            && !cross(&upper[upper.len() - 2], &upper[upper.len() - 1], p).is_positive()
        {
            upper.pop();
        }
        upper.push(p.clone());
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// Whether some edge line of `a` (counter-clockwise) has all of `b` weakly on its outer side.
fn separated_by_edge_of(a: &[[BigInt; 2]], b: &[[BigInt; 2]]) -> bool {
    let n = a.len();
    (0..n).any(|i| {
        let (p, q) = (&a[i], &a[(i + 1) % n]);
        b.iter().all(|v| !cross(p, q, v).is_positive())
    })
}

/// Whether two convex counter-clockwise polygons (with interiors) have disjoint interiors.
pub fn interiors_disjoint(a: &[[BigInt; 2]], b: &[[BigInt; 2]]) -> bool {
    separated_by_edge_of(a, b) || separated_by_edge_of(b, a)
}

fn ibox(pts: &[[BigInt; 2]]) -> IBox {
    let mut b = [i64::MAX, i64::MAX, i64::MIN, i64::MIN];
    for p in pts {
        let (x, y) = (p[0].to_i64_saturating(), p[1].to_i64_saturating());
        b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
    }
    b
}

fn floor_i64(x: &BigRational) -> i64 {
    x.floor().to_integer().to_i64_saturating()
}

fn ceil_i64(x: &BigRational) -> i64 {
    x.ceil().to_integer().to_i64_saturating()
}

/// Checks that translating the convex `moving` pieces along the polygonal `path`
/// (translations; 0 = the given placement) never makes an interior meet the interior of
/// a convex `fixed` piece.
///
/// ```
/// use apart::motion::check_translation_path;
/// use num_bigint::BigInt;
/// use num_rational::BigRational;
/// let r = |x0: i64, y0: i64, x1: i64, y1: i64| -> Vec<[BigInt; 2]> {
///     vec![[x0.into(), y0.into()], [x1.into(), y0.into()], [x1.into(), y1.into()], [x0.into(), y1.into()]]
/// };
/// let q = |x: i64, y: i64| [BigRational::from_integer(x.into()), BigRational::from_integer(y.into())];
/// let block = vec![r(0, 0, 1, 1)];
/// let wall = vec![r(2, -5, 3, 5)];
/// assert!(check_translation_path(&block, &wall, &[q(0, 0), q(1, 0), q(1, 7)]).is_ok()); // slides along the wall
/// assert!(check_translation_path(&block, &wall, &[q(0, 0), q(3, 0)]).is_err());
/// ```
pub fn check_translation_path(
    moving: &[Vec<[BigInt; 2]>],
    fixed: &[Vec<[BigInt; 2]>],
    path: &[RatPoint2],
) -> Result<(), MotionViolation> {
    if path.is_empty() {
        return Err(MotionViolation::EmptyPath);
    }
    let bvh = Bvh::new(fixed.iter().map(|f| ibox(f)).collect());
    let mbox: Vec<IBox> = moving.iter().map(|m| ibox(m)).collect();
    let single = [path[0].clone(), path[0].clone()];
    let segments: Vec<&[RatPoint2]> = if path.len() == 1 {
        vec![&single[..]]
    } else {
        path.windows(2).collect()
    };
    let mut cands = Vec::new();
    for (si, seg) in segments.iter().enumerate() {
        let (p, q) = (&seg[0], &seg[1]);
        let d = p[0]
            .denom()
            .lcm(p[1].denom())
            .lcm(q[0].denom())
            .lcm(q[1].denom());
        let scale = |x: &BigRational| x.numer() * (&d / x.denom());
        let (ps, qs) = ([scale(&p[0]), scale(&p[1])], [scale(&q[0]), scale(&q[1])]);
        let lo = [
            std::cmp::min(&p[0], &q[0]).clone(),
            std::cmp::min(&p[1], &q[1]).clone(),
        ];
        let hi = [
            std::cmp::max(&p[0], &q[0]).clone(),
            std::cmp::max(&p[1], &q[1]).clone(),
        ];
        for (mi, m) in moving.iter().enumerate() {
            let b = &mbox[mi];
            let sbox = [
                floor_i64(&(&lo[0] + BigRational::from_integer(b[0].into()))),
                floor_i64(&(&lo[1] + BigRational::from_integer(b[1].into()))),
                ceil_i64(&(&hi[0] + BigRational::from_integer(b[2].into()))),
                ceil_i64(&(&hi[1] + BigRational::from_integer(b[3].into()))),
            ];
            cands.clear();
            bvh.query(&sbox, &mut |j| cands.push(j));
            if cands.is_empty() {
                continue;
            }
            let mut pts = Vec::with_capacity(2 * m.len());
            for v in m {
                let s = [&v[0] * &d, &v[1] * &d];
                pts.push([&s[0] + &ps[0], &s[1] + &ps[1]]);
                pts.push([&s[0] + &qs[0], &s[1] + &qs[1]]);
            }
            let swept = hull(pts);
            for &fi in &cands {
                let f: Vec<[BigInt; 2]> =
                    fixed[fi].iter().map(|v| [&v[0] * &d, &v[1] * &d]).collect();
                if !interiors_disjoint(&swept, &f) {
                    return Err(MotionViolation::Collision {
                        segment: si,
                        moving: mi,
                        fixed: fi,
                    });
                }
            }
        }
    }
    Ok(())
}

fn dist2_point_segment(
    c: &[BigRational; 2],
    a: &[BigRational; 2],
    b: &[BigRational; 2],
) -> BigRational {
    let ab = [&b[0] - &a[0], &b[1] - &a[1]];
    let ac = [&c[0] - &a[0], &c[1] - &a[1]];
    let len2 = &ab[0] * &ab[0] + &ab[1] * &ab[1];
    let mut t = (&ac[0] * &ab[0] + &ac[1] * &ab[1]) / &len2;
    if t.is_negative() {
        t = BigRational::zero();
    } else if t > BigRational::one() {
        t = BigRational::one();
    }
    let px = &a[0] + &t * &ab[0] - &c[0];
    let py = &a[1] + &t * &ab[1] - &c[1];
    &px * &px + &py * &py
}

/// The squared distance from a point to a convex counter-clockwise polygon (0 inside).
pub fn dist2_to_convex(c: &[BigRational; 2], poly: &[[BigInt; 2]]) -> BigRational {
    let r: Vec<[BigRational; 2]> = poly
        .iter()
        .map(|v| {
            [
                BigRational::from_integer(v[0].clone()),
                BigRational::from_integer(v[1].clone()),
            ]
        })
        .collect();
    let n = r.len();
    let inside = (0..n).all(|i| {
        let (a, b) = (&r[i], &r[(i + 1) % n]);
        let cr = (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0]);
        !cr.is_negative()
    });
    if inside {
        return BigRational::zero();
    }
    (0..n)
        .map(|i| dist2_point_segment(c, &r[i], &r[(i + 1) % n]))
        .min()
        .expect("a polygon has edges")
}

/// Checks that rotating the `moving` pieces about `center` (by any angle) keeps their
/// interiors off every `fixed` piece, by the clearance disk; returns `R²`, the squared
/// radius of the disk swept.
pub fn check_rotation_clearance(
    moving: &[Vec<[BigInt; 2]>],
    fixed: &[Vec<[BigInt; 2]>],
    center: &[BigInt; 2],
) -> Result<BigInt, MotionViolation> {
    let r2 = moving
        .iter()
        .flatten()
        .map(|v| {
            let dx = &v[0] - &center[0];
            let dy = &v[1] - &center[1];
            &dx * &dx + &dy * &dy
        })
        .max()
        .unwrap_or_default();
    let c = [
        BigRational::from_integer(center[0].clone()),
        BigRational::from_integer(center[1].clone()),
    ];
    let r2q = BigRational::from_integer(r2.clone());
    let r = r2.sqrt() + BigInt::one(); // an integer above the radius, for the box filter
    let (cx, cy) = (center[0].to_i64_saturating(), center[1].to_i64_saturating());
    let ri = r.to_i64_saturating();
    let qbox = [
        cx.saturating_sub(ri),
        cy.saturating_sub(ri),
        cx.saturating_add(ri),
        cy.saturating_add(ri),
    ];
    let bvh = Bvh::new(fixed.iter().map(|f| ibox(f)).collect());
    let mut bad = None;
    bvh.query(&qbox, &mut |j| {
        if bad.is_none() && dist2_to_convex(&c, &fixed[j]) < r2q {
            bad = Some(j);
        }
    });
    match bad {
        Some(fixed) => Err(MotionViolation::Clearance { fixed }),
        None => Ok(r2),
    }
}

/// The pieces rotated by +90° (counter-clockwise) about an integer centre: exact.
pub fn rotate90(pieces: &[Vec<[BigInt; 2]>], center: &[BigInt; 2]) -> Vec<Vec<[BigInt; 2]>> {
    pieces
        .iter()
        .map(|p| {
            p.iter()
                .map(|v| {
                    [
                        &center[0] - (&v[1] - &center[1]),
                        &center[1] + (&v[0] - &center[0]),
                    ]
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(x0: i64, y0: i64, x1: i64, y1: i64) -> Vec<[BigInt; 2]> {
        vec![
            [x0.into(), y0.into()],
            [x1.into(), y0.into()],
            [x1.into(), y1.into()],
            [x0.into(), y1.into()],
        ]
    }

    fn q(x: i64, y: i64) -> RatPoint2 {
        [
            BigRational::from_integer(x.into()),
            BigRational::from_integer(y.into()),
        ]
    }

    #[test]
    fn tight_slot_and_diagonal_graze() {
        // a 1-tall slot between two slabs: sliding through it is free, a shift by 1/2 is not
        let slabs = vec![r(0, 1, 10, 2), r(0, -2, 10, 0)];
        let tile = vec![r(-3, 0, 0, 1)];
        assert!(check_translation_path(&tile, &slabs, &[q(0, 0), q(13, 0)]).is_ok());
        let half = [
            BigRational::from_integer(13.into()),
            BigRational::new(1.into(), 2.into()),
        ];
        assert!(check_translation_path(&tile, &slabs, &[q(0, 0), half]).is_err());
        // sliding into contact with a post's bottom edge, then along it, is free; pushing up is not
        let post = vec![r(2, 2, 3, 3)];
        let unit = vec![r(0, 0, 1, 1)];
        assert!(check_translation_path(&unit, &post, &[q(0, 0), q(2, 1), q(3, 1)]).is_ok());
        assert!(check_translation_path(&unit, &post, &[q(0, 0), q(2, 1), q(2, 2)]).is_err());
        // corner to corner, then on along the diagonal: the interiors meet after the contact
        assert!(check_translation_path(&unit, &post, &[q(0, 0), q(1, 1)]).is_ok());
        assert!(check_translation_path(&unit, &post, &[q(0, 0), q(3, 3)]).is_err());
    }

    #[test]
    fn clearance_disk() {
        let rod = vec![r(0, 0, 4, 1)];
        let c = [BigInt::from(2), BigInt::from(0)];
        // corners at distance² 4 + 1 = 5 from (2, 0)
        let far = vec![r(5, -5, 6, 5)];
        assert_eq!(
            check_rotation_clearance(&rod, &far, &c),
            Ok(BigInt::from(5))
        );
        let near = vec![r(4, 1, 5, 2)]; // corner (4, 1) at distance² 5: touching is allowed
        assert!(check_rotation_clearance(&rod, &near, &c).is_ok());
        let closer = vec![r(2, 2, 3, 3)]; // corner (2, 2) at distance² 4 < 5
        assert_eq!(
            check_rotation_clearance(&rod, &closer, &c),
            Err(MotionViolation::Clearance { fixed: 0 })
        );
        let rot = rotate90(&rod, &c);
        assert_eq!(rot[0][0], [BigInt::from(2), BigInt::from(-2)]);
    }
}
