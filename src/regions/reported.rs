//! The box a region reports: the region LP's optimal box shrunk to simple ends, with its
//! value made a monotone function of the LP's optimum.
//!
//! The region LP's optimum `V` is a function of Q_s alone, so it can only grow when the
//! pyramids grow (a larger P_s projects to a larger Q_s). The LP's optimal box is not (the
//! simplex may end at any optimal vertex), nor is the box shrunk to simple ends
//! ([`GraspBox::simplified`]). So the reported value is `below(V)`, the largest number of 20
//! significant bits strictly below `V` ([`value_below`]), and the reported box is shrunk
//! until its value is exactly that: the shortest side is narrowed about its own centre (so
//! the centring distance does not move), to `(below(V) + w_v v) / w_u`. Then every reported
//! value is a non-decreasing function of `V`, exactly: with the pyramids nested in mu, more
//! friction never reports less. The box starts from the LP's optimal box, or, where that
//! has `u = 0` (a centring penalty larger than any box's gain), from the widest box of value
//! at least `below(V)` (a second LP; boxes near the optimum on the segment towards any box
//! with `u > 0` have values near `V`, the value being concave, so one exists). (With
//! `w_u = 0` nothing can be narrowed, and the shrunk box's own value is reported.)

use super::box_lp::{axis_lengths, centring_directions, centring_distance, GraspBox, Weights};
use crate::grasp::Face;
use crate::linalg::Vec3;
use crate::num::Q;
use num_bigint::BigInt;
use num_traits::One;

/// Significant bits of a reported value.
const VALUE_BITS: u64 = 20;

/// `x` rounded down to `VALUE_BITS` significant bits: the largest `k 2^e <= x` with
/// `2^(VALUE_BITS - 1) <= |k| < 2^VALUE_BITS` (for negative `x`, the negative of `|x|`
/// rounded up), and 0 for 0. Non-decreasing in `x`.
pub fn value_floor(x: &Q) -> Q {
    if x.is_zero() {
        return Q::zero();
    }
    let magnitude = x.abs();
    // 2^(b - 1) <= |x| < 2^(b + 1), b = bits(numer) - bits(denom).
    let b = magnitude.numer().bits() as i64 - magnitude.denom().bits() as i64;
    let mut e = b - VALUE_BITS as i64;
    let scaled = |e: i64| -> Q {
        let p = Q::from_bigint(BigInt::one() << e.unsigned_abs());
        if e >= 0 {
            &magnitude / &p
        } else {
            &magnitude * &p
        }
    };
    let lo = Q::from_bigint(BigInt::one() << (VALUE_BITS - 1));
    let hi = Q::from_bigint(BigInt::one() << VALUE_BITS);
    for _ in 0..4 {
        let s = scaled(e);
        if s < lo {
            e -= 1;
        } else if s >= hi {
            e += 1;
        } else {
            break;
        }
    }
    let s = scaled(e);
    let k = if x.is_negative() {
        -Q::from_bigint(ceil(&s))
    } else {
        Q::from_bigint(s.floor())
    };
    let p = Q::from_bigint(BigInt::one() << e.unsigned_abs());
    if e >= 0 {
        k * p
    } else {
        k / p
    }
}

/// The reported value of a region whose LP optimum is `x`: the largest number of
/// `VALUE_BITS` significant bits strictly below `x` (`value_floor` of `x` lowered by
/// `max(|x|, 2^-64) / 2^21`, an increasing function), so non-decreasing in `x`, and below it
/// so that a box with `u > 0` always reaches it (module docs).
pub fn value_below(x: &Q) -> Q {
    let tiny = Q::one() / Q::from_bigint(BigInt::one() << 64);
    let step = x.abs().max(tiny) / Q::from_bigint(BigInt::one() << 21);
    value_floor(&(x - &step))
}

fn ceil(x: &Q) -> BigInt {
    -(-x).floor()
}

/// What a region reports: its box, shortest side `u`, centring distance `v` and value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReportedBox {
    pub grasp_box: GraspBox,
    pub u: Q,
    pub v: Q,
    pub value: Q,
}

/// The shortest side, centring distance and value of a box.
pub fn measure(
    grasp_box: GraspBox,
    faces: [&Face; 4],
    centre_of_mass: &Vec3,
    weights: &Weights,
) -> ReportedBox {
    let u = grasp_box.shortest_side(&axis_lengths(faces));
    let v = centring_distance(
        &centring_directions(faces),
        &contact_centroid(faces, &grasp_box),
        centre_of_mass,
    );
    let value = &weights.wu * &u - &weights.wv * &v;
    ReportedBox {
        grasp_box,
        u,
        v,
        value,
    }
}

