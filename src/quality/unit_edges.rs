//! Rational unit vectors inside a friction cone: the unit forces of the quality metrics.
//!
//! The points of the unit sphere with rational coordinates are the inverse stereographic
//! images of rational points of the plane: for rationals `(s, t)`, with `S = s^2 + t^2`,
//! `(2s, 2t, 1 - S) / (1 + S)` has norm exactly 1. Each edge of a pyramid inscribed in the
//! cone (strictly inside it, `grasp::friction`) is replaced by such a unit vector close to
//! its direction: the float direction only proposes `(s, t)` (projected from the pole
//! opposite to the edge's largest coordinate, so `|s|, |t| <= 1`), simple rationals near
//! them are taken, and the unit vector is kept only if it is exactly strictly inside the
//! cone; otherwise the proposal is made again at a finer tolerance.

use crate::grasp::coulomb::ConeContact;
use crate::grasp::friction::strictly_inside_cone;
use crate::linalg::Vec3;
use crate::num::Q;

/// The coarsest tolerance on `(s, t)`: `2^-8`, about 4e-3 in angle (coarse tolerances give
/// small denominators, and the hull walk pays for every digit). A narrow cone or many
/// sides start finer: see [`first_tolerance_bits`].
const FIRST_TOLERANCE_BITS: i32 = 8;
/// The finest tolerance tried before giving up: `2^-60`.
const LAST_TOLERANCE_BITS: i32 = 60;

/// The unit vector `(2s, 2t, 1 - S) / (1 + S)` with its third coordinate on `axis` and
/// signed by `sign`, the other two (in increasing axis order) from `s` and `t`.
pub fn unit_from_plane(s: &Q, t: &Q, axis: usize, positive: bool) -> Vec3 {
    let big_s = s * s + t * t;
    let denominator = Q::one() + &big_s;
    let mut along = (Q::one() - &big_s) / &denominator;
    if !positive {
        along = -along;
    }
    let two = Q::from_int(2);
    let others = [&two * s / &denominator, &two * t / &denominator];
    let mut coords = [Q::zero(), Q::zero(), Q::zero()];
    let mut next = others.into_iter();
    for (c, slot) in coords.iter_mut().enumerate() {
        *slot = if c == axis {
            along.clone()
        } else {
            next.next().unwrap_or_else(Q::zero)
        };
    }
    Vec3(coords)
}

/// A rational unit vector near the direction of `edge`, within `2^-bits` in the
/// stereographic plane.
fn unit_near(edge: &Vec3, bits: i32) -> Option<Vec3> {
    let f: Vec<f64> = edge.0.iter().map(Q::to_f64).collect();
    let norm = f.iter().map(|x| x * x).sum::<f64>().sqrt();
    if !norm.is_finite() || norm == 0.0 {
        return None;
    }
    let d: Vec<f64> = f.iter().map(|x| x / norm).collect();
    let axis = (0..3).max_by(|&a, &b| d[a].abs().total_cmp(&d[b].abs()))?;
    let positive = d[axis] >= 0.0;
    let denominator = 1.0 + d[axis].abs();
    let tolerance = 2f64.powi(-bits);
    let mut plane = (0..3)
        .filter(|&c| c != axis)
        .map(|c| d[c] / denominator)
        .map(|x| {
            let lo = Q::from_f64_exact(x - tolerance)?;
            let hi = Q::from_f64_exact(x + tolerance)?;
            Q::simplest_between(&lo, &hi)
        });
    let s = plane.next()??;
    let t = plane.next()??;
    Some(unit_from_plane(&s, &t, axis, positive))
}

/// The first tolerance, in bits: fine enough that edges `2 pi / m` apart on a cone of
/// half-angle about `mu` stay apart in the plane (their stereographic points are about
/// `mu pi / m` apart; the tolerance is a 64th of that), and never coarser than 2^-8.
fn first_tolerance_bits(mu: &Q, m: usize) -> i32 {
    let spacing = mu.to_f64().min(1.0) * std::f64::consts::PI / m.max(1) as f64;
    let bits = (64.0 / spacing).log2().ceil();
    if bits.is_finite() {
        (bits as i32).clamp(FIRST_TOLERANCE_BITS, LAST_TOLERANCE_BITS)
    } else {
        LAST_TOLERANCE_BITS
    }
}

