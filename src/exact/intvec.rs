//! Exact integer directions in R³, built on the number layer ([`super::num`]), with a
//! floating-point filter in front of every sign.
//!
//! Directions and plane normals on S² are built by cross products of cross products of
//! grid vectors: their bit size grows with the degree (a 47-bit grid gives 97-bit normals,
//! 195-bit vertices, 590-bit determinants). An [`IntVec3`] holds
//!
//! - its exact components in the narrowest width that holds them — `i64` below
//!   `2^`[`DIR_I64_BITS`], `i128` below `2^`[`DIR_I128_BITS`], [`I256`] below
//!   `2^`[`DIR_I256_BITS`], big integers beyond (one allocation per vector, never per
//!   operation, below that);
//! - an `f64` image of them scaled by a power of two (the largest component in `[1/2, 1]`),
//!   computed once from the exact components, with a relative error `≤ 2^-52` per component
//!   (plus `2^-1074` absolute where a component underflows).
//!
//! Constructions (`cross`, `add`, `neg`) are exact and **not** normalised: no gcd in the
//! hot paths. Two vectors of the same direction may have different components; the
//! identity of a direction (a hash key) is [`IntVec3::primitive`], and
//! [`IntVec3::same_direction`] compares two directions by cross-multiplication. Output
//! ([`IntVec3::to_primitive_big`]) is primitive.
//!
//! Every sign goes through the one filter ([`filter::filtered`]): the `f64` value decides
//! when it is farther from zero than its proven error bound
//! ([`DIR_DOT3_F64_ERROR`], [`DIR_DET3_F64_ERROR`], [`DIR_F64_ABS_ERROR`]; derivations in
//! [`super::num::bounds`]); otherwise the exact value is computed in the narrowest width
//! its bit bound allows — `i128` when the product bound is below `2^126`, [`I256`] below
//! `2^254`, big integers beyond — and counted ([`stats`]).
//!
//! | operation | exact width | filter |
//! |---|---|---|
//! | `a · b` sign | `bits(a) + bits(b) + 2` | `|d̃| > DIR_DOT3_F64_ERROR · Σ|ãᵢ b̃ᵢ| + DIR_F64_ABS_ERROR` |
//! | `det(a, b, c)` sign | `bits(a) + bits(b) + bits(c) + 3` (all below `2^40`: `i128` directly) | `|d̃| > DIR_DET3_F64_ERROR · permanent + DIR_F64_ABS_ERROR` |
//! | `a × b` | `bits(a) + bits(b) + 1` | none (a construction) |
//! | same direction | `bits(a) + bits(b) + 1` | a certainly nonzero `f64` 2×2 minor, or a certainly negative dot |

use super::Sign;
use super::num::bounds::{
    DET3_I128_BITS, DIR_DET3_F64_ERROR, DIR_DOT3_F64_ERROR, DIR_F64_ABS_ERROR, DIR_I64_BITS,
    DIR_I128_BITS, DIR_I256_BITS,
};
use super::num::stats::{self, Predicate};
use super::num::{I256, Int, filter, vec};
use num_bigint::BigInt;
use num_traits::ToPrimitive;
use std::cmp::Ordering;
use std::hash::{Hash, Hasher};

/// An integer vector of R³, exact, with its filtered `f64` image (see the module docs).
#[derive(Clone, Debug)]
pub struct IntVec3 {
    repr: Repr,
    /// Bits of the largest component (0 for the zero vector).
    bits: u32,
    /// Known to be primitive (gcd 1, or zero).
    primitive: bool,
    /// The components times `2^-bits`, each within `2^-52` relative (`2^-1074` absolute).
    approx: [f64; 3],
}

/// The exact components, in the narrowest width that holds them (so that equal vectors
/// have equal representations).
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
enum Repr {
    Small([i64; 3]),
    Mid([i128; 3]),
    Wide(Box<[I256; 3]>),
    Big(Box<[BigInt; 3]>),
}

