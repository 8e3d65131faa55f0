//! The kernels on rows of linear forms: [`RowKernel`], an extension of [`Kernel`].
//!
//! The linear algebra ([`crate::exact::linalg`]), the LP ([`crate::exact::lp`]) and the
//! hyperplane arrangements ([`crate::arrangement::hyperplane`]) are written once, generic
//! over a number type [`RowNum`], as a [`RowTask`]. A [`RowKernel`] decides which number
//! type a task runs on:
//!
//! | kernel | rows the task sees | number type |
//! |---|---|---|
//! | [`Exact`](crate::exact::Exact) | primitive integer rows | the narrowest of `i64` / `i128` / `I256` / `BigInt` whose width the task's proven bit bound fits ([`crate::exact::num`]) |
//! | [`ExactBig`](crate::exact::ExactBig) | primitive integer rows | `BigInt` always (the baseline without the fast path) |
//! | [`RobustF64`] | the input rounded to `f64`, then read back *exactly* as integer rows | as [`Exact`](crate::exact::Exact): exact on the rounded values, the analogue of adaptive predicates |
//! | [`NaiveF64`] | the input rounded to `f64`, each row divided by its largest entry | `f64`, a value is zero when `|x| ≤ NAIVE_EPS` (relative to the unit row scale) |
//!
//! Exact integer types run fraction-free (Bareiss / Edmonds pivoting, gcd
//! normalisation); `f64` runs the plain textbook algorithms with partial
//! pivoting. Both are expressed by the same [`RowNum`] operations, so the code
//! of every algorithm is shared and the comparison is fair.

use crate::exact::kernel::{ExactCoord, ExactOn};
use crate::exact::num::{Int, IntTask, Width};
use crate::exact::{Kernel, KernelError, NAIVE_EPS, NaiveF64, RobustF64, RowSet, Sign};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{FromPrimitive, Zero};
use std::cmp::Ordering;
use std::fmt::Debug;
use std::hash::Hasher;

/// The number type of a row algorithm: an exact integer ring or naive `f64`.
///
/// The operations are those of fraction-free elimination; for exact rings they
/// are exact (within the bound the kernel proved), for `f64` they are the
/// textbook floating-point versions.
pub trait RowNum: Clone + Debug + PartialEq + Send + Sync + 'static {
    /// Name of the type (`"i64"`, `"i128"`, `"i256"`, `"bigint"`, `"f64"`).
    const NAME: &'static str;
    /// Whether arithmetic is exact.
    const EXACT: bool;
    /// 0.
    fn zero() -> Self;
    /// 1.
    fn one() -> Self;
    /// `a + b`.
    fn add(&self, o: &Self) -> Self;
    /// `a − b`.
    fn sub(&self, o: &Self) -> Self;
    /// `a · b`.
    fn mul(&self, o: &Self) -> Self;
    /// `−a`.
    fn neg(&self) -> Self;
    /// `|a|`.
    fn abs(&self) -> Self;
    /// The sign (for `f64`: zero when `|a| ≤ NAIVE_EPS`).
    fn sign(&self) -> Sign;
    /// `a / b`: exact division (`b` divides `a`) for rings, float division for `f64`.
    fn div(&self, o: &Self) -> Self;
    /// Scales a row by a positive factor to its canonical size: primitive (gcd 1) for rings,
    /// largest magnitude 1 for `f64` (entries below the epsilon become 0). Returns `false`
    /// when the row is zero.
    fn normalize(row: &mut [Self]) -> bool;
    /// Whether `candidate` (nonzero) is a better pivot than `current`: smaller magnitude for
    /// rings (smaller products), larger magnitude for `f64` (partial pivoting).
    fn better_pivot(candidate: &Self, current: &Self) -> bool;
    /// Groups nonzero normalised rows into classes of parallel rows (positive or negative
    /// multiples of each other). See [`Classes`].
    fn group_parallel(rows: &[&[Self]]) -> Classes;
    /// One entry of a pivot step on the pivot `alpha_r` (row `r`), for a row whose entry in
    /// the pivot column is `alpha_i`, given the entry `x` and the pivot row's entry `x_r` of the
    /// same column: `(alpha_r·x − alpha_i·x_r) / d_prev` for rings (Bareiss / Edmonds, exact),
    /// `x − alpha_i·x_r / alpha_r` for `f64` (Gauss–Jordan).
    fn pivot_update(x: &Self, x_r: &Self, alpha_i: &Self, alpha_r: &Self, d_prev: &Self) -> Self;
    /// The pivot row's new entry: `x_r` for rings, `x_r / alpha_r` for `f64`.
    fn pivot_row(x_r: &Self, alpha_r: &Self) -> Self;
    /// The common denominator after the pivot: `alpha_r` for rings, 1 for `f64`.
    fn pivot_denominator(alpha_r: &Self) -> Self;
    /// Compares `b1 / a1` with `b2 / a2` for `a1, a2 > 0`.
    fn ratio_cmp(b1: &Self, a1: &Self, b2: &Self, a2: &Self) -> Ordering;
    /// The exact value (for output and checking only).
    fn to_rational(&self) -> BigRational;

    /// The dot product `a · b`.
    fn dot(a: &[Self], b: &[Self]) -> Self {
        let mut s = Self::zero();
        for (x, y) in a.iter().zip(b) {
            s = s.add(&x.mul(y));
        }
        s
    }
}

