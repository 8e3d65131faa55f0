//! Exact integer directions in R³ with a widening chain.
//!
//! Directions and plane normals on S² are built by cross products of
//! cross products of grid vectors: their bit size grows with the degree. An
//! [`IntVec3`] is kept primitive (divided by the gcd of its components: a
//! positive scaling, which keeps every sign) and stored in `i64` when every
//! component is below 2^62, in big integers otherwise. Predicates take the
//! fastest path their operands allow:
//!
//! | operation | `i64` operands (`< 2^62`) | otherwise |
//! |---|---|---|
//! | `a · b` sign | `i128`: three products `< 2^124`, sum `< 2^126` | `BigInt` |
//! | `a × b` | `i128` components `< 2^125`, reduced by gcd, back to `i64` if they fit | `BigInt` |
//! | `det(a, b, c)` sign | `i128` when all components `< 2^40` (`3·2^40·2^81 < 2^123`), else an `f64` filter with a proven bound, else `BigInt` | `BigInt` |

use super::Sign;
use super::wide::gcd_big;
use num_bigint::BigInt;
use num_traits::{Signed, ToPrimitive, Zero};

/// A primitive integer vector of R³ (gcd 1, or the zero vector), exact.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum IntVec3 {
    /// Every component below 2^62 in absolute value.
    Small([i64; 3]),
    /// Some component at least 2^62.
    Big(Box<[BigInt; 3]>),
}

const SMALL: i128 = 1 << 62;

/// The sign of `det(a, b, c)` for components below `2^62` in absolute value, exactly in
/// machine integers: `i128` when every component is below `2^40` (each product of three
/// below `2^120`, the six-term sum below `2^123`), otherwise an `f64` filter with a proven
/// error bound and, when it cannot decide, 256-bit integers (each product below `2^186`,
/// the sum below `2^189`); never a big integer.
pub(crate) fn det3_sign_i64(a: &[i64; 3], b: &[i64; 3], c: &[i64; 3]) -> Sign {
    const B40: i64 = 1 << 40;
    if a.iter().chain(b).chain(c).all(|x| x.abs() < B40) {
        let m = |x: i64| x as i128;
        let d = m(a[0]) * (m(b[1]) * m(c[2]) - m(b[2]) * m(c[1]))
            - m(a[1]) * (m(b[0]) * m(c[2]) - m(b[2]) * m(c[0]))
            + m(a[2]) * (m(b[0]) * m(c[1]) - m(b[1]) * m(c[0]));
        return Sign::of_i128(d);
    }
    // f64 filter: components below 2^62 convert with relative error ≤ 2^-53 each; with
    // Shewchuk's orient3d error bound (about 7.8·10^-16 of the permanent) widened for the
    // input rounding, 10^-14 of the permanent is a safe bound on the error of `d`
    let f = |x: i64| x as f64;
    let (p, q, r) = (a.map(f), b.map(f), c.map(f));
    let d = p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0])
        + p[2] * (q[0] * r[1] - q[1] * r[0]);
    let perm = p[0].abs() * (q[1].abs() * r[2].abs() + q[2].abs() * r[1].abs())
        + p[1].abs() * (q[0].abs() * r[2].abs() + q[2].abs() * r[0].abs())
        + p[2].abs() * (q[0].abs() * r[1].abs() + q[1].abs() * r[0].abs());
    let bound = 1e-14 * perm;
    if d > bound {
        return Sign::Positive;
    }
    if d < -bound {
        return Sign::Negative;
    }
    use super::wide::I256;
    let m = |x: i64| I256::from(x);
    let d = m(a[0]) * (m(b[1]) * m(c[2]) - m(b[2]) * m(c[1]))
        - m(a[1]) * (m(b[0]) * m(c[2]) - m(b[2]) * m(c[0]))
        + m(a[2]) * (m(b[0]) * m(c[1]) - m(b[1]) * m(c[0]));
    match d.signum().as_i64() {
        1 => Sign::Positive,
        -1 => Sign::Negative,
        _ => Sign::Zero,
    }
}

