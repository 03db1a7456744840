//! Coulomb friction cones and the rational pyramids inscribed in them (SPEC section 2).
//!
//! An inscribed pyramid is built in an orthogonal frame `(axis, t1, t2)` with `axis` along
//! the inward normal: edges `e_j = axis + x_j t1 + y_j t2` near angle `(2j + 1) pi / m`
//! (half a step off the `t1` axis, placed symmetrically about both axes), with
//! `x_j^2 |t1|^2 + y_j^2 |t2|^2` strictly below `mu^2 |axis|^2` (within a relative
//! [`RADIUS_PRECISION`]; see [`CircleDirection`]). The half step puts the pyramid's *sides*,
//! not its edges, on the axes: two edges with the same `y_j` span a facet whose normal is
//! orthogonal to `t1`. For a face, `t1 = u` and `t2 = v` (the face frame), so with m = 4
//! the edges lie on the diagonals and every facet involves one face coordinate only, as in
//! the paper. Every edge is verified strictly inside the true cone, so the pyramid is a
//! subset of it.

use super::faces::primitive_direction;
use super::object::Face;
use crate::linalg::Vec3;
use crate::num::{sqrt_below, sqrt_strictly_below, Sign, Q};
use num_traits::ToPrimitive;
use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::fmt;
use std::sync::{Mutex, OnceLock};

/// The relative precision at which pyramid radii are rounded down: `r >= (1 - 1/1000) r_max`.
pub const RADIUS_PRECISION: u64 = 1000;

/// A polyhedral cone: its edges in cyclic order and the inward facet normals `n_j`, the
/// positive multiple with coprime integer coordinates of `+-(e_j x e_(j+1))`, oriented so
/// that `n_j . e_k >= 0` for every edge `e_k` (and `n_j . N > 0` for inscribed pyramids).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pyramid {
    pub edges: Vec<Vec3>,
    pub facet_normals: Vec<Vec3>,
}

impl Pyramid {
    /// Whether the direction `y` lies in the (closed) pyramid.
    pub fn contains(&self, y: &Vec3) -> bool {
        self.facet_normals.iter().all(|n| !n.dot(y).is_negative())
    }
}

/// Why a pyramid cannot be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FrictionError {
    /// The friction coefficient must be positive.
    NonPositiveMu(Q),
    /// A pyramid needs at least three sides.
    TooFewSides(usize),
    /// The contact normal is zero.
    ZeroNormal,
    /// A tangent of the pyramid's frame is zero.
    DegenerateFrame,
    /// An edge does not point into the open half-space `f . N > 0`.
    EdgeNotInHalfSpace { edge: usize },
    /// The edges do not form a strictly convex cone (edge `edge` is not extreme).
    NotConvex { edge: usize },
    /// A constructed edge fails the exact strict cone test (an internal error).
    EdgeOutsideCone { edge: usize },
}

impl fmt::Display for FrictionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FrictionError::NonPositiveMu(mu) => {
                write!(f, "friction coefficient mu = {mu} must be positive")
            }
            FrictionError::TooFewSides(m) => {
                write!(f, "a friction pyramid needs at least 3 sides, got {m}")
            }
            FrictionError::ZeroNormal => write!(f, "the contact normal is zero"),
            FrictionError::DegenerateFrame => write!(f, "a tangent of the contact frame is zero"),
            FrictionError::EdgeNotInHalfSpace { edge } => {
                write!(
                    f,
                    "pyramid edge {edge} does not point into the object (f . N <= 0)"
                )
            }
            FrictionError::NotConvex { edge } => write!(
                f,
                "pyramid edges do not form a strictly convex cone (edge {edge} is not extreme)"
            ),
            FrictionError::EdgeOutsideCone { edge } => {
                write!(
                    f,
                    "pyramid edge {edge} is not strictly inside the friction cone"
                )
            }
        }
    }
}

impl std::error::Error for FrictionError {}