/// Classes of parallel rows, as computed by [`RowNum::group_parallel`].
///
/// Classes are numbered in the order of their smallest row (the class
/// representative `reps[c]`); `orientation[i]` is `Positive` when row `i` is a
/// positive multiple of its representative, `Negative` for a negative one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Classes {
    /// Class of each row.
    pub class: Vec<usize>,
    /// Orientation of each row relative to its class representative.
    pub orientation: Vec<Sign>,
    /// The representative (smallest row index) of each class, increasing.
    pub reps: Vec<usize>,
}

impl Classes {
    /// Classes from a leader per row (`leader[i] ≤ i`, `leader[leader[i]] = leader[i]`) and the
    /// orientation of each row relative to the canonical direction.
    pub(crate) fn from_leaders(leader: &[usize], canonical: &[Sign]) -> Classes {
        let n = leader.len();
        let mut class = vec![0; n];
        let mut orientation = vec![Sign::Zero; n];
        let mut reps = Vec::new();
        for i in 0..n {
            let l = leader[i];
            if l == i {
                class[i] = reps.len();
                reps.push(i);
            } else {
                class[i] = class[l];
            }
            orientation[i] = canonical[i] * canonical[l];
        }
        Classes {
            class,
            orientation,
            reps,
        }
    }

    /// Number of classes.
    pub fn len(&self) -> usize {
        self.reps.len()
    }

    /// Whether there are no classes (no rows).
    pub fn is_empty(&self) -> bool {
        self.reps.is_empty()
    }
}

/// A small fast hasher (the Fx hash of rustc) for grouping rows.
#[derive(Default)]
pub(crate) struct FxHasher {
    hash: u64,
}

impl FxHasher {
    #[inline]
    fn add(&mut self, w: u64) {
        self.hash = (self.hash.rotate_left(5) ^ w).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

impl Hasher for FxHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut buf = [0u8; 8];
            buf[..chunk.len()].copy_from_slice(chunk);
            self.add(u64::from_le_bytes(buf));
        }
    }
    #[inline]
    fn write_u8(&mut self, i: u8) {
        self.add(i as u64)
    }
    #[inline]
    fn write_u32(&mut self, i: u32) {
        self.add(i as u64)
    }
    #[inline]
    fn write_u64(&mut self, i: u64) {
        self.add(i)
    }
    #[inline]
    fn write_i64(&mut self, i: i64) {
        self.add(i as u64)
    }
    #[inline]
    fn write_u128(&mut self, i: u128) {
        self.add(i as u64);
        self.add((i >> 64) as u64);
    }
    #[inline]
    fn write_i128(&mut self, i: i128) {
        self.write_u128(i as u128)
    }
    #[inline]
    fn write_usize(&mut self, i: usize) {
        self.add(i as u64)
    }
    fn finish(&self) -> u64 {
        self.hash
    }
}

#[inline]
fn naive_sign(x: f64) -> Sign {
    if x.abs() <= NAIVE_EPS {
        Sign::Zero
    } else if x > 0.0 {
        Sign::Positive
    } else {
        Sign::Negative
    }
}

