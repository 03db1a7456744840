//! Items 4 to 6 for one region: an explicit equilibrium certificate at every vertex of the
//! box, and, when claimed, the conditions under which equilibrium implies force closure.

use super::face::Face;
use super::failure::{ensure, Failure, Item};
use super::pyramid::Pyramid;
use super::vector::{self as vec, V};
use crate::num::Q;
use crate::proof::types::{Rect, RegionRecord, VertexCertificate};

/// A verified face of a region with its verified pyramid.
pub struct Contact<'a> {
    pub face: &'a Face,
    pub pyramid: &'a Pyramid,
}

/// The four contact points at box vertex `k` (bit 2i of k: a_i+, bit 2i+1: b_i+).
pub fn vertex_contacts(contacts: &[Contact; 4], rects: &[Rect; 4], k: usize) -> [V; 4] {
    let pick =
        |interval: &[crate::proof::types::Rat; 2], bit: usize| interval[(k >> bit) & 1].0.clone();
    let point = |i: usize| {
        let a = pick(&rects[i].a, 2 * i);
        let b = pick(&rects[i].b, 2 * i + 1);
        contacts[i].face.point(&a, &b)
    };
    [point(0), point(1), point(2), point(3)]
}

/// Item 4 at one vertex: contacts in their faces, the focus point in the signed pyramids,
/// forces along the lines through it (positive multiples), summing to zero force and moment.
pub fn check_vertex(
    contacts: &[Contact; 4],
    signs: &[i8; 4],
    x: &[V; 4],
    cert: &VertexCertificate,
    item: &Item,
) -> Result<(), Failure> {
    let focus = vec::of(&cert.focus);
    ensure(
        cert.directions.is_empty() || cert.directions.len() == 4,
        item,
        || {
            format!(
                "{} directions recorded, expected 0 or 4",
                cert.directions.len()
            )
        },
    )?;
    let mut force_sum = vec::zero();
    let mut moment_sum = vec::zero();
    for i in 0..4 {
        let c = &contacts[i];
        ensure(c.face.contains(&x[i]), item, || {
            format!("contact {i} {} is outside its face", vec::show(&x[i]))
        })?;
        let s = Q::from_int(i64::from(signs[i]));
        let w = vec::scale(&vec::sub(&focus, &x[i]), &s);
        for (j, n) in c.pyramid.facets.iter().enumerate() {
            ensure(!vec::dot(&w, n).is_negative(), item, || {
                format!(
                    "focus point {} is outside the signed cone of contact {i} (facet {j})",
                    vec::show(&focus)
                )
            })?;
        }
        let recorded = cert.directions.get(i).and_then(Option::as_ref).map(vec::of);
        let direction = match (vec::is_zero(&w), recorded) {
            (false, None) => w,
            (true, Some(d)) => {
                ensure(!vec::is_zero(&d) && c.pyramid.contains(&d), item, || {
                    format!("recorded direction {i} is not a non-zero direction of the pyramid")
                })?;
                d
            }
            (true, None) => {
                return Err(Failure::at(
                    item.clone(),
                    format!("focus point equals contact {i} but no direction is recorded"),
                ))
            }
            (false, Some(_)) => {
                return Err(Failure::at(
                    item.clone(),
                    format!(
                    "a direction is recorded for contact {i} but the focus point is not the contact"
                ),
                ))
            }
        };
        let f = vec::of(&cert.forces[i]);
        ensure(
            vec::is_zero(&vec::cross(&f, &direction)) && vec::dot(&f, &direction).is_positive(),
            item,
            || {
                format!(
                    "force {i} {} is not a positive multiple of its direction {}",
                    vec::show(&f),
                    vec::show(&direction)
                )
            },
        )?;
        moment_sum = vec::add(&moment_sum, &vec::cross(&x[i], &f));
        force_sum = vec::add(&force_sum, &f);
    }
    ensure(vec::is_zero(&force_sum), item, || {
        format!("force sum is {}, not 0", vec::show(&force_sum))
    })?;
    ensure(vec::is_zero(&moment_sum), item, || {
        format!("moment sum is {}, not 0", vec::show(&moment_sum))
    })
}

/// The region's shape: signs are +-1, intervals are ordered, 256 vertex certificates.
pub fn check_shape(region: &RegionRecord, item: &Item) -> Result<(), Failure> {
    ensure(
        region.signs.iter().all(|&s| s == 1 || s == -1),
        item,
        || format!("signs {:?} are not all +1 or -1", region.signs),
    )?;
    for (i, r) in region.rects.iter().enumerate() {
        ensure(r.a[0] <= r.a[1] && r.b[0] <= r.b[1], item, || {
            format!("rectangle {i} has an empty interval")
        })?;
    }
    ensure(region.vertices.len() == 256, item, || {
        format!(
            "{} vertex certificates, expected 256",
            region.vertices.len()
        )
    })
}