/// Whether `f` is strictly inside the Coulomb cone of coefficient `mu` about `normal`:
/// `f . N > 0` and `|f|^2 |N|^2 - (f . N)^2 < mu^2 (f . N)^2`.
pub fn strictly_inside_cone(f: &Vec3, normal: &Vec3, mu: &Q) -> bool {
    let fn_ = f.dot(normal);
    if !fn_.is_positive() {
        return false;
    }
    let fn2 = &fn_ * &fn_;
    let tangential = f.norm_squared() * normal.norm_squared() - &fn2;
    tangential < mu * mu * fn2
}

/// The inscribed `m`-sided pyramid of the cone of coefficient `mu` at `face`, in the
/// face's frame (`axis` = [`Face::frame_normal`], `t1 = u`, `t2 = v`): it moves with the
/// object under rotations and scalings.
pub fn inscribed_pyramid(face: &Face, mu: &Q, m: usize) -> Result<Pyramid, FrictionError> {
    pyramid_in_frame(&face.frame_normal(), &face.u, &face.v, mu, m)
}

/// The inscribed `m`-sided pyramid about `normal`, with first tangent `t1` (projected onto
/// the plane orthogonal to `normal` if needed) and `t2 = normal x t1`.
pub fn inscribed_pyramid_about(
    normal: &Vec3,
    t1: &Vec3,
    mu: &Q,
    m: usize,
) -> Result<Pyramid, FrictionError> {
    let n2 = normal.norm_squared();
    if n2.is_zero() {
        return Err(FrictionError::ZeroNormal);
    }
    let t1 = t1.sub(&normal.scale(&(t1.dot(normal) / &n2)));
    let t1 = if t1.is_zero() {
        any_tangent(normal)
    } else {
        t1
    };
    let t2 = normal.cross(&t1);
    pyramid_in_frame(normal, &t1, &t2, mu, m)
}

/// The key of a memoised pyramid: axis, tangents, mu and number of sides.
type PyramidKey = (Vec3, Vec3, Vec3, Q, usize);

/// Entries kept by the pyramid memo before it is emptied (a plan of one object asks for a
/// few pyramids per face and bisection step, the same ones for every quadruple).
const MEMO_CAPACITY: usize = 1 << 14;

/// Memoised pyramids: the construction is a pure function of its arguments, and the P3
/// stage of a plan asks for the same pyramids once per face quadruple and bisection step.
fn pyramid_memo() -> &'static Mutex<BTreeMap<PyramidKey, Result<Pyramid, FrictionError>>> {
    static MEMO: OnceLock<Mutex<BTreeMap<PyramidKey, Result<Pyramid, FrictionError>>>> =
        OnceLock::new();
    MEMO.get_or_init(|| Mutex::new(BTreeMap::new()))
}

/// The inscribed pyramid in the frame `(axis, t1, t2)` (pairwise orthogonal, `axis` along
/// the inward normal), memoised.
fn pyramid_in_frame(
    axis: &Vec3,
    t1: &Vec3,
    t2: &Vec3,
    mu: &Q,
    m: usize,
) -> Result<Pyramid, FrictionError> {
    let key = (axis.clone(), t1.clone(), t2.clone(), mu.clone(), m);
    if let Ok(memo) = pyramid_memo().lock() {
        if let Some(found) = memo.get(&key) {
            return found.clone();
        }
    }
    let built = build_pyramid_in_frame(axis, t1, t2, mu, m);
    if let Ok(mut memo) = pyramid_memo().lock() {
        if memo.len() >= MEMO_CAPACITY {
            memo.clear();
        }
        memo.insert(key, built.clone());
    }
    built
}

/// `mu > 0` and at least three sides.
fn check_cone_parameters(mu: &Q, m: usize) -> Result<(), FrictionError> {
    if !mu.is_positive() {
        return Err(FrictionError::NonPositiveMu(mu.clone()));
    }
    if m < 3 {
        return Err(FrictionError::TooFewSides(m));
    }
    Ok(())
}

