//! Exact intersection of two convex polygons (Sutherland–Hodgman on rationals).
//!
//! Used off the hot path only: to give a witness point when two parts overlap.

use num_rational::BigRational;
use num_traits::{Signed, Zero};

pub use crate::exact::RatPoint;

use crate::exact::num::vec::orient2_rational as cross;

/// The intersection of two convex counter-clockwise polygons (possibly empty or degenerate).
pub fn convex_intersection(subject: &[RatPoint], clip: &[RatPoint]) -> Vec<RatPoint> {
    let mut out: Vec<RatPoint> = subject.to_vec();
    let n = clip.len();
    for e in 0..n {
        if out.is_empty() {
            break;
        }
        let a = &clip[e];
        let b = &clip[(e + 1) % n];
        let input = std::mem::take(&mut out);
        let m = input.len();
        for i in 0..m {
            let p = &input[i];
            let q = &input[(i + 1) % m];
            let sp = cross(a, b, p);
            let sq = cross(a, b, q);
            let p_in = !sp.is_negative();
            let q_in = !sq.is_negative();
            if p_in {
                out.push(p.clone());
            }
            if p_in != q_in && !(sp.is_zero() || sq.is_zero()) {
                // the edge p q crosses the line a b
                let t = &sp / (&sp - &sq);
                out.push([&p[0] + &t * (&q[0] - &p[0]), &p[1] + &t * (&q[1] - &p[1])]);
            }
        }
    }
    out
}

/// A point strictly inside the intersection of two convex polygons whose interiors meet
/// (the average of the intersection's vertices), or `None` when the interiors do not meet.
pub fn interior_witness(a: &[RatPoint], b: &[RatPoint]) -> Option<RatPoint> {
    let poly = convex_intersection(a, b);
    if poly.len() < 3 {
        return None;
    }
    let n = poly.len();
    let mut area = BigRational::zero();
    for i in 0..n {
        area += cross(&poly[0], &poly[i], &poly[(i + 1) % n]);
    }
    if !area.is_positive() {
        return None;
    }
    let k = BigRational::from_integer(n.into());
    let sx: BigRational = poly.iter().map(|p| p[0].clone()).sum();
    let sy: BigRational = poly.iter().map(|p| p[1].clone()).sum();
    Some([sx / &k, sy / k])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(v: &[[i64; 2]]) -> Vec<RatPoint> {
        v.iter()
            .map(|p| {
                [
                    BigRational::from_integer(p[0].into()),
                    BigRational::from_integer(p[1].into()),
                ]
            })
            .collect()
    }

    #[test]
    fn witness() {
        let a = pts(&[[0, 0], [2, 0], [2, 2], [0, 2]]);
        let b = pts(&[[1, 1], [3, 1], [3, 3], [1, 3]]);
        let w = interior_witness(&a, &b).unwrap();
        assert_eq!(
            w,
            [
                BigRational::new(3.into(), 2.into()),
                BigRational::new(3.into(), 2.into())
            ]
        );
        let c = pts(&[[2, 0], [4, 0], [4, 2], [2, 2]]);
        assert_eq!(interior_witness(&a, &c), None);
    }
}
