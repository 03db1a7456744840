//! Items 4 to 6 for one region: an explicit equilibrium certificate at every vertex of the
//! box, and, when claimed, the conditions under which equilibrium implies force closure.

use super::face::Face;
use super::failure::{ensure, Failure, Item};
use super::pyramid::Pyramid;
use super::vector::{self as vec, IV, V};
use crate::num::Q;
use crate::proof::types::{Rect, RegionRecord, VertexCertificate};
use num_traits::Signed;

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

/// The four corners of each contact's rectangle in object coordinates: `[i][c]` for
/// contact i and corner c = (bit 1: b+, bit 0: a+), the four points every box vertex takes
/// contact i at.
pub fn rect_corners(contacts: &[Contact; 4], rects: &[Rect; 4]) -> [[V; 4]; 4] {
    std::array::from_fn(|i| {
        std::array::from_fn(|c| {
            let (a, b) = (&rects[i].a[c & 1].0, &rects[i].b[(c >> 1) & 1].0);
            contacts[i].face.point(a, b)
        })
    })
}

/// Whether each rectangle corner of [`rect_corners`] lies in its contact's face.
pub fn corners_in_faces(contacts: &[Contact; 4], corners: &[[V; 4]; 4]) -> [[bool; 4]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|c| contacts[i].face.contains(&corners[i][c])))
}

/// The corner of contact i's rectangle that box vertex `k` takes (see [`corners_in_faces`]).
pub fn corner_of(k: usize, i: usize) -> usize {
    (k >> (2 * i)) & 3
}

/// One contact of a box vertex as the vertex check needs it: the point, the point as an
/// integer fraction, and whether it lies in its face.
pub struct VertexContact<'a> {
    pub x: &'a V,
    pub frac: &'a vec::Frac,
    pub inside: bool,
}

/// Item 5 at one vertex: contacts in their faces, the focus point in the signed pyramids,
/// and forces along the lines through it that balance: derived from the directions'
/// cofactors (version 3), or the recorded ones (version 2).
pub fn check_vertex(
    contacts: &[Contact; 4],
    signs: &[i8; 4],
    x: &[V; 4],
    cert: &VertexCertificate,
    item: &Item,
) -> Result<(), Failure> {
    let fracs = x.each_ref().map(vec::frac);
    let at: [VertexContact; 4] = std::array::from_fn(|i| VertexContact {
        x: &x[i],
        frac: &fracs[i],
        inside: contacts[i].face.contains(&x[i]),
    });
    check_vertex_at(contacts, signs, &at, cert, item)
}

