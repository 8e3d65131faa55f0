//! Kernels: the number types and predicates the planners are generic over.
//!
//! A kernel is a zero-sized type parameter in the style of CGAL's
//! `Epick`/`Epeck`. The same planner code runs on every kernel; that is how we
//! compare exact planning with floating-point planning and count the wrong
//! answers the float kernels give on degenerate contacts.
//!
//! | kernel | coordinates | predicates | exact? |
//! |---|---|---|---|
//! | [`Exact`] | `i64` grid integers, `|X| < 2^60` (checked once per model) | `i128` products, no overflow possible | yes |
//! | [`ExactBig`] | `BigInt` grid integers (models beyond the `i64` bound) | big-integer products | yes |
//! | [`RobustF64`] | the input rounded to `f64` | Shewchuk's adaptive predicates (`robust` crate), exact on the rounded values | on its rounded input only |
//! | [`NaiveF64`] | the input rounded to `f64` | plain `f64` with an epsilon of `1e-9`, relative to the operands in the predicates (absolute on a single coordinate); directions ordered by `atan2` | no |
//!
//! The bound of [`Exact`]: grid coordinates `|X| < 2^60`, so a
//! Minkowski-difference vertex `q − p` is below `2^61`, an edge of a Minkowski
//! difference (a difference of two such vertices) below `2^62`, a sum of two
//! such vectors below `2^63` (fits `i64`), and a 2×2 determinant of two such
//! vectors below `2·2^124 = 2^125` (fits `i128`).
//! Epsilons exist only inside [`NaiveF64`].

use crate::exact::IntVec3;
use crate::exact::Sign;
use crate::exact::intvec::det3_sign_i64;
use crate::exact::num::bounds::EXACT_I64_BITS;
use crate::exact::num::stats::{self, Predicate};
use crate::exact::num::{Int, Width, vec};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{FromPrimitive, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::fmt::Debug;
use std::marker::PhantomData;

/// Largest magnitude accepted by the `f64` kernels (`2^500`): products of two
/// coordinates stay finite, so no planar predicate sees an infinity. The polyhedral
/// directions have higher degree (a great-circle normal is a product of four coordinates)
/// and can overflow beyond about `2^250`: the float kernels are baselines to compare
/// against, not meant for such inputs.
pub const F64_MAX_MAGNITUDE: f64 = 3.273390607896142e150;

/// Relative tolerance of [`NaiveF64`].
pub const NAIVE_EPS: f64 = 1e-9;

/// A kernel could not represent its input, or a kernel computation could not be answered.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum KernelError {
    /// A grid coordinate at or beyond `2^bits` in absolute value, for [`Exact`]'s `i64`
    /// coordinates.
    GridBeyondI64 {
        /// The grid coordinate.
        grid: BigInt,
        /// The bound's exponent ([`EXACT_I64_BITS`]).
        bits: u64,
    },
    /// A coordinate beyond the `f64` range of a float kernel ([`F64_MAX_MAGNITUDE`]).
    BeyondF64 {
        /// The kernel's name.
        kernel: &'static str,
        /// The coordinate.
        value: BigRational,
        /// Its position `(row, column)` when it is an entry of a row set.
        entry: Option<(usize, usize)>,
    },
    /// A determinant asked of a row set that is not square.
    NotSquare {
        /// The kernel's name.
        kernel: &'static str,
        /// The rows' dimension (the rows a determinant needs).
        dimension: usize,
        /// The rows given.
        rows: usize,
    },
    /// The null space of a ray's hyperplanes does not meet its sign vector (a float kernel's
    /// inconsistent answer; unreachable in exact arithmetic).
    RayOutsideSignVector {
        /// The kernel's name.
        kernel: &'static str,
    },
}

impl KernelError {
    /// The name of the kernel that could not answer.
    pub fn kernel(&self) -> &'static str {
        match self {
            KernelError::GridBeyondI64 { .. } => Exact::NAME,
            KernelError::BeyondF64 { kernel, .. }
            | KernelError::NotSquare { kernel, .. }
            | KernelError::RayOutsideSignVector { kernel } => kernel,
        }
    }
}

