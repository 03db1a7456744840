//! The checker's own 3-vector arithmetic over Q (it does not use `crate::linalg`).

use crate::num::Q;
use crate::proof::types::Point;
use num_bigint::BigInt;
use num_traits::{One, Zero};

/// A point or direction.
pub type V = [Q; 3];

/// A direction as an integer vector (a positive multiple of a rational one): determinant and
/// dot-product signs need no fractions and no gcds.
pub type IV = [BigInt; 3];

/// The exact coordinates of a proof point.
pub fn of(p: &Point) -> V {
    [p[0].0.clone(), p[1].0.clone(), p[2].0.clone()]
}

pub fn dot(a: &V, b: &V) -> Q {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

pub fn cross(a: &V, b: &V) -> V {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

pub fn add(a: &V, b: &V) -> V {
    [&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]]
}

pub fn sub(a: &V, b: &V) -> V {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}

pub fn scale(a: &V, k: &Q) -> V {
    [&a[0] * k, &a[1] * k, &a[2] * k]
}

pub fn zero() -> V {
    [Q::zero(), Q::zero(), Q::zero()]
}

pub fn is_zero(a: &V) -> bool {
    a.iter().all(Q::is_zero)
}

/// det(a, b, c).
pub fn det(a: &V, b: &V, c: &V) -> Q {
    dot(a, &cross(b, c))
}

/// `(x, y, z)` for messages.
pub fn show(a: &V) -> String {
    format!("({}, {}, {})", a[0], a[1], a[2])
}

/// The primitive integer vector with the direction of `a` (a positive multiple of it), or
/// `a` itself if it is zero. Predicates on signs are unchanged and integer arithmetic is
/// much faster than arithmetic on fractions. The gcd and lcm are integer ones (Lehmer's),
/// so 4,000-digit coordinates cost milliseconds.
pub fn primitive(a: &V) -> V {
    let lcm = a
        .iter()
        .fold(BigInt::one(), |acc, x| crate::num::lcm(&acc, x.denom()));
    let ints: Vec<BigInt> = a.iter().map(|x| x.numer() * (&lcm / x.denom())).collect();
    let g = ints
        .iter()
        .fold(BigInt::zero(), |acc, x| crate::num::gcd(&acc, x));
    if g.is_zero() {
        return a.clone();
    }
    let [x, y, z] = [0, 1, 2].map(|k| Q::from_bigint(&ints[k] / &g));
    [x, y, z]
}

/// The primitive integer vector of `a` (see [`primitive`]) as integers.
pub fn primitive_int(a: &V) -> IV {
    primitive(a).map(|x| x.numer().clone())
}

pub fn icross(a: &IV, b: &IV) -> IV {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

pub fn idot(a: &IV, b: &IV) -> BigInt {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

/// det(a, b, c) of integer vectors.
pub fn idet(a: &IV, b: &IV, c: &IV) -> BigInt {
    idot(a, &icross(b, c))
}

/// A rational point as an integer vector over one positive denominator (not reduced: the
/// denominator is the product of the coordinates' distinct denominators, so building one
/// takes no gcd). Differences of such points are positive multiples of integer vectors,
/// which is all a sign test needs.
#[derive(Clone, Debug)]
pub struct Frac {
    pub num: IV,
    pub den: BigInt,
}

/// The [`Frac`] of `v`.
pub fn frac(v: &V) -> Frac {
    let mut den = BigInt::one();
    let mut seen: Vec<&BigInt> = Vec::new();
    for x in v {
        let d = x.denom();
        if !d.is_one() && !seen.contains(&d) {
            den *= d;
            seen.push(d);
        }
    }
    let num = std::array::from_fn(|k| {
        let d = v[k].denom();
        if d == &den {
            v[k].numer().clone()
        } else {
            v[k].numer() * (&den / d)
        }
    });
    Frac { num, den }
}

/// A positive multiple of `b - a` as an integer vector: `b.num a.den - a.num b.den`.
pub fn frac_sub(b: &Frac, a: &Frac) -> IV {
    std::array::from_fn(|k| {
        let x = if a.den.is_one() {
            b.num[k].clone()
        } else {
            &b.num[k] * &a.den
        };
        if b.den.is_one() {
            x - &a.num[k]
        } else {
            x - &a.num[k] * &b.den
        }
    })
}

pub fn iis_zero(a: &IV) -> bool {
    a.iter().all(Zero::is_zero)
}

pub fn ineg(a: IV) -> IV {
    a.map(|x| -x)
}

/// The leading bits of an integer vector: `v = 2^s (m + f)` with `m` the componentwise
/// `floor(v / 2^s)`, `|m_k| <= 2^40` and `|f_k| < 1`, for a shift `s` common to the three
/// coordinates. Determinant signs of large vectors are decided from these in `i128` when
/// an exact error bound allows ([`det_sign`]), else exactly.
#[derive(Clone, Copy, Debug)]
pub struct Shadow {
    pub m: [i128; 3],
    /// `max |m_k|`.
    pub max: i128,
}

/// Bits kept of each coordinate: products of three stay below 2^120, six such terms fit an
/// `i128`.
const SHADOW_BITS: u64 = 40;

/// The [`Shadow`] of `v`.
pub fn shadow(v: &IV) -> Shadow {
    let bits = v.iter().map(BigInt::bits).max().unwrap_or(0);
    let shift = bits.saturating_sub(SHADOW_BITS);
    // `>>` on a BigInt rounds towards minus infinity; |v_k| < 2^bits, so the result is
    // below 2^40 in magnitude and converts.
    let m = std::array::from_fn(|k| {
        use num_traits::ToPrimitive;
        (&v[k] >> shift).to_i128().unwrap_or(0)
    });
    let max = m.iter().map(|x: &i128| x.abs()).max().unwrap_or(0);
    Shadow { m, max }
}

/// `b x c` of shadows (components below 2^81 in magnitude).
pub fn shadow_cross(b: &Shadow, c: &Shadow) -> [i128; 3] {
    let (b, c) = (&b.m, &c.m);
    [
        b[1] * c[2] - b[2] * c[1],
        b[2] * c[0] - b[0] * c[2],
        b[0] * c[1] - b[1] * c[0],
    ]
}

/// The sign of `det(a, b, c)` from the shadows, when they decide it: `bc` is
/// [`shadow_cross`] of b and c. With a = 2^sa (A + alpha) and so on (|alpha_k| <= 1), det
/// is trilinear, so det(a, b, c) / 2^(sa + sb + sc) = det(A, B, C) plus seven terms each
/// with an alpha, beta or gamma in place of A, B or C; |det(x, y, z)| <= 6 |x| |y| |z| in the
/// max norm, so they sum to at most E = 6 (|B||C| + |A||C| + |A||B| + |A| + |B| + |C| + 1).
/// If |det(A, B, C)| > E the signs agree (and det is not zero); else `None`.
pub fn shadow_det_sign(a: &Shadow, b: &Shadow, c: &Shadow, bc: &[i128; 3]) -> Option<i8> {
    let d = a.m[0] * bc[0] + a.m[1] * bc[1] + a.m[2] * bc[2];
    let (x, y, z) = (a.max, b.max, c.max);
    let bound = 6 * (y * z + x * z + x * y + x + y + z + 1);
    if d > bound {
        Some(1)
    } else if d < -bound {
        Some(-1)
    } else {
        None
    }
}

/// The leading 256 bits of an integer vector: the second level, for determinants the
/// 40-bit [`Shadow`] leaves undecided (nearly dependent vectors), before the exact ones.
#[derive(Clone, Debug)]
pub struct WideShadow {
    pub m: IV,
    pub max: BigInt,
    /// Whether `m` is the vector itself (it has at most `WIDE_BITS` bits, shift 0).
    pub exact: bool,
}

/// Bits kept of each coordinate in a [`WideShadow`].
const WIDE_BITS: u64 = 256;

/// The [`WideShadow`] of `v` (as [`shadow`], with `WIDE_BITS` bits).
pub fn wide_shadow(v: &IV) -> WideShadow {
    let bits = v.iter().map(BigInt::bits).max().unwrap_or(0);
    let shift = bits.saturating_sub(WIDE_BITS);
    let m: IV = std::array::from_fn(|k| &v[k] >> shift);
    let max = m
        .iter()
        .map(num_traits::Signed::abs)
        .max()
        .unwrap_or_default();
    WideShadow {
        m,
        max,
        exact: shift == 0,
    }
}

/// The sign of `det(a, b, c)` from wide shadows when they decide it (`bc` = `icross` of
/// b's and c's mantissas), by the error bound of [`shadow_det_sign`]; when the three are
/// exact, `d` is the determinant itself and its sign is returned unless it is zero. Like
/// [`shadow_det_sign`], `Some` is always 1 or -1 (a zero determinant is left to the caller's
/// exact computation, cheap for vectors that short).
pub fn wide_det_sign(a: &WideShadow, b: &WideShadow, c: &WideShadow, bc: &IV) -> Option<i8> {
    let d = idot(&a.m, bc);
    if a.exact && b.exact && c.exact {
        return match sign_of(&d) {
            0 => None,
            s => Some(s),
        };
    }
    let (x, y, z) = (&a.max, &b.max, &c.max);
    let bound = (y * z + x * z + x * y + x + y + z + 1u32) * 6u32;
    if d > bound {
        Some(1)
    } else if d < -bound {
        Some(-1)
    } else {
        None
    }
}

/// An integer vector with both its shadows.
pub struct Filtered<'a> {
    pub v: &'a IV,
    pub low: &'a Shadow,
    pub wide: &'a WideShadow,
}

/// The sign of `det(a, b, c)` (-1, 0 or 1): from the 40-bit shadows when they decide it,
/// else from the 256-bit ones, else exactly.
pub fn det_sign(a: &Filtered, b: &Filtered, c: &Filtered) -> i8 {
    let bc = shadow_cross(b.low, c.low);
    shadow_det_sign(a.low, b.low, c.low, &bc)
        .or_else(|| {
            let wbc = icross(&b.wide.m, &c.wide.m);
            wide_det_sign(a.wide, b.wide, c.wide, &wbc)
        })
        .unwrap_or_else(|| sign_of(&idet(a.v, b.v, c.v)))
}

/// The sign of `a . b` from the 40-bit shadows when they decide it, else exactly: with
/// a = 2^sa (A + alpha), b = 2^sb (B + beta), |alpha_k|, |beta_k| <= 1, a . b / 2^(sa + sb)
/// differs from A . B by at most 3 (|A| + |B| + 1) (max norms).
pub fn dot_sign(a: (&IV, &Shadow), b: (&IV, &Shadow)) -> i8 {
    let (sa, sb) = (a.1, b.1);
    let d = sa.m[0] * sb.m[0] + sa.m[1] * sb.m[1] + sa.m[2] * sb.m[2];
    let bound = 3 * (sa.max + sb.max + 1);
    if d > bound {
        1
    } else if d < -bound {
        -1
    } else {
        sign_of(&idot(a.0, b.0))
    }
}

/// -1, 0 or 1.
pub fn sign_of(x: &BigInt) -> i8 {
    match x.sign() {
        num_bigint::Sign::Minus => -1,
        num_bigint::Sign::NoSign => 0,
        num_bigint::Sign::Plus => 1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primitive_vectors_are_coprime_integer_positive_multiples() {
        let q = |n, d| Q::new(n, d).unwrap();
        let a = [q(3, 4), q(-9, 10), q(0, 1)];
        assert_eq!(primitive(&a), [q(5, 1), q(-6, 1), q(0, 1)]);
        assert_eq!(primitive(&zero()), zero());
        assert_eq!(
            primitive(&[q(-12, 1), q(18, 1), q(0, 1)]),
            [q(-2, 1), q(3, 1), q(0, 1)]
        );
        assert_eq!(
            primitive(&[q(0, 1), q(-2, 7), q(0, 1)]),
            [q(0, 1), q(-1, 1), q(0, 1)]
        );
    }

    #[test]
    fn shadow_signs_are_exact_signs_or_undecided() {
        // Pseudo-random integer vectors of 1 to 300 digits, some dependent, some nearly.
        let mut seed = 99u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            seed >> 11
        };
        let (mut decided, mut wide) = (0, 0);
        for trial in 0..3000 {
            let digits = 1 + (next() % 300) as u32;
            let big = |n: &mut dyn FnMut() -> u64| -> BigInt {
                let scale = BigInt::from(10).pow(digits);
                let x = BigInt::from(n() % 2_000_001) - 1_000_000;
                x * &scale / 1_000_000 + BigInt::from(n() % 1000) - 500
            };
            let mut v = || -> IV { [big(&mut next), big(&mut next), big(&mut next)] };
            let (a, b) = (v(), v());
            let c = match trial % 5 {
                // Exactly dependent: det 0, which no shadow may claim to be non-zero.
                0 => [&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]],
                // Nearly dependent: a + b plus a small change (a relative 10^-digits,
                // then 10^-(digits / 2), which 256 bits decide up to about 140 digits).
                1 => [&a[0] + &b[0] + 1, &a[1] + &b[1], &a[2] + &b[2]],
                2 => {
                    let small = BigInt::from(10).pow(digits / 2);
                    [&a[0] + &b[0], &a[1] + &b[1] - small, &a[2] + &b[2]]
                }
                _ => v(),
            };
            let exact = sign_of(&idet(&a, &b, &c));
            let (sa, sb, sc) = (shadow(&a), shadow(&b), shadow(&c));
            let filtered = shadow_det_sign(&sa, &sb, &sc, &shadow_cross(&sb, &sc));
            if let Some(s) = filtered {
                assert_eq!(s, exact, "trial {trial}");
                decided += 1;
            }
            let (wa, wb, wc) = (wide_shadow(&a), wide_shadow(&b), wide_shadow(&c));
            if let Some(s) = wide_det_sign(&wa, &wb, &wc, &icross(&wb.m, &wc.m)) {
                assert_eq!(s, exact, "trial {trial} (wide)");
                wide += 1;
            }
            let f = |v, low, wide| Filtered { v, low, wide };
            assert_eq!(
                det_sign(&f(&a, &sa, &wa), &f(&b, &sb, &wb), &f(&c, &sc, &wc)),
                exact
            );
            let dot = sign_of(&idot(&a, &c));
            assert_eq!(dot_sign((&a, &sa), (&c, &sc)), dot, "trial {trial} (dot)");
        }
        assert!(decided > 1000, "{decided}");
        assert!(wide > decided, "{wide} {decided}");
    }
}