/// [`check_vertex`] with the contacts prepared (containment decided once per rectangle
/// corner, not per vertex). Every test is a sign of an integer expression: the direction
/// `w_i = s_i (x0 - x_i)` is taken as the integer positive multiple `s_i (X0 d_i - X_i d0)`
/// of the fractions `x0 = X0 / d0`, `x_i = X_i / d_i`, so no gcd is taken.
pub fn check_vertex_at(
    contacts: &[Contact; 4],
    signs: &[i8; 4],
    at: &[VertexContact; 4],
    cert: &VertexCertificate,
    item: &Item,
) -> Result<(), Failure> {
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
    let focus = vec::of(&cert.focus);
    let focus_frac = vec::frac(&focus);
    let mut directions: Vec<IV> = Vec::with_capacity(4);
    for i in 0..4 {
        let c = &contacts[i];
        ensure(at[i].inside, item, || {
            format!("contact {i} {} is outside its face", vec::show(at[i].x))
        })?;
        let w = vec::frac_sub(&focus_frac, at[i].frac);
        let w = if signs[i] < 0 { vec::ineg(w) } else { w };
        let w_shadow = vec::shadow(&w);
        let facets = c.pyramid.int_facets.iter().zip(&c.pyramid.facet_shadows);
        for (j, n) in facets.enumerate() {
            ensure(vec::dot_sign((&w, &w_shadow), n) >= 0, item, || {
                format!(
                    "focus point {} is outside the signed cone of contact {i} (facet {j})",
                    vec::show(&focus)
                )
            })?;
        }
        let recorded = cert.directions.get(i).and_then(Option::as_ref).map(vec::of);
        let direction = match (vec::iis_zero(&w), recorded) {
            (false, None) => w,
            (true, Some(d)) => {
                ensure(!vec::is_zero(&d) && c.pyramid.contains(&d), item, || {
                    format!("recorded direction {i} is not a non-zero direction of the pyramid")
                })?;
                vec::frac(&d).num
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
        directions.push(direction);
    }
    let directions: [IV; 4] = std::array::from_fn(|i| directions[i].clone());
    match &cert.forces {
        None => check_derived_forces(&directions, item),
        Some(forces) => {
            let x = [0, 1, 2, 3].map(|i| at[i].x.clone());
            let d = directions.map(|v| v.map(Q::from_bigint));
            check_recorded_forces(&x, &d, forces, item)
        }
    }
}

/// Version 3: the forces `l_i d_i`, with `l` the cofactors of the four (non-zero) directions
/// `d_i`, sum to zero for any `d` (`pyramid::cofactors`), and so do their moments: every
/// `d_i` is along the line from `x_i` through the focus point x0 (or `x_i = x0`), so
/// `x_i x l_i d_i = x0 x l_i d_i` and the moments sum to `x0 x 0`. Neither sum is recomputed.
/// What must be checked is that the forces are positive multiples of the directions:
/// the cofactors non-zero and of one sign (then `l` or `-l` is the multiplier vector).
/// Given P3 and the focus point in every signed pyramid this always holds (a choice of
/// directions in a closed half-space would give a choice of edges there), so it is the
/// vertex's own certificate, checked before P3 and so also by [`super::check_one_vertex`].
/// The directions are integer positive multiples of the true ones: the same signs.
fn check_derived_forces(d: &[IV; 4], item: &Item) -> Result<(), Failure> {
    let l = [
        vec::sign_of(&vec::idet(&d[1], &d[2], &d[3])),
        -vec::sign_of(&vec::idet(&d[0], &d[2], &d[3])),
        vec::sign_of(&vec::idet(&d[0], &d[1], &d[3])),
        -vec::sign_of(&vec::idet(&d[0], &d[1], &d[2])),
    ];
    if let Some(i) = l.iter().position(|&s| s == 0) {
        return Err(Failure::at(
            item.clone(),
            format!(
                "cofactor {i} of the force directions is 0 (the other three directions are \
                 linearly dependent): no positive forces along them balance"
            ),
        ));
    }
    let signs: Vec<&str> = l.iter().map(|&x| if x > 0 { "+" } else { "-" }).collect();
    ensure(
        l.iter().all(|&s| s > 0) || l.iter().all(|&s| s < 0),
        item,
        || {
            format!(
                "the cofactors of the force directions have signs {}: the directions do not \
             positively span R^3, no positive forces along them balance",
                signs.join(" ")
            )
        },
    )
}

/// Version 2: the recorded forces are positive multiples of the directions (`f x d = 0`,
/// `f . d > 0`) and sum to zero force and moment.
fn check_recorded_forces(
    x: &[V; 4],
    directions: &[V; 4],
    forces: &[crate::proof::types::Point; 4],
    item: &Item,
) -> Result<(), Failure> {
    let mut force_sum = vec::zero();
    let mut moment_sum = vec::zero();
    for i in 0..4 {
        let (f, direction) = (vec::of(&forces[i]), &directions[i]);
        ensure(
            vec::is_zero(&vec::cross(&f, direction)) && vec::dot(&f, direction).is_positive(),
            item,
            || {
                format!(
                    "force {i} {} is not a positive multiple of its direction {}",
                    vec::show(&f),
                    vec::show(direction)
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
/// they are disjoint iff separated along an axis or along the segment's normal. (Public
/// for `tests/check_geometry.rs`, whose hand cases touch every side and corner.)
pub fn segment_meets_rect(p: &(Q, Q), q: &(Q, Q), r: &Rect) -> bool {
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

/// The corners of one face on another's plane in the first's (a, b) coordinates, `None`
/// for coplanar faces ([`corners_on_plane`]).
pub type OnPlane = Option<Vec<(Q, Q)>>;

/// The corners of `fi` on the plane of `fj` (a vertex or an edge of `fi`, or none), in
/// `fi`'s (a, b) coordinates; `None` when more than two are (coplanar faces).
pub fn corners_on_plane(fi: &Face, fj: &Face) -> OnPlane {
    let mut on = Vec::new();
    for c in &fi.corners {
        if fj.height(c).is_zero() {
            if on.len() == 2 {
                return None;
            }
            on.push(c);
        }
    }
    Some(on.iter().filter_map(|c| coordinates(fi, c)).collect())
}

/// Item 6: no rectangle R_i meets another face F_j of the quadruple. On a convex object F_i
/// lies on one side of F_j's plane and F_i n F_j is inside F_i n plane(F_j), the corners
/// of F_i on that plane (a vertex or an edge); R_i must miss it.
pub fn check_rects_apart(
    contacts: &[Contact; 4],
    rects: &[Rect; 4],
    item: &Item,
) -> Result<(), Failure> {
    let on: [[OnPlane; 4]; 4] = std::array::from_fn(|i| {
        std::array::from_fn(|j| corners_on_plane(contacts[i].face, contacts[j].face))
    });
    check_rects_apart_on(&on, rects, item)
}

/// [`check_rects_apart`] given `on[i][j]`, the corners of face i on face j's plane
/// ([`corners_on_plane`]; the diagonal is not read).
pub fn check_rects_apart_on(
    on: &[[OnPlane; 4]; 4],
    rects: &[Rect; 4],
    item: &Item,
) -> Result<(), Failure> {
    for (i, (row, rect)) in on.iter().zip(rects).enumerate() {
        for (j, ab) in row.iter().enumerate() {
            if i == j {
                continue;
            }
            let Some(ab) = ab else {
                return Err(Failure::at(
                    item.clone(),
                    format!("faces of contacts {i} and {j} are coplanar"),
                ));
            };
            let meets = match ab.as_slice() {
                [] => false,
                [p] => segment_meets_rect(p, p, rect),
                [p, q] => segment_meets_rect(p, q, rect),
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

/// The contact points at the centre of the box.
fn centre_contacts(contacts: &[Contact; 4], rects: &[Rect; 4]) -> [V; 4] {
    let half = Q::from_int(2).recip().unwrap_or_default();
    let mid = |interval: &[crate::proof::types::Rat; 2]| (&interval[0].0 + &interval[1].0) * &half;
    let point = |i: usize| contacts[i].face.point(&mid(&rects[i].a), &mid(&rects[i].b));
    [point(0), point(1), point(2), point(3)]
}

/// `(x_j - x_i) x (x_k - x_i)`: zero iff the three points are collinear.
fn triangle_normal(x: &[V; 4], [i, j, k]: [usize; 3]) -> V {
    vec::cross(&vec::sub(&x[j], &x[i]), &vec::sub(&x[k], &x[i]))
}

/// Item 6, second way: three contacts that are never collinear anywhere in the box, found
/// from the 256 vertices alone. D = (x_j - x_i) x (x_k - x_i) = x_j x x_k - x_j x x_i -
/// x_i x x_k has no product of two coordinates of one contact, so for a fixed direction c,
/// c . D is affine in each box coordinate separately and its minimum over the box is at a
/// vertex. With c = D at the box centre, c . D > 0 at all 256 vertices makes D non-zero on
/// the whole box. Returns the first such triple.
pub fn non_collinear_triple(contacts: &[Contact; 4], rects: &[Rect; 4]) -> Option<[usize; 3]> {
    let corners = rect_corners(contacts, rects);
    let fracs = corners.each_ref().map(|row| row.each_ref().map(vec::frac));
    non_collinear_triple_at(contacts, rects, &fracs)
}

/// [`non_collinear_triple`] given the rectangles' corners ([`rect_corners`]) as integer
/// fractions ([`vec::frac`]): at each vertex D is taken as the positive multiple
/// `(X_j d_i - X_i d_j) x (X_k d_i - X_i d_k)`, so the 256 tests take no gcd.
pub fn non_collinear_triple_at(
    contacts: &[Contact; 4],
    rects: &[Rect; 4],
    corners: &[[vec::Frac; 4]; 4],
) -> Option<[usize; 3]> {
    let centre = centre_contacts(contacts, rects);
    [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]
        .into_iter()
        .find(|&triple| never_collinear(&centre, |k, i| &corners[i][corner_of(k, i)], triple))
}

/// Whether c . D > 0 at every vertex v (contact i of vertex v at `vertex(v, i)`), c = D at
/// the centre (so c != 0). D involves three contacts only, so of the 256 vertices the 64
/// with the other contact at its first corner give every distinct value.
fn never_collinear<'a>(
    centre: &[V; 4],
    vertex: impl Fn(usize, usize) -> &'a vec::Frac,
    [i, j, k]: [usize; 3],
) -> bool {
    let c = vec::primitive_int(&triangle_normal(centre, [i, j, k]));
    let other = (0..4).find(|p| ![i, j, k].contains(p)).unwrap_or(3);
    !vec::iis_zero(&c)
        && (0..256).filter(|v| corner_of(*v, other) == 0).all(|v| {
            let (xi, xj, xk) = (vertex(v, i), vertex(v, j), vertex(v, k));
            let d = vec::icross(&vec::frac_sub(xj, xi), &vec::frac_sub(xk, xi));
            vec::idot(&c, &d).is_positive()
        })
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

    fn v(x: i64, y: i64, z: i64) -> V {
        [q(x), q(y), q(z)]
    }

    /// A face through `origin` with coordinates along y (a) and z (b); corners unused here.
    fn face(origin: V) -> Face {
        Face {
            corners: Vec::new(),
            normal: v(1, 0, 0),
            origin,
            u: v(0, 1, 0),
            v: v(0, 0, 1),
            whole: true,
        }
    }

    fn half(n: i64) -> Q {
        Q::new(n, 2).unwrap()
    }

    /// Contacts x_i = (i, a_i, b_i) (x_2 = (2, 3/2 + a_2, b_2)) with the given rectangles,
    /// and whether triple (0, 1, 2) is certified never collinear.
    fn triple_012(rects: [Rect; 4]) -> (bool, Option<[usize; 3]>) {
        let faces = [
            face(v(0, 0, 0)),
            face(v(1, 0, 0)),
            face([q(2), half(3), q(0)]),
            face(v(0, 0, 5)),
        ];
        let pyramid = Pyramid::new(Vec::new(), Vec::new());
        let contacts = faces.each_ref().map(|f| Contact {
            face: f,
            pyramid: &pyramid,
        });
        let centre = centre_contacts(&contacts, &rects);
        let vertices: Vec<[vec::Frac; 4]> = (0..256)
            .map(|k| {
                vertex_contacts(&contacts, &rects, k)
                    .each_ref()
                    .map(vec::frac)
            })
            .collect();
        (
            never_collinear(&centre, |k, i| &vertices[k][i], [0, 1, 2]),
            non_collinear_triple(&contacts, &rects),
        )
    }

    fn rect_q(a: [Q; 2], b: [Q; 2]) -> Rect {
        Rect {
            a: a.map(Rat),
            b: b.map(Rat),
        }
    }

    /// Why `check_derived_forces` recomputes neither sum: for any four directions d_i and
    /// any focus x0, with contacts x_i = x0 - s_i d_i (so d_i = s_i (x0 - x_i)), the
    /// forces l_i d_i from the cofactors sum to zero force and zero moment. Checked on
    /// pseudo-random rational vectors (a linear congruential sequence), dependent ones too.
    #[test]
    fn cofactor_forces_balance_for_any_directions() {
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let n = ((seed >> 33) % 41) as i64 - 20;
            let d = ((seed >> 20) % 7) as i64 + 1;
            Q::new(n, d).unwrap()
        };
        for trial in 0..200 {
            let mut d: [V; 4] = std::array::from_fn(|_| [next(), next(), next()]);
            if trial % 10 == 0 {
                d[3] = vec::add(&d[0], &d[1]); // rank below 3 among d_0, d_1, d_3
            }
            let x0 = [next(), next(), next()];
            let signs = [1, -1, 1, -1].map(|s: i64| Q::from_int(s));
            let l = super::super::pyramid::cofactors(d.each_ref());
            let mut force = vec::zero();
            let mut moment = vec::zero();
            for i in 0..4 {
                let x = vec::sub(&x0, &vec::scale(&d[i], &signs[i]));
                let f = vec::scale(&d[i], &l[i]);
                force = vec::add(&force, &f);
                moment = vec::add(&moment, &vec::cross(&x, &f));
            }
            assert!(vec::is_zero(&force), "trial {trial}: force sum {force:?}");
            assert!(
                vec::is_zero(&moment),
                "trial {trial}: moment sum {moment:?}"
            );
        }
    }

    #[test]
    fn a_triangle_that_degenerates_inside_the_box_is_not_certified() {
        // In the plane z = 0 (b = 0), x0 = (0, a0, 0), x1 = (1, a1, 0), x2 = (2, 3/2, 0) are
        // collinear iff a1 = (a0 + 3/2) / 2: at a0 = -1/2, a1 = 1/2, inside the box
        // a0 in [-1, 1], a1 in [0, 1], though not at its centre (0, 1/2).
        let zero = [q(0), q(0)];
        let rects = [
            rect(-1, 1, 0, 0),
            rect_q([q(0), q(1)], zero.clone()),
            rect(0, 0, 0, 0),
            rect(0, 0, 0, 0),
        ];
        let x0 = [q(0), half(-1), q(0)];
        let x1 = [q(1), half(1), q(0)];
        let x2 = [q(2), half(3), q(0)];
        assert!(vec::is_zero(&vec::cross(
            &vec::sub(&x1, &x0),
            &vec::sub(&x2, &x0)
        )));
        let (certified, _) = triple_012(rects);
        assert!(!certified);
    }

    #[test]
    fn a_triangle_that_stays_fat_is_certified() {
        // x0 = (0, a0, b0), x1 = (1, a1, b1), x2 = (2, 3/2, 0) with |a_i|, |b_i| <= 1/4: the
        // z component of D is 3/2 + a0 - 2 a1 >= 3/4 on the whole box (and D = (0, 0, 3/2)
        // at the centre).
        let small = [half(-1) * half(1), half(1) * half(1)];
        let rects = [
            rect_q(small.clone(), small.clone()),
            rect_q(small.clone(), small.clone()),
            rect(0, 0, 0, 0),
            rect(0, 0, 0, 0),
        ];
        let (certified, first) = triple_012(rects);
        assert!(certified);
        assert_eq!(first, Some([0, 1, 2]));
    }
}
