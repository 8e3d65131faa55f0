//! Exact linear algebra on rows: rank, null space, determinants.
//!
//! Fraction-free: on an integer ring every step is Edmonds' integer-preserving
//! Gauss–Jordan pivot (Bareiss' division by the previous pivot, exact by
//! Sylvester's identity), so every entry stays a minor of the input and never a
//! fraction. On `f64` (the [`crate::exact::NaiveF64`] kernel) the same code is
//! textbook Gauss–Jordan with partial pivoting and the relative epsilon.
//!
//! Bit bounds (Hadamard): if every `k × k` minor of the input is below `2^h`, every
//! entry during elimination of a rank-`r` matrix is a minor of size at most `r`
//! and every product formed before a division is below `2^(2h+1)`. The exact
//! kernels pick the integer width from that bound ([`crate::exact::num`]).
//!
//! The kernel-generic entry points are [`rank`], [`null_space`] and [`det_sign`];
//! [`echelon`], [`det`] and [`det_chain`] are the number-type level.

pub use crate::exact::num::bounds::{det_bits_i64, echelon_bits};
use crate::exact::num::{Int, IntTask, Width, minor_bits, norms_sq};
use crate::exact::row_kernel::{RowKernel, RowNum, RowTask};
use crate::exact::{KernelError, RowSet, Sign};
use num_bigint::BigInt;
use num_rational::BigRational;

/// The reduced row echelon form of a matrix, fraction-free.
///
/// For an exact ring, `matrix = D · B⁻¹ · A` on the pivot rows, where `B` is the
/// pivot submatrix and `D > 0` up to sign its determinant: every pivot entry equals
/// `denominator`. For `f64` the pivot entries are 1 and `denominator` is 1.
#[derive(Clone, Debug, PartialEq)]
pub struct Echelon<N> {
    /// The reduced rows (the input rows, transformed; non-pivot rows are zero).
    pub matrix: Vec<Vec<N>>,
    /// `(row, column)` of each pivot, in the order they were chosen (columns increasing).
    pub pivots: Vec<(usize, usize)>,
    /// The common denominator `D` (the last pivot for rings, 1 for `f64`).
    pub denominator: N,
    /// Number of columns.
    pub columns: usize,
}

impl<N: RowNum> Echelon<N> {
    /// The rank.
    pub fn rank(&self) -> usize {
        self.pivots.len()
    }

    /// A basis of the null space `{x : A x = 0}`, one vector per non-pivot column,
    /// normalised (primitive for rings) with its first nonzero entry positive.
    ///
    /// For a non-pivot column `f` the vector has `x_f = D` and `x_c = −T_{r,f}` for each
    /// pivot `(r, c)`: entries are minors of the input of size at most the rank.
    pub fn null_space(&self) -> Vec<Vec<N>> {
        let mut is_pivot = vec![false; self.columns];
        for &(_, c) in &self.pivots {
            is_pivot[c] = true;
        }
        let mut basis = Vec::new();
        for f in (0..self.columns).filter(|&f| !is_pivot[f]) {
            let mut v = vec![N::zero(); self.columns];
            v[f] = self.denominator.clone();
            for &(r, c) in &self.pivots {
                v[c] = self.matrix[r][f].neg();
            }
            N::normalize(&mut v);
            if v.iter()
                .find(|x| !x.sign().is_zero())
                .is_some_and(|x| x.sign().is_negative())
            {
                v = v.iter().map(RowNum::neg).collect();
            }
            basis.push(v);
        }
        basis
    }
}