/// The construction behind [`pyramid_in_frame`].
fn build_pyramid_in_frame(
    axis: &Vec3,
    t1: &Vec3,
    t2: &Vec3,
    mu: &Q,
    m: usize,
) -> Result<Pyramid, FrictionError> {
    check_cone_parameters(mu, m)?;
    let a2 = axis.norm_squared();
    if a2.is_zero() {
        return Err(FrictionError::ZeroNormal);
    }
    if t1.is_zero() || t2.is_zero() {
        return Err(FrictionError::DegenerateFrame);
    }
    let edges: Vec<Vec3> = tangential_offsets(&a2, t1, t2, mu, m)
        .iter()
        .map(|(x, y)| axis.add(&t1.scale(x)).add(&t2.scale(y)))
        .collect();
    pyramid_of_edges_in_cone(edges, axis, axis, mu)
}

/// The tangential components `(x_j, y_j)` of the edges `axis + x_j t1 + y_j t2` of the
/// inscribed `m`-sided pyramid about an axis of squared length `axis2` (see
/// [`CircleDirection`]): `x_j^2 |t1|^2 + y_j^2 |t2|^2 < mu^2 axis2`, within
/// [`RADIUS_PRECISION`].
fn tangential_offsets(axis2: &Q, t1: &Vec3, t2: &Vec3, mu: &Q, m: usize) -> Vec<(Q, Q)> {
    unit_offsets(axis2, t1, t2, m)
        .iter()
        .map(|(x, y)| (x * mu, y * mu))
        .collect()
}

/// The offsets of [`tangential_offsets`] at `mu = 1`: `x_j^2 |t1|^2 + y_j^2 |t2|^2` strictly
/// below `axis2`, within [`RADIUS_PRECISION`]. The pyramid of coefficient `mu` takes them
/// times `mu`, so the pyramids of one face form a nested family: the one of `mu` lies
/// inside the one of any `mu' > mu` (its edges are positive combinations of the axis and
/// the larger pyramid's edges), and each lies strictly inside the cone of its own `mu`.
fn unit_offsets(axis2: &Q, t1: &Vec3, t2: &Vec3, m: usize) -> Vec<(Q, Q)> {
    // Squared bounds of the two tangential components: |axis|^2 / |t_k|^2.
    let bound1 = axis2 / &t1.norm_squared();
    let bound2 = axis2 / &t2.norm_squared();
    (0..m)
        .map(|j| {
            let direction = circle_direction(j, m);
            let x = sqrt_strictly_below(&(&bound1 * &direction.cos2), RADIUS_PRECISION);
            let y = sqrt_strictly_below(&(&bound2 * &direction.sin2), RADIUS_PRECISION);
            let x = if direction.cos_negative { -x } else { x };
            let y = if direction.sin_negative { -y } else { y };
            (x, y)
        })
        .collect()
}

/// The pyramid of `edges` (in cyclic order) with facets oriented towards `interior`, each
/// edge checked strictly inside the Coulomb cone of `mu` about `normal`.
fn pyramid_of_edges_in_cone(
    edges: Vec<Vec3>,
    interior: &Vec3,
    normal: &Vec3,
    mu: &Q,
) -> Result<Pyramid, FrictionError> {
    if let Some(bad) = edges
        .iter()
        .position(|e| !strictly_inside_cone(e, normal, mu))
    {
        return Err(FrictionError::EdgeOutsideCone { edge: bad });
    }
    let facet_normals = facets_in_order(&edges, interior)?;
    Ok(Pyramid {
        edges,
        facet_normals,
    })
}

/// The relative precision of [`tangent_units`].
pub const UNIT_PRECISION: u64 = 64;

/// The units of a direction's `u` and `v` coefficients when its coefficient of
/// [`Face::frame_normal`] (of length `|u| |v|`) is 1: `[|v|, |u|]`, rounded down by less
/// than 1/[`UNIT_PRECISION`] (exact when rational, as for boxes, also rotated ones). With
/// them `N + x l_u u + y l_v v` has `x` and `y` near the tangent of its angle to the
/// normal along `u` and `v`: numbers that do not change when the object is rotated,
/// translated, or scaled by a rational with small prime factors (`crate::num::sqrt_below`
/// commutes with those). Both are positive when `u` and `v` are non-zero.
pub fn tangent_units(face: &Face) -> [Q; 2] {
    [
        sqrt_below(&face.v.norm_squared(), UNIT_PRECISION),
        sqrt_below(&face.u.norm_squared(), UNIT_PRECISION),
    ]
}

