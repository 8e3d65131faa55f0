//! The twist frame of the float kernels: twists about a centre of the model, with lengths in
//! units of its size.
//!
//! A row `[a, b]` of a contact model constrains the twist `(v, ω)` about the origin by
//! `a·v + b·ω`; for a point contact `b = p × a`, so a model far from the origin (or very
//! large, or very small) has moment parts `b` that dwarf (or vanish beside) their force parts
//! `a`. Exactly that is harmless; rounded to `f64`, the force parts drown in the rounding
//! error of the moments (`RobustF64` then sees contacts displaced by the rounding error, and
//! `NaiveF64`'s epsilon zeroes the force parts, so every subassembly looks free and the search
//! lists exponentially many wrong splits; the 40-part engine translated by `10¹⁰/3` took
//! 17–28 s on `naive`, exact 0.5 s). A model `10⁴⁰⁰` out is beyond the `f64` range
//! altogether, though its shape is not. A float planner computes in a frame adapted to the model: the
//! twist `(u, ω')` about a centre `c`, with `ω' = L·ω` for a length unit `L`, i.e.
//!
//! > `u = v + ω × c`, `ω' = L·ω`, and the row `[a, b]` becomes `[a, (b − c × a) / L]`
//!
//! (in the plane `ω × c = ω·(−c_y, c_x)` and `c × a = c_x a_y − c_y a_x`). The change is
//! linear and exact (`row' · y = row · x`), so every sign, and so every answer, is the same
//! in exact arithmetic; only what rounding does to the rows changes. [`Frame::fit`] picks `c`
//! as the point nearest, in exact least squares, to the lines of action of the point-plane
//! rows (through the contact point, along the normal) and to the axes of the suggested
//! motions (cylinders, threads) — weighted so that translating or scaling the model
//! translates or scales `c` exactly — rounded to a dyadic grid of `L / 256`, and
//! `L` the power of two at least the largest distance from `c` to those lines. Both are dyadic, so the rows of an
//! integer model stay exactly representable in `f64` (a float kernel still sees them
//! exactly); translating a model moves `c` along, up to the grid, and scaling it by a power
//! of two scales `c` and `L` alike: the float kernels see a model within `L / 512` of its
//! centre at its own scale, wherever it was placed and however large it is.
//! [`Frame::rows_of`] also re-derives the rows of cylinders and threads in the frame (a basis
//! chosen in the model's coordinates is badly scaled in the frame when the model is far out).
//!
//! The exact kernels use the identity frame (their rows and answers are untouched).
//!
//! Complexity: [`Frame::fit`] is `O(rows)` big-integer products (the normal equations, the
//! distances) and one `3 × 3` exact elimination; [`Frame::row`] and the twist maps are `O(d)`
//! exact operations.

use crate::contact::ContactRows;
use crate::contact::model::primitive_ints;
use crate::exact::linalg::null_space;
use crate::exact::num::vec::{content, cross_rational};
use crate::exact::{Exact, RowSet};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

/// The grid of the centre: `L / 2^GRID_BITS`.
const GRID_BITS: i64 = 8;

/// A frame of twist coordinates: centre `c` and length unit `L`, a power of two (module docs).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Frame {
    /// Twist dimension: 3 (plane) or 6 (space).
    td: usize,
    /// The centre, 2 or 3 dyadic coordinates.
    centre: Vec<BigRational>,
    /// `L` as an exact rational (a power of two).
    unit: BigRational,
    identity: bool,
}

fn pow2(e: i64) -> BigRational {
    let p = BigInt::one() << e.unsigned_abs();
    if e >= 0 {
        BigRational::from_integer(p)
    } else {
        BigRational::new(BigInt::one(), p)
    }
}

/// `c × a`: a scalar in the plane (`k = 2`), a vector in space.
fn cross_ca(c: &[BigRational], a: &[BigRational]) -> Vec<BigRational> {
    if c.len() == 2 {
        vec![&c[0] * &a[1] - &c[1] * &a[0]]
    } else {
        cross_rational(c, a).to_vec()
    }
}

/// `ω × c` (in the plane `ω` is a scalar: `ω·(−c_y, c_x)`).
fn cross_wc(w: &[BigRational], c: &[BigRational]) -> Vec<BigRational> {
    if c.len() == 2 {
        vec![-(&w[0] * &c[1]), &w[0] * &c[0]]
    } else {
        cross_rational(w, c).to_vec()
    }
}

