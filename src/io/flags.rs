//! Flag values as numbers: positive integers (a cap or a budget of 0 would answer nothing)
//! and durations in exact decimal seconds (`--time-limit 2.5`), read exactly and written
//! back exactly ([`seconds_text`]). The command line passes the readers to clap, which
//! prints a refusal ([`FlagError`]) after the flag and the value.

use std::time::Duration;

/// Why a flag value was refused (clap prints it after the flag and the value).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FlagError {
    /// Zero where a positive integer is needed.
    Zero,
    /// Not an integer of the flag's type.
    NotAnInteger(std::num::ParseIntError),
    /// Not an exact number of seconds.
    NotSeconds {
        /// The value as given.
        text: String,
    },
    /// Seconds below 1 ns or beyond a year.
    SecondsOutOfRange,
}

impl std::fmt::Display for FlagError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FlagError::Zero => f.write_str("must be at least 1"),
            FlagError::NotAnInteger(e) => e.fmt(f),
            FlagError::NotSeconds { text } => write!(
                f,
                "{} is not a number of seconds",
                crate::exact::text::quote(text)
            ),
            FlagError::SecondsOutOfRange => {
                f.write_str("must be at least 1 ns and at most a year (31622400 s)")
            }
        }
    }
}

impl std::error::Error for FlagError {}

/// A flag value that must be a positive integer (a cap of 0 would report "none found").
pub fn positive_usize(s: &str) -> Result<usize, FlagError> {
    match s.parse::<usize>() {
        Ok(0) => Err(FlagError::Zero),
        Ok(n) => Ok(n),
        Err(e) => Err(FlagError::NotAnInteger(e)),
    }
}

/// A flag value that must be a positive integer (a budget of 0 would decide nothing).
pub fn positive_u64(s: &str) -> Result<u64, FlagError> {
    match s.parse::<u64>() {
        Ok(0) => Err(FlagError::Zero),
        Ok(n) => Ok(n),
        Err(e) => Err(FlagError::NotAnInteger(e)),
    }
}

/// A duration in seconds, a positive exact decimal or fraction (`--time-limit 2.5`), at most
/// a year; read exactly (no float) and rounded down to whole nanoseconds.
pub fn positive_seconds(s: &str) -> Result<Duration, FlagError> {
    use num_traits::{Signed, ToPrimitive};
    let x = crate::exact::parse_rational(s.trim()).map_err(|_| FlagError::NotSeconds {
        text: s.to_string(),
    })?;
    let nanos = (x * num_bigint::BigInt::from(1_000_000_000u32)).floor();
    let year = 366u64 * 86_400 * 1_000_000_000;
    match nanos.to_integer().to_u64() {
        Some(n) if nanos.is_positive() && n <= year => Ok(Duration::from_nanos(n)),
        _ => Err(FlagError::SecondsOutOfRange),
    }
}

/// A duration as exact decimal seconds (`0.5`, `2`, `0.000000001`).
pub fn seconds_text(d: Duration) -> String {
    match d.subsec_nanos() {
        0 => d.as_secs().to_string(),
        n => {
            let frac = format!("{n:09}");
            format!("{}.{}", d.as_secs(), frac.trim_end_matches('0'))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positive_integers() {
        assert_eq!(positive_usize("7"), Ok(7));
        assert_eq!(positive_usize("0"), Err(FlagError::Zero));
        assert!(matches!(
            positive_u64("-1"),
            Err(FlagError::NotAnInteger(_))
        ));
        assert_eq!(positive_u64("18446744073709551615"), Ok(u64::MAX));
    }

    #[test]
    fn seconds_round_trip() {
        for (text, nanos, back) in [
            ("2.5", 2_500_000_000, "2.5"),
            ("1/3", 333_333_333, "0.333333333"),
            ("1e-9", 1, "0.000000001"),
            ("60", 60_000_000_000, "60"),
        ] {
            let d = positive_seconds(text).unwrap();
            assert_eq!(d, Duration::from_nanos(nanos), "{text}");
            assert_eq!(seconds_text(d), back);
        }
        assert_eq!(positive_seconds("0"), Err(FlagError::SecondsOutOfRange));
        assert_eq!(positive_seconds("1e-10"), Err(FlagError::SecondsOutOfRange));
        assert_eq!(
            positive_seconds("31622401"),
            Err(FlagError::SecondsOutOfRange)
        );
        let e = positive_seconds("soon").unwrap_err();
        assert_eq!(e.to_string(), "\"soon\" is not a number of seconds");
    }
}
