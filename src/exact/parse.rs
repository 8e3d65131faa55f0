//! Exact parsing of the numbers found in input files.
//!
//! A coordinate is an integer (`"-12"`), a fraction (`"3/4"`), a decimal
//! (`"-0.125"`) or a number in scientific notation (`"1.5e-3"`). A decimal is
//! read as the exact rational it denotes: `"0.1"` is 1/10, never the nearest
//! `f64`. JSON numbers are read through their source text (serde_json's
//! `arbitrary_precision`), so `0.1` written as a JSON number is 1/10 as well.
//!
//! Limits, checked on the text before any big number is built: at most [`max_digits`]
//! digits in an integer, a numerator, a denominator or a decimal's mantissa (default
//! [`DEFAULT_MAX_DIGITS`], raised with the command line's `--max-digits`), and a decimal
//! exponent within ±[`MAX_EXPONENT`]. Converting decimal text to a big integer costs time
//! quadratic in its length, and every predicate on the number costs at least linear time,
//! so a file of a few hundred kilobytes could otherwise keep the tool busy for minutes.

use super::text::quote_with;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};
use std::fmt;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Largest decimal exponent accepted (`1e400` is fine, `1e100000` is refused:
/// it would allocate a number with a hundred thousand digits).
pub const MAX_EXPONENT: i64 = 4000;

/// Default of [`max_digits`]: 4000 decimal digits (about 13,000 bits), far beyond any
/// coordinate a model needs, and small enough that parsing and arithmetic stay fast.
pub const DEFAULT_MAX_DIGITS: usize = 4000;

static MAX_DIGITS: AtomicUsize = AtomicUsize::new(DEFAULT_MAX_DIGITS);

/// The largest number of digits [`parse_rational`] accepts in one integer (a numerator, a
/// denominator, or a decimal's digits before and after the point together).
pub fn max_digits() -> usize {
    MAX_DIGITS.load(Ordering::Relaxed)
}

/// Sets [`max_digits`] for the whole process (the command line's `--max-digits`; at least 1).
pub fn set_max_digits(digits: usize) {
    MAX_DIGITS.store(digits.max(1), Ordering::Relaxed);
}

/// Why a string is not an exact number.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NumberError {
    /// Nothing to parse.
    Empty,
    /// Not of the accepted forms; the offending text is kept.
    Malformed(String),
    /// `p/0`.
    ZeroDenominator(String),
    /// The exponent is beyond [`MAX_EXPONENT`].
    ExponentTooLarge(String),
    /// Not a number at all (in JSON: an array, an object, a boolean or null; its kind kept).
    WrongType(&'static str),
    /// More digits than [`max_digits`] in one integer of the number.
    TooManyDigits {
        /// The number's text (truncated when shown).
        text: String,
        /// Digits found.
        digits: usize,
        /// The limit.
        limit: usize,
    },
}

impl fmt::Display for NumberError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let q = |s: &str| quote_with(s, '\'');
        match self {
            NumberError::Empty => write!(f, "empty number"),
            NumberError::Malformed(s) => write!(
                f,
                "{} is not a number (expected an integer, p/q, a decimal or 1.5e-3 notation)",
                q(s)
            ),
            NumberError::WrongType(kind) => {
                write!(
                    f,
                    "expected a number (or a string holding one), found {kind}"
                )
            }
            NumberError::ZeroDenominator(s) => write!(f, "{} has a zero denominator", q(s)),
            NumberError::ExponentTooLarge(s) => {
                write!(f, "{} has an exponent beyond ±{MAX_EXPONENT}", q(s))
            }
            NumberError::TooManyDigits {
                text,
                digits,
                limit,
            } => write!(
                f,
                "{} has {digits} digits, more than the limit of {limit} (raise it with --max-digits)",
                q(text)
            ),
        }
    }
}

impl std::error::Error for NumberError {}