impl Frame {
    /// The identity frame (centre 0, unit 1) of twists of dimension `td`.
    pub fn identity(td: usize) -> Frame {
        let k = if td == 3 { 2 } else { 3 };
        Frame {
            td,
            centre: vec![BigRational::zero(); k],
            unit: BigRational::one(),
            identity: true,
        }
    }

    /// Whether this is the identity frame.
    #[cfg(test)]
    pub fn is_identity(&self) -> bool {
        self.identity
    }

    /// The frame adapted to a contact model's rows (module docs).
    ///
    /// The lines it is fitted to: the line of action of every point-plane row (through the
    /// contact point, along the normal), and the axis of every suggested motion (the rows of
    /// cylinders and threads are a basis of the twists they forbid, whose lines of action
    /// can lie anywhere; their axes are where they are).
    ///
    /// Complexity: `O(rows)` big-integer products.
    pub fn fit(rows: &ContactRows) -> Frame {
        let td = rows.twist_dimension();
        let mut skip = vec![false; rows.constraints.len()];
        for s in &rows.suggestions {
            skip[s.contact] = true;
        }
        let mut lines: Vec<Vec<BigInt>> = rows
            .rows
            .integers()
            .iter()
            .zip(&rows.row_contact)
            .filter(|(_, c)| !skip[**c])
            .map(|(r, _)| r.clone())
            .collect();
        let zero = BigInt::zero;
        for s in &rows.suggestions {
            let t = &s.twist;
            if td == 6 && t[3..].iter().any(|x| !x.is_zero()) {
                // the axis of (v, ω): direction ω, moment v
                lines.push(t[3..].iter().chain(&t[..3]).cloned().collect());
            } else if td == 3 && !t[2].is_zero() {
                // the centre q of a rotation (ω·q_y, −ω·q_x, ω): two lines through it
                lines.push(vec![t[2].clone(), zero(), -&t[0]]);
                lines.push(vec![zero(), t[2].clone(), -&t[1]]);
            }
        }
        Frame::fit_lines(td, &lines)
    }

    /// The frame fitted to lines `[a, b]` of twist dimension `td` (3 or 6; any other
    /// dimension, or no line with `a ≠ 0`, gives the identity): `b = p × a` for a point `p` of
    /// the line (in space, plus a multiple of `a`, which is ignored).
    fn fit_lines(td: usize, lines: &[Vec<BigInt>]) -> Frame {
        let mut frame = Frame::identity(td);
        if td != 3 && td != 6 {
            return frame;
        }
        let k = if td == 3 { 2 } else { 3 };
        let Some(mut centre) = exact_centre(lines, k) else {
            return frame;
        };
        // L = 2^l ≥ the largest distance, the centre on the grid L / 2^GRID_BITS
        let l = largest_distance_log2(lines, k, &centre).unwrap_or(0);
        let grid = pow2(l - GRID_BITS);
        for c in centre.iter_mut() {
            let steps = (&*c / &grid + BigRational::new(BigInt::one(), BigInt::from(2))).floor();
            *c = steps * &grid;
        }
        frame.unit = pow2(l);
        frame.identity = l == 0 && centre.iter().all(Zero::is_zero);
        frame.centre = centre;
        frame
    }

    /// The row `[a, b]` in this frame: `[a, (b − c × a) / L]`.
    pub fn row(&self, r: &[BigRational]) -> Vec<BigRational> {
        if self.identity {
            return r.to_vec();
        }
        let k = self.centre.len();
        let ca = cross_ca(&self.centre, &r[..k]);
        let mut out = r[..k].to_vec();
        out.extend(r[k..].iter().zip(&ca).map(|(b, x)| (b - x) / &self.unit));
        out
    }

