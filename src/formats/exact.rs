//! Exact numbers in JSON: a string holding an integer, `p/q`, a decimal or an exponent
//! (`"1/3"`, `"-0.25"`, `"1e-12"`), or a JSON integer. JSON non-integers are refused: a
//! JSON parser has already rounded them to binary.

use crate::linalg::Vec3;
use crate::num::Q;
use serde::de::{self, Deserializer, Visitor};
use serde::Deserialize;
use std::fmt;

/// An exact number read from JSON.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Exact(pub Q);

impl<'de> Deserialize<'de> for Exact {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Exact, D::Error> {
        d.deserialize_any(ExactVisitor)
    }
}

struct ExactVisitor;

impl Visitor<'_> for ExactVisitor {
    type Value = Exact;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a number as a string (\"1/3\", \"0.25\", \"1e-3\") or a JSON integer")
    }

    fn visit_str<E: de::Error>(self, text: &str) -> Result<Exact, E> {
        Q::parse(text).map(Exact).map_err(E::custom)
    }

    fn visit_i64<E: de::Error>(self, n: i64) -> Result<Exact, E> {
        Ok(Exact(Q::from_int(n)))
    }

    fn visit_u64<E: de::Error>(self, n: u64) -> Result<Exact, E> {
        Ok(Exact(Q::from_bigint(n.into())))
    }

    fn visit_f64<E: de::Error>(self, x: f64) -> Result<Exact, E> {
        Err(E::custom(format!(
            "{x} is a JSON float; write it as the string \"{x}\" so it is read exactly"
        )))
    }
}

/// Three exact coordinates.
pub fn vec3(v: &[Exact; 3]) -> Vec3 {
    Vec3::new(v[0].0.clone(), v[1].0.clone(), v[2].0.clone())
}

/// The edge count of a friction pyramid: an integer from 3 to 64.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Count(pub usize);

impl Count {
    pub const MIN: usize = 3;
    pub const MAX: usize = 64;
}

impl<'de> Deserialize<'de> for Count {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Count, D::Error> {
        d.deserialize_any(CountVisitor)
    }
}

struct CountVisitor;

impl Visitor<'_> for CountVisitor {
    type Value = Count;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "an integer from {} to {} (the pyramid's sides)",
            Count::MIN,
            Count::MAX
        )
    }

    fn visit_u64<E: de::Error>(self, n: u64) -> Result<Count, E> {
        usize::try_from(n)
            .ok()
            .filter(|m| (Count::MIN..=Count::MAX).contains(m))
            .map(Count)
            .ok_or_else(|| E::custom(out_of_range(n)))
    }

    fn visit_i64<E: de::Error>(self, n: i64) -> Result<Count, E> {
        match u64::try_from(n) {
            Ok(n) => self.visit_u64(n),
            Err(_) => Err(E::custom(out_of_range(n))),
        }
    }
}

fn out_of_range(n: impl fmt::Display) -> String {
    format!(
        "{n} sides; a pyramid needs between {} and {}",
        Count::MIN,
        Count::MAX
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exact(json: &str) -> Result<Q, String> {
        serde_json::from_str::<Exact>(json)
            .map(|e| e.0)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn strings_and_integers_are_exact_and_floats_refused() {
        assert_eq!(exact("\"0.1\"").unwrap(), Q::new(1, 10).unwrap());
        assert_eq!(exact("\"-1/3\"").unwrap(), Q::new(-1, 3).unwrap());
        assert_eq!(exact("-7").unwrap(), Q::from_int(-7));
        assert_eq!(
            exact("18446744073709551615").unwrap(),
            Q::from_bigint(u64::MAX.into())
        );
        assert!(exact("0.5").unwrap_err().contains("JSON float"));
        assert!(exact("\"half\"").unwrap_err().contains("not a number"));
        assert!(exact("[1]").unwrap_err().contains("a number as a string"));
    }

    #[test]
    fn counts_are_bounded() {
        let count = |json: &str| serde_json::from_str::<Count>(json).map_err(|e| e.to_string());
        assert_eq!(count("3").unwrap(), Count(3));
        assert_eq!(count("64").unwrap(), Count(64));
        assert!(count("2").unwrap_err().contains("between 3 and 64"));
        assert!(count("65").unwrap_err().contains("between 3 and 64"));
        assert!(count("-4").unwrap_err().contains("between 3 and 64"));
        assert!(count("\"four\"")
            .unwrap_err()
            .contains("an integer from 3 to 64"));
        assert!(count("4.0")
            .unwrap_err()
            .contains("an integer from 3 to 64"));
    }
}