impl std::fmt::Display for KernelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "kernel {}: ", self.kernel())?;
        match self {
            KernelError::GridBeyondI64 { grid, bits } => {
                write!(
                    f,
                    "grid coordinate {grid} is beyond 2^{bits} (use ExactBig)"
                )
            }
            KernelError::BeyondF64 { value, entry, .. } => {
                if let Some((i, j)) = entry {
                    write!(f, "rows[{i}][{j}]: ")?;
                }
                write!(
                    f,
                    "coordinate {} is beyond the f64 range of this kernel",
                    short_number(value)
                )
            }
            KernelError::NotSquare {
                dimension, rows, ..
            } => write!(f, "a determinant needs {dimension} rows, got {rows}"),
            KernelError::RayOutsideSignVector { .. } => {
                f.write_str("the null space of a ray's hyperplanes does not meet its sign vector")
            }
        }
    }
}

impl std::error::Error for KernelError {}

/// The predicates and constructions the planners need, and no more.
///
/// Vectors are `[Coord; 2]`. Sign conventions:
/// - [`Kernel::cross_sign`]`(u, v)` is the sign of `u.x·v.y − u.y·v.x`: positive when `v` is
///   counter-clockwise of `u` (by less than π);
/// - [`Kernel::orient2d`]`(a, b, c)` is `cross_sign(b − a, c − a)`: positive for a left turn;
/// - [`Kernel::dot_sign`]`(u, v)` is the sign of `u·v`;
/// - [`Kernel::dir_cmp`] is a total order of the directions of nonzero vectors, counter-clockwise
///   (for the exact kernels: starting at +x inclusive).
pub trait Kernel: Copy + Default + Debug + Send + Sync + 'static {
    /// The coordinate type (the field type of constructions).
    type Coord: Clone + Debug + PartialEq + Send + Sync;
    /// The name used on the command line and in bench ids.
    const NAME: &'static str;
    /// Whether every predicate is exact on the model's coordinates.
    const EXACT: bool;

    /// The kernel coordinate of a model coordinate, given as its grid integer and its exact value.
    fn coord(grid: &BigInt, value: &BigRational) -> Result<Self::Coord, KernelError>;
    /// The exact value of a kernel coordinate, on the kernel's own scale (grid units for the
    /// exact kernels, the value of the `f64` for the float kernels).
    fn to_rational(c: &Self::Coord) -> BigRational;
    /// `a − b` (exact for the integer kernels within their bounds, rounded for floats).
    fn sub(a: &Self::Coord, b: &Self::Coord) -> Self::Coord;
    /// `a + b`.
    fn add(a: &Self::Coord, b: &Self::Coord) -> Self::Coord;
    /// `−a` (exact in every kernel).
    fn neg(a: &Self::Coord) -> Self::Coord;
    /// Sign of a coordinate.
    fn sign(a: &Self::Coord) -> Sign;
    /// Sign of the cross product `u × v`.
    fn cross_sign(u: &[Self::Coord; 2], v: &[Self::Coord; 2]) -> Sign;

    /// Orientation of the triangle `a, b, c`: positive when counter-clockwise.
    fn orient2d(a: &[Self::Coord; 2], b: &[Self::Coord; 2], c: &[Self::Coord; 2]) -> Sign {
        Self::cross_sign(&Self::sub2(b, a), &Self::sub2(c, a))
    }

    /// Sign of the dot product `u · v` (computed as `u × rot90(v)`, exact where the cross is).
    fn dot_sign(u: &[Self::Coord; 2], v: &[Self::Coord; 2]) -> Sign {
        Self::cross_sign(u, &[Self::neg(&v[1]), v[0].clone()])
    }

    /// Counter-clockwise polar order of directions starting at +x (inclusive), by half-plane
    /// and cross sign. Geometric constructions (Minkowski merges) use this order in every
    /// kernel; [`Kernel::dir_cmp`] is the order a kernel sorts critical directions by.
    fn polar_cmp(u: &[Self::Coord; 2], v: &[Self::Coord; 2]) -> Ordering {
        let hu = Self::upper_half(u);
        let hv = Self::upper_half(v);
        if hu != hv {
            return if hu {
                Ordering::Less
            } else {
                Ordering::Greater
            };
        }
        match Self::cross_sign(u, v) {
            Sign::Positive => Ordering::Less,
            Sign::Negative => Ordering::Greater,
            Sign::Zero => Ordering::Equal,
        }
    }

    /// Total counter-clockwise order of directions used to sort critical directions
    /// (the exact kernels: [`Kernel::polar_cmp`]; [`NaiveF64`]: by `atan2`).
    fn dir_cmp(u: &[Self::Coord; 2], v: &[Self::Coord; 2]) -> Ordering {
        Self::polar_cmp(u, v)
    }

    /// Sorts items by the direction each carries, in [`Kernel::dir_cmp`] order.
    /// [`NaiveF64`] computes each `atan2` once (what a float planner does); the others sort
    /// with the exact comparison.
    fn sort_by_direction<'a, T>(items: &mut [T], dir: impl Fn(&T) -> &'a [Self::Coord; 2])
    where
        Self::Coord: 'a,
    {
        items.sort_unstable_by(|a, b| Self::dir_cmp(dir(a), dir(b)));
    }

    /// Whether two nonzero vectors point in the same direction.
    fn dir_same(u: &[Self::Coord; 2], v: &[Self::Coord; 2]) -> bool {
        Self::polar_cmp(u, v) == Ordering::Equal
    }

    /// Whether two points are equal in this kernel.
    fn same_point(a: &[Self::Coord; 2], b: &[Self::Coord; 2]) -> bool {
        Self::is_zero2(&Self::sub2(a, b))
    }

    /// Compares two coordinates (`sign(a − b)`).
    fn cmp_coord(a: &Self::Coord, b: &Self::Coord) -> Ordering {
        Self::sign(&Self::sub(a, b)).to_ordering()
    }

    /// `true` for directions with angle in `[0, π)`.
    fn upper_half(u: &[Self::Coord; 2]) -> bool {
        match Self::sign(&u[1]) {
            Sign::Positive => true,
            Sign::Negative => false,
            Sign::Zero => Self::sign(&u[0]).is_positive(),
        }
    }

    /// `a − b` for vectors.
    fn sub2(a: &[Self::Coord; 2], b: &[Self::Coord; 2]) -> [Self::Coord; 2] {
        [Self::sub(&a[0], &b[0]), Self::sub(&a[1], &b[1])]
    }

    /// `a + b` for vectors.
    fn add2(a: &[Self::Coord; 2], b: &[Self::Coord; 2]) -> [Self::Coord; 2] {
        [Self::add(&a[0], &b[0]), Self::add(&a[1], &b[1])]
    }

    /// `−a` for vectors.
    fn neg2(a: &[Self::Coord; 2]) -> [Self::Coord; 2] {
        [Self::neg(&a[0]), Self::neg(&a[1])]
    }

    /// Whether a vector is exactly zero in this kernel.
    fn is_zero2(a: &[Self::Coord; 2]) -> bool {
        Self::sign(&a[0]).is_zero() && Self::sign(&a[1]).is_zero()
    }

    /// The direction of a nonzero vector as a primitive integer vector (exact).
    fn primitive_direction(u: &[Self::Coord; 2]) -> [BigInt; 2] {
        crate::exact::num::vec::primitive_rational(&[
            Self::to_rational(&u[0]),
            Self::to_rational(&u[1]),
        ])
    }
}