/// The mean of the four rectangle centres.
fn contact_centroid(faces: [&Face; 4], grasp_box: &GraspBox) -> Vec3 {
    super::box_lp::contact_centroid(faces, &grasp_box.centre())
}

/// The reported box of a box `lp_box` of value at least `target` with `u > 0` (see the
/// module docs): a sub-box of it, so certified whenever it is, with value exactly `target`
/// when `w_u > 0` and `target > -w_v v` (else its own value).
pub fn reported_box(
    lp_box: &GraspBox,
    target: &Q,
    faces: [&Face; 4],
    centre_of_mass: &Vec3,
    weights: &Weights,
    fraction: &Q,
) -> ReportedBox {
    let target = target.clone();
    // Simple ends first; if that loses more than the rounding allows, finer ends, and at
    // worst the optimal box itself (whose value is lp_value >= target).
    let tries = [fraction.clone(), fraction * fraction, Q::zero()];
    let mut found = None;
    for f in &tries {
        let candidate = if f.is_zero() {
            lp_box.clone()
        } else {
            lp_box.simplified(f)
        };
        let measured = measure(candidate, faces, centre_of_mass, weights);
        if measured.value >= target {
            found = Some(measured);
            break;
        }
    }
    let measured = found.unwrap_or_else(|| measure(lp_box.clone(), faces, centre_of_mass, weights));
    narrowed_to(measured, &target, faces, weights)
}

/// `box` with its shortest side narrowed about its centre so that its value is `target`
/// (at most its own value), when `w_u > 0` and the narrowed side stays positive; the box
/// unchanged otherwise.
fn narrowed_to(
    measured: ReportedBox,
    target: &Q,
    faces: [&Face; 4],
    weights: &Weights,
) -> ReportedBox {
    let Some(inverse) = weights.wu.recip().filter(|_| weights.wu.is_positive()) else {
        return measured;
    };
    if &measured.value <= target {
        return measured;
    }
    let side = (target + &(&weights.wv * &measured.v)) * &inverse;
    if !side.is_positive() || side >= measured.u {
        return measured;
    }
    let lengths = axis_lengths(faces);
    let sides = measured.grasp_box.sides(&lengths);
    let Some(k) = (0..sides.len()).find(|&k| sides[k] == measured.u) else {
        return measured;
    };
    let Some(inverse_length) = lengths[k].recip() else {
        return measured;
    };
    let mut grasp_box = measured.grasp_box;
    let centre = (&grasp_box.lower[k] + &grasp_box.upper[k]) / Q::from_int(2);
    let half = &side * &inverse_length / Q::from_int(2);
    grasp_box.lower[k] = &centre - &half;
    grasp_box.upper[k] = &centre + &half;
    ReportedBox {
        grasp_box,
        u: side,
        v: measured.v,
        value: target.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    #[test]
    fn values_below_are_strictly_below_monotone_and_close() {
        let mut previous: Option<Q> = None;
        for n in -40i64..40 {
            let x = q(n, 7);
            let b = value_below(&x);
            assert!(b < x, "{x} -> {b}");
            assert!(
                &x - &b <= x.abs().max(q(1, 1 << 40)) / Q::from_int(1 << 18),
                "{x} -> {b}"
            );
            if let Some(p) = &previous {
                assert!(&b >= p, "{x}: {b} < {p}");
            }
            previous = Some(b);
        }
        // Grid values themselves go one step down.
        assert!(value_below(&q(1, 2)) < q(1, 2));
        assert!(value_below(&Q::zero()).is_negative());
    }

    #[test]
    fn value_floors_are_monotone_below_and_close() {
        let values = [
            q(1, 3),
            q(-1, 3),
            q(2, 1),
            q(1_048_575, 1),
            q(1_048_577, 1),
            q(-7, 1_000_003),
            q(123_456_789, 1000),
            Q::zero(),
        ];
        for x in &values {
            let f = value_floor(x);
            assert!(&f <= x, "{x} -> {f}");
            if !x.is_zero() {
                let loss = (x - &f) / x.abs();
                assert!(loss < q(1, 1 << 19), "{x} -> {f}");
            }
            assert_eq!(value_floor(&f), f, "floors are fixed points: {x}");
        }
        let mut sorted = values.to_vec();
        sorted.sort();
        let floors: Vec<Q> = sorted.iter().map(value_floor).collect();
        assert!(floors.windows(2).all(|w| w[0] <= w[1]), "{floors:?}");
        // Exact binary values with few bits are their own floors.
        assert_eq!(value_floor(&q(3, 8)), q(3, 8));
        assert_eq!(value_floor(&q(-3, 8)), q(-3, 8));
    }
}