/// A tilted sub-pyramid of the cone of `mu` at `face`: the inscribed pyramid's shape, scaled
/// by `scale` (in `(0, 1]`) and moved so that its axis is `axis` (any direction strictly
/// inside the cone; it is first scaled to the normal component of [`Face::frame_normal`]):
/// edges `axis + scale (x_j u + y_j v)`, each offset then shrunk simply in
/// [`tangent_units`] (`l shrunk_simply(scale x_j / l)`), so that the pyramid moves with the
/// object under rotations, translations and scalings. Its sides stay on the face axes (two edges with the
/// same `y_j` span a facet orthogonal to `u`), so the region LP stays small. Every edge is
/// checked strictly inside the true cone; facets are oriented towards the axis.
pub fn tilted_pyramid(
    face: &Face,
    axis: &Vec3,
    scale: &Q,
    mu: &Q,
    m: usize,
) -> Result<Pyramid, FrictionError> {
    check_cone_parameters(mu, m)?;
    let centre = face.frame_normal();
    let a2 = centre.norm_squared();
    let along = axis.dot(&centre);
    if a2.is_zero() || face.u.is_zero() || face.v.is_zero() {
        return Err(FrictionError::DegenerateFrame);
    }
    if !along.is_positive() {
        return Err(FrictionError::EdgeNotInHalfSpace { edge: 0 });
    }
    let axis = axis.scale(&(&a2 / &along));
    let [unit_u, unit_v] = tangent_units(face);
    let shrunk = |t: &Q, unit: &Q| unit * &shrunk_simply(&(&(t * scale) / unit));
    let edges: Vec<Vec3> = tangential_offsets(&a2, &face.u, &face.v, mu, m)
        .iter()
        .map(|(x, y)| {
            axis.add(&face.u.scale(&shrunk(x, &unit_u)))
                .add(&face.v.scale(&shrunk(y, &unit_v)))
        })
        .collect();
    pyramid_of_edges_in_cone(edges, &axis, &face.normal, mu)
}

/// The simplest rational between `(1 - 1/64) t` and `t` (towards zero for negative `t`):
/// smaller numbers for a tilted pyramid's edges, at most 1/64 of its size lost. The offsets
/// of an edge shrink coordinate by coordinate, each by a function of its absolute value, so
/// the pyramid keeps its two symmetries and, being symmetric and convex, contains the
/// shrunk one: what held for it (edges strictly inside the cone, P3) holds for the new one.
fn shrunk_simply(t: &Q) -> Q {
    let inner = t - &(t / &Q::from_int(64));
    if t.is_negative() {
        Q::simplest_between(t, &inner)
    } else {
        Q::simplest_between(&inner, t)
    }
    .unwrap_or_else(|| t.clone())
}

/// A pyramid from user-given primitive force directions: each must point into the open
/// half-space `f . N > 0`, and together they must be the extreme rays of a convex cone.
/// A valid cyclic order (either direction) is kept; otherwise the edges are sorted by
/// angle about their sum.
pub fn pyramid_from_edges(normal: &Vec3, edges: Vec<Vec3>) -> Result<Pyramid, FrictionError> {
    if normal.is_zero() {
        return Err(FrictionError::ZeroNormal);
    }
    if edges.len() < 3 {
        return Err(FrictionError::TooFewSides(edges.len()));
    }
    if let Some(bad) = edges.iter().position(|e| !e.dot(normal).is_positive()) {
        return Err(FrictionError::EdgeNotInHalfSpace { edge: bad });
    }
    let axis = edges.iter().fold(Vec3::zero(), |acc, e| acc.add(e));
    if let Ok(facet_normals) = facets_in_order(&edges, &axis) {
        return Ok(Pyramid {
            edges,
            facet_normals,
        });
    }
    let sorted = sorted_about(&edges, &axis);
    let facet_normals = facets_in_order(&sorted, &axis)?;
    Ok(Pyramid {
        edges: sorted,
        facet_normals,
    })
}