/// Fraction-free Gauss–Jordan elimination.
///
/// Arguments: the rows (each of length `columns`). Returns the [`Echelon`] form.
/// Complexity: `O(m · n · r)` ring operations for an `m × n` matrix of rank `r`;
/// on an exact ring every product is below `2^(2h+1)` when every minor is below `2^h`.
///
/// ```
/// use apart::exact::linalg::echelon;
/// let e = echelon(vec![vec![2i64, 4, 6], vec![1, 2, 3], vec![0, 1, 1]], 3);
/// assert_eq!(e.rank(), 2);
/// // the null space of the rows is spanned by (1, 1, -1)
/// assert_eq!(e.null_space(), vec![vec![1, 1, -1]]);
/// ```
pub fn echelon<N: RowNum>(mut matrix: Vec<Vec<N>>, columns: usize) -> Echelon<N> {
    let m = matrix.len();
    let mut d = N::one();
    let mut pivots = Vec::new();
    let mut used = vec![false; m];
    for s in 0..columns {
        let mut best: Option<usize> = None;
        for i in (0..m).filter(|&i| !used[i]) {
            if matrix[i][s].sign().is_zero() {
                continue;
            }
            if best.is_none_or(|b| N::better_pivot(&matrix[i][s], &matrix[b][s])) {
                best = Some(i);
            }
        }
        let Some(r) = best else { continue };
        let alpha: Vec<N> = (0..m).map(|i| matrix[i][s].clone()).collect();
        let pivot_row = matrix[r].clone();
        for (i, row) in matrix.iter_mut().enumerate() {
            if i == r {
                for x in row.iter_mut() {
                    *x = N::pivot_row(x, &alpha[r]);
                }
                continue;
            }
            for (x, xr) in row.iter_mut().zip(&pivot_row) {
                *x = N::pivot_update(x, xr, &alpha[i], &alpha[r], &d);
            }
            if !N::EXACT {
                // the pivot column is zero by construction; keep it exactly so
                row[s] = N::zero();
            }
        }
        d = N::pivot_denominator(&alpha[r]);
        used[r] = true;
        pivots.push((r, s));
        if pivots.len() == m {
            break;
        }
    }
    Echelon {
        matrix,
        pivots,
        denominator: d,
        columns,
    }
}

/// The determinant of a square integer matrix, by Bareiss' fraction-free elimination.
///
/// Arguments: `n × n` entries in row-major order. Returns the exact determinant.
/// Complexity: `O(n³)` ring operations; with every `(n−1)`-minor below `2^h` every product
/// is below `2^(2h+1)`, which must fit `I` (see [`det_chain`] for the width choice).
/// Singular matrices stop at the first zero column (fast).
///
/// ```
/// use apart::exact::linalg::det;
/// assert_eq!(det::<i128>(&[2, 1, 1, 3], 2), 5);
/// assert_eq!(det::<i64>(&[1, 2, 2, 4], 2), 0);
/// ```
pub fn det<I: Int>(entries: &[I], n: usize) -> I {
    let mut a = entries.to_vec();
    det_in_place(&mut a, n)
}

fn det_in_place<I: Int>(a: &mut [I], n: usize) -> I {
    let (swapped, last) = eliminate(a, n);
    if swapped { last.neg() } else { last }
}

/// The one determinant elimination, in place on `n × n` entries in row-major order: Bareiss'
/// fraction-free elimination on exact rings (pivot: the first nonzero entry of the column;
/// every entry stays a minor of the input, every division is exact by Sylvester's identity),
/// Gaussian elimination with partial pivoting on `f64` ([`RowNum::pivot_update`] is both).
///
/// Returns whether an odd number of row swaps was made and the last pivot: for a ring the
/// determinant is `±` the last pivot (zero when the matrix is singular); for `f64`, the sign
/// of the determinant is the product of the signs of the pivots, returned in place of it.
fn eliminate<N: RowNum>(a: &mut [N], n: usize) -> (bool, N) {
    debug_assert_eq!(a.len(), n * n);
    if n == 0 {
        return (false, N::one());
    }
    let mut swapped = false;
    let mut float_sign = Sign::Positive;
    let mut prev = N::one();
    for k in 0..n {
        // a ring takes the diagonal entry whenever it is nonzero (the common case: no
        // search), else the first nonzero entry below it; a float the largest of the column
        let diagonal = N::EXACT && !a[k * n + k].sign().is_zero();
        let mut best: Option<usize> = diagonal.then_some(k);
        if !diagonal {
            for i in k..n {
                if a[i * n + k].sign().is_zero() {
                    continue;
                }
                if best.is_none_or(|b| N::better_pivot(&a[i * n + k], &a[b * n + k])) {
                    best = Some(i);
                    if N::EXACT {
                        break;
                    }
                }
            }
        }
        let Some(p) = best else {
            return (false, N::zero());
        };
        if p != k {
            for j in 0..n {
                a.swap(k * n + j, p * n + j);
            }
            swapped = !swapped;
        }
        let akk = a[k * n + k].clone();
        if !N::EXACT {
            float_sign = float_sign * akk.sign();
        }
        for i in k + 1..n {
            let aik = a[i * n + k].clone();
            for j in k + 1..n {
                let v = N::pivot_update(&a[i * n + j], &a[k * n + j], &aik, &akk, &prev);
                a[i * n + j] = v;
            }
        }
        if N::EXACT {
            prev = akk;
        }
    }
    if N::EXACT {
        (swapped, a[n * n - 1].clone())
    } else {
        let s = if float_sign.is_negative() {
            N::one().neg()
        } else {
            N::one()
        };
        (swapped, s)
    }
}