impl PartialEq for IntVec3 {
    fn eq(&self, o: &IntVec3) -> bool {
        self.repr == o.repr
    }
}
impl Eq for IntVec3 {}
impl Hash for IntVec3 {
    fn hash<H: Hasher>(&self, h: &mut H) {
        self.repr.hash(h)
    }
}
impl PartialOrd for IntVec3 {
    fn partial_cmp(&self, o: &IntVec3) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for IntVec3 {
    fn cmp(&self, o: &IntVec3) -> Ordering {
        self.repr.cmp(&o.repr)
    }
}

/// The sign of `det(a, b, c)` for components below `2^62` in absolute value, exactly in
/// machine integers: `i128` when every component is below `2^40` (each product of three
/// below `2^120`, the six-term sum below `2^123`), otherwise the `f64` filter with a proven
/// error bound and, when it cannot decide, 256-bit integers (each product below `2^186`,
/// the sum below `2^189`); never a big integer. A filter failure counts against `p`.
#[inline]
pub(crate) fn det3_sign_i64(p: Predicate, a: &[i64; 3], b: &[i64; 3], c: &[i64; 3]) -> Sign {
    const B: i64 = 1 << DET3_I128_BITS;
    if a.iter().chain(b).chain(c).all(|x| x.abs() < B) {
        let m = |v: &[i64; 3]| v.map(|x| x as i128);
        return Sign::of(&vec::det3(&m(a), &m(b), &m(c)));
    }
    filter::filtered(
        || filter::det3_f64(a, b, c),
        || {
            stats::failure(p);
            let m = |v: &[i64; 3]| v.map(I256::from);
            Sign::of(&vec::det3(&m(a), &m(b), &m(c)))
        },
    )
}

/// `2^k` for `k ≤ 0` (0 below the subnormal range).
#[inline]
fn pow2(k: i64) -> f64 {
    if k >= -1022 {
        f64::from_bits(((1023 + k) as u64) << 52)
    } else if k >= -1074 {
        f64::from_bits(1u64 << (k + 1074))
    } else {
        0.0
    }
}

/// `x · 2^-e` as `f64` for `|x| < 2^e`, from the top 63 bits `t = ⌊x / 2^s⌋` of `x` (`s`
/// the bits dropped): relative error `≤ 2^-53 + 2^-62` (the rounding of `t` to nearest, in
/// one instruction, and the dropped bits: `|x − t·2^s| < 2^s ≤ 2^-62 |x|`), absolute
/// `≤ 2^-1074` where the result underflows.
#[inline]
fn scaled(t: i64, s: u64, e: u32) -> f64 {
    if t == 0 {
        return 0.0;
    }
    let bt = 64 - t.unsigned_abs().leading_zeros() as i64;
    // m = t · 2^-bt in [1/2, 1] (an exact scaling of the rounded t), then · 2^(bt + s − e) ≤ 1
    let m = (t as f64) * pow2(-bt);
    m * pow2(bt + s as i64 - e as i64)
}

#[inline]
fn approx_i64(v: &[i64; 3], e: u32) -> [f64; 3] {
    [scaled(v[0], 0, e), scaled(v[1], 0, e), scaled(v[2], 0, e)]
}

#[inline]
fn approx_i128(v: &[i128; 3], e: u32) -> [f64; 3] {
    let one = |x: i128| {
        let s = Int::bits(&x).saturating_sub(63);
        scaled((x >> s) as i64, s, e)
    };
    [one(v[0]), one(v[1]), one(v[2])]
}

fn approx_i256(v: &[I256; 3], e: u32) -> [f64; 3] {
    v.map(|x| {
        let s = Int::bits(&x).saturating_sub(63);
        scaled((x >> s as u32).as_i64(), s, e)
    })
}

fn approx_big(v: &[BigInt; 3], e: u32) -> [f64; 3] {
    v.each_ref().map(|x| {
        let s = x.bits().saturating_sub(63);
        let t: BigInt = x >> s;
        scaled(t.to_i64().expect("63 bits fit i64"), s, e)
    })
}

impl IntVec3 {
    fn small(v: [i64; 3]) -> IntVec3 {
        let bits = v.iter().map(Int::bits).max().unwrap_or(0) as u32;
        IntVec3 {
            approx: approx_i64(&v, bits),
            bits,
            primitive: false,
            repr: Repr::Small(v),
        }
    }

    /// The vector `v`, as it is (not normalised), in the narrowest width.
    fn raw_i128(v: [i128; 3]) -> IntVec3 {
        let bits = v.iter().map(Int::bits).max().unwrap_or(0) as u32;
        let approx = approx_i128(&v, bits);
        let repr = if bits as u64 <= DIR_I64_BITS {
            Repr::Small(v.map(|c| c as i64))
        } else if bits as u64 <= DIR_I128_BITS {
            Repr::Mid(v)
        } else {
            Repr::Wide(Box::new(v.map(I256::from)))
        };
        IntVec3 {
            repr,
            bits,
            primitive: false,
            approx,
        }
    }

