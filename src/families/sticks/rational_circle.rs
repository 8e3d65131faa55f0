//! Regular N-gons with exactly rational vertices on one circle: the pins of the stick maze
//! with `--exact-circle`.
//!
//! All vertices are lattice points of the circle `a² + b² = D²` for one common denominator
//! [`CIRCLE_DENOMINATOR`] `D = 5·13·17·29·37·41·53·61·73`, the product of the first nine
//! primes `≡ 1 (mod 4)`: each such prime is a product `π·π̄` of two conjugate Gaussian
//! primes, so the Gaussian integers of norm `D²` are the `3⁹` products
//! `∏ π_i^e_i · π̄_i^(2−e_i)` (`e_i ∈ {0, 1, 2}`) times units — a Pythagorean triple
//! `(a, b, D)` each, 19,682 of them with `a, b > 0`, their angles at most `4.7·10⁻⁴` rad
//! apart. Vertex `j` of the N-gon is the point of this circle nearest in angle to
//! `2πj/N`, chosen so that the polygon has every symmetry of the regular N-gon that maps
//! lattice points to lattice points (the reflections in the axes and, when `4 | N`, in the
//! diagonal — except at the diagonal vertex itself, which no lattice point of the circle
//! lies on): vertices at angles `0, π/2, π, 3π/2` are exact, and a pin mirrored in an axis
//! is exactly another pin's mirror image.
//!
//! For `3 ≤ N ≤ 256` every vertex is within 0.9% of the angular spacing `2π/N` of its
//! regular position (checked for every `N` by the tests), so the polygons are strictly
//! convex, inscribed in the circle (contained in the disc: a pin never reaches beyond its
//! circle) and within `7·10⁻⁵` of the regular N-gon at the pins' radius 0.3 (at most
//! `2.25·10⁻⁴` rad off).
//!
//! The grid of a maze on these points divides `10·D` (`0.3·a/D` over tenths), ≈ 2^46.7, so
//! its largest coordinate (7) is at most a 50-bit grid integer (50 from N = 16 on, 46 for
//! N = 8, whose few distinct points need only some of the primes): the size of the SGAL
//! files' grids (51 bits for N = 8, 53 from N = 16 on), but with every contact exact by
//! construction.

use super::float::cos_sin;
use std::sync::OnceLock;

/// The primes `p ≡ 1 (mod 4)` of [`CIRCLE_DENOMINATOR`], each with `(u, v)`, `u² + v² = p`.
pub const CIRCLE_PRIMES: [(i64, i64, i64); 9] = [
    (5, 2, 1),
    (13, 3, 2),
    (17, 4, 1),
    (29, 5, 2),
    (37, 6, 1),
    (41, 5, 4),
    (53, 7, 2),
    (61, 6, 5),
    (73, 8, 3),
];

/// The common denominator `D` of the rational circle: the product of [`CIRCLE_PRIMES`].
pub const CIRCLE_DENOMINATOR: i64 = 5 * 13 * 17 * 29 * 37 * 41 * 53 * 61 * 73;

/// The most vertices of a rational polygon ([`rational_polygon`]): the approximation is
/// checked up to here.
pub const MAX_RATIONAL_SEGMENTS: usize = 256;

const _: () = {
    let mut i = 0;
    while i < CIRCLE_PRIMES.len() {
        let (p, u, v) = CIRCLE_PRIMES[i];
        assert!(u * u + v * v == p && p % 4 == 1);
        i += 1;
    }
    assert!(CIRCLE_DENOMINATOR == 11_472_932_050_385);
};

/// Gaussian integers as `(re, im)`; the products stay below `D` in each part.
fn mul(x: (i128, i128), y: (i128, i128)) -> (i128, i128) {
    (x.0 * y.0 - x.1 * y.1, x.0 * y.1 + x.1 * y.0)
}