struct DetTask<'a> {
    entries: &'a [i64],
    n: usize,
}

impl IntTask for DetTask<'_> {
    type Output = BigInt;
    fn run<I: Int>(self) -> BigInt {
        let mut a: Vec<I> = self.entries.iter().map(|&x| I::from_i64(x)).collect();
        det_in_place(&mut a, self.n).to_bigint()
    }
}

struct DetSignTask<'a> {
    entries: &'a [i64],
    n: usize,
}

impl IntTask for DetSignTask<'_> {
    type Output = Sign;
    fn run<I: Int>(self) -> Sign {
        let mut a: Vec<I> = self.entries.iter().map(|&x| I::from_i64(x)).collect();
        det_in_place(&mut a, self.n).sign()
    }
}

/// The width the widening chain picks for the determinant of these entries.
pub fn det_width(entries: &[i64], n: usize) -> Width {
    Width::for_bits(det_bits_i64(entries, n))
}

/// The exact determinant of an `n × n` matrix of `i64` entries through the widening chain:
/// `i64` / `i128` / 256-bit / `BigInt`, the narrowest that the Hadamard bound allows.
///
/// ```
/// use apart::exact::linalg::det_chain;
/// let big = 1i64 << 40;
/// // 2x2 determinant of 2^40-sized entries needs 81 bits: i128 is chosen
/// assert_eq!(det_chain(&[big, 1, 1, big], 2), num_bigint::BigInt::from((big as i128) * (big as i128) - 1));
/// ```
pub fn det_chain(entries: &[i64], n: usize) -> BigInt {
    det_width(entries, n).run(DetTask { entries, n })
}

/// The sign of the determinant through the widening chain (no big-integer allocation on
/// the fast path).
pub fn det_chain_sign(entries: &[i64], n: usize) -> Sign {
    det_width(entries, n).run(DetSignTask { entries, n })
}

struct RankTask {
    columns: usize,
}

impl RowTask for RankTask {
    type Output = usize;
    fn required_bits(&self, rows: &[Vec<BigInt>]) -> u64 {
        echelon_bits(rows, self.columns)
    }
    fn run<N: RowNum>(self, rows: Vec<Vec<N>>, _scales: &[BigRational]) -> usize {
        echelon(normalized(rows), self.columns).rank()
    }
}

fn normalized<N: RowNum>(mut rows: Vec<Vec<N>>) -> Vec<Vec<N>> {
    for r in &mut rows {
        N::normalize(r);
    }
    rows
}

struct NullSpaceTask {
    columns: usize,
}

