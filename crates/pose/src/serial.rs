//! Exact numbers and planes in the index file: rationals as strings
//! (`"3"`, `"-7/2"`), planes as four integer strings `[A, B, C, D]`.

use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serializer};
use steinitz_exact::number::{parse_rational, rational_to_string};
use steinitz_exact::{Int, Plane, Rational};

fn parse<E: serde::de::Error>(s: &str) -> Result<Rational, E> {
    parse_rational(s).ok_or_else(|| E::custom(format!("{s:?} is not an exact number")))
}

/// One rational.
pub mod rational {
    use super::*;

    /// Writes `r` as a string.
    pub fn serialize<S: Serializer>(r: &Rational, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&rational_to_string(r))
    }

    /// Reads a rational from a string.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Rational, D::Error> {
        parse(&String::deserialize(d)?)
    }
}

/// Three rationals.
pub mod rational3 {
    use super::*;

    /// Writes `v` as three strings.
    pub fn serialize<S: Serializer>(v: &[Rational; 3], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(v.iter().map(rational_to_string))
    }

    /// Reads three rationals.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[Rational; 3], D::Error> {
        let v = <[String; 3]>::deserialize(d)?;
        Ok([parse(&v[0])?, parse(&v[1])?, parse(&v[2])?])
    }
}

/// A 3×3 matrix of rationals, row major.
pub mod rational33 {
    use super::*;

    /// Writes `m` as three rows of three strings.
    pub fn serialize<S: Serializer>(m: &[[Rational; 3]; 3], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(
            m.iter()
                .map(|row| row.iter().map(rational_to_string).collect::<Vec<_>>()),
        )
    }

    /// Reads three rows of three rationals.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[[Rational; 3]; 3], D::Error> {
        let m = <[[String; 3]; 3]>::deserialize(d)?;
        let row = |r: &[String; 3]| -> Result<[Rational; 3], D::Error> {
            Ok([parse(&r[0])?, parse(&r[1])?, parse(&r[2])?])
        };
        Ok([row(&m[0])?, row(&m[1])?, row(&m[2])?])
    }
}

/// An oriented plane.
pub mod plane {
    use super::*;

    /// Writes `p` as `[A, B, C, D]`, integer strings (`A x + B y + C z = D`).
    pub fn serialize<S: Serializer>(p: &Plane, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(p.coefficients().iter().map(ToString::to_string))
    }

    /// Reads `[A, B, C, D]`; refuses non-integers and a zero normal.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Plane, D::Error> {
        let v = <[String; 4]>::deserialize(d)?;
        let int = |s: &str| -> Result<Int, D::Error> {
            s.trim()
                .parse()
                .map_err(|_| D::Error::custom(format!("{s:?} is not an integer")))
        };
        let [a, b, c, e] = [int(&v[0])?, int(&v[1])?, int(&v[2])?, int(&v[3])?];
        // a multiple of the normalized coefficients names the same plane
        Plane::new(a, b, c, e)
            .ok_or_else(|| D::Error::custom("a plane needs a nonzero normal (A, B, C)"))
    }
}
