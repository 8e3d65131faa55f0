//! Brute-force oracles, written from the definitions in rational arithmetic and sharing no
//! algorithm with the library (only its `SignVector`/`Sign` containers).

use apart::exact::Sign;
use num_rational::BigRational;
use num_traits::{One, Zero};
use std::collections::{BTreeMap, BTreeSet};

pub type Q = BigRational;

pub fn q(x: i64) -> Q {
    Q::from_integer(x.into())
}

pub fn to_q(rows: &[Vec<i64>]) -> Vec<Vec<Q>> {
    rows.iter()
        .map(|r| r.iter().map(|&x| q(x)).collect())
        .collect()
}

/// Reduced row echelon form over Q: (rows, pivot columns).
#[allow(clippy::needless_range_loop)] // textbook form, the oracle
pub fn rref(rows: &[Vec<Q>], d: usize) -> (Vec<Vec<Q>>, Vec<usize>) {
    let mut m: Vec<Vec<Q>> = rows.to_vec();
    let mut pivots = Vec::new();
    let mut r = 0;
    for c in 0..d {
        let Some(p) = (r..m.len()).find(|&i| !m[i][c].is_zero()) else {
            continue;
        };
        m.swap(r, p);
        let inv = Q::one() / &m[r][c];
        for x in m[r].iter_mut() {
            *x *= &inv;
        }
        for i in 0..m.len() {
            if i != r && !m[i][c].is_zero() {
                let f = m[i][c].clone();
                for j in 0..d {
                    let v = &m[r][j] * &f;
                    m[i][j] -= v;
                }
            }
        }
        pivots.push(c);
        r += 1;
        if r == m.len() {
            break;
        }
    }
    m.truncate(r);
    (m, pivots)
}

pub fn rank(rows: &[Vec<Q>], d: usize) -> usize {
    rref(rows, d).1.len()
}

pub fn null_space(rows: &[Vec<Q>], d: usize) -> Vec<Vec<Q>> {
    let (m, pivots) = rref(rows, d);
    let mut basis = Vec::new();
    for f in (0..d).filter(|c| !pivots.contains(c)) {
        let mut v = vec![Q::zero(); d];
        v[f] = Q::one();
        for (k, &c) in pivots.iter().enumerate() {
            v[c] = -m[k][f].clone();
        }
        basis.push(v);
    }
    basis
}

