//! Coulomb friction cones and the rational pyramids inscribed in them (SPEC section 2).
//!
//! An inscribed pyramid has edges `e_j = N + r1 c_j t1 + r2 s_j t2` with `t1 = u`,
//! `t2 = N x t1`, `(c_j, s_j)` exact rational points of the unit circle near angle
//! `2 pi j / m`, and `r_k` rational strictly below `mu |N| / |t_k|` (within a relative
//! [`RADIUS_PRECISION`]). Every edge is verified strictly inside the true cone, so the
//! pyramid is a subset of it.

use super::faces::primitive_direction;
use super::object::Face;
use crate::linalg::Vec3;
use crate::num::{Sign, Q};
use num_bigint::BigInt;
use num_traits::ToPrimitive;
use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::fmt;
use std::sync::{Mutex, OnceLock};

/// The relative precision at which pyramid radii are rounded down: `r >= (1 - 1/1000) r_max`.
pub const RADIUS_PRECISION: i64 = 1000;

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

/// The inscribed `m`-sided pyramid of the cone of coefficient `mu` at `face`
/// (normal `N`, `t1 = u`).
pub fn inscribed_pyramid(face: &Face, mu: &Q, m: usize) -> Result<Pyramid, FrictionError> {
    inscribed_pyramid_about(&face.normal, &face.u, mu, m)
}

/// The key of a memoised pyramid: normal, first tangent, mu and number of sides.
type PyramidKey = (Vec3, Vec3, Q, usize);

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

/// The inscribed `m`-sided pyramid about `normal`, with first tangent `t1`
/// (projected onto the plane orthogonal to `normal` if needed).
pub fn inscribed_pyramid_about(
    normal: &Vec3,
    t1: &Vec3,
    mu: &Q,
    m: usize,
) -> Result<Pyramid, FrictionError> {
    let key = (normal.clone(), t1.clone(), mu.clone(), m);
    if let Ok(memo) = pyramid_memo().lock() {
        if let Some(found) = memo.get(&key) {
            return found.clone();
        }
    }
    let built = build_inscribed_pyramid(normal, t1, mu, m);
    if let Ok(mut memo) = pyramid_memo().lock() {
        if memo.len() >= MEMO_CAPACITY {
            memo.clear();
        }
        memo.insert(key, built.clone());
    }
    built
}