    fn raw_i256(v: [I256; 3]) -> IntVec3 {
        let bits = v.iter().map(Int::bits).max().unwrap_or(0) as u32;
        if bits as u64 <= DIR_I128_BITS {
            return IntVec3::raw_i128(v.map(|x| x.as_i128()));
        }
        let approx = approx_i256(&v, bits);
        let repr = if bits as u64 <= DIR_I256_BITS {
            Repr::Wide(Box::new(v))
        } else {
            Repr::Big(Box::new(vec::to_big(&v)))
        };
        IntVec3 {
            repr,
            bits,
            primitive: false,
            approx,
        }
    }

    fn raw_big(v: [BigInt; 3]) -> IntVec3 {
        let bits = v.iter().map(|x| x.bits()).max().unwrap_or(0);
        if bits <= DIR_I128_BITS {
            return IntVec3::raw_i128(v.map(|x| x.to_i128().expect("fits i128")));
        }
        if bits <= DIR_I256_BITS {
            return IntVec3::raw_i256(v.map(|x| I256::from_bigint(&x).expect("fits I256")));
        }
        let approx = approx_big(&v, bits as u32);
        IntVec3 {
            repr: Repr::Big(Box::new(v)),
            bits: bits as u32,
            primitive: false,
            approx,
        }
    }

    /// The primitive vector with the direction of `v` (zero stays zero).
    pub fn from_i128(v: [i128; 3]) -> IntVec3 {
        IntVec3::raw_i128(vec::primitive(v)).known_primitive()
    }

    fn known_primitive(mut self) -> IntVec3 {
        self.primitive = true;
        self
    }

    /// The primitive vector with the direction of `v`.
    pub fn from_big(v: [BigInt; 3]) -> IntVec3 {
        IntVec3::raw_big(vec::primitive(v)).known_primitive()
    }

    /// The vector `v` exactly as given (not normalised).
    pub fn from_i64_exact(v: [i64; 3]) -> IntVec3 {
        if v.iter().all(|x| x.unsigned_abs() < 1u64 << DIR_I64_BITS) {
            IntVec3::small(v)
        } else {
            IntVec3::raw_i128(v.map(|x| x as i128))
        }
    }

    /// The primitive vector of this direction: the identity of the direction (equal for
    /// all positive multiples; a gcd per component).
    pub fn primitive(&self) -> IntVec3 {
        if self.primitive {
            return self.clone();
        }
        let p = match &self.repr {
            Repr::Small(v) => IntVec3::small(vec::primitive(*v)),
            Repr::Mid(v) => IntVec3::raw_i128(vec::primitive(*v)),
            Repr::Wide(v) => IntVec3::raw_i256(vec::primitive(**v)),
            Repr::Big(v) => IntVec3::raw_big(vec::primitive((**v).clone())),
        };
        p.known_primitive()
    }

    /// The components as big integers, as they are.
    pub fn to_big(&self) -> [BigInt; 3] {
        match &self.repr {
            Repr::Small(v) => vec::to_big(v),
            Repr::Mid(v) => vec::to_big(v),
            Repr::Wide(v) => vec::to_big(v),
            Repr::Big(b) => (**b).clone(),
        }
    }

    /// The components of the primitive vector of this direction, as big integers.
    pub fn to_primitive_big(&self) -> [BigInt; 3] {
        self.primitive().to_big()
    }

    /// The components in `i128` (the caller knows `bits ≤ 127`).
    #[inline]
    fn i128s(&self) -> [i128; 3] {
        match &self.repr {
            Repr::Small(v) => v.map(|x| x as i128),
            Repr::Mid(v) => *v,
            _ => unreachable!("components beyond i128"),
        }
    }

    /// The components in `I256` (the caller knows `bits ≤ 255`).
    #[inline]
    fn i256s(&self) -> [I256; 3] {
        match &self.repr {
            Repr::Small(v) => v.map(I256::from),
            Repr::Mid(v) => v.map(I256::from),
            Repr::Wide(v) => **v,
            Repr::Big(_) => unreachable!("components beyond I256"),
        }
    }

    /// Whether this is the zero vector.
    pub fn is_zero(&self) -> bool {
        self.bits == 0
    }