impl RowNum for f64 {
    const NAME: &'static str = "f64";
    const EXACT: bool = false;
    #[inline]
    fn zero() -> Self {
        0.0
    }
    #[inline]
    fn one() -> Self {
        1.0
    }
    #[inline]
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    #[inline]
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    #[inline]
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    #[inline]
    fn neg(&self) -> Self {
        -self
    }
    #[inline]
    fn abs(&self) -> Self {
        f64::abs(*self)
    }
    #[inline]
    fn sign(&self) -> Sign {
        naive_sign(*self)
    }
    #[inline]
    fn div(&self, o: &Self) -> Self {
        self / o
    }
    fn normalize(row: &mut [Self]) -> bool {
        let m = row.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if m <= NAIVE_EPS || !m.is_finite() {
            row.iter_mut().for_each(|x| *x = 0.0);
            return false;
        }
        for x in row.iter_mut() {
            *x /= m;
            if x.abs() <= NAIVE_EPS {
                *x = 0.0;
            }
        }
        true
    }
    #[inline]
    fn better_pivot(candidate: &Self, current: &Self) -> bool {
        candidate.abs() > current.abs()
    }
    fn group_parallel(rows: &[&[Self]]) -> Classes {
        let canon: Vec<(Sign, Vec<f64>)> = rows
            .iter()
            .map(|r| {
                let s = r
                    .iter()
                    .map(|x| naive_sign(*x))
                    .find(|s| !s.is_zero())
                    .unwrap_or(Sign::Zero);
                let c = r
                    .iter()
                    .map(|x| if s.is_negative() { -x } else { *x })
                    .collect();
                (s, c)
            })
            .collect();
        // sort by the first coordinate; a row joins the group of the first earlier row that
        // is within the epsilon in every coordinate (only rows whose first coordinate is
        // within the epsilon need to be looked at)
        let first = |i: usize| canon[i].1.first().copied().unwrap_or(0.0);
        let mut order: Vec<usize> = (0..rows.len()).collect();
        order.sort_by(|&a, &b| first(a).total_cmp(&first(b)).then(a.cmp(&b)));
        let close = |a: usize, b: usize| {
            canon[a]
                .1
                .iter()
                .zip(&canon[b].1)
                .all(|(x, y)| (x - y).abs() <= NAIVE_EPS)
        };
        // the leader of a group is its smallest row
        let mut leader: Vec<usize> = (0..rows.len()).collect();
        for (pos, &i) in order.iter().enumerate() {
            for &j in order[..pos].iter().rev() {
                if first(i) - first(j) > NAIVE_EPS {
                    break;
                }
                if close(i, j) {
                    let (a, b) = (leader[j], i);
                    if a < b {
                        leader[b] = a;
                    } else {
                        // i is smaller than the group's leader: it becomes the leader
                        let old = a;
                        for l in leader.iter_mut() {
                            if *l == old {
                                *l = b;
                            }
                        }
                        leader[b] = b;
                    }
                    break;
                }
            }
        }
        let signs: Vec<Sign> = canon.iter().map(|c| c.0).collect();
        Classes::from_leaders(&leader, &signs)
    }
    #[inline]
    fn pivot_update(x: &Self, x_r: &Self, alpha_i: &Self, alpha_r: &Self, _d: &Self) -> Self {
        x - alpha_i * x_r / alpha_r
    }
    #[inline]
    fn pivot_row(x_r: &Self, alpha_r: &Self) -> Self {
        x_r / alpha_r
    }
    #[inline]
    fn pivot_denominator(_alpha_r: &Self) -> Self {
        1.0
    }
    fn ratio_cmp(b1: &Self, a1: &Self, b2: &Self, a2: &Self) -> Ordering {
        let (r1, r2) = (b1 / a1, b2 / a2);
        if (r1 - r2).abs() <= NAIVE_EPS * 1f64.max(r1.abs()).max(r2.abs()) {
            Ordering::Equal
        } else {
            r1.total_cmp(&r2)
        }
    }
    fn to_rational(&self) -> BigRational {
        BigRational::from_f64(*self).unwrap_or_else(BigRational::zero)
    }
}

