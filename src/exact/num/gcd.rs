//! The one gcd of the number layer: binary (Stein) on machine words, Lehmer on big integers.
//!
//! Every primitive vector, reduced fraction and normalised row of the crate divides by a gcd
//! computed here ([`super::Int::gcd`] on every width, [`gcd_big`] on big integers).

use num_bigint::{BigInt, BigUint};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{Signed, ToPrimitive, Zero};

/// Binary (Stein) gcd on an unsigned machine type: no division.
macro_rules! binary_gcd {
    ($name:ident, $u:ty, $zero:expr) => {
        #[inline]
        pub(crate) fn $name(mut a: $u, mut b: $u) -> $u {
            if a == $zero {
                return b;
            }
            if b == $zero {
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
                if b == $zero {
                    break;
                }
            }
            a << shift
        }
    };
}

binary_gcd!(gcd_u64, u64, 0u64);
binary_gcd!(gcd_u128_slow, u128, 0u128);
binary_gcd!(gcd_u256, ethnum::U256, ethnum::U256::ZERO);

/// The gcd of two `u128`s: the 64-bit binary gcd when both fit 64 bits; otherwise one
/// Euclidean remainder first (it removes the size difference of unbalanced operands — the
/// usual case when a vector's gcd is accumulated — in one division, where the binary gcd
/// takes a pass per bit), then the binary gcd on whatever width the pair then needs.
#[inline]
pub(crate) fn gcd_u128(a: u128, b: u128) -> u128 {
    if (a | b) >> 64 == 0 {
        return gcd_u64(a as u64, b as u64) as u128;
    }
    let (a, b) = if a < b { (b, a) } else { (a, b) };
    if b == 0 {
        return a;
    }
    let r = a % b;
    if (b | r) >> 64 == 0 {
        gcd_u64(b as u64, r as u64) as u128
    } else {
        gcd_u128_slow(b, r)
    }
}

/// The non-negative gcd of two big integers, by Lehmer's algorithm.
///
/// num-bigint's `gcd` is Stein's binary algorithm, which removes about one bit per pass over
/// the larger number: `gcd(9, 10^3352)` costs ~11,000 passes of 200 words (a millisecond),
/// a rows file of such numbers took seconds to read, and on a model with a 1,400-bit grid
/// 72% of `partition --motion infinitesimal --method rays` was spent there (fuzz, `perf`).
/// Here a Euclidean remainder is taken while one operand has 64 or more bits more than the
/// other (each `O(n·m)` and removing at least 64 bits), numbers that fit in 64 bits finish
/// with the machine gcd, and operands of about the same size take Lehmer's steps (Knuth,
/// TAOCP vol. 2, §4.5.2, Algorithm L): the quotients of the leading 63 bits, while they are
/// provably those of the whole numbers, are composed into a 2×2 cofactor matrix applied to
/// both numbers at once, removing ~30 bits per pass of four word-by-bignum products.
///
/// ```
/// use apart::exact::num::gcd_big;
/// use num_bigint::BigInt;
/// let big = num_traits::pow(BigInt::from(10), 3352) * 3;
/// assert_eq!(gcd_big(&BigInt::from(-9), &big), BigInt::from(3));
/// assert_eq!(gcd_big(&BigInt::from(0), &BigInt::from(-4)), BigInt::from(4));
/// ```
pub fn gcd_big(a: &BigInt, b: &BigInt) -> BigInt {
    BigInt::from(gcd_biguint(a.magnitude().clone(), b.magnitude().clone()))
}

fn gcd_biguint(mut a: BigUint, mut b: BigUint) -> BigUint {
    loop {
        if a < b {
            std::mem::swap(&mut a, &mut b);
        }
        if b.is_zero() {
            return a;
        }
        if let (Some(x), Some(y)) = (a.to_u64(), b.to_u64()) {
            return BigUint::from(Integer::gcd(&x, &y));
        }
        if a.bits() >= b.bits() + 64 || b.bits() <= 64 {
            a %= &b;
            continue;
        }
        match lehmer_matrix(&a, &b) {
            None => a %= &b,
            Some([p, q, r, s]) => {
                let (na, nb) = (apply_row(&a, &b, p, q), apply_row(&a, &b, r, s));
                a = na;
                b = nb;
            }
        }
    }
}

/// The cofactors `[A, B, C, D]` (`|·| ≤ 2^63`, bounded by the leading digits) of Lehmer's inner
/// loop on the leading 63 bits of `a ≥ b` (`b` within 64 bits of `a`'s size): the pair
/// `(A·a + B·b, C·a + D·b)` is a pair of consecutive remainders of Euclid's algorithm on
/// `(a, b)`. `None` when not even the first quotient is certain (then one Euclidean step
/// is taken).
fn lehmer_matrix(a: &BigUint, b: &BigUint) -> Option<[i128; 4]> {
    let shift = a.bits().saturating_sub(63);
    let mut x = (a >> shift).to_u64().expect("63 bits") as i128;
    let mut y = (b >> shift).to_u64().expect("63 bits") as i128;
    let (mut p, mut q, mut r, mut s) = (1i128, 0i128, 0i128, 1i128);
    // the quotient is the whole numbers' one when both ends of the interval holding
    // `a / b` give it (Knuth's test; the ends are kept non-negative, so that integer
    // division is the floor)
    loop {
        if y + r <= 0 || y + s <= 0 || x + p < 0 || x + q < 0 {
            break;
        }
        let q1 = (x + p) / (y + r);
        let q2 = (x + q) / (y + s);
        if q1 != q2 {
            break;
        }
        let t = p - q1 * r;
        p = r;
        r = t;
        let t = q - q1 * s;
        q = s;
        s = t;
        let t = x - q1 * y;
        x = y;
        y = t;
    }
    if q == 0 {
        return None;
    }
    Some([p, q, r, s])
}