    /// Every row of `rows` in this frame (the rows as given for the identity). The rows of a
    /// cylinder or thread are a basis of the twists it forbids, chosen by the contact layer in
    /// the model's coordinates: far from the origin its lines of action lie far outside the
    /// model, and in this frame its force parts would vanish beside its moments. They are
    /// re-derived here (the null space of the null space of the framed rows, made
    /// primitive): the same constraint exactly, with a basis that is well scaled in the frame.
    ///
    /// Complexity: `O(rows · d)` exact operations, and two `d × d` eliminations per cylinder
    /// or thread.
    pub fn rows_of(&self, rows: &ContactRows) -> Vec<Vec<BigRational>> {
        let mut out: Vec<Vec<BigRational>> =
            rows.rows.rationals().iter().map(|r| self.row(r)).collect();
        if self.identity {
            return out;
        }
        let td = self.td;
        for s in &rows.suggestions {
            let Some(c) = rows.constraints.iter().find(|c| c.contact == s.contact) else {
                continue;
            };
            // one alternative of rows in pairs (r, −r): every row vanishes
            let [alt] = c.alternatives.as_slice() else {
                continue;
            };
            if alt.len() % 2 != 0
                || alt
                    .chunks(2)
                    .any(|p| out[p[1]].iter().zip(&out[p[0]]).any(|(x, y)| *x != -y))
            {
                continue;
            }
            let basis: Vec<Vec<BigRational>> = alt.chunks(2).map(|p| out[p[0]].clone()).collect();
            let Some(fresh) = reduced_annihilator(td, basis) else {
                continue;
            };
            if fresh.len() * 2 != alt.len() {
                continue;
            }
            for (p, r) in alt.chunks(2).zip(fresh) {
                out[p[1]] = r.iter().map(|x| -x).collect();
                out[p[0]] = r;
            }
        }
        out
    }

    /// A twist `(v, ω)` about the origin in this frame: `(v + ω × c, L·ω)`.
    pub fn twist_in(&self, x: &[BigRational]) -> Vec<BigRational> {
        if self.identity {
            return x.to_vec();
        }
        let k = self.centre.len();
        let wc = cross_wc(&x[k..], &self.centre);
        let mut out: Vec<BigRational> = x[..k].iter().zip(&wc).map(|(v, y)| v + y).collect();
        out.extend(x[k..].iter().map(|w| w * &self.unit));
        out
    }

    /// A twist `(u, ω')` of this frame about the origin: `(u − ω × c, ω)` with `ω = ω' / L`.
    pub fn twist_out(&self, y: &[BigRational]) -> Vec<BigRational> {
        if self.identity {
            return y.to_vec();
        }
        let k = self.centre.len();
        let w: Vec<BigRational> = y[k..].iter().map(|x| x / &self.unit).collect();
        let wc = cross_wc(&w, &self.centre);
        let mut out: Vec<BigRational> = y[..k].iter().zip(&wc).map(|(u, z)| u - z).collect();
        out.extend(w);
        out
    }
}

/// The rows spanning the same space as `basis`, as the null space of its null space
/// (primitive integer rows); `None` if the exact kernel fails (it does not).
fn reduced_annihilator(td: usize, basis: Vec<Vec<BigRational>>) -> Option<Vec<Vec<BigRational>>> {
    let rows = RowSet::new(td, basis).ok()?;
    let motions = null_space::<Exact>(&rows).ok()?;
    if motions.is_empty() {
        return None;
    }
    let again = null_space::<Exact>(&RowSet::new(td, motions).ok()?).ok()?;
    Some(
        again
            .iter()
            .map(|r| {
                primitive_ints(r)
                    .into_iter()
                    .map(BigRational::from_integer)
                    .collect()
            })
            .collect(),
    )
}

