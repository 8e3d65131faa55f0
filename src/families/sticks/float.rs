//! SGAL's floating-point pin coordinates, reproduced exactly and on every platform.
//!
//! The SGAL stick mazes (`efifogel/sgal`, `data/puzzles/stick_maze/`) write the vertex of
//! angle `θ_j` of a pin as the decimal `%.15g` of a double: in C terms
//! `center + sign * 0.3 * cos(2 * M_PI * j / N)` (and `sin` for the other coordinate),
//! printed with 15 significant digits. Every coordinate of the 4-, 8-, 16- and 32-segment
//! files is this number, digit for digit (checked in `tests/fixtures3d/sticks.rs`).
//!
//! Two things make such a number depend on the platform, and both are fixed here:
//!
//! - `cos` and `sin` of the C library are not correctly rounded (glibc 2.36 differs from the
//!   correctly rounded value by one unit in the last place for 92 of the 32,634 angles
//!   `2πj/N`, `3 ≤ N ≤ 256`, though for none with N = 4, 8, 16 or 32), and Rust's
//!   `f64::cos` is whatever the platform's library gives. [`cos_sin`] returns the correctly
//!   rounded values, computed in big-integer fixed point (a Taylor series with a proven error
//!   bound, the precision doubled until the rounding is certain, as in CRlibm or MPFR's Ziv
//!   loop);
//! - `%.15g` rounds the exact binary value of the double to 15 significant digits, ties to
//!   even (glibc's default rounding mode). [`round_significant`] does that exactly, on
//!   rationals, never through a float formatter.
//!
//! The arithmetic between them (`2π·j`, `/N`, `0.3·c`, `center + …`) is IEEE 754 double
//! arithmetic, the same everywhere.

use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// The binary value of a finite double as `(m, e)` with `x = m · 2^e` exactly.
fn decompose(x: f64) -> (BigInt, i64) {
    debug_assert!(x.is_finite());
    let bits = x.to_bits();
    let negative = bits >> 63 == 1;
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let frac = bits & ((1u64 << 52) - 1);
    let (m, e) = if exp == 0 {
        (frac, -1074) // subnormal (or zero)
    } else {
        (frac | (1u64 << 52), exp - 1075)
    };
    let m = BigInt::from(m);
    (if negative { -m } else { m }, e)
}

/// The exact rational value of a finite double.
///
/// ```
/// use apart::families::sticks::exact_value;
/// use num_rational::BigRational;
/// assert_eq!(exact_value(0.375), BigRational::new(3.into(), 8.into()));
/// // 0.1 is not 1/10 but the nearest double
/// assert_eq!(exact_value(0.1), BigRational::new(3602879701896397u64.into(), (1u64 << 55).into()));
/// ```
pub fn exact_value(x: f64) -> BigRational {
    assert!(x.is_finite(), "a finite double, got {x}");
    let (m, e) = decompose(x);
    if e >= 0 {
        BigRational::from_integer(m << e as usize)
    } else {
        BigRational::new(m, BigInt::one() << (-e) as usize)
    }
}

/// `cos x` and `sin x`, each correctly rounded to the nearest double (round to nearest).
///
/// Arguments: a finite `x` with `|x| < 16` (the pins use `0 ≤ x < 2π`).
/// Returns: `(cos x, sin x)`, the doubles nearest to the exact values of the exact value of
/// `x` (neither is ever a tie: for `x ≠ 0` both are transcendental).
///
/// Complexity: a Taylor series in fixed point of `p = 192` bits (doubled until the rounding
/// is certain; never needed beyond 192 for the pins' angles): about 60 terms, each one
/// big-integer product and division of `p`-bit numbers.
///
/// ```
/// use apart::families::sticks::cos_sin;
/// assert_eq!(cos_sin(0.0), (1.0, 0.0));
/// let (c, s) = cos_sin(std::f64::consts::FRAC_PI_4);
/// assert_eq!((c, s), (0.7071067811865476, 0.7071067811865475));
/// ```
///
/// # Panics
/// If `x` is not finite or `|x| ≥ 16`.
pub fn cos_sin(x: f64) -> (f64, f64) {
    assert!(
        x.is_finite() && x.abs() < 16.0,
        "cos_sin: |x| < 16, got {x}"
    );
    if x == 0.0 {
        return (1.0, 0.0);
    }
    let mut p = 192;
    loop {
        if let Some(r) = cos_sin_at(x, p) {
            return r;
        }
        p *= 2;
    }
}