/// A row algorithm, written once for every number type.
pub trait RowTask {
    /// What the task returns (independent of the number type).
    type Output;
    /// A proven bound `b` (in bits) such that every intermediate value of the task on these
    /// primitive integer rows is below `2^b` in absolute value. The exact kernels pick the
    /// integer width from it.
    fn required_bits(&self, rows: &[Vec<BigInt>]) -> u64;
    /// Runs on rows of type `N`. `scales[i] > 0` is the factor with
    /// `rows[i] = scales[i] · (row i as the kernel sees it)` (see [`RowKernel::seen_rows`]);
    /// tasks whose answers are not invariant under positive row scaling (LP multipliers)
    /// use it to report answers about the seen rows.
    fn run<N: RowNum>(self, rows: Vec<Vec<N>>, scales: &[BigRational]) -> Self::Output;
}

/// A kernel that can run row algorithms: the extension of [`Kernel`] for linear algebra,
/// LPs and hyperplane arrangements.
pub trait RowKernel: Kernel {
    /// Runs `task` on this kernel's version of `rows` (see the module table).
    ///
    /// Errors: a float kernel cannot represent an entry (beyond the `f64` range of the kernel).
    fn run_rows<T: RowTask>(rows: &RowSet, task: T) -> Result<T::Output, KernelError>;

    /// The exact values of the rows this kernel computes with: the input for the exact
    /// kernels, the input rounded to `f64` for the float kernels. An answer of the kernel
    /// is exact (for the exact kernels and [`RobustF64`]) with respect to these rows.
    fn seen_rows(rows: &RowSet) -> Result<Vec<Vec<BigRational>>, KernelError>;
}

struct Adapter<'a, T> {
    task: T,
    rows: &'a [Vec<BigInt>],
    scales: &'a [BigRational],
}

impl<T: RowTask> IntTask for Adapter<'_, T> {
    type Output = T::Output;
    fn run<I: Int>(self) -> T::Output {
        let rows: Vec<Vec<I>> = self
            .rows
            .iter()
            .map(|r| {
                r.iter()
                    .map(|x| I::from_bigint(x).expect("the bound covers the input entries"))
                    .collect()
            })
            .collect();
        self.task.run::<I>(rows, self.scales)
    }
}

/// The width the exact kernels pick for `task` on primitive integer rows.
pub fn width_for<T: RowTask>(rows: &[Vec<BigInt>], task: &T) -> Width {
    let input = rows.iter().flatten().map(|x| x.bits()).max().unwrap_or(0);
    Width::for_bits(task.required_bits(rows).max(input + 1))
}

fn run_exact<T: RowTask>(rows: &[Vec<BigInt>], scales: &[BigRational], task: T) -> T::Output {
    width_for(rows, &task).run(Adapter { task, rows, scales })
}

fn rounded<K: Kernel<Coord = f64>>(rows: &RowSet) -> Result<Vec<Vec<f64>>, KernelError> {
    let zero = BigInt::from(0);
    rows.rationals()
        .iter()
        .enumerate()
        .map(|(i, r)| {
            r.iter()
                .enumerate()
                .map(|(j, x)| {
                    K::coord(&zero, x).map_err(|e| match e {
                        KernelError::BeyondF64 { kernel, value, .. } => KernelError::BeyondF64 {
                            kernel,
                            value,
                            entry: Some((i, j)),
                        },
                        other => other,
                    })
                })
                .collect()
        })
        .collect()
}

fn rationals_of(rows: &[Vec<f64>]) -> Vec<Vec<BigRational>> {
    rows.iter()
        .map(|r| r.iter().map(RowNum::to_rational).collect())
        .collect()
}

impl<C: ExactCoord> RowKernel for ExactOn<C> {
    fn run_rows<T: RowTask>(rows: &RowSet, task: T) -> Result<T::Output, KernelError> {
        let (ints, scales) = (rows.integers(), rows.scales());
        Ok(match C::ROW_WIDTH {
            None => run_exact(ints, scales, task),
            Some(width) => width.run(Adapter {
                task,
                rows: ints,
                scales,
            }),
        })
    }
    fn seen_rows(rows: &RowSet) -> Result<Vec<Vec<BigRational>>, KernelError> {
        Ok(rows.rationals().to_vec())
    }
}

