//! The check of a region's quality bound ([`QualityBoundRecord`]): the unit forces lie in
//! the Coulomb cones of the proof's mu, the bases are the complete hull certificate of the
//! wrenches at the recorded contacts ([`hull::verify_hull`]), and the recorded bound is at
//! most the facet bound with every hull point moved to the worst corner of the box
//! ([`hull::facet_bound_squared`]; the claim and its proof are in `quality::region`).

use super::face::Face;
use super::hull;
use super::vector::{self as vec, V};
use crate::num::Q;
use crate::proof::types::{QualityBoundRecord, MAX_QUALITY_BITS, MAX_QUALITY_CORNER_BITS};

/// Every number of the record has a numerator and a denominator of at most
/// [`MAX_QUALITY_BITS`] bits, so that the hull check's cost per basis is bounded.
pub fn numbers_within_limit(record: &QualityBoundRecord) -> Result<(), String> {
    let points = std::iter::once(&record.centre)
        .chain(&record.contacts)
        .chain(record.forces.iter().flat_map(|f| &f.0));
    let numbers = points
        .flat_map(|p| p.iter().map(|r| &r.0))
        .chain([&record.torque_scale.0, &record.lower_bound.0]);
    for q in numbers {
        if !within_bits(q) {
            return Err(format!(
                "a number of the quality record has more than {MAX_QUALITY_BITS} bits (the limit)"
            ));
        }
    }
    Ok(())
}

/// Whether the numerator and denominator of `q` have at most [`MAX_QUALITY_BITS`] bits.
fn within_bits(q: &Q) -> bool {
    q.numer().bits() <= MAX_QUALITY_BITS && q.denom().bits() <= MAX_QUALITY_BITS
}

/// The wrench `(f, (x - centre) x f / scale)`.
fn wrench(x: &V, f: &V, centre: &V, scale: &Q) -> [Q; 6] {
    let torque = vec::cross(&vec::sub(x, centre), f);
    [
        f[0].clone(),
        f[1].clone(),
        f[2].clone(),
        &torque[0] / scale,
        &torque[1] / scale,
        &torque[2] / scale,
    ]
}

/// Whether `f` is a unit vector in the closed Coulomb cone of `mu` about the inward
/// normal `n`: `f . n > 0` and `|f x n|^2 <= mu^2 (f . n)^2`.
fn in_cone(f: &V, n: &V, mu: &Q) -> Result<(), &'static str> {
    if vec::dot(f, f) != Q::one() {
        return Err("is not a unit vector");
    }
    let along = vec::dot(f, n);
    if !along.is_positive() {
        return Err("does not point into the object");
    }
    let c = vec::cross(f, n);
    if vec::dot(&c, &c) > mu * mu * &along * &along {
        return Err("is outside the Coulomb cone of mu");
    }
    Ok(())
}

/// Checks the record for a region whose contact i lies on `faces[i]` and takes the four
/// corners `corners[i]`; returns the verified bound.
pub fn check_bound(
    record: &QualityBoundRecord,
    mu: &Q,
    faces: [&Face; 4],
    corners: &[[V; 4]; 4],
) -> Result<Q, String> {
    numbers_within_limit(record)?;
    let long = |q: &Q| {
        q.numer().bits() > MAX_QUALITY_CORNER_BITS || q.denom().bits() > MAX_QUALITY_CORNER_BITS
    };
    if corners.iter().flatten().flatten().any(long) {
        return Err(format!(
            "a corner of the box has a coordinate of more than {MAX_QUALITY_CORNER_BITS} bits \
             (the limit for a quality record)"
        ));
    }
    let scale = &record.torque_scale.0;
    if !scale.is_positive() {
        return Err(format!("the torque scale {scale} is not positive"));
    }
    if !record.lower_bound.0.is_positive() {
        return Err(format!(
            "the lower bound {} is not positive (a record claims a positive bound)",
            record.lower_bound
        ));
    }
    let centre = vec::of(&record.centre);
    let forces: Vec<Vec<V>> = record
        .forces
        .iter()
        .map(|f| f.0.iter().map(vec::of).collect())
        .collect();
    for (i, fs) in forces.iter().enumerate() {
        if fs.is_empty() {
            return Err(format!("contact {} has no force", i + 1));
        }
        for (k, f) in fs.iter().enumerate() {
            in_cone(f, &faces[i].normal, mu)
                .map_err(|why| format!("force {} of contact {} {why}", k + 1, i + 1))?;
        }
    }
    let contacts: Vec<V> = record.contacts.iter().map(vec::of).collect::<Vec<_>>();
    let wrenches: Vec<[Q; 6]> = forces
        .iter()
        .zip(&contacts)
        .flat_map(|(fs, x)| fs.iter().map(|f| wrench(x, f, &centre, scale)))
        .collect();
    let counts: Vec<usize> = forces.iter().map(Vec::len).collect();
    let points = hull::hull_points(record.metric, &counts)?;
    let facts = hull::verify_hull(&wrenches, &points, &record.bases)?;
    let at_corners: Vec<Vec<[Q; 6]>> = forces
        .iter()
        .zip(corners)
        .flat_map(|(fs, cs)| {
            fs.iter()
                .map(|f| cs.iter().map(|x| wrench(x, f, &centre, scale)).collect())
        })
        .collect();
    let bound = &record.lower_bound.0;
    let shown = hull::facet_bound_squared(&facts.vertices, &points, &at_corners).ok_or(
        "a hull point moved to a corner of the box reaches a facet's plane through the origin: \
         no positive bound is shown",
    )?;
    if bound * bound > shown {
        return Err(format!(
            "the lower bound {bound} (about {}) is above the facet bound (about {})",
            bound.to_decimal(9),
            crate::num::sqrt_below(&shown, 1_000_000_000).to_decimal(9)
        ));
    }
    Ok(bound.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: i64, y: i64, z: i64, d: i64) -> V {
        [x, y, z].map(|c| Q::from_int(c) / Q::from_int(d))
    }

    #[test]
    fn a_force_is_in_the_cone_only_if_unit_inward_and_within_mu() {
        let n = v(0, 0, 7, 1);
        let half = Q::from_int(1) / Q::from_int(2);
        assert!(in_cone(&v(0, 0, 1, 1), &n, &half).is_ok());
        // tan 5/12 < 1/2: inside; tan 8/15 and 3/4 > 1/2: outside.
        assert!(in_cone(&v(5, 0, 12, 13), &n, &half).is_ok());
        assert!(in_cone(&v(8, 0, 15, 17), &n, &half).is_err());
        assert!(in_cone(&v(3, 0, 4, 5), &n, &half).is_err());
        // On the cone of mu = 3/4: the cone is closed.
        let three_quarters = Q::from_int(3) / Q::from_int(4);
        assert!(in_cone(&v(3, 0, 4, 5), &n, &three_quarters).is_ok());
        // Tangent, outward, not unit.
        assert!(in_cone(&v(3, 4, 0, 5), &n, &half).is_err());
        assert!(in_cone(&v(0, 0, -1, 1), &n, &half).is_err());
        assert!(in_cone(&v(1, 0, 2, 5), &n, &half).is_err());
    }
}
