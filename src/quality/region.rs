//! A proved lower bound on epsilon over every grasp of a region (four contact rectangles):
//! epsilon at the representative grasp (the box centre) minus how far the wrenches can
//! move.
//!
//! Claim: if every contact point moves from x0_i to a point x_i of its rectangle, with
//! `|x_i - x0_i| <= delta_i`, the epsilon of the moved grasp (same unit forces: a face's
//! pyramid does not depend on the point) is at least `epsilon_0 - D / rho`, with
//! `D = max_i delta_i` under L1 and `D = sum_i delta_i` under L-infinity.
//! Proof: a wrench `(f, (x - c) x f / rho)` moves by `|(x_i - x0_i) x f| / rho <=
//! delta_i / rho` (`|f| = 1`). Under L1 every hull point is one wrench, so it moves by at
//! most `max_i delta_i / rho`; under L-infinity a point is a sum of at most one wrench per
//! contact, so it moves by at most `sum_i delta_i / rho`. If every point of a set moves by
//! at most r, the support function `h(u) = max_p p . u` drops by at most r on unit u, and
//! epsilon is `min_u h(u)` over unit u while the origin is inside: it drops by at most r.
//! The farthest point of a rectangle from x0_i is a corner (the distance is convex), so
//! delta_i is the largest corner distance, bounded above by a rational root.
//! The bound is taken 0 when it is not positive.

use super::{epsilon, unit_edges, ForceContact, Metric, Quality, QualityError, TorqueFrame};
use crate::grasp::coulomb::ConeContact;
use crate::grasp::friction::inscribed_pyramid;
use crate::grasp::Object;
use crate::linalg::Vec3;
use crate::num::{sqrt_below, Q};

/// The relative precision of the square roots: `1/10^6`.
const ROOT_PRECISION: u64 = 1_000_000;

/// The quality of a region.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegionQuality {
    /// epsilon at the representative grasp, with its certificate.
    pub representative: Quality,
    /// An upper bound on how far a wrench (L1) or a Minkowski point (L-infinity) moves
    /// over the region: `D / rho`.
    pub reach: Q,
    /// A lower bound on epsilon over every grasp of the region (0 when none is proved).
    pub lower_bound: Q,
}

/// A rational `r >= sqrt(x)` within `1/ROOT_PRECISION` relative (x >= 0).
fn sqrt_above(x: &Q) -> Q {
    let r = sqrt_below(x, ROOT_PRECISION);
    if &(&r * &r) >= x {
        return r;
    }
    let p = Q::from_int(ROOT_PRECISION as i64);
    // r >= (1 - 1/p) sqrt(x), so sqrt(x) <= r p / (p - 1).
    &r * &p / (&p - Q::one())
}

/// The quality of the region whose representative contacts are `contacts` on `faces`
/// (indices into the object's faces), each free to move within the parallelogram
/// `rectangles[i]` (its corners `(a-, b-), (a+, b-), (a+, b+), (a-, b+)`), with the unit
/// forces of the cones of `mu` (pyramids of `m` sides), in the object's default torque
/// frame. With `splits > 1` each rectangle is cut into `splits x splits` pieces and the
/// bound is the least over every choice of one piece per contact (`splits^8` epsilons):
/// the reach halves with each doubling.
#[allow(clippy::too_many_arguments)]
pub fn region_quality(
    object: &Object,
    faces: &[usize; 4],
    contacts: &[Vec3],
    rectangles: &[Vec<Vec3>],
    mu: &Q,
    m: usize,
    metric: Metric,
    splits: usize,
) -> Result<RegionQuality, QualityError> {
    let frame = TorqueFrame::reaching(object.centre_of_mass.clone(), &object.vertices)?;
    let mut units = Vec::with_capacity(4);
    for (i, (&f, point)) in faces.iter().zip(contacts).enumerate() {
        let face = object
            .faces
            .get(f)
            .ok_or_else(|| QualityError::Hull(format!("face {f} does not exist")))?;
        let pyramid =
            inscribed_pyramid(face, mu, m).map_err(|e| QualityError::Hull(e.to_string()))?;
        let cone = ConeContact {
            point: point.clone(),
            normal: face.normal.clone(),
            mu: mu.clone(),
        };
        units.push(unit_edges::unit_edges(&pyramid.edges, &cone).ok_or(
            QualityError::NoUnitForce {
                contact: i,
                edge: 0,
            },
        )?);
    }
    let at = |points: &[Vec3]| -> Result<Quality, QualityError> {
        let forces: Vec<ForceContact> = points
            .iter()
            .zip(&units)
            .map(|(p, f)| ForceContact {
                point: p.clone(),
                forces: f.clone(),
            })
            .collect();
        epsilon(&forces, &frame, metric)
    };
    let representative = at(contacts)?;
    let pieces: Vec<Vec<Vec<Vec3>>> = rectangles
        .iter()
        .map(|r| split_parallelogram(r, splits.max(1)))
        .collect();
    let mut lower_bound: Option<Q> = None;
    let mut reach_used = Q::zero();
    for choice in choices(&pieces.iter().map(Vec::len).collect::<Vec<_>>()) {
        let corners: Vec<&Vec<Vec3>> = choice
            .iter()
            .enumerate()
            .map(|(i, &k)| &pieces[i][k])
            .collect();
        let centres: Vec<Vec3> = corners.iter().map(|c| centre(c)).collect();
        let quality = if splits <= 1 {
            representative.clone()
        } else {
            at(&centres)?
        };
        let centre_points: &[Vec3] = if splits <= 1 { contacts } else { &centres };
        let reach = reach(centre_points, &corners, metric) / &frame.scale;
        let bound = sqrt_below(&quality.epsilon_squared, ROOT_PRECISION) - &reach;
        if lower_bound.as_ref().is_none_or(|b| &bound < b) {
            lower_bound = Some(bound);
            reach_used = reach;
        }
    }
    let bound = lower_bound.unwrap_or_else(Q::zero);
    let lower_bound = if bound.is_positive() {
        // A simpler rational just below (a lower bound stays one).
        let slack = &bound / &Q::from_int(1_000_000_000);
        Q::simplest_between(&(&bound - &slack), &bound).unwrap_or(bound)
    } else {
        Q::zero()
    };
    Ok(RegionQuality {
        representative,
        reach: reach_used,
        lower_bound,
    })
}