/// Parses an exact rational number.
///
/// Accepted forms (surrounding whitespace is ignored, a leading `+` or `-` is allowed):
/// integers `12`, fractions of integers `-3/4`, decimals `0.125`, `.5`, `5.`,
/// and scientific notation `1.5e-3`, `2E+10`.
///
/// ```
/// use apart::exact::parse_rational;
/// use num_rational::BigRational;
/// let x = parse_rational("0.1").unwrap();
/// assert_eq!(x, BigRational::new(1.into(), 10.into()));
/// assert_eq!(parse_rational("1.5e-3").unwrap(), BigRational::new(3.into(), 2000.into()));
/// assert_eq!(parse_rational("-6/4").unwrap(), BigRational::new((-3).into(), 2.into()));
/// assert!(parse_rational("1/0").is_err());
/// ```
pub fn parse_rational(text: &str) -> Result<BigRational, NumberError> {
    let s = text.trim();
    if s.is_empty() {
        return Err(NumberError::Empty);
    }
    check_digits(s)?;
    if let Some((p, q)) = s.split_once('/') {
        let num = parse_integer(p.trim()).ok_or_else(|| NumberError::Malformed(s.to_string()))?;
        let den = parse_integer(q.trim()).ok_or_else(|| NumberError::Malformed(s.to_string()))?;
        if den.is_zero() {
            return Err(NumberError::ZeroDenominator(s.to_string()));
        }
        return Ok(super::num::ratio_big(num, den));
    }
    parse_decimal(s)
}

/// Refuses a number with a run of more than [`max_digits`] digits (counted on the text,
/// before anything is allocated; the digits before and after a decimal point count together).
fn check_digits(s: &str) -> Result<(), NumberError> {
    let limit = max_digits();
    if s.len() <= limit {
        return Ok(());
    }
    let mantissa = match s.find(['e', 'E']) {
        Some(i) => &s[..i],
        None => s,
    };
    let digits = mantissa
        .split('/')
        .map(|part| part.bytes().filter(u8::is_ascii_digit).count())
        .max()
        .unwrap_or(0);
    if digits > limit {
        return Err(NumberError::TooManyDigits {
            text: s.to_string(),
            digits,
            limit,
        });
    }
    Ok(())
}

/// An optionally signed run of ASCII digits.
fn parse_integer(s: &str) -> Option<BigInt> {
    let (neg, digits) = split_sign(s);
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let v: BigInt = digits.parse().ok()?;
    Some(if neg { -v } else { v })
}

fn split_sign(s: &str) -> (bool, &str) {
    if let Some(rest) = s.strip_prefix('-') {
        (true, rest)
    } else if let Some(rest) = s.strip_prefix('+') {
        (false, rest)
    } else {
        (false, s)
    }
}

fn parse_decimal(s: &str) -> Result<BigRational, NumberError> {
    let bad = || NumberError::Malformed(s.to_string());
    let (neg, body) = split_sign(s);
    let (mantissa, exponent) = match body.find(['e', 'E']) {
        Some(i) => (&body[..i], Some(&body[i + 1..])),
        None => (body, None),
    };
    let (int_part, frac_part) = match mantissa.split_once('.') {
        Some((a, b)) => (a, b),
        None => (mantissa, ""),
    };
    if int_part.is_empty() && frac_part.is_empty() {
        return Err(bad());
    }
    if !int_part.bytes().all(|b| b.is_ascii_digit())
        || !frac_part.bytes().all(|b| b.is_ascii_digit())
    {
        return Err(bad());
    }
    let mut exp: i64 = match exponent {
        None => 0,
        Some(e) => {
            let (eneg, edigits) = split_sign(e);
            if edigits.is_empty() || !edigits.bytes().all(|b| b.is_ascii_digit()) {
                return Err(bad());
            }
            if edigits.len() > 12 {
                return Err(NumberError::ExponentTooLarge(s.to_string()));
            }
            let v: i64 = edigits.parse().map_err(|_| bad())?;
            if eneg { -v } else { v }
        }
    };
    exp -= frac_part.len() as i64;
    let digits = format!("{int_part}{frac_part}");
    let digits = digits.trim_start_matches('0');
    let mut num: BigInt = if digits.is_empty() {
        BigInt::zero()
    } else {
        digits.parse().map_err(|_| bad())?
    };
    if num.is_zero() {
        return Ok(BigRational::zero());
    }
    if exp.abs() > MAX_EXPONENT {
        return Err(NumberError::ExponentTooLarge(s.to_string()));
    }
    if neg {
        num = -num;
    }
    let ten = BigInt::from(10u32);
    let scale = num_traits::pow(ten, exp.unsigned_abs() as usize);
    Ok(if exp >= 0 {
        BigRational::from_integer(num * scale)
    } else {
        super::num::ratio_big(num, scale)
    })
}