/// The facet normals of edges in cyclic order, oriented towards `interior`, checking that
/// every other edge is strictly on the inner side of every facet.
fn facets_in_order(edges: &[Vec3], interior: &Vec3) -> Result<Vec<Vec3>, FrictionError> {
    let m = edges.len();
    let mut normals = Vec::with_capacity(m);
    for j in 0..m {
        let mut n = primitive_direction(&edges[j].cross(&edges[(j + 1) % m]));
        match n.dot(interior).sign() {
            Sign::Positive => {}
            Sign::Negative => n = n.neg(),
            Sign::Zero => return Err(FrictionError::NotConvex { edge: j }),
        }
        for (k, e) in edges.iter().enumerate() {
            if k != j && k != (j + 1) % m && !n.dot(e).is_positive() {
                return Err(FrictionError::NotConvex { edge: k });
            }
        }
        normals.push(n);
    }
    Ok(normals)
}

/// The edges sorted by angle about `axis`, counter-clockwise, from a fixed tangent.
fn sorted_about(edges: &[Vec3], axis: &Vec3) -> Vec<Vec3> {
    let t1 = any_tangent(axis);
    let t2 = axis.cross(&t1);
    let key = |e: &Vec3| {
        let (x, y) = (e.dot(&t1), e.dot(&t2));
        let upper = y.is_positive() || (y.is_zero() && x.is_positive());
        (!upper, x, y)
    };
    let mut keyed: Vec<(bool, Q, Q, Vec3)> = edges
        .iter()
        .map(|e| {
            let (h, x, y) = key(e);
            (h, x, y, e.clone())
        })
        .collect();
    keyed.sort_by(|a, b| match a.0.cmp(&b.0) {
        Ordering::Equal => {
            // a before b when a x b > 0 (b is counter-clockwise from a).
            let cross = &a.1 * &b.2 - &a.2 * &b.1;
            Q::zero().cmp(&cross)
        }
        other => other,
    });
    keyed.into_iter().map(|k| k.3).collect()
}

/// A non-zero vector orthogonal to `n` (non-zero).
fn any_tangent(n: &Vec3) -> Vec3 {
    let candidates = [
        Vec3::from_ints(1, 0, 0),
        Vec3::from_ints(0, 1, 0),
        Vec3::from_ints(0, 0, 1),
    ];
    candidates
        .iter()
        .map(|axis| n.cross(axis))
        .find(|t| !t.is_zero())
        .unwrap_or_else(Vec3::zero)
}

/// The direction of edge `j` of an `m`-sided pyramid, near angle `(2j + 1) pi / m` in its
/// tangent plane: rational `cos2 + sin2 = 1` close to the squared cosine and sine, and the
/// signs. The edge's tangential components are then rounded square roots of
/// `cos2 mu^2 |axis|^2 / |t1|^2` and `sin2 mu^2 |axis|^2 / |t2|^2`, which keeps the
/// numbers small, makes the pyramid scale with the frame (the squares are constants), and
/// lands exactly on the diagonals for m = 4 (`cos2 = sin2 = 1/2`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CircleDirection {
    pub cos2: Q,
    pub sin2: Q,
    pub cos_negative: bool,
    pub sin_negative: bool,
}