/// Whether `u` is closer in angle to `edges[j]` than to every other edge (cosines compared
/// exactly, as `(u . e)^2 / |e|^2` with `u . e > 0`).
fn nearest_to_own_edge(u: &Vec3, edges: &[Vec3], j: usize) -> bool {
    let own = u.dot(&edges[j]);
    if !own.is_positive() {
        return false;
    }
    let own_cos2 = &own * &own / edges[j].norm_squared();
    edges.iter().enumerate().all(|(k, e)| {
        if k == j {
            return true;
        }
        let d = u.dot(e);
        !d.is_positive() || &d * &d / e.norm_squared() < own_cos2
    })
}

/// Rational unit vectors, one near each of `edges` (each strictly inside `cone`), each
/// verified exactly: unit length, strictly inside the Coulomb cone, and closer to its own
/// edge than to any other (so a narrow cone cannot collapse them onto the normal). `None`
/// if some edge finds none down to the finest tolerance.
pub fn unit_edges(edges: &[Vec3], cone: &ConeContact) -> Option<Vec<Vec3>> {
    let first = first_tolerance_bits(&cone.mu, edges.len());
    (0..edges.len())
        .map(|j| {
            (first..=LAST_TOLERANCE_BITS)
                .step_by(2)
                .filter_map(|bits| unit_near(&edges[j], bits))
                .find(|u| {
                    u.norm_squared() == Q::one()
                        && strictly_inside_cone(u, &cone.normal, &cone.mu)
                        && nearest_to_own_edge(u, edges, j)
                })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::friction::inscribed_pyramid_about;
    use proptest::prelude::*;

    #[test]
    fn the_plane_maps_onto_the_unit_sphere() {
        for (s, t) in [(0, 0), (1, 0), (3, 7), (-2, 5)] {
            let (s, t) = (Q::from_int(s), Q::from_int(t) / Q::from_int(11));
            for axis in 0..3 {
                for positive in [true, false] {
                    let u = unit_from_plane(&s, &t, axis, positive);
                    assert_eq!(u.norm_squared(), Q::one());
                }
            }
        }
        let pole = unit_from_plane(&Q::zero(), &Q::zero(), 1, false);
        assert_eq!(pole, Vec3::from_ints(0, -1, 0));
    }

    proptest! {
        #[test]
        fn unit_edges_are_unit_inside_the_cone_and_near_the_edges(
            n in prop::array::uniform3(-20i64..20),
            mu_num in 1i64..40,
            narrow in any::<bool>(),
            m in 3usize..9,
        ) {
            prop_assume!(n != [0, 0, 0]);
            let normal = Vec3::from_ints(n[0], n[1], n[2]);
            // Down to mu = 1/40,000: a narrow cone must not collapse the forces.
            let mu = Q::from_int(mu_num) / Q::from_int(if narrow { 1000 } else { 10 });
            let pyramid = inscribed_pyramid_about(&normal, &Vec3::from_ints(1, 0, 0), &mu, m)
                .expect("a pyramid");
            let cone = ConeContact { point: Vec3::zero(), normal: normal.clone(), mu: mu.clone() };
            let units = unit_edges(&pyramid.edges, &cone).expect("unit edges");
            prop_assert_eq!(units.len(), m);
            for (u, e) in units.iter().zip(&pyramid.edges) {
                prop_assert_eq!(u.norm_squared(), Q::one());
                prop_assert!(strictly_inside_cone(u, &normal, &mu));
                // Near the edge's direction: within 2^-8 in the stereographic plane, about
                // 0.011 in angle at most, so cos^2 above 1 - 1/5000.
                let cos2 = u.dot(e) * u.dot(e) / e.norm_squared();
                prop_assert!(u.dot(e).is_positive());
                prop_assert!(cos2 > Q::one() - Q::from_int(1) / Q::from_int(5000));
            }
            for (j, u) in units.iter().enumerate() {
                prop_assert!(units[..j].iter().all(|v| v != u), "forces collapsed");
            }
        }
    }
}