pub fn dot(a: &[Q], b: &[Q]) -> Q {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

pub fn sign_string(rows: &[Vec<Q>], x: &[Q]) -> String {
    rows.iter()
        .map(|r| match Sign::of(&dot(r, x)) {
            Sign::Positive => '+',
            Sign::Zero => '0',
            Sign::Negative => '-',
        })
        .collect()
}

fn zero_rows_of(rows: &[Vec<Q>], signs: &str) -> Vec<Vec<Q>> {
    rows.iter()
        .zip(signs.chars())
        .filter(|(_, c)| *c == '0')
        .map(|(r, _)| r.clone())
        .collect()
}

/// Dimension of the face with this sign vector: `d − rank(rows vanishing on it)`.
pub fn face_dimension(rows: &[Vec<Q>], d: usize, signs: &str) -> usize {
    d - rank(&zero_rows_of(rows, signs), d)
}

pub fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    fn rec(start: usize, n: usize, k: usize, cur: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if cur.len() == k {
            out.push(cur.clone());
            return;
        }
        for i in start..n {
            cur.push(i);
            rec(i + 1, n, k, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    rec(0, n, k, &mut Vec::new(), &mut out);
    out
}

/// The rays (minimal faces above the lineality space): every `(r−1)`-subset of rows of rank
/// `r − 1` (`r` the rank of all rows) spans a flat of dimension `ℓ + 1`; a vector of it outside
/// the lineality space and its negative give the two rays. Returns sign vectors and one
/// vector per ray.
pub fn rays(rows: &[Vec<Q>], d: usize) -> BTreeMap<String, Vec<Q>> {
    let r = rank(rows, d);
    let mut out = BTreeMap::new();
    if r == 0 {
        return out;
    }
    for s in subsets(rows.len(), r - 1) {
        let sub: Vec<Vec<Q>> = s.iter().map(|&i| rows[i].clone()).collect();
        if rank(&sub, d) != r - 1 {
            continue;
        }
        let Some(v) = null_space(&sub, d)
            .into_iter()
            .find(|v| rows.iter().any(|a| !dot(a, v).is_zero()))
        else {
            continue;
        };
        let neg: Vec<Q> = v.iter().map(|x| -x).collect();
        out.entry(sign_string(rows, &v)).or_insert(v);
        out.entry(sign_string(rows, &neg)).or_insert(neg);
    }
    out
}

/// Every face (sign vector, dimension): the sign vectors of the origin and of all sums of
/// at most `rank` ray vectors. Complete because a face of dimension `ℓ + k` is, modulo the
/// lineality space, the relative interior of a pointed cone spanned by its rays, and a
/// triangulation of it by its rays has a `k`-dimensional simplicial cone whose ray sum lies
/// in that relative interior. Sums are taken in `i128` on primitive integer ray vectors.
pub fn faces(rows: &[Vec<i64>], d: usize) -> BTreeSet<(usize, String)> {
    let qrows = to_q(rows);
    let r = rank(&qrows, d);
    let rays: Vec<Vec<i128>> = rays(&qrows, d).into_values().map(|v| integer(&v)).collect();
    let irows: Vec<Vec<i128>> = rows
        .iter()
        .map(|r| r.iter().map(|&x| x as i128).collect())
        .collect();
    let mut seen: BTreeSet<String> = BTreeSet::new();
    let add = |x: &[i128], seen: &mut BTreeSet<String>| {
        let s: String = irows
            .iter()
            .map(|a| {
                let v: i128 = a.iter().zip(x).map(|(p, q)| p * q).sum();
                match v.signum() {
                    1 => '+',
                    0 => '0',
                    _ => '-',
                }
            })
            .collect();
        seen.insert(s);
    };
    add(&vec![0; d], &mut seen);
    for k in 1..=r.min(rays.len()) {
        for t in subsets(rays.len(), k) {
            let mut x = vec![0i128; d];
            for &i in &t {
                for (a, b) in x.iter_mut().zip(&rays[i]) {
                    *a += b;
                }
            }
            add(&x, &mut seen);
        }
    }
    seen.into_iter()
        .map(|s| (face_dimension(&qrows, d, &s), s))
        .collect()
}

/// The primitive integer multiple of a rational vector.
pub fn integer(v: &[Q]) -> Vec<i128> {
    use num_integer::Integer;
    let den = v
        .iter()
        .fold(num_bigint::BigInt::one(), |a, x| a.lcm(x.denom()));
    let ints: Vec<num_bigint::BigInt> = v.iter().map(|x| x.numer() * (&den / x.denom())).collect();
    let g = ints
        .iter()
        .fold(num_bigint::BigInt::zero(), |a, x| a.gcd(x));
    ints.iter()
        .map(|x| {
            let y = if g.is_zero() { x.clone() } else { x / &g };
            i128::try_from(y).expect("small test vectors")
        })
        .collect()
}

/// Cells by Whitney's formula and Zaslavsky's theorem:
/// `r(A) = Σ_{S ⊆ A} (−1)^{|S| + rank S}` over the nonzero rows.
pub fn whitney_cells(rows: &[Vec<Q>], d: usize) -> i64 {
    let nonzero: Vec<Vec<Q>> = rows
        .iter()
        .filter(|r| r.iter().any(|x| !x.is_zero()))
        .cloned()
        .collect();
    let n = nonzero.len();
    let mut total = 0i64;
    for mask in 0u32..(1 << n) {
        let sub: Vec<Vec<Q>> = (0..n)
            .filter(|i| mask >> i & 1 == 1)
            .map(|i| nonzero[i].clone())
            .collect();
        let e = sub.len() + rank(&sub, d);
        total += if e.is_multiple_of(2) { 1 } else { -1 };
    }
    total
}

/// Whether `min(m, d)` of the rows are always independent.
pub fn general_position(rows: &[Vec<Q>], d: usize) -> bool {
    let k = rows.len().min(d);
    subsets(rows.len(), k).iter().all(|s| {
        let sub: Vec<Vec<Q>> = s.iter().map(|&i| rows[i].clone()).collect();
        rank(&sub, d) == k
    })
}
