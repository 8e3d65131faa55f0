//! The kernels in three dimensions: points, and directions on S².
//!
//! Points are `[Coord; 3]` of the kernel (grid integers or `f64`). Directions
//! and great-circle normals on S² are built by cross products and never
//! normalised; their type is the kernel's [`Kernel3::Dir`]:
//!
//! | kernel | `Dir` | predicates |
//! |---|---|---|
//! | [`Exact`] (every coordinate width) | [`IntVec3`], exact, not normalised (the key is the primitive vector), `f64` filter, then `i128`/`I256`, `BigInt` beyond | exact |
//! | [`RobustF64`] | `[f64; 3]`, constructions rounded | exact signs of the rounded values (expansion arithmetic; `robust::orient3d` for determinants) |
//! | [`NaiveF64`] | `[f64; 3]` | plain `f64`, relative epsilon [`NAIVE_EPS`] |
//!
//! Sign conventions: `orient3d(a, b, c, d)` is the sign of `det(b − a, c − a, d − a)`,
//! positive when `d` lies on the side `(b − a) × (c − a)` points to; `det3(a, b, c)` is
//! the sign of `a · (b × c)`.

use super::Sign;
use super::intvec::IntVec3;
use super::kernel::{ExactCoord, ExactOn, Kernel, NAIVE_EPS, NaiveF64, RobustF64};
use super::num::stats::{self, Predicate};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{FromPrimitive, Zero};
use std::fmt::Debug;
use std::hash::Hash;

/// The three-dimensional predicates and constructions of a kernel.
pub trait Kernel3: Kernel {
    /// A direction or a plane normal through the origin.
    type Dir: Clone + Debug + Send + Sync;
    /// An identity of directions: equal keys for equal directions (exactly, for the exact
    /// kernels and `RobustF64`; within tolerance, for `NaiveF64`).
    type DirKey: Clone + Debug + PartialEq + Eq + Hash + Ord + Send + Sync;

    /// Orientation of four points (see the module docs).
    fn orient3d(
        a: &[Self::Coord; 3],
        b: &[Self::Coord; 3],
        c: &[Self::Coord; 3],
        d: &[Self::Coord; 3],
    ) -> Sign;
    /// The vector `b − a` of two points as a direction.
    fn dir_between(a: &[Self::Coord; 3], b: &[Self::Coord; 3]) -> Self::Dir;
    /// `a × b`.
    fn cross3(a: &Self::Dir, b: &Self::Dir) -> Self::Dir;
    /// `a + b` (a direction strictly between `a` and `b` when they are neither equal nor opposite).
    fn add3(a: &Self::Dir, b: &Self::Dir) -> Self::Dir;
    /// `−a`.
    fn neg3(a: &Self::Dir) -> Self::Dir;
    /// Sign of `a · b`.
    fn dot3(a: &Self::Dir, b: &Self::Dir) -> Sign;
    /// Sign of `a · (b × c)`.
    fn det3(a: &Self::Dir, b: &Self::Dir, c: &Self::Dir) -> Sign;
    /// Whether `a` is the zero vector (for `NaiveF64`: within tolerance of its inputs' scale).
    fn is_zero3(a: &Self::Dir) -> bool;
    /// The identity of a direction.
    fn key3(a: &Self::Dir) -> Self::DirKey;
    /// The same direction in its smallest exact representation (the primitive integer
    /// vector, for the exact kernels; the direction itself otherwise): worth it for
    /// directions that are stored and used many times.
    fn reduce3(a: &Self::Dir) -> Self::Dir {
        a.clone()
    }
    /// Whether two directions have the same identity (`key3(a) == key3(b)`, which is what
    /// this does unless a kernel has a cheaper exact test).
    fn same_key3(a: &Self::Dir, b: &Self::Dir) -> bool {
        Self::key3(a) == Self::key3(b)
    }
    /// The direction as a primitive integer vector (exact value of the kernel's representation).
    fn ints3(a: &Self::Dir) -> [BigInt; 3];
    /// A direction given by integers (e.g. the axes).
    fn from_ints3(v: [i64; 3]) -> Self::Dir;
    /// A unit vector within `10^-14` (per component) of the direction, for spatial indexes
    /// (bounding boxes that only prune; every decision stays with the predicates). The zero
    /// vector gives zero.
    fn approx3(a: &Self::Dir) -> [f64; 3];