/// Binary (Stein) gcd on `u64`: no division.
fn gcd_u64(mut a: u64, mut b: u64) -> u64 {
    if a == 0 {
        return b;
    }
    if b == 0 {
        return a;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

fn gcd_i128(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    if a <= u64::MAX as u128 && b <= u64::MAX as u128 {
        return gcd_u64(a as u64, b as u64) as i128;
    }
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a as i128
}

impl IntVec3 {
    /// The primitive vector with the direction of `v` (zero stays zero).
    pub fn from_i128(v: [i128; 3]) -> IntVec3 {
        let g = gcd_i128(gcd_i128(v[0], v[1]), v[2]);
        debug_assert!(g >= 0);
        let v = if g <= 1 {
            v
        } else if v.iter().all(|c| i64::try_from(*c).is_ok()) {
            // a 64-bit division where it suffices (the 128-bit one is a library call)
            let g = g as i64;
            v.map(|c| (c as i64 / g) as i128)
        } else {
            [v[0] / g, v[1] / g, v[2] / g]
        };
        if v.iter().all(|c| c.abs() < SMALL) {
            IntVec3::Small([v[0] as i64, v[1] as i64, v[2] as i64])
        } else {
            IntVec3::from_big([v[0].into(), v[1].into(), v[2].into()])
        }
    }

    /// The primitive vector with the direction of `v`.
    pub fn from_big(v: [BigInt; 3]) -> IntVec3 {
        let g = gcd_big(&gcd_big(&v[0], &v[1]), &v[2]);
        let v = if g > BigInt::from(1) {
            [&v[0] / &g, &v[1] / &g, &v[2] / &g]
        } else {
            v
        };
        match (v[0].to_i64(), v[1].to_i64(), v[2].to_i64()) {
            (Some(a), Some(b), Some(c))
                if [a, b, c].iter().all(|x| (x.unsigned_abs() as i128) < SMALL) =>
            {
                IntVec3::Small([a, b, c])
            }
            _ => IntVec3::Big(Box::new(v)),
        }
    }

    /// The components as big integers.
    pub fn to_big(&self) -> [BigInt; 3] {
        match self {
            IntVec3::Small(v) => [v[0].into(), v[1].into(), v[2].into()],
            IntVec3::Big(b) => (**b).clone(),
        }
    }

    /// Whether this is the zero vector.
    pub fn is_zero(&self) -> bool {
        match self {
            IntVec3::Small(v) => v.iter().all(|&c| c == 0),
            IntVec3::Big(b) => b.iter().all(|c| c.is_zero()),
        }
    }

    /// `−self`.
    pub fn neg(&self) -> IntVec3 {
        match self {
            IntVec3::Small(v) => IntVec3::Small([-v[0], -v[1], -v[2]]),
            IntVec3::Big(b) => IntVec3::Big(Box::new([-&b[0], -&b[1], -&b[2]])),
        }
    }

    /// Sign of `self · other`.
    pub fn dot_sign(&self, other: &IntVec3) -> Sign {
        match (self, other) {
            (IntVec3::Small(a), IntVec3::Small(b)) => Sign::of_i128(
                a[0] as i128 * b[0] as i128
                    + a[1] as i128 * b[1] as i128
                    + a[2] as i128 * b[2] as i128,
            ),
            _ => {
                let (a, b) = (self.to_big(), other.to_big());
                Sign::of(&(&a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]))
            }
        }
    }

    /// `self × other`, primitive.
    pub fn cross(&self, other: &IntVec3) -> IntVec3 {
        match (self, other) {
            (IntVec3::Small(a), IntVec3::Small(b)) => {
                let (a0, a1, a2) = (a[0] as i128, a[1] as i128, a[2] as i128);
                let (b0, b1, b2) = (b[0] as i128, b[1] as i128, b[2] as i128);
                IntVec3::from_i128([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])
            }
            _ => {
                let (a, b) = (self.to_big(), other.to_big());
                IntVec3::from_big([
                    &a[1] * &b[2] - &a[2] * &b[1],
                    &a[2] * &b[0] - &a[0] * &b[2],
                    &a[0] * &b[1] - &a[1] * &b[0],
                ])
            }
        }
    }

    /// `self + other` (of the primitive representatives), primitive. For two directions this is
    /// a direction strictly between them when they are not opposite.
    pub fn add(&self, other: &IntVec3) -> IntVec3 {
        match (self, other) {
            (IntVec3::Small(a), IntVec3::Small(b)) => IntVec3::from_i128([
                a[0] as i128 + b[0] as i128,
                a[1] as i128 + b[1] as i128,
                a[2] as i128 + b[2] as i128,
            ]),
            _ => {
                let (a, b) = (self.to_big(), other.to_big());
                IntVec3::from_big([&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]])
            }
        }
    }

    /// Sign of `det(a, b, c) = a · (b × c)`.
    pub fn det_sign(a: &IntVec3, b: &IntVec3, c: &IntVec3) -> Sign {
        if let (IntVec3::Small(a), IntVec3::Small(b), IntVec3::Small(c)) = (a, b, c) {
            return det3_sign_i64(a, b, c);
        }
        let (a, b, c) = (a.to_big(), b.to_big(), c.to_big());
        let d = &a[0] * (&b[1] * &c[2] - &b[2] * &c[1]) - &a[1] * (&b[0] * &c[2] - &b[2] * &c[0])
            + &a[2] * (&b[0] * &c[1] - &b[1] * &c[0]);
        Sign::of(&d)
    }

    /// Bits of the largest component.
    pub fn bits(&self) -> u64 {
        match self {
            IntVec3::Small(v) => v
                .iter()
                .map(|c| 64 - c.unsigned_abs().leading_zeros() as u64)
                .max()
                .unwrap_or(0),
            IntVec3::Big(b) => b.iter().map(|c| c.abs().bits()).max().unwrap_or(0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The machine-integer determinant equals the big-integer one on both widths, with
    /// singular inputs (`c = a + b`) and components up to `2^62 − 1`.
    #[test]
    fn det3_machine_integers_against_big_integers() {
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = |bits: u32| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let v = (x >> (64 - bits)) as i64;
            if x & 1 == 0 { v } else { -v }
        };
        for bits in [10u32, 39, 41, 55, 60] {
            for k in 0..200 {
                let a = [next(bits), next(bits), next(bits)];
                let b = [next(bits), next(bits), next(bits)];
                let c = if k % 3 == 0 {
                    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
                } else {
                    [next(bits), next(bits), next(bits)]
                };
                let big = |v: &[i64; 3]| v.map(BigInt::from);
                let (p, q, r) = (big(&a), big(&b), big(&c));
                let d = &p[0] * (&q[1] * &r[2] - &q[2] * &r[1])
                    - &p[1] * (&q[0] * &r[2] - &q[2] * &r[0])
                    + &p[2] * (&q[0] * &r[1] - &q[1] * &r[0]);
                assert_eq!(det3_sign_i64(&a, &b, &c), Sign::of(&d), "{a:?} {b:?} {c:?}");
            }
        }
        let m = (1i64 << 62) - 1;
        assert_eq!(
            det3_sign_i64(&[m, 0, 0], &[0, m, 0], &[0, 0, m]),
            Sign::Positive
        );
        assert_eq!(
            det3_sign_i64(&[m, m, 0], &[m, m - 1, 0], &[0, 0, -m]),
            Sign::Positive
        );
    }

    #[test]
    fn binary_gcd() {
        for (a, b) in [
            (0u64, 5u64),
            (12, 18),
            (1 << 40, 3 << 20),
            (u64::MAX, 3),
            (17, 17),
        ] {
            let mut x = a as u128;
            let mut y = b as u128;
            while y != 0 {
                let t = x % y;
                x = y;
                y = t;
            }
            assert_eq!(gcd_u64(a, b) as u128, x);
        }
    }

    #[test]
    fn primitive_and_widening() {
        assert_eq!(IntVec3::from_i128([4, -6, 8]), IntVec3::Small([2, -3, 4]));
        let big = IntVec3::from_i128([1 << 70, 3, 0]);
        assert!(matches!(big, IntVec3::Big(_)));
        let x = IntVec3::Small([1, 0, 0]);
        let y = IntVec3::Small([0, 1, 0]);
        assert_eq!(x.cross(&y), IntVec3::Small([0, 0, 1]));
        assert_eq!(IntVec3::det_sign(&x, &y, &x.cross(&y)), Sign::Positive);
        assert_eq!(x.dot_sign(&y), Sign::Zero);
        // near-degenerate determinant with large components: the filter must defer to BigInt
        let m = (1i64 << 61) + 1;
        let a = IntVec3::Small([m, m - 1, 0]);
        let b = IntVec3::Small([m - 1, m - 2, 0]);
        let c = IntVec3::Small([0, 0, 1]);
        assert_eq!(IntVec3::det_sign(&a, &b, &c), Sign::Negative);
        let bb = IntVec3::Big(Box::new(a.to_big()));
        assert_eq!(IntVec3::det_sign(&bb, &b, &c), Sign::Negative);
        assert_eq!(a.cross(&b).bits(), 1);
    }
}