/// Formats a rational exactly: an integer as `"-3"`, otherwise `"p/q"` in lowest terms.
///
/// ```
/// use apart::exact::{format_rational, parse_rational};
/// assert_eq!(format_rational(&parse_rational("0.75").unwrap()), "3/4");
/// assert_eq!(format_rational(&parse_rational("-4/2").unwrap()), "-2");
/// ```
pub fn format_rational(x: &BigRational) -> String {
    if x.denom().is_one() {
        x.numer().to_string()
    } else {
        format!("{}/{}", x.numer(), x.denom())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(p: i64, q: i64) -> BigRational {
        BigRational::new(p.into(), q.into())
    }

    #[test]
    fn accepted_forms() {
        assert_eq!(parse_rational("12").unwrap(), r(12, 1));
        assert_eq!(parse_rational(" -12 ").unwrap(), r(-12, 1));
        assert_eq!(parse_rational("+3/6").unwrap(), r(1, 2));
        assert_eq!(parse_rational("-3/-6").unwrap(), r(1, 2));
        assert_eq!(parse_rational("0.125").unwrap(), r(1, 8));
        assert_eq!(parse_rational("-.5").unwrap(), r(-1, 2));
        assert_eq!(parse_rational("5.").unwrap(), r(5, 1));
        assert_eq!(parse_rational("1.5e-3").unwrap(), r(3, 2000));
        assert_eq!(parse_rational("2E+3").unwrap(), r(2000, 1));
        assert_eq!(parse_rational("0e99999999").unwrap(), r(0, 1));
        assert_eq!(parse_rational("-0.0").unwrap(), r(0, 1));
        assert_eq!(parse_rational("6.6").unwrap(), r(33, 5));
        assert_eq!(
            parse_rational("1e400").unwrap().numer().to_string().len(),
            401
        );
    }

    #[test]
    fn refused_forms() {
        for s in [
            "", " ", "abc", "1/", "/2", "1.2.3", "e5", "1e", "1e+", "--1", "0x10", "1/2/3", "nan",
            "inf", "1,5", ".",
        ] {
            assert!(parse_rational(s).is_err(), "{s:?} should be refused");
        }
        assert_eq!(
            parse_rational("1/0"),
            Err(NumberError::ZeroDenominator("1/0".into()))
        );
        assert!(matches!(
            parse_rational("1e5000"),
            Err(NumberError::ExponentTooLarge(_))
        ));
        assert!(matches!(
            parse_rational("1e99999999999999"),
            Err(NumberError::ExponentTooLarge(_))
        ));
    }

    #[test]
    fn digit_counts_are_capped() {
        let n = DEFAULT_MAX_DIGITS;
        let ok = "7".repeat(n);
        assert!(parse_rational(&ok).is_ok());
        assert!(parse_rational(&format!("1/{ok}")).is_ok());
        assert!(parse_rational(&format!("{}.{}", &ok[..n / 2], &ok[n / 2..])).is_ok());
        for bad in [
            "7".repeat(n + 1),
            format!("1/{ok}7"),
            format!("-{ok}7/3"),
            format!("{ok}.5"),
            format!("0.{ok}e-3"),
        ] {
            match parse_rational(&bad) {
                Err(NumberError::TooManyDigits { digits, limit, .. }) => {
                    assert_eq!((digits, limit), (n + 1, n), "{}", &bad[..20]);
                }
                other => panic!("{other:?}"),
            }
        }
        // the message stays short and names the flag
        let e = parse_rational(&"9".repeat(200_000))
            .unwrap_err()
            .to_string();
        assert!(
            e.len() < 200 && e.contains("200000 digits") && e.contains("--max-digits"),
            "{e}"
        );
    }

    #[test]
    fn round_trip() {
        for s in ["0", "7", "-7", "1/3", "-22/7"] {
            assert_eq!(format_rational(&parse_rational(s).unwrap()), s);
        }
    }
}