/// The exact kernel: grid integers of the number layer as coordinates, predicates on the
/// width of their products. One implementation for every coordinate width
/// ([`ExactCoord`]); which width runs a model is resolved by the kernel table
/// ([`KernelChoice::resolve`](crate::exact::KernelChoice::resolve)) from the model's bound:
/// [`Exact`] (`i64` grid coordinates below `2^`[`EXACT_I64_BITS`], `i128` predicates) or
/// [`ExactBig`] (`BigInt`: any grid, big-integer predicates).
pub struct ExactOn<C>(PhantomData<fn() -> C>);

/// The exact kernel on machine-integer coordinates: `i64` grid coordinates below
/// `2^`[`EXACT_I64_BITS`], `i128` predicates; rows on the narrowest width their proven bound
/// allows.
pub type Exact = ExactOn<i64>;

/// The exact kernel on big-integer coordinates: models of any size (the kernel table's
/// choice beyond [`EXACT_I64_BITS`]), and the baseline of the tests that compare both widths.
pub type ExactBig = ExactOn<BigInt>;

impl<C> Clone for ExactOn<C> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<C> Copy for ExactOn<C> {}
impl<C> Default for ExactOn<C> {
    fn default() -> Self {
        ExactOn(PhantomData)
    }
}
impl<C> PartialEq for ExactOn<C> {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}
impl<C> Eq for ExactOn<C> {}
impl<C: ExactCoord> Debug for ExactOn<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ExactOn<{}>", C::NAME)
    }
}