/// The lattice points `(a, b)` with `a, b > 0` of the circle `a² + b² = D²`, by increasing
/// angle.
fn quadrant_points() -> &'static [(i64, i64)] {
    static POINTS: OnceLock<Vec<(i64, i64)>> = OnceLock::new();
    POINTS.get_or_init(|| {
        let mut ws: Vec<(i128, i128)> = vec![(1, 0)];
        for &(_, u, v) in &CIRCLE_PRIMES {
            let (pi, pi_bar) = ((u as i128, v as i128), (u as i128, -v as i128));
            let mut next = Vec::with_capacity(ws.len() * 3);
            for &w in &ws {
                next.push(mul(mul(w, pi_bar), pi_bar));
                next.push(mul(mul(w, pi), pi_bar));
                next.push(mul(mul(w, pi), pi));
            }
            ws = next;
        }
        let mut pts: Vec<(i64, i64)> = ws
            .into_iter()
            .map(|(mut a, mut b)| {
                // the unit that brings it into a > 0, b ≥ 0
                while !(a > 0 && b >= 0) {
                    (a, b) = (-b, a);
                }
                (a as i64, b as i64)
            })
            .filter(|&(_, b)| b > 0)
            .collect();
        // by angle: (a1, b1) before (a2, b2) iff b1·a2 < b2·a1
        pts.sort_by(|p, q| (p.1 as i128 * q.0 as i128).cmp(&(q.1 as i128 * p.0 as i128)));
        pts.dedup();
        pts
    })
}

/// The lattice point of the first quadrant nearest in angle to the direction `(c, s)`
/// (`c, s > 0`): of the two points on either side of it (a binary search by angle), the one
/// of larger `a·c + b·s` (IEEE doubles: the same choice everywhere; the first on a tie).
fn nearest(c: f64, s: f64) -> (i64, i64) {
    let pts = quadrant_points();
    // the first point at or past the direction: b·c − a·s ≥ 0
    let k = pts.partition_point(|&(a, b)| b as f64 * c - a as f64 * s < 0.0);
    let dot = |(a, b): (i64, i64)| a as f64 * c + b as f64 * s;
    let before = pts[k.saturating_sub(1)];
    let after = pts[k.min(pts.len() - 1)];
    if dot(after) > dot(before) {
        after
    } else {
        before
    }
}

/// The vertices of an N-gon inscribed in the circle of radius [`CIRCLE_DENOMINATOR`] about
/// the origin, with integer coordinates, counterclockwise from `(D, 0)`: vertex `j` near
/// `D·(cos 2πj/N, sin 2πj/N)` (see the module docs for the choice and its symmetries).
///
/// Complexity: `O(N log 3⁹)` (a binary search among the circle's points per vertex; the
/// `3⁹` points are computed and sorted once per process).
///
/// ```
/// use apart::families::sticks::{CIRCLE_DENOMINATOR as D, rational_polygon};
/// let square = rational_polygon(4);
/// assert_eq!(square, vec![[D, 0], [0, D], [-D, 0], [0, -D]]);
/// let octagon = rational_polygon(8);
/// for [a, b] in &octagon {
///     assert_eq!(*a as i128 * *a as i128 + *b as i128 * *b as i128, (D as i128).pow(2));
/// }
/// // mirror-symmetric in both axes
/// assert_eq!(octagon[1], [-octagon[3][0], octagon[3][1]]);
/// assert_eq!(octagon[1], [octagon[7][0], -octagon[7][1]]);
/// ```
///
/// # Panics
/// If `n < 3` or `n > MAX_RATIONAL_SEGMENTS`.
pub fn rational_polygon(n: usize) -> Vec<[i64; 2]> {
    assert!(
        (3..=MAX_RATIONAL_SEGMENTS).contains(&n),
        "rational_polygon: 3 ≤ n ≤ {MAX_RATIONAL_SEGMENTS}, got {n}"
    );
    (0..n).map(|j| vertex(n, j)).collect()
}