    /// `−self`.
    pub fn neg(&self) -> IntVec3 {
        let repr = match &self.repr {
            Repr::Small(v) => Repr::Small(vec::neg(v)),
            Repr::Mid(v) => Repr::Mid(vec::neg(v)),
            Repr::Wide(v) => Repr::Wide(Box::new(vec::neg(v))),
            Repr::Big(b) => Repr::Big(Box::new(vec::neg(b))),
        };
        IntVec3 {
            repr,
            bits: self.bits,
            primitive: self.primitive,
            approx: self.approx.map(|x| -x),
        }
    }

    /// Sign of `self · other`.
    pub fn dot_sign(&self, other: &IntVec3) -> Sign {
        stats::call(Predicate::DirDot3);
        if let (Repr::Small(a), Repr::Small(b)) = (&self.repr, &other.repr) {
            // below 2^62: three products below 2^124, the sum below 2^126, exact in i128
            return vec::dot_sign(&a.map(|x| x as i128), &b.map(|x| x as i128));
        }
        let (a, b) = (&self.approx, &other.approx);
        filter::filtered(
            || {
                let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
                let p = (a[0] * b[0]).abs() + (a[1] * b[1]).abs() + (a[2] * b[2]).abs();
                filter::certain_sign(d, DIR_DOT3_F64_ERROR * p + DIR_F64_ABS_ERROR)
            },
            || {
                stats::failure(Predicate::DirDot3);
                let need = self.bits as u64 + other.bits as u64 + 2;
                if need <= DIR_I128_BITS {
                    vec::dot_sign(&self.i128s(), &other.i128s())
                } else if need <= DIR_I256_BITS {
                    vec::dot_sign(&self.i256s(), &other.i256s())
                } else {
                    stats::big(Predicate::DirDot3);
                    vec::dot_sign(&self.to_big(), &other.to_big())
                }
            },
        )
    }

    /// `self × other`, exact (not normalised).
    pub fn cross(&self, other: &IntVec3) -> IntVec3 {
        let need = self.bits as u64 + other.bits as u64 + 1;
        if need <= DIR_I128_BITS {
            IntVec3::raw_i128(vec::cross(&self.i128s(), &other.i128s()))
        } else if need <= DIR_I256_BITS {
            IntVec3::raw_i256(vec::cross(&self.i256s(), &other.i256s()))
        } else {
            IntVec3::raw_big(vec::cross(&self.to_big(), &other.to_big()))
        }
    }

    /// `self + other`, exact (not normalised). For two directions of equal length class this
    /// is a direction strictly between them when they are not opposite.
    pub fn add(&self, other: &IntVec3) -> IntVec3 {
        let need = self.bits.max(other.bits) as u64 + 1;
        if need <= DIR_I128_BITS {
            IntVec3::raw_i128(vec::add(&self.i128s(), &other.i128s()))
        } else if need <= DIR_I256_BITS {
            IntVec3::raw_i256(vec::add(&self.i256s(), &other.i256s()))
        } else {
            IntVec3::raw_big(vec::add(&self.to_big(), &other.to_big()))
        }
    }

