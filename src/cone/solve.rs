//! Procedure SOLVE (Figure 19): the cone of solutions of `x·nᵢ ≥ 0`, i = 1..N.
//!
//! Homem de Mello & Sanderson, Appendix I.4: start from SPACE and intersect
//! with one halfspace at a time (procedure INTER), stopping at POINT. Inputs
//! are exact: integer vectors are made primitive; rational vectors are first
//! scaled by the positive lcm of their denominators. The whole run is on
//! `i128` when every input coordinate has at most
//! [`CONE_I128_BITS`] bits (the bound of the table, [`crate::exact::num::bounds`]), on
//! big integers otherwise.

use super::inter::inter;
use super::shape::Cone;
use crate::exact::num::Int;
use crate::exact::num::bounds::CONE_I128_BITS;
use crate::exact::num::vec::{V3, convert, primitive};
use num_bigint::BigInt;

/// SOLVE on one scalar type: `C₀ = SPACE`, `Cᵢ = INTER(Cᵢ₋₁, nᵢ)`, stopping at POINT.
///
/// Arguments: the tangential representation (need not be minimal; zero vectors
/// are no constraint). The vectors must already be primitive integer vectors
/// (see [`primitive`]); on `i128` each coordinate must have at most
/// [`CONE_I128_BITS`] bits. Returns the cone.
///
/// Complexity: O(N·k) for N normals and a final cone with k facets (k ≤ N).
///
/// ```
/// use apart::cone::{solve_in, Shape};
/// let c = solve_in::<i128>(&[[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]]);
/// assert_eq!(c.shape(), Shape::Line);
/// ```
pub fn solve_in<T: Int>(normals: &[V3<T>]) -> Cone<T> {
    let mut c = Cone::Space;
    for n in normals {
        if matches!(c, Cone::Point) {
            break;
        }
        c = inter(&c, n);
    }
    c
}

/// SOLVE recording every intermediate cone `C₁ … C_M` (M ≤ N: the run stops at POINT).
pub fn solve_steps_in<T: Int>(normals: &[V3<T>]) -> Vec<Cone<T>> {
    let mut steps = Vec::with_capacity(normals.len());
    let mut c = Cone::Space;
    for n in normals {
        if matches!(c, Cone::Point) {
            break;
        }
        c = inter(&c, n);
        steps.push(c.clone());
    }
    steps
}

/// Whether every coordinate of `v` has at most [`CONE_I128_BITS`] bits: whether a cone with
/// this normal runs on `i128`.
pub fn fits_small(v: &V3<BigInt>) -> bool {
    v.iter().all(|x| x.bits() <= CONE_I128_BITS)
}

/// The result of [`solve`]: the final cone and every intermediate one, on big integers.
#[derive(Clone, Debug)]
pub struct Solution {
    /// The primitive integer normals the run used, in input order.
    pub normals: Vec<V3<BigInt>>,
    /// `C₁ … C_M`, the cone after each INTER (empty for no normals).
    pub steps: Vec<Cone<BigInt>>,
    /// The final cone.
    pub cone: Cone<BigInt>,
    /// Whether the run was on `i128` (all inputs within the bound).
    pub machine_integers: bool,
}

/// SOLVE on exact integer vectors of any size: made primitive, then run on
/// `i128` when within the bound, on big integers otherwise.
///
/// ```
/// use apart::cone::{solve, Shape};
/// use num_bigint::BigInt;
/// let v = |x: [i64; 3]| x.map(BigInt::from);
/// let s = solve(&[v([1, 0, 0]), v([0, 0, 1]), v([0, 2, 1])]);
/// assert_eq!(s.cone.shape(), Shape::Polygonal);
/// assert_eq!(s.cone.paper_form(), "(POLYGONAL ((1 0 0) (0 0 1) (0 2 1)) ((0 1 0) (1 0 0) (0 -1 2)))");
/// ```
pub fn solve(normals: &[V3<BigInt>]) -> Solution {
    let normals: Vec<V3<BigInt>> = normals.iter().map(|n| primitive(n.clone())).collect();
    let small: Option<Vec<V3<i128>>> = if normals.iter().all(fits_small) {
        normals.iter().map(convert::<BigInt, i128>).collect()
    } else {
        None
    };
    let (steps, machine_integers) = match small {
        Some(ns) => (solve_steps_in(&ns).iter().map(Cone::to_big).collect(), true),
        None => (solve_steps_in(&normals), false),
    };
    let cone = steps.last().cloned().unwrap_or(Cone::Space);
    Solution {
        normals,
        steps,
        cone,
        machine_integers,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cone::Shape;
    use crate::cone::primitive_rational;
    use num_rational::BigRational;

    fn big(x: [i64; 3]) -> V3<BigInt> {
        x.map(BigInt::from)
    }

    /// Section I.5, Figure 22: the seven normals and the paper's cone after each iteration.
    #[test]
    fn figure_22_step_by_step() {
        let normals: Vec<V3<BigInt>> = [
            [1, 0, 0],
            [0, 0, 1],
            [0, 2, 1],
            [0, -2, 1],
            [0, 1, 1],
            [0, -1, 1],
            [0, 0, 1],
        ]
        .into_iter()
        .map(big)
        .collect();
        let s = solve(&normals);
        let paper = [
            "(HALFSPACE (1 0 0))",
            "(QUADRANT (1 0 0) (0 0 1))",
            "(POLYGONAL ((1 0 0) (0 0 1) (0 2 1)) ((0 1 0) (1 0 0) (0 -1 2)))",
            "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
            "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
            "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
            "(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))",
        ];
        assert_eq!(s.steps.len(), 7);
        for (i, (c, p)) in s.steps.iter().zip(paper).enumerate() {
            assert_eq!(c.paper_form(), p, "iteration {}", i + 1);
        }
        assert!(s.machine_integers);
        let r = s.cone.representations();
        assert_eq!(r.shape, Shape::Polygonal);
        assert_eq!(
            r.point,
            vec![big([0, 1, 2]), big([1, 0, 0]), big([0, -1, 2])]
        );
    }

    #[test]
    fn big_inputs_take_the_big_path_and_agree() {
        let scale = BigInt::from(1u64 << 50);
        let raw = [[3, 1, 0], [0, 1, 1], [-1, 2, 5], [1, -1, 1]];
        let small: Vec<V3<BigInt>> = raw.iter().map(|x| big(*x)).collect();
        // Coordinates near 2^52, not sharing a common factor.
        let large: Vec<V3<BigInt>> = raw
            .iter()
            .map(|x| x.map(|c| BigInt::from(c) * &scale + BigInt::from(c.signum())))
            .collect();
        let a = solve(&large);
        assert!(!a.machine_integers);
        let b = solve(&small);
        assert_eq!(a.cone.shape(), b.cone.shape());
        // The big path agrees with itself on i128-sized inputs.
        let c = solve_steps_in::<BigInt>(&small);
        assert_eq!(c.last().unwrap(), &b.cone);
    }

    #[test]
    fn rational_inputs_are_scaled_positively() {
        let q = |p: i64, d: i64| BigRational::new(p.into(), d.into());
        let v = primitive_rational(&[q(1, 2), q(-1, 3), q(0, 1)]);
        assert_eq!(v, big([3, -2, 0]));
        let z = primitive_rational(&[q(0, 1), q(0, 5), q(0, 1)]);
        assert_eq!(z, big([0, 0, 0]));
        assert_eq!(solve(&[z]).cone, Cone::Space);
    }
}