/// A coordinate width of the exact kernel: an [`Int`] of the number layer with the width
/// of its products and the grid bound it holds ([`crate::exact::num::bounds`]). Implemented
/// by `i64` (products in `i128`, grid below `2^`[`EXACT_I64_BITS`]) and `BigInt` (any grid).
pub trait ExactCoord: Int {
    /// The width of a product of two coordinates (the planar predicates' width).
    type Product: Int;
    /// Grid coordinates must have at most this many bits (`u64::MAX`: any).
    const GRID_BITS: u64;
    /// The width rows run on: `None` for the narrowest one the task's proven bound allows,
    /// `Some` for a fixed one (`BigInt`: the baseline without the fast path).
    const ROW_WIDTH: Option<Width>;
    /// `self · o` in the product width.
    fn product(&self, o: &Self) -> Self::Product;
    /// The sign of `det(a, b, c)` of differences of two grid points.
    fn det3_sign(a: &[Self; 3], b: &[Self; 3], c: &[Self; 3]) -> Sign;
    /// The primitive direction of a difference of two grid points.
    fn direction(v: [Self; 3]) -> IntVec3;
}

impl ExactCoord for i64 {
    type Product = i128;
    const GRID_BITS: u64 = EXACT_I64_BITS;
    const ROW_WIDTH: Option<Width> = None;
    #[inline]
    fn product(&self, o: &i64) -> i128 {
        *self as i128 * *o as i128
    }
    #[inline]
    fn det3_sign(a: &[i64; 3], b: &[i64; 3], c: &[i64; 3]) -> Sign {
        // grid coordinates below 2^60: the differences are below 2^61
        det3_sign_i64(Predicate::Orient3, a, b, c)
    }
    #[inline]
    fn direction(v: [i64; 3]) -> IntVec3 {
        IntVec3::from_i128(v.map(|x| x as i128))
    }
}

impl ExactCoord for BigInt {
    type Product = BigInt;
    const GRID_BITS: u64 = u64::MAX;
    const ROW_WIDTH: Option<Width> = Some(Width::Big);
    fn product(&self, o: &BigInt) -> BigInt {
        self * o
    }
    fn det3_sign(a: &[BigInt; 3], b: &[BigInt; 3], c: &[BigInt; 3]) -> Sign {
        stats::big(Predicate::Orient3);
        vec::triple_sign(a, b, c)
    }
    fn direction(v: [BigInt; 3]) -> IntVec3 {
        IntVec3::from_big(v)
    }
}

/// `f64` coordinates with Shewchuk's adaptive predicates (the `robust` crate).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RobustF64;

/// Plain `f64` with a relative epsilon: the baseline of typical planners.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NaiveF64;

impl<C: ExactCoord> Kernel for ExactOn<C> {
    type Coord = C;
    const NAME: &'static str = "exact";
    const EXACT: bool = true;

    fn coord(grid: &BigInt, _value: &BigRational) -> Result<C, KernelError> {
        match C::from_bigint(grid) {
            Some(v) if grid.bits() <= C::GRID_BITS => Ok(v),
            _ => Err(KernelError::GridBeyondI64 {
                grid: grid.clone(),
                bits: EXACT_I64_BITS,
            }),
        }
    }
    fn to_rational(c: &C) -> BigRational {
        BigRational::from_integer(c.to_bigint())
    }
    #[inline]
    fn sub(a: &C, b: &C) -> C {
        a.sub(b)
    }
    #[inline]
    fn add(a: &C, b: &C) -> C {
        a.add(b)
    }
    #[inline]
    fn neg(a: &C) -> C {
        a.neg()
    }
    #[inline]
    fn sign(a: &C) -> Sign {
        a.sign()
    }
    #[inline]
    fn cross_sign(u: &[C; 2], v: &[C; 2]) -> Sign {
        // i64: every vector the planners pass is below 2^62 (grid points, Minkowski
        // vertices and edges): products below 2^124
        Sign::from_ordering(u[0].product(&v[1]).cmp(&u[1].product(&v[0])))
    }
    #[inline]
    fn dot_sign(u: &[C; 2], v: &[C; 2]) -> Sign {
        use crate::exact::row_kernel::RowNum;
        RowNum::add(&u[0].product(&v[0]), &u[1].product(&v[1])).sign()
    }
}