/// The centre minimising `Σ |b_i − c × a_i|² / g_i²` over the lines `[a_i, b_i]` (integer
/// rows, `g_i` the gcd of `a_i`: the weight of a line is `|a_i / g_i|²`, whatever multiple
/// of it is given, so that translating or scaling the lines translates or scales the centre
/// exactly), exactly: with `a₀ = a / g`, the normal equations
/// `(Σ |a₀|² I − a₀ a₀ᵀ) c = Σ a₀ × b / g` in space, `(Σ g₀ g₀ᵀ) c = Σ g₀ b / g` with
/// `g₀ = (a₀_y, −a₀_x)` in the plane, solved by exact elimination (free coordinates 0: when
/// every `a` is parallel to a direction `n`, the component of `c` along `n` changes no row).
/// `None` when no line has `a ≠ 0`.
/// Complexity: `O(lines)` big-number products and one `k × k` elimination.
#[allow(clippy::needless_range_loop)] // textbook form
fn exact_centre(lines: &[Vec<BigInt>], k: usize) -> Option<Vec<BigRational>> {
    let mut s = vec![vec![BigInt::zero(); k]; k];
    let mut r = vec![BigRational::zero(); k];
    let mut any = false;
    for l in lines {
        let g = content(&l[..k]);
        if g.is_zero() {
            continue;
        }
        any = true;
        let a: Vec<BigInt> = l[..k].iter().map(|x| x / &g).collect();
        let b = &l[k..];
        let over_g = |x: BigInt| BigRational::new(x, g.clone());
        if k == 2 {
            let h = [a[1].clone(), -&a[0]];
            for i in 0..2 {
                for j in 0..2 {
                    s[i][j] += &h[i] * &h[j];
                }
                r[i] += over_g(&h[i] * &b[0]);
            }
        } else {
            let n2: BigInt = a.iter().map(|x| x * x).sum();
            for i in 0..3 {
                for j in 0..3 {
                    s[i][j] -= &a[i] * &a[j];
                }
                s[i][i] += &n2;
            }
            for i in 0..3 {
                let (j, m) = ((i + 1) % 3, (i + 2) % 3);
                r[i] += over_g(&a[j] * &b[m] - &a[m] * &b[j]);
            }
        }
    }
    if !any {
        return None;
    }
    // Gauss–Jordan on the augmented k × (k+1) matrix, in rationals
    let mut m: Vec<Vec<BigRational>> = s
        .into_iter()
        .zip(r)
        .map(|(row, x)| {
            row.into_iter()
                .map(BigRational::from_integer)
                .chain(std::iter::once(x))
                .collect()
        })
        .collect();
    let mut pivots = Vec::new();
    let mut next = 0;
    for col in 0..k {
        let Some(p) = (next..k).find(|&i| !m[i][col].is_zero()) else {
            continue;
        };
        m.swap(next, p);
        let piv = m[next][col].clone();
        for x in m[next].iter_mut() {
            *x /= &piv;
        }
        let prow = m[next].clone();
        for (i, row) in m.iter_mut().enumerate() {
            if i != next && !row[col].is_zero() {
                let f = row[col].clone();
                for (x, y) in row.iter_mut().zip(&prow) {
                    *x -= &f * y;
                }
            }
        }
        pivots.push((next, col));
        next += 1;
    }
    let mut c = vec![BigRational::zero(); k];
    for (row, col) in pivots {
        c[col] = m[row][k].clone();
    }
    Some(c)
}

