//! Exact parsing of numbers as users write them: integers, `p/q`, decimals and exponent
//! notation (`-1.25e-3`), straight to rationals with no float on the way.

use super::Q;
use num_bigint::BigInt;
use num_traits::One;
use std::fmt;
use std::str::FromStr;

/// Why a string is not an exact number.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    pub text: String,
    pub reason: &'static str,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "'{}' is not a number: {}", self.text, self.reason)
    }
}

impl std::error::Error for ParseError {}

impl FromStr for Q {
    type Err = ParseError;

    fn from_str(text: &str) -> Result<Q, ParseError> {
        let fail = |reason| ParseError {
            text: text.to_string(),
            reason,
        };
        let trimmed = text.trim();
        if trimmed.is_empty() {
            return Err(fail("empty"));
        }
        if trimmed.split('/').any(exponent_beyond_limit) {
            return Err(fail(EXPONENT_REASON));
        }
        if let Some((numer, denom)) = trimmed.split_once('/') {
            let numer = parse_decimal(numer).ok_or_else(|| fail("bad numerator"))?;
            let denom = parse_decimal(denom).ok_or_else(|| fail("bad denominator"))?;
            if denom.is_zero() {
                return Err(fail("zero denominator"));
            }
            return Ok(numer / denom);
        }
        parse_decimal(trimmed).ok_or_else(|| fail("expected an integer, p/q, or a decimal"))
    }
}

/// `[+-]digits[.digits][(e|E)[+-]digits]`, with at least one digit in the mantissa.
fn parse_decimal(text: &str) -> Option<Q> {
    let (negative, rest) = match text.as_bytes().first()? {
        b'-' => (true, &text[1..]),
        b'+' => (false, &text[1..]),
        _ => (false, text),
    };
    let (mantissa, exponent) = match rest.find(['e', 'E']) {
        Some(at) => (&rest[..at], parse_exponent(&rest[at + 1..])?),
        None => (rest, 0),
    };
    let (whole, fraction) = match mantissa.split_once('.') {
        Some((w, f)) => (w, f),
        None => (mantissa, ""),
    };
    let all_digits = |s: &str| s.bytes().all(|b| b.is_ascii_digit());
    if (whole.is_empty() && fraction.is_empty()) || !all_digits(whole) || !all_digits(fraction) {
        return None;
    }
    let digits = format!("{whole}{fraction}");
    let mut value = BigInt::from_str(&digits).ok()?;
    if negative {
        value = -value;
    }
    let scale = exponent - i64::try_from(fraction.len()).ok()?;
    let ten_power = |e: i64| -> Option<BigInt> {
        let e = u32::try_from(e).ok()?;
        Some(num_traits::pow(BigInt::from(10), e as usize))
    };
    if scale >= 0 {
        Some(Q::from_bigint(value * ten_power(scale)?))
    } else {
        Q::from_bigints(value, ten_power(-scale)?)
    }
}

/// The largest decimal exponent in absolute value, so that a hostile file cannot ask for
/// 10^(10^18).
const EXPONENT_LIMIT: i64 = 10_000;

/// The reason given for an exponent beyond [`EXPONENT_LIMIT`].
const EXPONENT_REASON: &str = "its exponent is beyond the limit of 10000 in absolute value";

/// A decimal exponent, bounded by [`EXPONENT_LIMIT`].
fn parse_exponent(text: &str) -> Option<i64> {
    let e: i64 = text.parse().ok()?;
    if e.abs() > EXPONENT_LIMIT {
        None
    } else {
        Some(e)
    }
}

/// Whether `text` (one side of a `p/q`) has a well-formed exponent beyond the limit.
fn exponent_beyond_limit(text: &str) -> bool {
    let Some((_, exponent)) = text.split_once(['e', 'E']) else {
        return false;
    };
    let digits = exponent.strip_prefix(['+', '-']).unwrap_or(exponent);
    !digits.is_empty()
        && digits.bytes().all(|b| b.is_ascii_digit())
        && !matches!(exponent.parse::<i64>(), Ok(e) if e.abs() <= EXPONENT_LIMIT)
}

impl Q {
    /// Parses an exact number (see the module docs).
    pub fn parse(text: &str) -> Result<Q, ParseError> {
        text.parse()
    }

    /// Whether this is exactly one (used by parsers to avoid building a `Q`).
    pub fn is_one(&self) -> bool {
        self.numer().is_one() && self.denom().is_one()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    #[test]
    fn parses_every_notation_exactly() {
        assert_eq!(Q::parse("42").unwrap(), q(42, 1));
        assert_eq!(Q::parse("-3/6").unwrap(), q(-1, 2));
        assert_eq!(Q::parse("0.1").unwrap(), q(1, 10));
        assert_eq!(Q::parse("-1.25e-3").unwrap(), q(-1, 800));
        assert_eq!(Q::parse("1E6").unwrap(), q(1_000_000, 1));
        assert_eq!(Q::parse(".5").unwrap(), q(1, 2));
        assert_eq!(Q::parse("5.").unwrap(), q(5, 1));
        assert_eq!(Q::parse("+2.5e+1").unwrap(), q(25, 1));
        assert_eq!(Q::parse("1.5/0.5").unwrap(), q(3, 1));
    }

    #[test]
    fn an_exponent_beyond_the_limit_says_so() {
        assert_eq!(
            Q::parse("1e10000").unwrap().numer().to_string().len(),
            10_001
        );
        for bad in [
            "1e10001",
            "-2.5E-10001",
            "1/1e99999999999999999999",
            "3e+20000/7",
        ] {
            let e = Q::parse(bad).unwrap_err().to_string();
            assert!(e.contains("beyond the limit of 10000"), "{bad}: {e}");
        }
        let e = Q::parse("1e1x").unwrap_err().to_string();
        assert!(!e.contains("limit"), "{e}");
    }

    #[test]
    fn rejects_what_is_not_a_number() {
        for bad in [
            "", "abc", "1/0", "1.2.3", "--1", "1e", "e5", ".", "1e99999", "nan", "1/",
        ] {
            assert!(Q::parse(bad).is_err(), "{bad} should be rejected");
        }
    }
}
