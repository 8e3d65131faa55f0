//! Exact integer directions in R³, built on the number layer ([`super::num`]).
//!
//! Directions and plane normals on S² are built by cross products of
//! cross products of grid vectors: their bit size grows with the degree. An
//! [`IntVec3`] is kept primitive ([`vec::primitive`]) and stored in `i64` when every
//! component is below `2^`[`DIR_I64_BITS`], in big integers otherwise: the width is chosen
//! once per vector, by the bound of the table ([`super::num::bounds`]); the arithmetic is
//! the number layer's ([`vec::dot`], [`vec::cross`], [`vec::det3`]) on the width the bound
//! proves:
//!
//! | operation | `i64` operands (`< 2^62`) | otherwise |
//! |---|---|---|
//! | `a · b` sign | `i128`: three products `< 2^124`, sum `< 2^126` | `BigInt` |
//! | `a × b` | `i128` components `< 2^125`, reduced by gcd, back to `i64` if they fit | `BigInt` |
//! | `det(a, b, c)` sign | `i128` when all components `< 2^`[`DET3_I128_BITS`], else the `f64` filter ([`filter::det3_f64`]), else `I256` | `BigInt` |

use super::Sign;
use super::num::bounds::{DET3_I128_BITS, DIR_I64_BITS};
use super::num::{I256, Int, filter, vec};
use num_bigint::BigInt;

/// A primitive integer vector of R³ (gcd 1, or the zero vector), exact.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum IntVec3 {
    /// Every component below 2^62 in absolute value.
    Small([i64; 3]),
    /// Some component at least 2^62.
    Big(Box<[BigInt; 3]>),
}

/// The sign of `det(a, b, c)` for components below `2^62` in absolute value, exactly in
/// machine integers: `i128` when every component is below `2^40` (each product of three
/// below `2^120`, the six-term sum below `2^123`), otherwise the `f64` filter with a proven
/// error bound and, when it cannot decide, 256-bit integers (each product below `2^186`,
/// the sum below `2^189`); never a big integer.
#[inline]
pub(crate) fn det3_sign_i64(a: &[i64; 3], b: &[i64; 3], c: &[i64; 3]) -> Sign {
    const B: i64 = 1 << DET3_I128_BITS;
    if a.iter().chain(b).chain(c).all(|x| x.abs() < B) {
        let m = |v: &[i64; 3]| v.map(|x| x as i128);
        return Sign::of(&vec::det3(&m(a), &m(b), &m(c)));
    }
    filter::filtered(
        || filter::det3_f64(a, b, c),
        || {
            let m = |v: &[i64; 3]| v.map(I256::from);
            Sign::of(&vec::det3(&m(a), &m(b), &m(c)))
        },
    )
}

/// Whether a value of the `i64` width is a small component (below `2^62`).
#[inline]
fn small(x: i128) -> bool {
    x.unsigned_abs() < 1u128 << DIR_I64_BITS
}

impl IntVec3 {
    /// The primitive vector with the direction of `v` (zero stays zero).
    pub fn from_i128(v: [i128; 3]) -> IntVec3 {
        let v = vec::primitive(v);
        if v.iter().all(|&c| small(c)) {
            IntVec3::Small(v.map(|c| c as i64))
        } else {
            IntVec3::Big(Box::new(vec::to_big(&v)))
        }
    }

    /// The primitive vector with the direction of `v`.
    pub fn from_big(v: [BigInt; 3]) -> IntVec3 {
        let v = vec::primitive(v);
        match (
            i64::from_bigint(&v[0]),
            i64::from_bigint(&v[1]),
            i64::from_bigint(&v[2]),
        ) {
            (Some(a), Some(b), Some(c)) if [a, b, c].iter().all(|&x| small(x as i128)) => {
                IntVec3::Small([a, b, c])
            }
            _ => IntVec3::Big(Box::new(v)),
        }
    }

    /// The components as big integers.
    pub fn to_big(&self) -> [BigInt; 3] {
        match self {
            IntVec3::Small(v) => vec::to_big(v),
            IntVec3::Big(b) => (**b).clone(),
        }
    }

    /// Whether this is the zero vector.
    pub fn is_zero(&self) -> bool {
        match self {
            IntVec3::Small(v) => vec::is_zero(v),
            IntVec3::Big(b) => vec::is_zero(b),
        }
    }

    /// `−self`.
    pub fn neg(&self) -> IntVec3 {
        match self {
            IntVec3::Small(v) => IntVec3::Small(vec::neg(v)),
            IntVec3::Big(b) => IntVec3::Big(Box::new(vec::neg(b))),
        }
    }

    /// Sign of `self · other`.
    pub fn dot_sign(&self, other: &IntVec3) -> Sign {
        match (self, other) {
            (IntVec3::Small(a), IntVec3::Small(b)) => vec::dot_sign(&wide(a), &wide(b)),
            _ => vec::dot_sign(&self.to_big(), &other.to_big()),
        }
    }

    /// `self × other`, primitive.
    pub fn cross(&self, other: &IntVec3) -> IntVec3 {
        match (self, other) {
            (IntVec3::Small(a), IntVec3::Small(b)) => {
                IntVec3::from_i128(vec::cross(&wide(a), &wide(b)))
            }
            _ => IntVec3::from_big(vec::cross(&self.to_big(), &other.to_big())),
        }
    }

    /// `self + other` (of the primitive representatives), primitive. For two directions this is
    /// a direction strictly between them when they are not opposite.
    pub fn add(&self, other: &IntVec3) -> IntVec3 {
        match (self, other) {
            (IntVec3::Small(a), IntVec3::Small(b)) => {
                IntVec3::from_i128(vec::add(&wide(a), &wide(b)))
            }
            _ => IntVec3::from_big(vec::add(&self.to_big(), &other.to_big())),
        }
    }

    /// Sign of `det(a, b, c) = a · (b × c)`.
    pub fn det_sign(a: &IntVec3, b: &IntVec3, c: &IntVec3) -> Sign {
        if let (IntVec3::Small(a), IntVec3::Small(b), IntVec3::Small(c)) = (a, b, c) {
            return det3_sign_i64(a, b, c);
        }
        vec::triple_sign(&a.to_big(), &b.to_big(), &c.to_big())
    }

    /// Bits of the largest component.
    pub fn bits(&self) -> u64 {
        match self {
            IntVec3::Small(v) => v.iter().map(Int::bits).max().unwrap_or(0),
            IntVec3::Big(b) => b.iter().map(Int::bits).max().unwrap_or(0),
        }
    }
}

/// The components of a small vector in `i128`, where its products are proven to fit.
#[inline]
fn wide(v: &[i64; 3]) -> [i128; 3] {
    v.map(|x| x as i128)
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