    /// Sign of `det(a, b, c) = a · (b × c)`.
    pub fn det_sign(a: &IntVec3, b: &IntVec3, c: &IntVec3) -> Sign {
        stats::call(Predicate::DirDet3);
        if let (Repr::Small(p), Repr::Small(q), Repr::Small(r)) = (&a.repr, &b.repr, &c.repr) {
            return det3_sign_i64(Predicate::DirDet3, p, q, r);
        }
        let (p, q, r) = (&a.approx, &b.approx, &c.approx);
        filter::filtered(
            || {
                let d = p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0])
                    + p[2] * (q[0] * r[1] - q[1] * r[0]);
                let perm = p[0].abs() * ((q[1] * r[2]).abs() + (q[2] * r[1]).abs())
                    + p[1].abs() * ((q[0] * r[2]).abs() + (q[2] * r[0]).abs())
                    + p[2].abs() * ((q[0] * r[1]).abs() + (q[1] * r[0]).abs());
                filter::certain_sign(d, DIR_DET3_F64_ERROR * perm + DIR_F64_ABS_ERROR)
            },
            || {
                stats::failure(Predicate::DirDet3);
                let need = a.bits as u64 + b.bits as u64 + c.bits as u64 + 3;
                if need <= DIR_I128_BITS {
                    vec::triple_sign(&a.i128s(), &b.i128s(), &c.i128s())
                } else if need <= DIR_I256_BITS {
                    vec::triple_sign(&a.i256s(), &b.i256s(), &c.i256s())
                } else {
                    stats::big(Predicate::DirDet3);
                    vec::triple_sign(&a.to_big(), &b.to_big(), &c.to_big())
                }
            },
        )
    }

    /// Whether two nonzero vectors have the same direction (parallel, same sense), by
    /// cross-multiplication: no normalisation.
    pub fn same_direction(&self, o: &IntVec3) -> bool {
        stats::call(Predicate::DirSame);
        if self.repr == o.repr {
            return true;
        }
        if let (Repr::Small(a), Repr::Small(b)) = (&self.repr, &o.repr) {
            // two products below 2^124: the cross product exactly in i128
            let w = |v: &[i64; 3]| v.map(|x| x as i128);
            return vec::is_zero(&vec::cross(&w(a), &w(b)))
                && vec::dot_sign(&w(a), &w(b)).is_positive();
        }
        let (a, b) = (&self.approx, &o.approx);
        let minor = |i: usize, j: usize| {
            let m = a[i] * b[j] - a[j] * b[i];
            let p = (a[i] * b[j]).abs() + (a[j] * b[i]).abs();
            filter::certain_sign(m, DIR_DOT3_F64_ERROR * p + DIR_F64_ABS_ERROR)
        };
        let certainly_not = |s: Option<Sign>| matches!(s, Some(x) if !x.is_zero());
        if certainly_not(minor(0, 1)) || certainly_not(minor(0, 2)) || certainly_not(minor(1, 2)) {
            return false;
        }
        stats::failure(Predicate::DirSame);
        let need = self.bits as u64 + o.bits as u64 + 2;
        let parallel = if need <= DIR_I128_BITS {
            vec::is_zero(&vec::cross(&self.i128s(), &o.i128s()))
        } else if need <= DIR_I256_BITS {
            vec::is_zero(&vec::cross(&self.i256s(), &o.i256s()))
        } else {
            stats::big(Predicate::DirSame);
            vec::is_zero(&vec::cross(&self.to_big(), &o.to_big()))
        };
        parallel && self.dot_sign(o).is_positive()
    }

    /// The components times `2^-bits`, each within `2^-52` relative (`2^-1074` absolute):
    /// the image the filter works on.
    pub fn approx(&self) -> [f64; 3] {
        self.approx
    }

    /// Bits of the largest component.
    pub fn bits(&self) -> u64 {
        self.bits as u64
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
                assert_eq!(
                    det3_sign_i64(Predicate::DirDet3, &a, &b, &c),
                    Sign::of(&d),
                    "{a:?} {b:?} {c:?}"
                );
            }
        }
        let m = (1i64 << 62) - 1;
        assert_eq!(
            det3_sign_i64(Predicate::DirDet3, &[m, 0, 0], &[0, m, 0], &[0, 0, m]),
            Sign::Positive
        );
        assert_eq!(
            det3_sign_i64(Predicate::DirDet3, &[m, m, 0], &[m, m - 1, 0], &[0, 0, -m]),
            Sign::Positive
        );
    }

    #[test]
    fn primitive_and_widening() {
        assert_eq!(
            IntVec3::from_i128([4, -6, 8]),
            IntVec3::from_i64_exact([2, -3, 4])
        );
        let big = IntVec3::from_i128([1 << 70, 3, 0]);
        assert!(matches!(big.repr, Repr::Mid(_)));
        assert!(matches!(
            IntVec3::from_i128([i128::MAX, 3, 0]).repr,
            Repr::Wide(_)
        ));
        let x = IntVec3::from_i64_exact([1, 0, 0]);
        let y = IntVec3::from_i64_exact([0, 1, 0]);
        assert_eq!(x.cross(&y), IntVec3::from_i64_exact([0, 0, 1]));
        assert_eq!(IntVec3::det_sign(&x, &y, &x.cross(&y)), Sign::Positive);
        assert_eq!(x.dot_sign(&y), Sign::Zero);
        // near-degenerate determinant with large components: the filter must defer to BigInt
        let m = (1i64 << 61) + 1;
        let a = IntVec3::from_i64_exact([m, m - 1, 0]);
        let b = IntVec3::from_i64_exact([m - 1, m - 2, 0]);
        let c = IntVec3::from_i64_exact([0, 0, 1]);
        assert_eq!(IntVec3::det_sign(&a, &b, &c), Sign::Negative);
        let bb = IntVec3::raw_big(a.to_big());
        assert_eq!(IntVec3::det_sign(&bb, &b, &c), Sign::Negative);
        assert_eq!(a.cross(&b).bits(), 1);
    }
}