impl RowTask for NullSpaceTask {
    type Output = (&'static str, Vec<Vec<BigRational>>);
    fn required_bits(&self, rows: &[Vec<BigInt>]) -> u64 {
        echelon_bits(rows, self.columns)
    }
    fn run<N: RowNum>(self, rows: Vec<Vec<N>>, _scales: &[BigRational]) -> Self::Output {
        let basis = echelon(normalized(rows), self.columns).null_space();
        (
            N::NAME,
            basis
                .iter()
                .map(|v| v.iter().map(RowNum::to_rational).collect())
                .collect(),
        )
    }
}

struct DetSignRowTask;

impl RowTask for DetSignRowTask {
    type Output = Sign;
    fn required_bits(&self, rows: &[Vec<BigInt>]) -> u64 {
        2 * minor_bits(&norms_sq(rows), rows.len().saturating_sub(1)).max(1) + 1
    }
    fn run<N: RowNum>(self, rows: Vec<Vec<N>>, _scales: &[BigRational]) -> Sign {
        det_sign_of(rows)
    }
}

/// The sign of the determinant of a square matrix on any [`RowNum`]: Bareiss on rings,
/// Gaussian elimination with partial pivoting (product of the pivots) on `f64`.
///
/// Rows may be scaled by positive factors beforehand (normalisation): the sign is unchanged.
pub fn det_sign_of<N: RowNum>(a: Vec<Vec<N>>) -> Sign {
    let n = a.len();
    let mut flat: Vec<N> = a.into_iter().flatten().collect();
    let (swapped, last) = eliminate(&mut flat, n);
    if swapped { -last.sign() } else { last.sign() }
}

/// The rank of a set of rows on kernel `K`.
///
/// Arguments: the rows. Returns their rank (0 for no rows).
/// Complexity: `O(m · d · r)` operations of the kernel's number type.
///
/// ```
/// use apart::exact::{Exact, RowSet, linalg};
/// let rows = RowSet::from_i64(3, &[vec![1, 2, 3], vec![2, 4, 6], vec![0, 0, 0]]).unwrap();
/// assert_eq!(linalg::rank::<Exact>(&rows).unwrap(), 1);
/// ```
pub fn rank<K: RowKernel>(rows: &RowSet) -> Result<usize, KernelError> {
    K::run_rows(
        rows,
        RankTask {
            columns: rows.dimension(),
        },
    )
}

/// A basis of the null space `{x ∈ R^d : a_i · x = 0 for all rows}` on kernel `K`.
///
/// Arguments: the rows. Returns `d − rank` vectors (integer vectors for the exact kernels
/// and [`crate::exact::RobustF64`], the values of the `f64`s for [`crate::exact::NaiveF64`]).
/// Complexity: as [`rank`].
///
/// ```
/// use apart::exact::{Exact, RowSet, linalg};
/// use num_rational::BigRational;
/// let rows = RowSet::from_i64(3, &[vec![1, 1, 0]]).unwrap();
/// let basis = linalg::null_space::<Exact>(&rows).unwrap();
/// assert_eq!(basis.len(), 2);
/// let int = |x: i64| BigRational::from_integer(x.into());
/// assert_eq!(basis[0], vec![int(1), int(-1), int(0)]);
/// ```
pub fn null_space<K: RowKernel>(rows: &RowSet) -> Result<Vec<Vec<BigRational>>, KernelError> {
    Ok(K::run_rows(
        rows,
        NullSpaceTask {
            columns: rows.dimension(),
        },
    )?
    .1)
}

/// The sign of the determinant of `d` rows in R^d on kernel `K`.
///
/// Arguments: exactly `d` rows. Returns the sign (rows are scaled by positive factors on
/// the way in, which keeps it). Complexity: `O(d³)`.
///
/// ```
/// use apart::exact::{Exact, RowSet, Sign, linalg};
/// let rows = RowSet::from_i64(2, &[vec![0, 1], vec![1, 0]]).unwrap();
/// assert_eq!(linalg::det_sign::<Exact>(&rows).unwrap(), Sign::Negative);
/// ```
pub fn det_sign<K: RowKernel>(rows: &RowSet) -> Result<Sign, KernelError> {
    if rows.len() != rows.dimension() {
        return Err(KernelError::NotSquare {
            kernel: K::NAME,
            dimension: rows.dimension(),
            rows: rows.len(),
        });
    }
    K::run_rows(rows, DetSignRowTask)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::num::I256;
    use crate::exact::{Exact, ExactBig, NaiveF64, RobustF64};

    #[allow(clippy::needless_range_loop)] // textbook form, the oracle
    fn rational_det(a: &[Vec<i64>]) -> BigRational {
        // textbook Gaussian elimination over the rationals: the oracle
        let n = a.len();
        let mut m: Vec<Vec<BigRational>> = a
            .iter()
            .map(|r| {
                r.iter()
                    .map(|&x| BigRational::from_integer(x.into()))
                    .collect()
            })
            .collect();
        let mut det = BigRational::from_integer(1.into());
        for k in 0..n {
            let Some(p) = (k..n).find(|&i| m[i][k] != BigRational::from_integer(0.into())) else {
                return BigRational::from_integer(0.into());
            };
            if p != k {
                m.swap(p, k);
                det = -det;
            }
            det *= &m[k][k];
            for i in k + 1..n {
                let f = &m[i][k] / &m[k][k];
                for j in k..n {
                    let v = &m[k][j] * &f;
                    m[i][j] -= v;
                }
            }
        }
        det
    }

    fn lcg(seed: &mut u64) -> i64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 33) % 11) as i64 - 5
    }

    #[test]
    fn bareiss_agrees_with_rational_elimination_on_every_width() {
        let mut seed = 7u64;
        for n in 1..=6 {
            for trial in 0..30 {
                let mut a: Vec<Vec<i64>> = (0..n)
                    .map(|_| (0..n).map(|_| lcg(&mut seed)).collect())
                    .collect();
                if trial % 3 == 0 && n > 1 {
                    // singular on purpose: a row is a combination of two others
                    let (r0, r1) = (a[0].clone(), a[1 % n].clone());
                    a[n - 1] = r0.iter().zip(&r1).map(|(x, y)| 2 * x - y).collect();
                }
                let want = rational_det(&a);
                let flat: Vec<i64> = a.iter().flatten().copied().collect();
                let got = BigRational::from_integer(det_chain(&flat, n));
                assert_eq!(got, want, "{a:?}");
                let i: Vec<i128> = flat.iter().map(|&x| x as i128).collect();
                assert_eq!(BigRational::from_integer(det::<i128>(&i, n).into()), want);
                let w: Vec<I256> = flat.iter().map(|&x| I256::from(x)).collect();
                assert_eq!(
                    BigRational::from_integer(det::<I256>(&w, n).to_bigint()),
                    want
                );
                let b: Vec<BigInt> = flat.iter().map(|&x| BigInt::from(x)).collect();
                assert_eq!(BigRational::from_integer(det::<BigInt>(&b, n)), want);
                let sign = Sign::of(&want);
                assert_eq!(det_chain_sign(&flat, n), sign);
                let rows = RowSet::from_i64(n, &a).unwrap();
                assert_eq!(det_sign::<Exact>(&rows).unwrap(), sign);
                assert_eq!(det_sign::<ExactBig>(&rows).unwrap(), sign);
                assert_eq!(det_sign::<RobustF64>(&rows).unwrap(), sign);
                assert_eq!(det_sign::<NaiveF64>(&rows).unwrap(), sign, "{a:?}");
            }
        }
    }

    #[test]
    fn the_chain_widens_with_the_entries() {
        let id = |x: i64| vec![x, 0, 0, 0, x, 0, 0, 0, x];
        assert_eq!(det_width(&id(3), 3), Width::I64);
        assert_eq!(det_width(&id(1 << 20), 3), Width::I128);
        assert_eq!(det_width(&id(1 << 40), 3), Width::I256);
        let big = 1i64 << 60;
        let m = vec![big, 1, 0, 1, big, 1, 0, 1, big];
        let want = rational_det(&[vec![big, 1, 0], vec![1, big, 1], vec![0, 1, big]]);
        assert_eq!(BigRational::from_integer(det_chain(&m, 3)), want);
        let m6: Vec<i64> = (0..36).map(|k| if k % 7 == 0 { big } else { k }).collect();
        assert_eq!(det_width(&m6, 6), Width::Big);
        let rows: Vec<Vec<i64>> = m6.chunks(6).map(|c| c.to_vec()).collect();
        assert_eq!(
            BigRational::from_integer(det_chain(&m6, 6)),
            rational_det(&rows)
        );
    }

    #[test]
    fn rank_and_null_space_on_degenerate_rows() {
        let rows = RowSet::from_i64(
            4,
            &[
                vec![1, 2, 0, -1],
                vec![-2, -4, 0, 2],
                vec![0, 0, 0, 0],
                vec![1, 0, 1, 0],
                vec![2, 2, 1, -1],
            ],
        )
        .unwrap();
        for r in [
            rank::<Exact>(&rows).unwrap(),
            rank::<ExactBig>(&rows).unwrap(),
            rank::<RobustF64>(&rows).unwrap(),
            rank::<NaiveF64>(&rows).unwrap(),
        ] {
            assert_eq!(r, 2);
        }
        let basis = null_space::<Exact>(&rows).unwrap();
        assert_eq!(basis.len(), 2);
        for v in &basis {
            for r in rows.rationals() {
                let dot: BigRational = r.iter().zip(v).map(|(a, b)| a * b).sum();
                assert_eq!(dot, BigRational::from_integer(0.into()));
            }
        }
        assert_eq!(
            rank::<Exact>(&RowSet::from_i64(3, &[]).unwrap()).unwrap(),
            0
        );
        assert_eq!(
            null_space::<Exact>(&RowSet::from_i64(2, &[]).unwrap())
                .unwrap()
                .len(),
            2
        );
    }
}