/// The (a, b) coordinates of a point of the face's plane.
fn coordinates(face: &Face, x: &V) -> Option<(Q, Q)> {
    let d = vec::sub(x, &face.origin);
    let (uu, uv, vv) = (
        vec::dot(&face.u, &face.u),
        vec::dot(&face.u, &face.v),
        vec::dot(&face.v, &face.v),
    );
    let (du, dv) = (vec::dot(&d, &face.u), vec::dot(&d, &face.v));
    let det = (&uu * &vv - &uv * &uv).recip()?;
    Some((
        (&du * &vv - &dv * &uv) * &det,
        (&uu * &dv - &uv * &du) * &det,
    ))
}

/// Whether the closed segment p-q (in (a, b) coordinates) meets the closed rectangle:
/// they are disjoint iff separated along an axis or along the segment's normal.
fn segment_meets_rect(p: &(Q, Q), q: &(Q, Q), r: &Rect) -> bool {
    let (a0, a1, b0, b1) = (&r.a[0].0, &r.a[1].0, &r.b[0].0, &r.b[1].0);
    let apart = |lo: &Q, hi: &Q, s: &Q, t: &Q| s.max(t) < lo || s.min(t) > hi;
    if apart(a0, a1, &p.0, &q.0) || apart(b0, b1, &p.1, &q.1) {
        return false;
    }
    let (na, nb) = (&p.1 - &q.1, &q.0 - &p.0);
    let side = |a: &Q, b: &Q| &na * a + &nb * b;
    let line = side(&p.0, &p.1);
    let corners = [side(a0, b0), side(a0, b1), side(a1, b0), side(a1, b1)];
    !(corners.iter().all(|c| c > &line) || corners.iter().all(|c| c < &line))
}

/// Item 6: no rectangle R_i meets another face F_j of the quadruple. On a convex object F_i
/// lies on one side of F_j's plane and F_i n F_j is inside F_i n plane(F_j), the corners
/// of F_i on that plane (a vertex or an edge); R_i must miss it.
pub fn check_rects_apart(
    contacts: &[Contact; 4],
    rects: &[Rect; 4],
    item: &Item,
) -> Result<(), Failure> {
    for i in 0..4 {
        for j in 0..4 {
            if i == j {
                continue;
            }
            let (fi, fj) = (contacts[i].face, contacts[j].face);
            let on: Vec<&V> = fi
                .corners
                .iter()
                .filter(|c| fj.height(c).is_zero())
                .collect();
            ensure(on.len() <= 2, item, || {
                format!("faces of contacts {i} and {j} are coplanar")
            })?;
            let ab: Vec<(Q, Q)> = on.iter().filter_map(|c| coordinates(fi, c)).collect();
            let meets = match ab.as_slice() {
                [] => false,
                [p] => segment_meets_rect(p, p, &rects[i]),
                [p, q] => segment_meets_rect(p, q, &rects[i]),
                _ => true,
            };
            ensure(!meets, item, || {
                format!(
                    "rectangle {i} meets the face of contact {j}: force closure is not certified"
                )
            })?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::proof::types::Rat;

    fn q(n: i64) -> Q {
        Q::from_int(n)
    }

    fn rect(a0: i64, a1: i64, b0: i64, b1: i64) -> Rect {
        Rect {
            a: [Rat(q(a0)), Rat(q(a1))],
            b: [Rat(q(b0)), Rat(q(b1))],
        }
    }

    #[test]
    fn segment_rectangle_tests_by_hand() {
        let r = rect(0, 2, 0, 2);
        // A diagonal passing by the corner (2, 2) at distance: x + y = 5.
        assert!(!segment_meets_rect(&(q(5), q(0)), &(q(0), q(5)), &r));
        // Touching the corner exactly: x + y = 4.
        assert!(segment_meets_rect(&(q(4), q(0)), &(q(0), q(4)), &r));
        // Crossing the rectangle.
        assert!(segment_meets_rect(&(q(-1), q(1)), &(q(3), q(1)), &r));
        // Beside it, overlapping in a but not in b.
        assert!(!segment_meets_rect(&(q(-1), q(3)), &(q(3), q(3)), &r));
        // A point inside and outside.
        assert!(segment_meets_rect(&(q(1), q(1)), &(q(1), q(1)), &r));
        assert!(!segment_meets_rect(&(q(3), q(1)), &(q(3), q(1)), &r));
    }
}