/// One attempt of [`cos_sin`] in fixed point with `p` fractional bits: `None` when the
/// error bound does not decide a rounding.
fn cos_sin_at(x: f64, p: usize) -> Option<(f64, f64)> {
    let (m, e) = decompose(x);
    // X = x · 2^p, truncated (exact for every x ≥ 2^(−p−52)); error < 1 unit
    let shift = e + p as i64;
    let xs = if shift >= 0 {
        m << shift as usize
    } else {
        m >> (-shift) as usize
    };
    let one = BigInt::one() << p;
    let (mut c, mut s) = (BigInt::zero(), BigInt::zero());
    let mut term = one; // x^k / k!, k = 0
    let mut k: u64 = 0;
    loop {
        match k % 4 {
            0 => c += &term,
            1 => s += &term,
            2 => c -= &term,
            _ => s -= &term,
        }
        k += 1;
        term = (&term * &xs) / (BigInt::from(k) << p);
        if term.is_zero() {
            break;
        }
    }
    // Error of each computed term (units of 2^−p): δ_k ≤ δ_{k−1}·|x|/k + 1 (the truncated
    // division) plus the effect of X's error (under one unit, times |x|^k/k!), so
    // δ_k ≤ 2·Σ_j 16^j/j! < 2e^16 < 2^25. The loop stops at the first computed term 0, so the
    // true term is below 2^25 + 1 units, i.e. |x|^k/k! < 2^(26−p) ≤ 2^−166, which needs
    // k > 4|x| (|x| < 16); past that the terms fall by more than half each step, so the
    // true tail is below twice the last true term. Each sum is off by less than
    // (k + 4)·2^25 units.
    let err = BigInt::from(k + 4) << 25;
    Some((nearest_f64(&c, p, &err)?, nearest_f64(&s, p, &err)?))
}

/// The double nearest to `v · 2^−p` when every value within `err · 2^−p` of it rounds to the
/// same double; `None` otherwise. Only for results of magnitude at least `2^−1000` (normal
/// doubles; `cos` and `sin` of a nonzero `|x| < 16` are above `10^−17`).
fn nearest_f64(v: &BigInt, p: usize, err: &BigInt) -> Option<f64> {
    let a = v.abs();
    let len = a.bits();
    // enough bits beyond the 53 of the result for the error to stay below an eighth of its
    // last place (a power of two as result: the binade below has a last place half as big)
    if len < 53 + err.bits() + 4 {
        return None;
    }
    let q = len - 53;
    let mant: BigInt = &a >> q as usize;
    let rest = &a - (&mant << q as usize);
    let half = BigInt::one() << (q - 1) as usize;
    let mant = if &rest + err < half {
        mant
    } else if &rest - err > half {
        mant + 1
    } else {
        return None;
    };
    let m = u64::try_from(&mant).expect("a 53-bit mantissa (or 2^53)");
    let exp = q as i64 - p as i64;
    assert!(exp > -1000 && exp < 900, "cos_sin: result out of range");
    let scale = f64::from_bits(((1023 + exp) as u64) << 52);
    let r = m as f64 * scale; // exact: m ≤ 2^53 and a power of two in the normal range
    Some(if v.sign() == Sign::Minus { -r } else { r })
}