/// `⌈log₂⌉` of the largest distance from `c` to a line `[a, b]` with `a ≠ 0` (in the plane
/// `|b − c × a| / |a|`, in space the part of `b − c × a` perpendicular to `a`, over `|a|`),
/// exactly: with `b' = (b − c × a)·D` (`D` the common denominator of `c`), the squared
/// distance is `N / M` with `N = b'²`, `M = |a|² D²` in the plane and
/// `N = |b'|²|a|² − (a·b')²`, `M = |a|⁴ D²` in space, and the result is the least `l` with
/// `4^l · M ≥ N`. `None` when every such line passes through `c`.
fn largest_distance_log2(lines: &[Vec<BigInt>], k: usize, c: &[BigRational]) -> Option<i64> {
    // c = C / D, D > 0 the common denominator
    let big_d = c.iter().fold(BigInt::one(), |d, x| {
        crate::exact::num::lcm_big(&d, x.denom())
    });
    let big_c: Vec<BigInt> = c.iter().map(|x| x.numer() * (&big_d / x.denom())).collect();
    let dot = |x: &[BigInt], y: &[BigInt]| -> BigInt { x.iter().zip(y).map(|(p, q)| p * q).sum() };
    let mut best: Option<i64> = None;
    for r in lines {
        let a = &r[..k];
        if a.iter().all(Zero::is_zero) {
            continue;
        }
        // (b − c × a)·D = D b − C × a, exactly
        let bt: Vec<BigInt> = if k == 2 {
            vec![&r[2] * &big_d - (&big_c[0] * &a[1] - &big_c[1] * &a[0])]
        } else {
            (0..3)
                .map(|i| {
                    let (j, l) = ((i + 1) % 3, (i + 2) % 3);
                    &r[3 + i] * &big_d - (&big_c[j] * &a[l] - &big_c[l] * &a[j])
                })
                .collect()
        };
        let a2 = dot(a, a);
        let d2 = &big_d * &big_d;
        let (n, m) = if k == 2 {
            (&bt[0] * &bt[0], &a2 * &d2)
        } else {
            let ab = dot(a, &bt);
            (dot(&bt, &bt) * &a2 - &ab * &ab, &a2 * &a2 * &d2)
        };
        if n.is_zero() {
            continue;
        }
        // N / M < 2^(bits N − bits M + 1): start above, step down while 4^(l−1)·M ≥ N
        let mut l = (n.bits() as i64 - m.bits() as i64 + 2).div_euclid(2);
        let fits = |l: i64| {
            if l >= 0 {
                (&m << (2 * l) as usize) >= n
            } else {
                m >= (&n << (-2 * l) as usize)
            }
        };
        while fits(l - 1) {
            l -= 1;
        }
        debug_assert!(fits(l));
        best = Some(best.map_or(l, |b| b.max(l)));
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_traits::Signed;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    fn zero3() -> [BigRational; 3] {
        [q(0, 1), q(0, 1), q(0, 1)]
    }

    fn fit_rows(rows: &RowSet) -> Frame {
        Frame::fit_lines(rows.dimension(), rows.integers())
    }

    fn dot(a: &[BigRational], b: &[BigRational]) -> BigRational {
        a.iter().zip(b).map(|(x, y)| x * y).sum()
    }

    /// Rows `[n, p × n]` of point contacts (space).
    fn point_rows(pts: &[([i64; 3], [i64; 3])], shift: &[BigRational; 3]) -> RowSet {
        let rows = pts
            .iter()
            .map(|(p, n)| {
                let p: Vec<BigRational> = p.iter().zip(shift).map(|(x, t)| q(*x, 1) + t).collect();
                let n: Vec<BigRational> = n.iter().map(|x| q(*x, 1)).collect();
                let mut r = n.clone();
                r.push(&p[1] * &n[2] - &p[2] * &n[1]);
                r.push(&p[2] * &n[0] - &p[0] * &n[2]);
                r.push(&p[0] * &n[1] - &p[1] * &n[0]);
                r
            })
            .collect();
        RowSet::new(6, rows).unwrap()
    }

    const BOX: [([i64; 3], [i64; 3]); 6] = [
        ([0, 0, 0], [0, 0, 1]),
        ([4, 0, 0], [0, 0, 1]),
        ([4, 2, 0], [0, 0, 1]),
        ([0, 0, 3], [1, 0, 0]),
        ([0, 2, 3], [0, -1, 0]),
        ([4, 2, 3], [-1, 0, 0]),
    ];

    #[test]
    fn rows_and_twists_transform_together() {
        let z = q(0, 1);
        let rows = point_rows(&BOX, &[q(1_000_000_001, 3), q(-2, 7), z.clone()]);
        let f = fit_rows(&rows);
        assert!(!f.is_identity());
        let twists = [
            vec![q(1, 1), q(2, 1), q(-3, 1), q(5, 7), q(-1, 2), q(3, 1)],
            vec![
                z.clone(),
                z.clone(),
                z.clone(),
                q(1, 1),
                z.clone(),
                z.clone(),
            ],
        ];
        for x in &twists {
            let y = f.twist_in(x);
            assert_eq!(&f.twist_out(&y), x);
            for r in rows.rationals() {
                assert_eq!(dot(&f.row(r), &y), dot(r, x));
            }
        }
        // the plane
        let f2 = Frame {
            td: 3,
            centre: vec![q(7, 2), q(-3, 4)],
            unit: q(8, 1),
            identity: false,
        };
        let r = vec![q(1, 3), q(-2, 1), q(5, 1)];
        let x = vec![q(1, 1), q(4, 5), q(-2, 3)];
        assert_eq!(dot(&f2.row(&r), &f2.twist_in(&x)), dot(&r, &x));
        assert_eq!(f2.twist_out(&f2.twist_in(&x)), x);
    }

    #[test]
    fn the_centre_follows_the_model_and_integer_rows_stay_dyadic() {
        let z = q(0, 1);
        let near = fit_rows(&point_rows(&BOX, &[z.clone(), z.clone(), z.clone()]));
        // the box spans [0,4]×[0,2]×[0,3]: a unit of 4, the centre inside the box
        assert_eq!(near.unit, q(4, 1));
        for (c, hi) in near.centre.iter().zip([4, 2, 3]) {
            assert!(*c >= z && *c <= q(hi, 1), "{c}");
            assert!((c * q(64, 1)).is_integer(), "{c} on the grid 4/256");
        }
        for big in [q(10i64.pow(12), 3), q(-(10i64.pow(15)), 7)] {
            let shift = [big.clone(), big.clone() * q(2, 1), q(5, 11)];
            let far_rows = point_rows(&BOX, &shift);
            // the least-squares centre moves exactly with the model
            let c_near = exact_centre(point_rows(&BOX, &zero3()).integers(), 3).unwrap();
            let c_far = exact_centre(far_rows.integers(), 3).unwrap();
            for ((f, t), n) in c_far.iter().zip(&shift).zip(&c_near) {
                assert_eq!(f - t, *n);
            }
            let far = fit_rows(&far_rows);
            assert_eq!(far.unit, near.unit);
            for ((f, t), n) in far.centre.iter().zip(&shift).zip(&near.centre) {
                let d = (f - t - n).abs();
                assert!(d <= q(1, 32), "{d}");
            }
        }
        // the twist dimension of a non-twist row set: identity
        let rows = RowSet::from_i64(4, &[vec![1, 2, 3, 4]]).unwrap();
        assert!(fit_rows(&rows).is_identity());
        assert_eq!(Frame::identity(6).centre.len(), 3);
    }

    #[test]
    fn scaling_scales_the_unit() {
        let z = q(0, 1);
        let zero = [z.clone(), z.clone(), z.clone()];
        let base = fit_rows(&point_rows(&BOX, &zero));
        let scaled_pts: Vec<([i64; 3], [i64; 3])> = BOX
            .iter()
            .map(|(p, n)| ([p[0] << 20, p[1] << 20, p[2] << 20], *n))
            .collect();
        let big = fit_rows(&point_rows(&scaled_pts, &zero));
        assert_eq!(big.unit, &base.unit * q(1 << 20, 1));
        for (b, c) in big.centre.iter().zip(&base.centre) {
            assert_eq!(*b, c * q(1 << 20, 1));
        }
    }

    #[test]
    fn the_engine_frame_is_inside_the_engine() {
        // contact points span [-1, 16] × [0, 8] × [0, 16]; cylinders and threads included
        // (the generator of `fixtures/contact/models/engine40.json`, which
        // `tests/infinitesimal/models.rs` checks to be that model)
        let engine = crate::families::engine_model();
        let f = Frame::fit(&engine.rows());
        assert!(f.unit == q(8, 1) || f.unit == q(16, 1), "{}", f.unit);
        for (c, (lo, hi)) in f.centre.iter().zip([(-1, 16), (0, 8), (0, 16)]) {
            assert!(*c >= q(lo, 1) && *c <= q(hi, 1), "{c}");
        }
    }

    /// A bolt through a plate into a base (`fixtures/contact/bolt_in_plate.json`) moved
    /// `10^400` out: every row in the frame, the re-derived cylinder and thread rows
    /// included, is of the model's own size.
    #[test]
    fn far_cylinders_and_threads_get_rows_of_the_frame_s_size() {
        use crate::contact::{Contact, ContactModel};
        let big = BigInt::from(10).pow(400);
        let t = [
            BigRational::new(big.clone(), 3.into()),
            BigRational::new(-big * 2, 7.into()),
            q(5, 11),
        ];
        let p = |x: i64, y: i64, z: i64| -> Vec<BigRational> {
            [x, y, z]
                .iter()
                .zip(&t)
                .map(|(a, b)| q(*a, 1) + b)
                .collect()
        };
        let v = |x: i64, y: i64, z: i64| vec![q(x, 1), q(y, 1), q(z, 1)];
        let contacts = vec![
            Contact::Polygon {
                parts: [1, 0],
                points: vec![p(0, 0, 1), p(4, 0, 1), p(4, 4, 1), p(0, 4, 1)],
                normal: v(0, 0, 1),
            },
            Contact::Cylinder {
                parts: [2, 1],
                point: p(2, 2, 0),
                axis: Some(v(0, 0, 1)),
            },
            Contact::Thread {
                parts: [2, 0],
                point: p(2, 2, 0),
                axis: v(0, 0, 1),
                pitch: q(-1, 8),
            },
        ];
        let names = ["base", "plate", "bolt"].map(String::from).to_vec();
        let rows = ContactModel::new(None, 3, names, contacts).unwrap().rows();
        let f = Frame::fit(&rows);
        let limit = q(1 << 20, 1);
        for (i, r) in f.rows_of(&rows).iter().enumerate() {
            let r = primitive_ints(r);
            assert!(
                r.iter().all(|x| BigRational::from_integer(x.abs()) < limit),
                "row {i}: {r:?} (frame {f:?})"
            );
        }
    }
}