/// [`CircleDirection`] of edge `j` of `m`: the angle reflected into the first quadrant,
/// `cos2` the rational with denominator `1000 m` nearest its squared cosine (a float only
/// chooses it; exact 0, 1/4, 1/2, 3/4, 1 at multiples of 30 and 45 degrees), reflected
/// back by signs. Angles `theta`, `-theta` and `pi - theta` share `cos2` and `sin2`, so
/// the pyramid is exactly symmetric about both tangent axes.
pub fn circle_direction(j: usize, m: usize) -> CircleDirection {
    let m = m.max(1);
    // The angle is `pi * odd / m`.
    let odd = 2 * (j % m) + 1;
    let quadrant = 2 * odd / m;
    // The first-quadrant angle `pi * first / m`.
    let first = match quadrant {
        0 => odd,
        1 => m - odd,
        2 => odd - m,
        _ => 2 * m - odd,
    };
    let denom = 1000 * m as i64;
    let angle = std::f64::consts::PI * first as f64 / m as f64;
    let numer = (angle.cos().powi(2) * denom as f64)
        .round()
        .to_i64()
        .unwrap_or(0)
        .clamp(0, denom);
    let cos2 = Q::new(numer, denom).unwrap_or_else(Q::zero);
    CircleDirection {
        sin2: Q::one() - &cos2,
        cos2,
        cos_negative: quadrant == 1 || quadrant == 2,
        sin_negative: quadrant >= 2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    #[test]
    fn shrunk_offsets_lie_within_a_64th_towards_zero_keep_symmetry_and_get_simpler() {
        for (n, d) in [
            (7488189, 40960000),
            (311619213, 696320000),
            (1, 3),
            (5, 1),
            (2118, 4096),
        ] {
            let t = q(n, d);
            let s = shrunk_simply(&t);
            assert!(s <= t && s >= &t - &(&t / &q(64, 1)), "{t} -> {s}");
            assert!(s.denom() <= t.denom(), "{t} -> {s}");
            assert_eq!(shrunk_simply(&-t.clone()), -s.clone());
        }
        assert_eq!(shrunk_simply(&q(1, 3)), q(1, 3));
        assert_eq!(shrunk_simply(&q(7488189, 40960000)), q(2, 11));
        assert_eq!(shrunk_simply(&Q::zero()), Q::zero());
    }

    #[test]
    fn square_pyramid_has_its_sides_on_the_axes_and_lies_inside() {
        let n = Vec3::from_ints(0, 0, 1);
        let u = Vec3::from_ints(1, 0, 0);
        let p = inscribed_pyramid_about(&n, &u, &q(1, 2), 4).unwrap();
        // Edges (+-x, +-y, 1) near the diagonals, with |(x, y)| just below 1/2.
        let (x, y) = (p.edges[0].x().clone(), p.edges[0].y().clone());
        assert!(x.is_positive() && y.is_positive());
        let r2 = &x * &x + &y * &y;
        assert!(r2 < q(1, 4) && r2 >= q(999 * 999, 4_000_000), "{r2}");
        assert!((&x - &y).abs() < q(1, 100), "near the diagonal: {x} {y}");
        let signs = [(1, 1), (-1, 1), (-1, -1), (1, -1)];
        for (e, (sx, sy)) in p.edges.iter().zip(signs) {
            let want = Vec3::new(&x * &Q::from_int(sx), &y * &Q::from_int(sy), Q::one());
            assert_eq!(e, &want);
        }
        // Each facet involves one tangent only: its normal is orthogonal to x or to y.
        for f in &p.facet_normals {
            assert!(f.x().is_zero() != f.y().is_zero(), "{f:?}");
            assert!(f.dot(&n).is_positive());
            for e in &p.edges {
                assert!(!f.dot(e).is_negative());
            }
        }
        assert!(p.contains(&n));
        assert!(!p.contains(&Vec3::from_ints(1, 0, 1)));
    }

    #[test]
    fn face_pyramid_facets_each_involve_one_face_coordinate() {
        // A face frame with axes of very different lengths (u = (3, 0, 0), v = (0, 1/7, 0)).
        let face = Face {
            corners: Vec::new(),
            normal: Vec3::from_ints(0, 0, 5),
            origin: Vec3::zero(),
            u: Vec3::from_ints(3, 0, 0),
            v: Vec3::new(Q::zero(), q(1, 7), Q::zero()),
            edges: Vec::new(),
            source_polygons: Vec::new(),
        };
        let mu = q(1, 3);
        let p = inscribed_pyramid(&face, &mu, 4).unwrap();
        for f in &p.facet_normals {
            assert!(f.dot(&face.u).is_zero() != f.dot(&face.v).is_zero());
        }
        for e in &p.edges {
            assert!(strictly_inside_cone(e, &face.normal, &mu));
            // Tangential part within 1/1000 of the cone: |e_t|^2 >= (999/1000)^2 mu^2 e_n^2.
            let en = e.z().clone();
            let et2 = e.x() * e.x() + e.y() * e.y();
            assert!(et2 * Q::from_int(1_000_000) >= Q::from_int(998_001) * &mu * &mu * &en * &en);
        }
        // m = 8: four of the eight sides lie on the axes.
        let p = inscribed_pyramid(&face, &mu, 8).unwrap();
        let aligned = p
            .facet_normals
            .iter()
            .filter(|f| f.dot(&face.u).is_zero() || f.dot(&face.v).is_zero())
            .count();
        assert_eq!(aligned, 4);
    }

    #[test]
    fn cone_membership_is_strict() {
        let n = Vec3::from_ints(0, 0, 2);
        let mu = q(1, 2);
        assert!(!strictly_inside_cone(
            &Vec3::new(q(1, 2), Q::zero(), Q::one()),
            &n,
            &mu
        ));
        assert!(strictly_inside_cone(
            &Vec3::new(q(49, 100), Q::zero(), Q::one()),
            &n,
            &mu
        ));
        assert!(!strictly_inside_cone(&Vec3::from_ints(0, 0, -1), &n, &mu));
    }

    #[test]
    fn edge_directions_are_symmetric_and_near_their_angles() {
        for m in 3..13 {
            for j in 0..m {
                let d = circle_direction(j, m);
                assert_eq!(&d.cos2 + &d.sin2, Q::one(), "m {m} j {j}");
                // Mirror image: the angle -theta has the same squares, the other sine sign.
                // (A sign is irrelevant where its square is 0.)
                let mirror = circle_direction(m - 1 - j, m);
                assert_eq!(&mirror.cos2, &d.cos2);
                assert!(d.cos2.is_zero() || mirror.cos_negative == d.cos_negative);
                assert!(d.sin2.is_zero() || mirror.sin_negative != d.sin_negative);
                // Close to (2j + 1) pi / m.
                let angle = std::f64::consts::PI * (2 * j + 1) as f64 / m as f64;
                assert!((d.cos2.to_f64() - angle.cos().powi(2)).abs() < 0.001);
                assert!(d.cos2.is_zero() || d.cos_negative == (angle.cos() < 0.0));
                assert!(d.sin2.is_zero() || d.sin_negative == (angle.sin() < 0.0));
            }
            let p = inscribed_pyramid_about(
                &Vec3::from_ints(1, 2, 2),
                &Vec3::from_ints(2, -1, 0),
                &q(3, 5),
                m,
            )
            .unwrap();
            assert_eq!(p.edges.len(), m);
        }
    }

    #[test]
    fn bad_parameters_are_errors() {
        let n = Vec3::from_ints(0, 0, 1);
        let u = Vec3::from_ints(1, 0, 0);
        assert!(matches!(
            inscribed_pyramid_about(&n, &u, &Q::zero(), 4),
            Err(FrictionError::NonPositiveMu(_))
        ));
        assert!(matches!(
            inscribed_pyramid_about(&n, &u, &q(1, 2), 2),
            Err(FrictionError::TooFewSides(2))
        ));
    }

    #[test]
    fn user_edges_are_ordered_and_checked() {
        let n = Vec3::from_ints(0, 0, 1);
        let e = |x, y| Vec3::from_ints(x, y, 2);
        let p = pyramid_from_edges(&n, vec![e(1, 0), e(-1, 0), e(0, 1), e(0, -1)]).unwrap();
        assert_eq!(p.edges.len(), 4);
        assert!(p
            .facet_normals
            .iter()
            .all(|f| p.edges.iter().all(|x| !f.dot(x).is_negative())));
        let inner = pyramid_from_edges(&n, vec![e(1, 0), e(-1, 0), e(0, 1), e(0, 0)]);
        assert!(matches!(inner, Err(FrictionError::NotConvex { .. })));
        let below = pyramid_from_edges(&n, vec![e(1, 0), Vec3::from_ints(0, 1, -1), e(0, -1)]);
        assert_eq!(below, Err(FrictionError::EdgeNotInHalfSpace { edge: 1 }));
    }
}