/// Vertex `j` of [`rational_polygon`]`(n)`.
fn vertex(n: usize, j: usize) -> [i64; 2] {
    let d = CIRCLE_DENOMINATOR;
    if j == 0 {
        return [d, 0];
    }
    if 2 * j == n {
        return [-d, 0];
    }
    if 4 * j == n {
        return [0, d];
    }
    if 4 * j == 3 * n {
        return [0, -d];
    }
    if 2 * j > n {
        // θ → −θ maps vertex n − j to vertex j
        let [a, b] = vertex(n, n - j);
        return [a, -b];
    }
    if 4 * j > n {
        // θ ∈ (π/2, π)
        if n.is_multiple_of(2) {
            // θ → π − θ maps vertex n/2 − j to vertex j
            let [a, b] = vertex(n, n / 2 - j);
            return [-a, b];
        }
        let (c, s) = angle(n, j);
        let (a, b) = nearest(-c, s);
        return [-a, b];
    }
    // θ ∈ (0, π/2)
    if n.is_multiple_of(4) && 8 * j > n {
        // θ → π/2 − θ maps vertex n/4 − j to vertex j
        let [a, b] = vertex(n, n / 4 - j);
        return [b, a];
    }
    let (c, s) = angle(n, j);
    let (a, b) = nearest(c, s);
    [a, b]
}

/// `(cos, sin)` of the double `2π·j/n`, correctly rounded.
fn angle(n: usize, j: usize) -> (f64, f64) {
    cos_sin(2.0 * std::f64::consts::PI * j as f64 / n as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_circle_has_its_points() {
        let pts = quadrant_points();
        assert_eq!(pts.len(), 19_682);
        let d2 = (CIRCLE_DENOMINATOR as i128).pow(2);
        assert!(
            pts.iter()
                .all(|&(a, b)| (a as i128).pow(2) + (b as i128).pow(2) == d2)
        );
        // symmetric under the swap, by increasing angle
        for (k, &(a, b)) in pts.iter().enumerate() {
            assert_eq!(pts[pts.len() - 1 - k], (b, a));
        }
    }

    /// Every polygon up to the bound: on the circle, counterclockwise, strictly convex, each
    /// vertex within 1% of the spacing of its regular position, and with the symmetries.
    #[test]
    fn every_polygon_is_a_near_regular_convex_inscribed_polygon() {
        let d2 = (CIRCLE_DENOMINATOR as i128).pow(2);
        let mut worst: f64 = 0.0;
        for n in 3..=MAX_RATIONAL_SEGMENTS {
            let poly = rational_polygon(n);
            let v = |j: usize| poly[j % n].map(|x| x as i128);
            for j in 0..n {
                let (p, q, r) = (v(j), v(j + 1), v(j + 2));
                assert_eq!(p[0] * p[0] + p[1] * p[1], d2);
                // turning left at q: strictly convex, counterclockwise
                let turn = (q[0] - p[0]) * (r[1] - q[1]) - (q[1] - p[1]) * (r[0] - q[0]);
                assert!(turn > 0, "n = {n}, vertex {j}");
                let want = 2.0 * std::f64::consts::PI * j as f64 / n as f64;
                let got = (p[1] as f64)
                    .atan2(p[0] as f64)
                    .rem_euclid(std::f64::consts::TAU);
                let mut err = (got - want).abs();
                err = err.min(std::f64::consts::TAU - err);
                worst = worst.max(err / (std::f64::consts::TAU / n as f64));
                // θ → −θ always; θ → π − θ for even n
                assert_eq!(v(n - j), [p[0], -p[1]]);
                if n.is_multiple_of(2) {
                    assert_eq!(v(n / 2 + n - j), [-p[0], p[1]]);
                }
            }
            // one turn around: the angles increase (every step below π, n ≥ 3 steps)
            let crosses = (0..n).all(|j| {
                let (p, q) = (v(j), v(j + 1));
                p[0] * q[1] - p[1] * q[0] > 0
            });
            assert!(crosses, "n = {n}");
        }
        assert!(worst < 0.01, "worst angle error {worst} of the spacing");
    }
}
