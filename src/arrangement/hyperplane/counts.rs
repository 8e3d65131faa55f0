//! Closed forms for face counts and the Euler relation of central arrangements.
//!
//! # General position
//!
//! `m` central hyperplanes in R^d are in general position when every `min(m, d)` of their
//! normals are linearly independent. Then a flat of codimension `s < d` is contained in
//! exactly `s` hyperplanes and the others restrict to `m − s` hyperplanes in general
//! position on it, so (with `c(n, k)` the number of cells of `n` generic central
//! hyperplanes in R^k, `c(0, k) = 1`, `c(n, k) = 2·Σ_{i<k} C(n−1, i)`):
//!
//! - `f_k = C(m, d−k) · c(m − d + k, k)` for `1 ≤ k ≤ d` (and 0 when `d − k > m`),
//! - `f_0 = 1` if `m ≥ d` (the origin), else 0,
//! - in particular cells `f_d = 2·Σ_{i<d} C(m−1, i)` and rays `f_1 = 2·C(m, d−1)` (`m ≥ d`).
//!
//! # The Euler relation we use
//!
//! We count the relatively open faces of the arrangement *in R^d*, including the minimal
//! face — the lineality space `L = {x : a_i·x = 0 ∀i}` (the origin when the rows span R^d),
//! of dimension `ℓ = d − rank`. These faces partition R^d into relatively open polyhedral
//! cones, a `k`-dimensional one homeomorphic to R^k, whose Euler characteristic with compact
//! support is `(−1)^k`; since that characteristic is additive and `χ_c(R^d) = (−1)^d`,
//!
//! > `Σ_{k=0}^{d} (−1)^k f_k = (−1)^d`, for every central arrangement, degenerate or not.
//!
//! Faces of dimension below `ℓ` do not exist (`f_k = 0`). On the sphere: when `ℓ = 0` the
//! faces other than the origin cut `S^{d−1}` into cells of one dimension less, and the
//! relation reads `Σ_{k=1}^{d} (−1)^(k−1) f_k = χ(S^{d−1}) = 1 + (−1)^(d−1)` — the same
//! relation with `f_0 = 1` moved over. When `ℓ > 0` the faces meet the sphere in sets that
//! are not cells (they contain the sphere `L ∩ S^{d−1}`); the sphere relation then holds in
//! the quotient `R^d / L` of dimension `d − ℓ`, with `f'_j = f_{j+ℓ}`, which is again the
//! relation above multiplied by `(−1)^ℓ`.

/// The binomial coefficient `C(n, k)`, `None` on overflow of `u128`.
pub fn binomial(n: u64, k: u64) -> Option<u128> {
    if k > n {
        return Some(0);
    }
    let k = k.min(n - k);
    let mut c: u128 = 1;
    for i in 0..k {
        // c · (n − i) / (i + 1) is an integer at every step
        c = c.checked_mul((n - i) as u128)? / (i as u128 + 1);
    }
    Some(c)
}

/// Cells of `n` central hyperplanes in general position in R^k.
pub fn general_position_cells(n: u64, k: u64) -> Option<u128> {
    if n == 0 {
        return Some(1);
    }
    let mut s: u128 = 0;
    for i in 0..k {
        s = s.checked_add(binomial(n - 1, i)?)?;
    }
    s.checked_mul(2)
}

/// Rays (one-dimensional faces) of `m ≥ d` central hyperplanes in general position in R^d:
/// `2·C(m, d−1)`.
pub fn general_position_rays(m: u64, d: u64) -> Option<u128> {
    binomial(m, d.checked_sub(1)?)?.checked_mul(2)
}

/// The f-vector `(f_0, …, f_d)` of `m` central hyperplanes in general position in R^d
/// (module documentation), `None` on overflow.
///
/// ```
/// use apart::arrangement::hyperplane::counts::general_position_f_vector;
/// // the three coordinate planes of R^3: origin, 6 half-axes, 12 quadrants, 8 octants
/// assert_eq!(general_position_f_vector(3, 3), Some(vec![1, 6, 12, 8]));
/// ```
pub fn general_position_f_vector(m: u64, d: u64) -> Option<Vec<u128>> {
    let mut f = vec![0u128; d as usize + 1];
    f[0] = u128::from(m >= d);
    for k in 1..=d {
        let s = d - k;
        if s > m {
            continue;
        }
        f[k as usize] = binomial(m, s)?.checked_mul(general_position_cells(m - s, k)?)?;
    }
    Some(f)
}

/// `Σ_k (−1)^k f_k`.
pub fn euler_characteristic(f: &[u64]) -> i128 {
    f.iter()
        .enumerate()
        .map(|(k, &x)| if k % 2 == 0 { x as i128 } else { -(x as i128) })
        .sum()
}

/// The value `(−1)^d` the Euler characteristic of every central arrangement in R^d takes.
pub fn euler_expected(d: usize) -> i128 {
    if d.is_multiple_of(2) { 1 } else { -1 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_forms() {
        assert_eq!(binomial(10, 3), Some(120));
        assert_eq!(binomial(3, 5), Some(0));
        assert_eq!(general_position_cells(4, 3), Some(14));
        assert_eq!(general_position_rays(4, 3), Some(12));
        assert_eq!(general_position_f_vector(4, 3), Some(vec![1, 12, 24, 14]));
        // fewer hyperplanes than dimensions: lineality d − m
        assert_eq!(general_position_f_vector(1, 3), Some(vec![0, 0, 1, 2]));
        assert_eq!(general_position_f_vector(0, 2), Some(vec![0, 0, 1]));
        for d in 1..=7u64 {
            for m in 0..=12u64 {
                let f = general_position_f_vector(m, d).unwrap();
                let f: Vec<u64> = f.iter().map(|&x| x as u64).collect();
                assert_eq!(
                    euler_characteristic(&f),
                    euler_expected(d as usize),
                    "{m} {d}"
                );
            }
        }
    }
}