/// `p·a + q·b` for cofactors of opposite signs (or one zero) whose combination is known
/// to be non-negative.
fn apply_row(a: &BigUint, b: &BigUint, p: i128, q: i128) -> BigUint {
    let (pa, qb) = (a * p.unsigned_abs(), b * q.unsigned_abs());
    match (p < 0, q < 0) {
        (false, false) => pa + qb,
        (false, true) => pa - qb,
        (true, false) => qb - pa,
        (true, true) => unreachable!("Lehmer cofactors alternate in sign"),
    }
}

/// The non-negative lcm of two big integers (0 when either is 0), by [`gcd_big`].
pub fn lcm_big(a: &BigInt, b: &BigInt) -> BigInt {
    if a.is_zero() || b.is_zero() {
        return <BigInt as Zero>::zero();
    }
    Signed::abs(&(a / gcd_big(a, b) * b))
}

/// `n / d` in lowest terms with a positive denominator, reduced by [`gcd_big`] (what
/// `BigRational::new` does with Stein's gcd). Panics when `d` is zero, as `new` does.
pub fn ratio_big(n: BigInt, d: BigInt) -> BigRational {
    assert!(!d.is_zero(), "zero denominator");
    let g = gcd_big(&n, &d);
    let (mut n, mut d) = (n / &g, d / &g);
    if d.is_negative() {
        n = -n;
        d = -d;
    }
    BigRational::new_raw(n, d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_traits::One;

    #[test]
    fn binary_gcd_agrees_with_euclid() {
        for (a, b) in [
            (0u64, 5u64),
            (12, 18),
            (1 << 40, 3 << 20),
            (u64::MAX, 3),
            (17, 17),
        ] {
            let (mut x, mut y) = (a as u128, b as u128);
            while y != 0 {
                let t = x % y;
                x = y;
                y = t;
            }
            assert_eq!(gcd_u64(a, b) as u128, x);
            assert_eq!(gcd_u128((a as u128) << 70, (b as u128) << 70), x << 70);
        }
    }

    /// `gcd_big`, `lcm_big` and `ratio_big` agree with num's on operands of every relative
    /// size and sign (the fast paths: unbalanced, machine-sized, balanced, zero).
    #[test]
    fn big_gcd_agrees_with_num() {
        fn next(x: &mut u64) -> u64 {
            *x ^= *x << 13;
            *x ^= *x >> 7;
            *x ^= *x << 17;
            *x
        }
        fn make(x: &mut u64, limbs: u64) -> BigInt {
            let mut v = <BigInt as Zero>::zero();
            for _ in 0..limbs {
                v = (v << 64) + BigInt::from(next(x));
            }
            if next(x) % 2 == 0 { -v } else { v }
        }
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..400 {
            let (la, lb, lc) = (next(&mut x) % 12, next(&mut x) % 12, next(&mut x) % 4);
            let common = make(&mut x, lc);
            let a = make(&mut x, la) * &common;
            let b = make(&mut x, lb) * &common;
            assert_eq!(gcd_big(&a, &b), Integer::gcd(&a, &b), "{a} {b}");
            assert_eq!(lcm_big(&a, &b), Integer::lcm(&a, &b), "{a} {b}");
            if !b.is_zero() {
                let r = ratio_big(a.clone(), b.clone());
                assert_eq!(r, BigRational::new(a.clone(), b.clone()));
                assert!(Signed::is_positive(r.denom()));
                assert_eq!(gcd_big(r.numer(), r.denom()), <BigInt as One>::one());
            }
        }
    }

    /// Lehmer's steps on operands of the same size, where they act: random balanced pairs
    /// with common factors, consecutive Fibonacci numbers (the most quotient steps), equal
    /// and adjacent numbers, powers of two, and numbers whose leading 63 bits agree.
    #[test]
    fn lehmer_gcd_agrees_with_num_on_balanced_operands() {
        let mut x: u64 = 0x2545_F491_4F6C_DD1D;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let mut make = |limbs: u64| {
            let mut v = BigUint::zero();
            for _ in 0..limbs {
                v = (v << 64) + BigUint::from(next());
            }
            v
        };
        let mut pairs: Vec<(BigUint, BigUint)> = Vec::new();
        for k in 0..300u64 {
            let limbs = 2 + k % 30;
            let common = make(k % 5);
            let (a, b) = (make(limbs), make(limbs));
            pairs.push((&a * &common, &b * &common));
            // the same leading bits, different tails
            let c = (&a >> 100u32 << 100u32) + make(1);
            pairs.push((a.clone(), c));
            pairs.push((a.clone(), &a + 1u32));
            pairs.push((a.clone(), a.clone()));
        }
        let (mut f0, mut f1) = (BigUint::one(), BigUint::one());
        for _ in 0..3000 {
            let f2 = &f0 + &f1;
            f0 = std::mem::replace(&mut f1, f2);
        }
        pairs.push((f1.clone(), f0.clone()));
        pairs.push((&f1 * 6u32, &f0 * 6u32));
        pairs.push((BigUint::one() << 1000u32, BigUint::one() << 999u32));
        pairs.push((
            (BigUint::one() << 1000u32) - 1u32,
            (BigUint::one() << 999u32) - 1u32,
        ));
        for (a, b) in pairs {
            let (ia, ib) = (BigInt::from(a.clone()), -BigInt::from(b.clone()));
            assert_eq!(
                gcd_big(&ia, &ib),
                BigInt::from(Integer::gcd(&a, &b)),
                "{a} {b}"
            );
            assert_eq!(
                gcd_big(&ib, &ia),
                BigInt::from(Integer::gcd(&a, &b)),
                "{b} {a}"
            );
        }
    }
}