    /// Whether two nonzero directions are equal (parallel, same sense).
    fn same3(a: &Self::Dir, b: &Self::Dir) -> bool {
        Self::is_zero3(&Self::cross3(a, b)) && Self::dot3(a, b).is_positive()
    }
}

impl<C: ExactCoord> Kernel3 for ExactOn<C> {
    type Dir = IntVec3;
    type DirKey = IntVec3;

    fn orient3d(a: &[C; 3], b: &[C; 3], c: &[C; 3], d: &[C; 3]) -> Sign {
        stats::call(Predicate::Orient3);
        let s = |p: &[C; 3]| [p[0].sub(&a[0]), p[1].sub(&a[1]), p[2].sub(&a[2])];
        C::det3_sign(&s(b), &s(c), &s(d))
    }
    fn dir_between(a: &[C; 3], b: &[C; 3]) -> IntVec3 {
        C::direction([b[0].sub(&a[0]), b[1].sub(&a[1]), b[2].sub(&a[2])])
    }
    fn cross3(a: &IntVec3, b: &IntVec3) -> IntVec3 {
        a.cross(b)
    }
    fn add3(a: &IntVec3, b: &IntVec3) -> IntVec3 {
        a.add(b)
    }
    fn neg3(a: &IntVec3) -> IntVec3 {
        a.neg()
    }
    fn dot3(a: &IntVec3, b: &IntVec3) -> Sign {
        a.dot_sign(b)
    }
    fn det3(a: &IntVec3, b: &IntVec3, c: &IntVec3) -> Sign {
        IntVec3::det_sign(a, b, c)
    }
    fn is_zero3(a: &IntVec3) -> bool {
        a.is_zero()
    }
    fn key3(a: &IntVec3) -> IntVec3 {
        a.primitive()
    }
    fn reduce3(a: &IntVec3) -> IntVec3 {
        a.primitive()
    }
    fn same_key3(a: &IntVec3, b: &IntVec3) -> bool {
        a.same_direction(b)
    }
    fn ints3(a: &IntVec3) -> [BigInt; 3] {
        a.to_primitive_big()
    }
    fn from_ints3(v: [i64; 3]) -> IntVec3 {
        IntVec3::from_i128([v[0] as i128, v[1] as i128, v[2] as i128])
    }
    fn approx3(a: &IntVec3) -> [f64; 3] {
        unit(a.approx())
    }
    fn same3(a: &IntVec3, b: &IntVec3) -> bool {
        a.same_direction(b)
    }
}

/// Exact sign of a sum of `f64` products `Σ aᵢ·bᵢ` (error-free transformations: each
/// product split by FMA into value and error, the terms summed as a nonoverlapping expansion).
pub fn exact_dot_sign(a: &[f64], b: &[f64]) -> Sign {
    let mut terms: Vec<f64> = Vec::with_capacity(2 * a.len());
    for (x, y) in a.iter().zip(b) {
        let p = x * y;
        let e = x.mul_add(*y, -p);
        terms.push(p);
        terms.push(e);
    }
    expansion_sign(&terms)
}

/// Exact sign of a sum of finite `f64`s (grow-expansion with two-sum, Shewchuk 1997).
fn expansion_sign(terms: &[f64]) -> Sign {
    let mut e: Vec<f64> = Vec::with_capacity(terms.len());
    for &t in terms {
        let mut q = t;
        let mut next = Vec::with_capacity(e.len() + 1);
        for &c in &e {
            let s = q + c;
            let bv = s - q;
            let av = s - bv;
            let err = (q - av) + (c - bv);
            if err != 0.0 {
                next.push(err);
            }
            q = s;
        }
        if q != 0.0 {
            next.push(q);
        }
        e = next;
    }
    // the largest-magnitude component is last and carries the sign
    match e.last() {
        Some(&x) if x > 0.0 => Sign::Positive,
        Some(&x) if x < 0.0 => Sign::Negative,
        _ => Sign::Zero,
    }
}