impl RowKernel for RobustF64 {
    fn run_rows<T: RowTask>(rows: &RowSet, task: T) -> Result<T::Output, KernelError> {
        let seen = RowSet::new(rows.dimension(), Self::seen_rows(rows)?)
            .expect("rounding keeps the shape of the rows");
        Ok(run_exact(seen.integers(), seen.scales(), task))
    }
    fn seen_rows(rows: &RowSet) -> Result<Vec<Vec<BigRational>>, KernelError> {
        Ok(rationals_of(&rounded::<RobustF64>(rows)?))
    }
}

impl RowKernel for NaiveF64 {
    fn run_rows<T: RowTask>(rows: &RowSet, task: T) -> Result<T::Output, KernelError> {
        let mut f = rounded::<NaiveF64>(rows)?;
        let mut scales = Vec::with_capacity(f.len());
        for r in &mut f {
            let m = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            if m > 0.0 {
                r.iter_mut().for_each(|x| *x /= m);
                scales.push(BigRational::from_f64(m).map_or_else(BigRational::zero, |q| q.recip()));
            } else {
                scales.push(num_traits::One::one());
            }
        }
        Ok(task.run::<f64>(f, &scales))
    }
    fn seen_rows(rows: &RowSet) -> Result<Vec<Vec<BigRational>>, KernelError> {
        Ok(rationals_of(&rounded::<NaiveF64>(rows)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::Exact;
    use crate::exact::num::I256;

    fn grouping<N: RowNum>(rows: &[Vec<N>]) -> Classes {
        let refs: Vec<&[N]> = rows.iter().map(|r| r.as_slice()).collect();
        N::group_parallel(&refs)
    }

    fn check_grouping<N: RowNum>(conv: impl Fn(i64) -> N) {
        let raw = [
            vec![0, 2, -1],
            vec![1, 0, 0],
            vec![0, -2, 1],
            vec![-1, 0, 0],
            vec![0, 2, -1],
            vec![1, 1, 1],
        ];
        let rows: Vec<Vec<N>> = raw
            .iter()
            .map(|r| {
                let mut v: Vec<N> = r.iter().map(|&x| conv(x)).collect();
                assert!(N::normalize(&mut v));
                v
            })
            .collect();
        let c = grouping(&rows);
        assert_eq!(c.reps, vec![0, 1, 5], "{}", N::NAME);
        assert_eq!(c.class, vec![0, 1, 0, 1, 0, 2]);
        use Sign::*;
        assert_eq!(
            c.orientation,
            vec![Positive, Positive, Negative, Negative, Positive, Positive]
        );
    }

    #[test]
    fn parallel_classes_on_every_number_type() {
        check_grouping::<i64>(|x| x);
        check_grouping::<i128>(|x| x as i128);
        check_grouping::<I256>(I256::from);
        check_grouping::<BigInt>(BigInt::from);
        check_grouping::<f64>(|x| x as f64);
    }

    #[test]
    fn normalisation_is_a_positive_scaling() {
        let mut r = vec![-6i64, 9, 0, 3];
        assert!(RowNum::normalize(&mut r));
        assert_eq!(r, vec![-2, 3, 0, 1]);
        let mut z = vec![0i128, 0];
        assert!(!RowNum::normalize(&mut z));
        let mut f = vec![-4.0f64, 2.0, 1e-12];
        assert!(RowNum::normalize(&mut f));
        assert_eq!(f, vec![-1.0, 0.5, 0.0]);
    }

    #[test]
    fn kernels_see_the_rows_they_compute_with() {
        let rows = RowSet::new(
            2,
            vec![vec![
                crate::exact::parse_rational("0.1").unwrap(),
                BigRational::from_integer(3.into()),
            ]],
        )
        .unwrap();
        assert_eq!(Exact::seen_rows(&rows).unwrap(), rows.rationals());
        let r = RobustF64::seen_rows(&rows).unwrap();
        assert_ne!(r[0][0], rows.rational(0)[0]);
        assert_eq!(r[0][0], BigRational::from_f64(0.1).unwrap());
        let huge = RowSet::new(
            1,
            vec![vec![BigRational::from_integer(BigInt::from(10).pow(300))]],
        )
        .unwrap();
        let e = NaiveF64::seen_rows(&huge).unwrap_err();
        assert!(
            matches!(
                e,
                KernelError::BeyondF64 {
                    entry: Some((0, 0)),
                    ..
                }
            ),
            "{e}"
        );
    }
}