/// The construction behind [`inscribed_pyramid_about`].
fn build_inscribed_pyramid(
    normal: &Vec3,
    t1: &Vec3,
    mu: &Q,
    m: usize,
) -> Result<Pyramid, FrictionError> {
    if !mu.is_positive() {
        return Err(FrictionError::NonPositiveMu(mu.clone()));
    }
    if m < 3 {
        return Err(FrictionError::TooFewSides(m));
    }
    let n2 = normal.norm_squared();
    if n2.is_zero() {
        return Err(FrictionError::ZeroNormal);
    }
    // Make t1 exactly tangent.
    let t1 = t1.sub(&normal.scale(&(t1.dot(normal) / &n2)));
    let t1 = if t1.is_zero() {
        any_tangent(normal)
    } else {
        t1
    };
    let t2 = normal.cross(&t1);
    let mu2 = mu * mu;
    let r1 = rational_below_sqrt(&(&mu2 * &n2 / t1.norm_squared()));
    let r2 = rational_below_sqrt(&(&mu2 * &n2 / t2.norm_squared()));
    let edges: Vec<Vec3> = (0..m)
        .map(|j| {
            let (c, s) = unit_circle_point(j, m);
            normal
                .add(&t1.scale(&(&r1 * &c)))
                .add(&t2.scale(&(&r2 * &s)))
        })
        .collect();
    if let Some(bad) = edges
        .iter()
        .position(|e| !strictly_inside_cone(e, normal, mu))
    {
        return Err(FrictionError::EdgeOutsideCone { edge: bad });
    }
    let facet_normals = facets_in_order(&edges, normal)?;
    Ok(Pyramid {
        edges,
        facet_normals,
    })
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

/// An exact rational point of the unit circle near angle `2 pi j / m`: exact at multiples
/// of a quarter turn, otherwise `((1 - t^2) / (1 + t^2), 2 t / (1 + t^2))` with `t` the
/// rational with denominator `1000 m` nearest `tan(pi j / m)` (a float only chooses `t`).
pub fn unit_circle_point(j: usize, m: usize) -> (Q, Q) {
    let j = j % m.max(1);
    if (4 * j).is_multiple_of(m) {
        return match 4 * j / m {
            0 => (Q::one(), Q::zero()),
            1 => (Q::zero(), Q::one()),
            2 => (-Q::one(), Q::zero()),
            _ => (Q::zero(), -Q::one()),
        };
    }
    let denom = 1000 * m as i64;
    let half_angle = std::f64::consts::PI * j as f64 / m as f64;
    let numer = (half_angle.tan() * denom as f64)
        .round()
        .to_i64()
        .unwrap_or(0);
    let t = Q::new(numer, denom).unwrap_or_else(Q::zero);
    let t2 = &t * &t;
    let d = Q::one() + &t2;
    ((Q::one() - t2) / &d, Q::from_int(2) * t / d)
}

/// A positive rational `r` with `r^2 < x` and `r >= (1 - 1/RADIUS_PRECISION) sqrt(x)`,
/// for positive `x`: `r = isqrt(floor(K^2 x)) / K` with `K` a power of ten large enough,
/// lowered by `1/K` when that is exactly `sqrt(x)`.
pub fn rational_below_sqrt(x: &Q) -> Q {
    let target = Q::from_int(4 * RADIUS_PRECISION * RADIUS_PRECISION);
    let mut k = BigInt::from(1);
    let kq = |k: &BigInt| Q::from_bigint(k.clone());
    while &(kq(&k) * kq(&k)) * x < target {
        k *= 10;
    }
    let scaled = (kq(&k) * kq(&k) * x).floor();
    let s = scaled.sqrt();
    let mut r = Q::from_bigints(s, k.clone()).unwrap_or_else(Q::zero);
    if &(&r * &r) >= x {
        r -= Q::from_bigints(BigInt::from(1), k).unwrap_or_else(Q::zero);
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    #[test]
    fn square_pyramid_is_axis_aligned_and_inside() {
        let n = Vec3::from_ints(0, 0, 1);
        let u = Vec3::from_ints(1, 0, 0);
        let p = inscribed_pyramid_about(&n, &u, &q(1, 2), 4).unwrap();
        // r1 = r2 just below 1/2: edges (r,0,1), (0,r,1), (-r,0,1), (0,-r,1).
        let r = p.edges[0].x().clone();
        assert!(r < q(1, 2) && r >= q(999, 2000));
        assert_eq!(p.edges[0], Vec3::new(r.clone(), Q::zero(), Q::one()));
        assert_eq!(p.edges[1], Vec3::new(Q::zero(), r.clone(), Q::one()));
        assert_eq!(p.edges[2], Vec3::new(-r.clone(), Q::zero(), Q::one()));
        for (j, f) in p.facet_normals.iter().enumerate() {
            assert!(f.dot(&n).is_positive());
            for e in &p.edges {
                assert!(!f.dot(e).is_negative(), "facet {j}");
            }
        }
        assert!(p.contains(&n));
        assert!(!p.contains(&Vec3::from_ints(1, 0, 1)));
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
    fn radius_is_strictly_below_even_for_rational_roots() {
        let r = rational_below_sqrt(&q(1, 4));
        assert!(r < q(1, 2) && r * Q::from_int(1000) >= q(999, 2));
        let r = rational_below_sqrt(&Q::from_int(2));
        assert!(&r * &r < Q::from_int(2) && r > q(1412, 1000));
    }

    #[test]
    fn circle_points_are_exact_and_ordered() {
        for m in 3..13 {
            for j in 0..m {
                let (c, s) = unit_circle_point(j, m);
                assert_eq!(&c * &c + &s * &s, Q::one(), "m {m} j {j}");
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