/// `D`: the farthest corner distance of each piece from its point, bounded above, and
/// their largest (L1) or sum (L-infinity).
fn reach(points: &[Vec3], corners: &[&Vec<Vec3>], metric: Metric) -> Q {
    let deltas = points.iter().zip(corners).map(|(x0, cs)| {
        let farthest = cs
            .iter()
            .map(|c| c.sub(x0).norm_squared())
            .max()
            .unwrap_or_else(Q::zero);
        sqrt_above(&farthest)
    });
    match metric {
        Metric::L1 => deltas.max().unwrap_or_else(Q::zero),
        Metric::LInfinity => deltas.sum(),
    }
}

/// The mean of the corners.
fn centre(corners: &[Vec3]) -> Vec3 {
    let sum = corners.iter().fold(Vec3::zero(), |acc, c| acc.add(c));
    sum.scale(&(Q::one() / Q::from_int(corners.len().max(1) as i64)))
}

/// The `k x k` pieces of the parallelogram with corners `p0, p1, p2, p3` (p0 + (p1 - p0)
/// s + (p3 - p0) t for s, t in [0, 1]), each as its four corners; a degenerate input (not
/// four corners) is one piece.
fn split_parallelogram(corners: &[Vec3], k: usize) -> Vec<Vec<Vec3>> {
    if corners.len() != 4 || k <= 1 {
        return vec![corners.to_vec()];
    }
    let (p0, du, dv) = (
        &corners[0],
        corners[1].sub(&corners[0]),
        corners[3].sub(&corners[0]),
    );
    let at = |i: usize, j: usize| {
        let (s, t) = (
            Q::from_int(i as i64) / Q::from_int(k as i64),
            Q::from_int(j as i64) / Q::from_int(k as i64),
        );
        p0.add(&du.scale(&s)).add(&dv.scale(&t))
    };
    let mut pieces = Vec::with_capacity(k * k);
    for i in 0..k {
        for j in 0..k {
            pieces.push(vec![at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    pieces
}

/// Every choice of one index below `counts[i]` per position, in lexicographic order.
fn choices(counts: &[usize]) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new()];
    for &c in counts {
        out = out
            .into_iter()
            .flat_map(|prefix| {
                (0..c).map(move |k| {
                    let mut v = prefix.clone();
                    v.push(k);
                    v
                })
            })
            .collect();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_root_from_above_is_above_and_close() {
        for x in [2, 3, 10, 12345] {
            let x = Q::from_int(x) / Q::from_int(7);
            let r = sqrt_above(&x);
            assert!(&r * &r >= x);
            let close = &r * &(Q::one() - Q::from_int(2) / Q::from_int(ROOT_PRECISION as i64));
            assert!(&close * &close < x);
        }
        assert_eq!(sqrt_above(&Q::from_int(9)), Q::from_int(3));
    }

    #[test]
    fn pieces_tile_the_parallelogram() {
        let corners = vec![
            Vec3::from_ints(0, 0, 0),
            Vec3::from_ints(2, 0, 0),
            Vec3::from_ints(3, 2, 0),
            Vec3::from_ints(1, 2, 0),
        ];
        let pieces = split_parallelogram(&corners, 2);
        assert_eq!(pieces.len(), 4);
        assert_eq!(pieces[0][0], corners[0]);
        assert_eq!(pieces[3][2], corners[2]);
        assert_eq!(choices(&[2, 3]).len(), 6);
    }
}