fn f64_coord(kernel: &'static str, value: &BigRational) -> Result<f64, KernelError> {
    let v = value.to_f64().unwrap_or(f64::NAN);
    if v.is_finite() && v.abs() <= F64_MAX_MAGNITUDE {
        Ok(v)
    } else {
        Err(KernelError::BeyondF64 {
            kernel,
            value: value.clone(),
            entry: None,
        })
    }
}

/// A number for an error message: in full up to 40 characters, otherwise its sign and
/// approximate size (`about 10^4000`).
fn short_number(value: &BigRational) -> String {
    let text = value.to_string();
    if text.len() <= 40 {
        return text;
    }
    let digits = |x: &BigInt| x.magnitude().to_string().len() as i64;
    let e = digits(value.numer()) - digits(value.denom());
    let sign = if value.is_negative() { "-" } else { "" };
    format!("{sign}about 10^{e}")
}

fn f64_to_rational(c: f64) -> BigRational {
    BigRational::from_f64(c).unwrap_or_else(BigRational::zero)
}

/// The coordinate methods the two float kernels share: `f64` coordinates, the exact value
/// rounded to the nearest double ([`f64_coord`]), and plain `f64` arithmetic.
macro_rules! f64_coordinates {
    () => {
        fn coord(_grid: &BigInt, value: &BigRational) -> Result<f64, KernelError> {
            f64_coord(Self::NAME, value)
        }
        fn to_rational(c: &f64) -> BigRational {
            f64_to_rational(*c)
        }
        #[inline]
        fn sub(a: &f64, b: &f64) -> f64 {
            a - b
        }
        #[inline]
        fn add(a: &f64, b: &f64) -> f64 {
            a + b
        }
        #[inline]
        fn neg(a: &f64) -> f64 {
            -a
        }
    };
}

impl Kernel for RobustF64 {
    type Coord = f64;
    const NAME: &'static str = "robust";
    const EXACT: bool = false;

    f64_coordinates!();
    #[inline]
    fn sign(a: &f64) -> Sign {
        Sign::of(a)
    }
    #[inline]
    fn cross_sign(u: &[f64; 2], v: &[f64; 2]) -> Sign {
        let o = robust::Coord { x: 0.0, y: 0.0 };
        Sign::of(&robust::orient2d(
            o,
            robust::Coord { x: u[0], y: u[1] },
            robust::Coord { x: v[0], y: v[1] },
        ))
    }
    #[inline]
    fn orient2d(a: &[f64; 2], b: &[f64; 2], c: &[f64; 2]) -> Sign {
        Sign::of(&robust::orient2d(
            robust::Coord { x: a[0], y: a[1] },
            robust::Coord { x: b[0], y: b[1] },
            robust::Coord { x: c[0], y: c[1] },
        ))
    }
}

impl NaiveF64 {
    #[inline]
    fn angle(u: &[f64; 2]) -> f64 {
        u[1].atan2(u[0])
    }
}

impl Kernel for NaiveF64 {
    type Coord = f64;
    const NAME: &'static str = "naive";
    const EXACT: bool = false;