fn f64_primitive(a: &[f64; 3]) -> [BigInt; 3] {
    let r = a.map(|x| BigRational::from_f64(x).unwrap_or_else(BigRational::zero));
    IntVec3::from_big(super::num::vec::integers(&r)).to_big()
}

fn f64_cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The constructions the two float kernels share: directions, cross products, sums and
/// negations in plain `f64` (rounded; only the predicates differ).
macro_rules! f64_constructions {
    () => {
        fn dir_between(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
            [b[0] - a[0], b[1] - a[1], b[2] - a[2]]
        }
        fn cross3(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
            f64_cross(a, b)
        }
        fn add3(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
            [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
        }
        fn neg3(a: &[f64; 3]) -> [f64; 3] {
            [-a[0], -a[1], -a[2]]
        }
    };
}

impl Kernel3 for RobustF64 {
    type Dir = [f64; 3];
    type DirKey = [BigInt; 3];

    fn orient3d(a: &[f64; 3], b: &[f64; 3], c: &[f64; 3], d: &[f64; 3]) -> Sign {
        let p = |v: &[f64; 3]| robust::Coord3D {
            x: v[0],
            y: v[1],
            z: v[2],
        };
        // robust::orient3d(a, b, c, d) = det(a − d, b − d, c − d) = −det(b − a, c − a, d − a)
        -Sign::of(&robust::orient3d(p(a), p(b), p(c), p(d)))
    }
    f64_constructions!();
    fn dot3(a: &[f64; 3], b: &[f64; 3]) -> Sign {
        exact_dot_sign(a, b)
    }
    fn det3(a: &[f64; 3], b: &[f64; 3], c: &[f64; 3]) -> Sign {
        let p = |v: &[f64; 3]| robust::Coord3D {
            x: v[0],
            y: v[1],
            z: v[2],
        };
        Sign::of(&robust::orient3d(p(a), p(b), p(c), p(&[0.0; 3])))
    }
    fn is_zero3(a: &[f64; 3]) -> bool {
        a.iter().all(|&x| x == 0.0)
    }
    fn key3(a: &[f64; 3]) -> [BigInt; 3] {
        f64_primitive(a)
    }
    fn ints3(a: &[f64; 3]) -> [BigInt; 3] {
        f64_primitive(a)
    }
    fn from_ints3(v: [i64; 3]) -> [f64; 3] {
        [v[0] as f64, v[1] as f64, v[2] as f64]
    }
    fn approx3(a: &[f64; 3]) -> [f64; 3] {
        unit(*a)
    }
    fn same3(a: &[f64; 3], b: &[f64; 3]) -> bool {
        // exact: parallel (every 2×2 minor zero) and same sense
        let m = |i: usize, j: usize| exact_dot_sign(&[a[i], -a[j]], &[b[j], b[i]]);
        m(0, 1).is_zero()
            && m(0, 2).is_zero()
            && m(1, 2).is_zero()
            && exact_dot_sign(a, b).is_positive()
    }
}

/// `a / |a|` (scaled first by its largest component, so that no square overflows).
fn unit(a: [f64; 3]) -> [f64; 3] {
    let m = norm_inf(&a);
    if m == 0.0 || !m.is_finite() {
        return [0.0; 3];
    }
    let b = a.map(|x| x / m);
    let n = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
    b.map(|x| x / n)
}

fn norm_inf(a: &[f64; 3]) -> f64 {
    a[0].abs().max(a[1].abs()).max(a[2].abs())
}

impl Kernel3 for NaiveF64 {
    type Dir = [f64; 3];
    type DirKey = [i64; 3];

    fn orient3d(a: &[f64; 3], b: &[f64; 3], c: &[f64; 3], d: &[f64; 3]) -> Sign {
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let w = [d[0] - a[0], d[1] - a[1], d[2] - a[2]];
        Self::det3(&u, &v, &w)
    }
    f64_constructions!();
    fn dot3(a: &[f64; 3], b: &[f64; 3]) -> Sign {
        let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        if d.abs() <= NAIVE_EPS * norm_inf(a) * norm_inf(b) {
            Sign::Zero
        } else {
            Sign::of(&d)
        }
    }
    fn det3(a: &[f64; 3], b: &[f64; 3], c: &[f64; 3]) -> Sign {
        let bc = f64_cross(b, c);
        let d = a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2];
        if d.abs() <= NAIVE_EPS * norm_inf(a) * norm_inf(b) * norm_inf(c) {
            Sign::Zero
        } else {
            Sign::of(&d)
        }
    }
    fn is_zero3(a: &[f64; 3]) -> bool {
        norm_inf(a) == 0.0
    }
    fn key3(a: &[f64; 3]) -> [i64; 3] {
        // the unit vector rounded to the tolerance
        let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        if n == 0.0 {
            return [0; 3];
        }
        let q = |x: f64| (x / n / NAIVE_EPS / 10.0).round() as i64;
        [q(a[0]), q(a[1]), q(a[2])]
    }
    fn ints3(a: &[f64; 3]) -> [BigInt; 3] {
        f64_primitive(a)
    }
    fn from_ints3(v: [i64; 3]) -> [f64; 3] {
        [v[0] as f64, v[1] as f64, v[2] as f64]
    }
    fn approx3(a: &[f64; 3]) -> [f64; 3] {
        unit(*a)
    }
    fn same3(a: &[f64; 3], b: &[f64; 3]) -> bool {
        let c = f64_cross(a, b);
        norm_inf(&c) <= NAIVE_EPS * norm_inf(a) * norm_inf(b) && Self::dot3(a, b).is_positive()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{Exact, ExactBig};

    #[test]
    fn conventions_agree_across_kernels() {
        let a = [0i64, 0, 0];
        let b = [1i64, 0, 0];
        let c = [0i64, 1, 0];
        let up = [0i64, 0, 1];
        assert_eq!(Exact::orient3d(&a, &b, &c, &up), Sign::Positive);
        let f = |v: [i64; 3]| [v[0] as f64, v[1] as f64, v[2] as f64];
        assert_eq!(
            RobustF64::orient3d(&f(a), &f(b), &f(c), &f(up)),
            Sign::Positive
        );
        assert_eq!(
            NaiveF64::orient3d(&f(a), &f(b), &f(c), &f(up)),
            Sign::Positive
        );
        let big = |v: [i64; 3]| [BigInt::from(v[0]), BigInt::from(v[1]), BigInt::from(v[2])];
        assert_eq!(
            ExactBig::orient3d(&big(a), &big(b), &big(c), &big(up)),
            Sign::Positive
        );
        let (x, y, z) = (
            Exact::from_ints3([1, 0, 0]),
            Exact::from_ints3([0, 1, 0]),
            Exact::from_ints3([0, 0, 1]),
        );
        assert_eq!(Exact::det3(&x, &y, &z), Sign::Positive);
        assert_eq!(
            RobustF64::det3(&[1.0, 0.0, 0.0], &[0.0, 1.0, 0.0], &[0.0, 0.0, 1.0]),
            Sign::Positive
        );
        assert_eq!(
            NaiveF64::det3(&[1.0, 0.0, 0.0], &[0.0, 1.0, 0.0], &[0.0, 0.0, 1.0]),
            Sign::Positive
        );
    }

    #[test]
    fn exact_float_dot() {
        // 0.1·0.1 + 0.2·0.2 − 0.05 is not zero for the doubles, though it is for the decimals
        let s = exact_dot_sign(&[0.1, 0.2, 1.0], &[0.1, 0.2, -0.05]);
        assert_ne!(s, Sign::Zero);
        assert_eq!(
            exact_dot_sign(&[1e300, 1.0, -1e300], &[1.0, 1.0, 1.0]),
            Sign::Positive
        );
        assert_eq!(exact_dot_sign(&[3.0, -1.5], &[1.0, 2.0]), Sign::Zero);
        assert!(RobustF64::same3(&[0.5, 0.25, 0.0], &[2.0, 1.0, 0.0]));
        assert!(!RobustF64::same3(&[0.5, 0.25, 0.0], &[-2.0, -1.0, 0.0]));
    }
}