/// The exact value of the double `x` rounded to `digits` significant decimal digits, ties
/// to even: the number C's `printf("%.*g", digits, x)` prints (with glibc, whose rounding is
/// exact), as an exact rational.
///
/// Arguments: a finite `x`, `1 ≤ digits ≤ 40`.
/// Complexity: a few big-integer products of `O(digits + |exponent|)` digits.
///
/// ```
/// use apart::families::sticks::round_significant;
/// use apart::exact::parse_rational;
/// let x = 6.3 + 0.3 * std::f64::consts::FRAC_1_SQRT_2;
/// assert_eq!(round_significant(x, 15), parse_rational("6.51213203435596").unwrap());
/// assert_eq!(round_significant(6.3 - 0.3, 15), parse_rational("6").unwrap());
/// // an exact tie goes to the even digit: 0.125 has three digits, 0.12 and 0.13 are as near
/// assert_eq!(round_significant(0.125, 2), parse_rational("0.12").unwrap());
/// assert_eq!(round_significant(0.375, 2), parse_rational("0.38").unwrap());
/// ```
///
/// # Panics
/// If `x` is not finite or `digits` is out of range.
pub fn round_significant(x: f64, digits: u32) -> BigRational {
    assert!(x.is_finite(), "round_significant: a finite double, got {x}");
    assert!((1..=40).contains(&digits), "1 ≤ digits ≤ 40, got {digits}");
    if x == 0.0 {
        return BigRational::zero();
    }
    let v = exact_value(x).abs();
    let ten = BigRational::from_integer(10.into());
    let pow10 = |k: i64| -> BigRational {
        let p = ten.pow(k.unsigned_abs() as i32);
        if k >= 0 { p } else { p.recip() }
    };
    // k = floor(log10 v): start from the float estimate, correct it exactly
    let mut k = x.abs().log10().floor() as i64;
    while pow10(k) > v {
        k -= 1;
    }
    while pow10(k + 1) <= v {
        k += 1;
    }
    let unit = pow10(k + 1 - digits as i64); // the last place kept
    let scaled = &v / &unit;
    let (q, r): (BigInt, BigInt) = scaled.numer().div_rem(scaled.denom());
    let twice: BigInt = r * BigInt::from(2);
    let n = match twice.cmp(scaled.denom()) {
        std::cmp::Ordering::Less => q,
        std::cmp::Ordering::Greater => q + 1,
        std::cmp::Ordering::Equal if q.is_even() => q,
        std::cmp::Ordering::Equal => q + 1,
    };
    let out = BigRational::from_integer(n) * unit;
    if x < 0.0 { -out } else { out }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::parse_rational;

    /// The correctly rounded value against an independent bound: the exact value is nearer
    /// to the result than to either neighbouring double, checked on the exact sum of the
    /// alternating series in rationals (to a term below 2^−200).
    #[test]
    fn cos_sin_is_correctly_rounded() {
        let series = |x: &BigRational, odd: bool| {
            let mut sum = BigRational::zero();
            let mut term = if odd { x.clone() } else { BigRational::one() };
            let mut k = u32::from(odd);
            let tiny = BigRational::new(1.into(), BigInt::one() << 200);
            for sign in [true, false].into_iter().cycle() {
                if sign {
                    sum += &term;
                } else {
                    sum -= &term;
                }
                term = term * x * x / BigRational::from_integer(((k + 1) * (k + 2)).into());
                k += 2;
                if term.abs() < tiny && &BigRational::from_integer(k.into()) > x {
                    break;
                }
            }
            sum
        };
        for (n, js) in [
            (3u32, 0..3),
            (7, 0..7),
            (16, 0..16),
            (32, 0..32),
            (255, 38..42),
        ] {
            for j in js {
                let x = 2.0 * std::f64::consts::PI * f64::from(j) / f64::from(n);
                let (c, s) = cos_sin(x);
                for (got, odd) in [(c, false), (s, true)] {
                    if got == 0.0 {
                        assert_eq!((x, odd), (0.0, true));
                        continue;
                    }
                    let exact = series(&exact_value(x), odd);
                    let d = (&exact - exact_value(got)).abs();
                    for nb in [got.to_bits() + 1, got.to_bits() - 1].map(f64::from_bits) {
                        assert!(d < (&exact - exact_value(nb)).abs(), "{n}, {j}: {got}");
                    }
                }
            }
        }
        // cos(fl(π)) = −1 + 7.5·10^−33 rounds to −1; sin(fl(π)) = π − fl(π) + …
        assert_eq!(
            cos_sin(std::f64::consts::PI),
            (-1.0, 1.2246467991473532e-16)
        );
        // where glibc 2.36 is one unit off (by 80-digit decimal arithmetic): 2π·86/244 and
        // 2π·40/255
        let x = 2.0 * std::f64::consts::PI * 86.0 / 244.0;
        assert_eq!(cos_sin(x).0, -0.600214280548368);
        let x = 2.0 * std::f64::consts::PI * 40.0 / 255.0;
        assert_eq!(cos_sin(x).1, 0.8336023852211195);
    }

    #[test]
    fn round_significant_matches_printf() {
        for (x, want) in [
            (6.3 + 0.3 * 0.9238795325112867, "6.57716385975339"),
            (0.7 + 0.3 * 0.9238795325112867, "0.977163859753386"),
            (2.5 + 0.3 * 0.3826834323650898, "2.61480502970953"),
            (123456.0, "123456"),
            (-0.000_123_456_789_012_345_67, "-0.000123456789012346"),
            (1e300, "1e300"),
        ] {
            assert_eq!(
                round_significant(x, 15),
                parse_rational(want).unwrap(),
                "{x}"
            );
        }
        // rounding up across a power of ten
        assert_eq!(
            round_significant(9.999999999999998, 15),
            parse_rational("10").unwrap()
        );
        assert_eq!(
            round_significant(0.000009999, 3),
            parse_rational("0.00001").unwrap()
        );
    }
}