    f64_coordinates!();
    #[inline]
    fn sign(a: &f64) -> Sign {
        if a.abs() <= NAIVE_EPS {
            Sign::Zero
        } else {
            Sign::of(a)
        }
    }
    #[inline]
    fn cross_sign(u: &[f64; 2], v: &[f64; 2]) -> Sign {
        let det = u[0] * v[1] - u[1] * v[0];
        let scale = u[0].abs().max(u[1].abs()) * v[0].abs().max(v[1].abs());
        if det.abs() <= NAIVE_EPS * scale {
            Sign::Zero
        } else {
            Sign::of(&det)
        }
    }
    #[inline]
    fn dot_sign(u: &[f64; 2], v: &[f64; 2]) -> Sign {
        let dot = u[0] * v[0] + u[1] * v[1];
        let scale = u[0].abs().max(u[1].abs()) * v[0].abs().max(v[1].abs());
        if dot.abs() <= NAIVE_EPS * scale {
            Sign::Zero
        } else {
            Sign::of(&dot)
        }
    }
    /// Orders directions by `atan2` (what typical planners do).
    #[inline]
    fn dir_cmp(u: &[f64; 2], v: &[f64; 2]) -> Ordering {
        Self::angle(u).total_cmp(&Self::angle(v))
    }
    fn sort_by_direction<'a, T>(items: &mut [T], dir: impl Fn(&T) -> &'a [f64; 2]) {
        // the angle as a key in f64's total order
        items.sort_by_cached_key(|t| {
            let bits = Self::angle(dir(t)).to_bits() as i64;
            bits ^ (((bits >> 63) as u64) >> 1) as i64
        });
    }
    /// Two directions are the same when their angles differ by at most the epsilon.
    #[inline]
    fn dir_same(u: &[f64; 2], v: &[f64; 2]) -> bool {
        let d = (Self::angle(u) - Self::angle(v)).abs();
        d <= NAIVE_EPS || d >= 2.0 * std::f64::consts::PI - NAIVE_EPS
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn order_check<K: Kernel>(dirs: &[[K::Coord; 2]]) {
        for (i, a) in dirs.iter().enumerate() {
            for (j, b) in dirs.iter().enumerate() {
                assert_eq!(K::dir_cmp(a, b), i.cmp(&j), "{} {a:?} {b:?}", K::NAME);
            }
        }
    }

    #[test]
    fn ccw_order_from_plus_x() {
        let d = [
            [1, 0],
            [5, 1],
            [1, 1],
            [0, 3],
            [-1, 1],
            [-1, 0],
            [-2, -1],
            [0, -1],
            [3, -1],
        ];
        order_check::<Exact>(&d);
        let db: Vec<[BigInt; 2]> = d.iter().map(|v| [v[0].into(), v[1].into()]).collect();
        order_check::<ExactBig>(&db);
        let df: Vec<[f64; 2]> = d.iter().map(|v| [v[0] as f64, v[1] as f64]).collect();
        order_check::<RobustF64>(&df);
        assert!(Exact::dir_same(&[2, 4], &[1, 2]));
        assert!(!Exact::dir_same(&[2, 4], &[-1, -2]));
    }

    #[test]
    fn exact_at_the_bound() {
        let m = (1i64 << 62) - 1; // beyond the largest vector the planners build
        assert_eq!(
            Exact::cross_sign(&[m, m - 1], &[m - 1, m - 2]),
            Sign::Negative
        );
        let big = |v: i64| BigInt::from(v);
        assert_eq!(
            ExactBig::cross_sign(&[big(m), big(m - 1)], &[big(m - 1), big(m - 2)]),
            Sign::Negative
        );
        // f64 cannot see it: both products round to the same value
        let f = m as f64;
        assert_eq!(
            NaiveF64::cross_sign(&[f, f - 1.0], &[f - 1.0, f - 2.0]),
            Sign::Zero
        );
        assert!(Exact::coord(&BigInt::from(1i64 << 60), &BigRational::zero()).is_err());
        assert!(Exact::coord(&BigInt::from((1i64 << 60) - 1), &BigRational::zero()).is_ok());
    }

    #[test]
    fn robust_is_exact_on_its_inputs_naive_is_not() {
        // three collinear points with coordinates not representable in binary
        let a = [0.1f64, 0.1];
        let b = [0.2f64, 0.2];
        let c = [0.30000000000000004f64, 0.30000000000000004];
        let exact = RobustF64::orient2d(&a, &b, &c);
        let naive = NaiveF64::orient2d(&a, &b, &c);
        assert_eq!(naive, Sign::Zero);
        // robust reports the true sign of the rounded values (here zero too, since they are exactly collinear)
        assert_eq!(exact, Sign::Zero);
        let c2 = [0.3f64, 0.30000000000000004];
        assert_eq!(NaiveF64::orient2d(&a, &b, &c2), Sign::Zero);
        assert_eq!(RobustF64::orient2d(&a, &b, &c2), Sign::Positive);
    }

    #[test]
    fn primitive_directions() {
        assert_eq!(
            Exact::primitive_direction(&[6, -4]),
            [BigInt::from(3), BigInt::from(-2)]
        );
        assert_eq!(
            RobustF64::primitive_direction(&[0.5, 0.25]),
            [BigInt::from(2), BigInt::from(1)]
        );
        assert_eq!(
            Exact::primitive_direction(&[0, -7]),
            [BigInt::from(0), BigInt::from(-1)]
        );
    }

    #[test]
    fn f64_range() {
        let huge = BigRational::from_integer(BigInt::from(10).pow(200));
        assert!(RobustF64::coord(&BigInt::zero(), &huge).is_err());
        assert!(NaiveF64::coord(&BigInt::zero(), &BigRational::new(1.into(), 3.into())).is_ok());
    }
}
