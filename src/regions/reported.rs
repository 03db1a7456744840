//! The box a region reports: the region LP's optimal box shrunk to simple ends, with its
//! value made a monotone function of the LP's optimum.
//!
//! The region LP's optimum `V` is a function of Q_s alone, so it can only grow when the
//! pyramids grow (a larger P_s projects to a larger Q_s). The LP's optimal box is not (the
//! simplex may end at any optimal vertex), nor is the box shrunk to simple ends
//! ([`GraspBox::simplified`]). So the reported box is shrunk further until its value is
//! exactly `floor(V)`, `V` rounded down to 20 significant bits ([`value_floor`]): the
//! shortest side is narrowed about its own centre (so the centring distance does not move),
//! to `(floor(V) + w_v v) / w_u`. Then every reported value is a non-decreasing function of
//! `V`, exactly: with the pyramids nested in mu, more friction never reports less.
//! (With `w_u = 0` nothing can be narrowed, and the shrunk box's own value is reported.)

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

/// The reported box of an optimal box `lp_box` of value `lp_value` (see the module docs):
/// a sub-box of it, so certified whenever it is, with value `value_floor(lp_value)` when
/// `w_u > 0` and that is reachable (it is whenever `lp_value`'s box has `u > 0` and the
/// floor is above `-w_v v`).
pub fn reported_box(
    lp_box: &GraspBox,
    lp_value: &Q,
    faces: [&Face; 4],
    centre_of_mass: &Vec3,
    weights: &Weights,
    fraction: &Q,
) -> ReportedBox {
    let target = value_floor(lp_value);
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
