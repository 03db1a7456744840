//! Tilted sub-pyramids for face quadruples whose centred pyramids fail P3 (beyond the paper:
//! SPEC 2 allows any pyramid inside the Coulomb cone, and what is certified for a sub-pyramid
//! holds for the cone).
//!
//! The faces of a box, a prism or a frustum never have four normals that positively span
//! R^3, so pyramids centred on the normals never satisfy P3; yet a box is easily held: on
//! its faces +x, -x, +y, -y the forces (-1, 0, t), (1, 0, t), (0, -1, -t), (0, 1, -t),
//! 0 < t < mu, lie in the cones and positively span R^3. Which quadruples can work:
//!
//! **Claim.** Let C_1..C_4 be open convex cones in R^3. Some d_i in C_i positively span R^3
//! iff some d_i in C_i satisfy d_1 + d_2 + d_3 + d_4 = 0 and span R^3.
//!
//! *Proof.* If d_i in C_i positively span R^3, some lambda_i > 0 have sum lambda_i d_i = 0
//! (four vectors positively span R^3 iff they span it with a strictly positive dependency,
//! see `p3`); the lambda_i d_i lie in the cones, sum to 0 and span what the d_i span.
//! Conversely, d_i spanning R^3 with sum d_i = 0 have the strictly positive dependency
//! (1, 1, 1, 1), so they positively span R^3. []
//!
//! The sum condition is linear: the directions are the solutions `f` of an LP (`n . f_i >= t`
//! for every facet `n` of pyramid i, `sum f_i = 0`, a bound on each `f_i`), feasible with
//! `t > 0` iff directions strictly inside the pyramids sum to 0. Spanning is then generic:
//! within the 9-dimensional set of sum-zero solutions the configurations of rank below 3
//! have dimension at most 8, so a solution of rank 2 (or 1) is moved out of its plane by a
//! small sum-zero perturbation that keeps it inside (see [`spanning`]).
//!
//! The LP is solved for the inscribed pyramids (a sufficient condition: the sub-pyramids
//! chosen are inside them) and, when it has no solution, for pyramids *circumscribed* about
//! the cones: no solution there proves that no pyramid inside the Coulomb cones satisfies P3.
//!
//! **Frames.** Every quantity the choice depends on is computed in the faces' nearly
//! orthonormal [`Frame`]s (`N / (|u| |v|)`, `u / |u|`, `v / |v|`, the lengths rounded below
//! by `sqrt_below`), never in world coordinates: the LP's variables are the directions'
//! frame coordinates, its sum condition is taken along face 0's frame, the move out of a
//! plane and the axis rounding act on frame coordinates, and `tilted_pyramid` rounds offsets
//! relative to the same lengths. A rotated or translated object, or one scaled by a rational
//! with prime factors below `SMOOTH_BOUND`, therefore gets literally the same LPs and
//! roundings: the same scale and the moved axes and pyramids (`tests/plan_invariance.rs`).
//! What follows the tilt (the region LP, the ranking's centring term) is not part of this.
//!
//! **Choice.** The axes are the LP's most central solution (the smallest facet slack, rows
//! scaled to largest frame coefficient 1, as large as possible), and the sub-pyramids the
//! inscribed pyramid's shape moved to each axis and scaled by one common factor `s`, the
//! largest (by exact bisection, to within 1/[`SCALE_PRECISION`]) for which every edge is
//! strictly inside its true cone and P3 holds. A larger `s` gives larger friction margins,
//! hence a larger P_s and larger regions; one common factor keeps the search
//! one-dimensional. Both conditions are monotone in `s` (the sub-pyramids for a smaller `s`
//! lie inside those for a larger one), so bisection is exact. Each edge's tangential
//! offsets are then shrunk to the simplest rationals within 1/64 of them (towards zero, in
//! units of the face's side lengths, `friction::tilted_pyramid`): a sub-pyramid of the one tested, with numbers of a few
//! digits instead of about ten, which halves the cube's plan time for 0.5% of box size.

use super::friction::{inscribed_pyramid, tangent_units, tilted_pyramid, FrictionError, Pyramid};
use super::object::Face;
use super::p3::{p3_sign, positively_span};
use crate::linalg::Vec3;
use crate::lp::{maximize_inequalities, LpOutcome};
use crate::num::Q;

/// The relative precision of the common scale of tilted sub-pyramids: within
/// `1 / SCALE_PRECISION` of the largest that works.
pub const SCALE_PRECISION: i64 = 4096;

/// What the search for tilted sub-pyramids found for one quadruple.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Tilt {
    /// Sub-pyramids with these axes (one per face, in quadruple order) and common scale
    /// satisfy P3; `pyramids` are the sub-pyramids themselves.
    Found {
        axes: Box<[Vec3; 4]>,
        scale: Q,
        pyramids: Vec<Pyramid>,
    },
    /// No directions strictly inside pyramids circumscribed about the four Coulomb cones sum
    /// to 0: no pyramids inside the cones, tilted or not, satisfy P3.
    Impossible,
    /// No directions strictly inside the inscribed pyramids sum to 0, though some inside the
    /// circumscribed ones do: the true cones may admit sub-pyramids these cannot find.
    NotInInscribed,
    /// Directions exist, but no sub-pyramids around them were found to satisfy P3 (their
    /// scale would be below `2^-64`, or the directions could not be made to span R^3).
    NotFound,
}

/// Tilted sub-pyramids of the Coulomb cones of `mu` at four faces (see the module docs).
pub fn tilt(faces: [&Face; 4], mu: &Q, m: usize) -> Result<Tilt, FrictionError> {
    let frames: [Frame; 4] = faces.map(Frame::of);
    if frames.iter().any(|f| f.norms2.iter().any(Q::is_zero)) {
        return Err(FrictionError::DegenerateFrame);
    }
    let inscribed: Vec<Pyramid> = faces
        .iter()
        .map(|f| inscribed_pyramid(f, mu, m))
        .collect::<Result<_, _>>()?;
    let Some(directions) = central_directions(&frames, &inscribed) else {
        let circumscribed: Vec<Pyramid> = faces
            .iter()
            .map(|f| circumscribed_pyramid(f, mu))
            .collect::<Result<_, _>>()?;
        return Ok(match central_directions(&frames, &circumscribed) {
            None => Tilt::Impossible,
            Some(_) => Tilt::NotInInscribed,
        });
    };
    let mut best: Option<([Vec3; 4], Q, Vec<Pyramid>)> = None;
    for axes in candidate_axes(directions, &inscribed, &frames[0]) {
        let axes = simplified_axes(axes, &inscribed, &frames);
        if let Some((scale, pyramids)) = largest_scale(faces, &axes, mu, m)? {
            if best.as_ref().is_none_or(|b| scale > b.1) {
                best = Some((axes, scale, pyramids));
            }
        }
    }
    Ok(match best {
        Some((axes, scale, pyramids)) => Tilt::Found {
            axes: Box::new(axes),
            scale,
            pyramids,
        },
        None => Tilt::NotFound,
    })
}

/// Whether some directions strictly inside the inscribed pyramids of `mu` at the four
/// faces sum to zero (the LP of [`tilt`]; by the module's claim, necessary and, with
/// spanning, sufficient for tilted sub-pyramids inside those pyramids to exist).
pub fn directions_can_balance(faces: [&Face; 4], mu: &Q, m: usize) -> Result<bool, FrictionError> {
    let frames: [Frame; 4] = faces.map(Frame::of);
    if frames.iter().any(|f| f.norms2.iter().any(Q::is_zero)) {
        return Err(FrictionError::DegenerateFrame);
    }
    let inscribed: Vec<Pyramid> = faces
        .iter()
        .map(|f| inscribed_pyramid(f, mu, m))
        .collect::<Result<_, _>>()?;
    Ok(central_directions(&frames, &inscribed).is_some())
}

/// About the smallest friction coefficient in `[from, up_to]` at which some directions
/// inside the inscribed pyramids balance ([`directions_can_balance`]), for messages: the
/// reciprocal of the largest grid point `t` (`num::largest_grid_point`) in
/// `[1 / up_to, 1 / from]` at which they balance with mu = 1/t (more friction only helps,
/// so the search is exact on that grid). `None` if they do not balance even at `up_to`.
pub fn least_balancing_mu(
    faces: [&Face; 4],
    m: usize,
    from: &Q,
    up_to: &Q,
) -> Result<Option<Q>, FrictionError> {
    let (Some(lowest), Some(highest)) = (up_to.recip(), from.recip()) else {
        return Ok(None);
    };
    let found = crate::num::largest_grid_point(&lowest, &highest, |t| match t.recip() {
        Some(mu) => directions_can_balance(faces, &mu, m),
        None => Ok(false),
    })?;
    Ok(found.and_then(|t| t.recip()))
}

/// The axes with simple coordinates: each written `t (1, x, y)` in its face's [`Frame`]
/// (`x`, `y` the tangents of its angles to the normal along `u` and `v`), `x` and `y` moved to the simplest rationals within 1/1000 (the LP's vertex has
/// denominators of many digits, which every pyramid, P_s and proof would carry), kept only
/// if the rounded axes still lie strictly inside their pyramids and positively span R^3.
/// The rounding acts on frame coordinates, so it commutes with rotations and scalings.
fn simplified_axes(axes: [Vec3; 4], pyramids: &[Pyramid], frames: &[Frame; 4]) -> [Vec3; 4] {
    let slack = Q::one() / Q::from_int(1000);
    let simplest =
        |x: Q| Q::simplest_between(&(&x - &slack), &(&x + &slack)).unwrap_or_else(|| x.clone());
    let mut simple: [Vec3; 4] = axes.clone();
    for (i, frame) in frames.iter().enumerate() {
        let [t, x, y] = frame.local(&axes[i]);
        let Some(r) = t.recip().filter(|_| t.is_positive()) else {
            return axes;
        };
        simple[i] = frame.world(&[Q::one(), simplest(&x * &r), simplest(&y * &r)]);
    }
    let inside = simple
        .iter()
        .zip(pyramids)
        .all(|(v, p)| p.facet_normals.iter().all(|n| n.dot(v).is_positive()));
    if inside && positively_span([&simple[0], &simple[1], &simple[2], &simple[3]]).is_ok() {
        simple
    } else {
        axes
    }
}

/// Whether some four face normals of the object positively span R^3 (early exit on the
/// first). When none do, as for boxes, prisms and frusta, pyramids centred on the normals
/// never satisfy P3 at any mu, and only tilted sub-pyramids can give regions.
pub fn some_normals_positively_span(faces: &[Face]) -> bool {
    let n = faces.len();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                for l in k + 1..n {
                    let normals = [
                        &faces[i].normal,
                        &faces[j].normal,
                        &faces[k].normal,
                        &faces[l].normal,
                    ];
                    if positively_span(normals).is_ok() {
                        return true;
                    }
                }
            }
        }
    }
    false
}

/// The largest common scale in `(0, 1]` (to within `1 / SCALE_PRECISION`, and at least
/// `2^-64`) at which the sub-pyramids about `axes` lie strictly inside their cones and
/// satisfy P3, with those sub-pyramids; `None` if there is none.
fn largest_scale(
    faces: [&Face; 4],
    axes: &[Vec3; 4],
    mu: &Q,
    m: usize,
) -> Result<Option<(Q, Vec<Pyramid>)>, FrictionError> {
    let works = |scale: &Q| -> Result<Option<Vec<Pyramid>>, FrictionError> {
        let mut pyramids = Vec::with_capacity(4);
        for (face, axis) in faces.iter().zip(axes) {
            match tilted_pyramid(face, axis, scale, mu, m) {
                Ok(p) => pyramids.push(p),
                Err(FrictionError::EdgeOutsideCone { .. }) => return Ok(None),
                Err(e) => return Err(e),
            }
        }
        let edges: [&[Vec3]; 4] = std::array::from_fn(|i| pyramids[i].edges.as_slice());
        Ok(p3_sign(edges).map(|_| pyramids))
    };
    if let Some(pyramids) = works(&Q::one())? {
        return Ok(Some((Q::one(), pyramids)));
    }
    let two = Q::from_int(2);
    let precision = Q::one() / Q::from_int(SCALE_PRECISION);
    let (mut lo, mut hi, mut best) = (Q::zero(), Q::one(), None);
    let mut halvings = 0;
    while &hi - &lo > precision || best.is_none() {
        let mid = (&lo + &hi) / &two;
        match works(&mid)? {
            Some(p) => {
                lo = mid;
                best = Some(p);
            }
            None => hi = mid,
        }
        if best.is_none() {
            halvings += 1;
            if halvings > 64 {
                return Ok(None);
            }
        }
    }
    Ok(best.map(|pyramids| (lo, pyramids)))
}

/// Axes to try, from sum-zero directions strictly inside the pyramids: the directions
/// themselves when they positively span R^3; when they span only a plane (as the normals of
/// +-x, +-y do), each sign pattern `+ + - -`, `+ - + -`, `+ - - +` of moves `+-eps nu` out
/// of the plane (sum zero) at a quarter, half and three quarters of the largest `eps` that
/// keeps every direction inside its pyramid: a move large enough to leave room between the
/// tilted pairs, small enough to leave room around each axis. Other degenerate cases fall
/// back to [`spanning`].
fn candidate_axes(directions: [Vec3; 4], pyramids: &[Pyramid], frame: &Frame) -> Vec<[Vec3; 4]> {
    if positively_span([
        &directions[0],
        &directions[1],
        &directions[2],
        &directions[3],
    ])
    .is_ok()
    {
        return vec![directions];
    }
    let mut out = Vec::new();
    if rank(&directions) == 2 {
        if let Some(nu) = orthogonal_to_span(&directions, frame) {
            let nu = frame.unit_max(&nu);
            for pattern in [[1, 1, -1, -1], [1, -1, 1, -1], [1, -1, -1, 1]] {
                let Some(limit) = largest_move(&directions, &nu, &pattern, pyramids) else {
                    continue;
                };
                for k in 1..=3 {
                    let eps = &limit * Q::new(k, 4).unwrap_or_default();
                    let moved: [Vec3; 4] = std::array::from_fn(|i| {
                        directions[i].add(&nu.scale(&(&eps * Q::from_int(pattern[i]))))
                    });
                    if positively_span([&moved[0], &moved[1], &moved[2], &moved[3]]).is_ok() {
                        out.push(moved);
                    }
                }
            }
        }
    }
    if out.is_empty() {
        out.extend(spanning(directions, pyramids, frame));
    }
    out
}

/// The supremum of `eps > 0` for which every `d_i + eps p_i nu` stays strictly inside
/// pyramid i (`n . (d_i + eps p_i nu) > 0` for its facets), or `None` if it is unbounded
/// or zero.
fn largest_move(d: &[Vec3; 4], nu: &Vec3, pattern: &[i64; 4], pyramids: &[Pyramid]) -> Option<Q> {
    let mut limit: Option<Q> = None;
    for (i, pyramid) in pyramids.iter().enumerate() {
        let step = nu.scale(&Q::from_int(pattern[i]));
        for n in &pyramid.facet_normals {
            let rate = n.dot(&step);
            if rate.is_negative() {
                let bound = n.dot(&d[i]) / -rate;
                if limit.as_ref().is_none_or(|l| &bound < l) {
                    limit = Some(bound);
                }
            }
        }
    }
    limit.filter(Q::is_positive)
}

/// `v` scaled by the inverse of its largest absolute coordinate (`v` itself if zero).
fn unit_max<const N: usize>(v: [Q; N]) -> [Q; N] {
    let largest = v.iter().map(Q::abs).max().unwrap_or_else(Q::zero);
    match largest.recip() {
        Some(r) => v.map(|x| &x * &r),
        None => v,
    }
}

/// A face's frame, nearly orthonormal: `N / (|u| |v|)`, `u / |u|`, `v / |v|` with `N` the
/// [`Face::frame_normal`] and the lengths those of
/// [`friction::tangent_units`](super::friction::tangent_units) (below the true ones by less
/// than 1/64, exact for boxes). The vectors are pairwise orthogonal and move with the
/// object, so a vector's coordinates in the frame do not change
/// when the object is rotated or translated, nor (the units commute with such scalings) when
/// it is scaled by a rational with small prime factors. Everything the tilt chooses is
/// computed from such coordinates, never from world coordinates.
pub struct Frame {
    basis: [Vec3; 3],
    norms2: [Q; 3],
}

impl Frame {
    /// The frame of `face` (with a zero vector, and a zero squared norm, if it is degenerate).
    pub fn of(face: &Face) -> Frame {
        // unit_u is |v| and unit_v is |u|.
        let [unit_u, unit_v] = tangent_units(face);
        let inverse = |x: &Q| x.recip().unwrap_or_else(Q::zero);
        let basis = [
            face.frame_normal().scale(&inverse(&(&unit_u * &unit_v))),
            face.u.scale(&inverse(&unit_v)),
            face.v.scale(&inverse(&unit_u)),
        ];
        let norms2 = basis.each_ref().map(Vec3::norm_squared);
        Frame { basis, norms2 }
    }

    /// The coordinates `z` of `w = z_0 N / (|u| |v|) + z_1 u / |u| + z_2 v / |v|`.
    pub fn local(&self, w: &Vec3) -> [Q; 3] {
        std::array::from_fn(|k| {
            self.norms2[k]
                .recip()
                .map_or_else(Q::zero, |r| w.dot(&self.basis[k]) * r)
        })
    }

    /// The vector of coordinates `z`.
    pub fn world(&self, z: &[Q; 3]) -> Vec3 {
        self.basis[0]
            .scale(&z[0])
            .add(&self.basis[1].scale(&z[1]))
            .add(&self.basis[2].scale(&z[2]))
    }

    /// `w` scaled to largest frame coordinate 1 (`w` itself if zero).
    fn unit_max(&self, w: &Vec3) -> Vec3 {
        self.world(&unit_max(self.local(w)))
    }
}

/// The most central directions `f_i` strictly inside the four pyramids with `sum f_i = 0`,
/// in the faces' [`Frame`]s (`z_i` the coordinates of `f_i`): maximise `t`
/// subject to `c . z_i >= t` for every facet of pyramid `i` (`c` its normal in frame
/// coordinates, scaled to largest coefficient 1), `z_i0 <= 1` (the normal component, so the
/// `f_i` are bounded), and `sum f_i = 0` as its three components along face 0's frame
/// (divided by their squared lengths). Every coefficient is a frame coordinate or a ratio
/// of dot products of frame vectors, so a rotated, translated or scaled object gives the
/// same LP, hence the same solution. `Some(f)` when the optimum `t` is positive.
fn central_directions(frames: &[Frame; 4], pyramids: &[Pyramid]) -> Option<[Vec3; 4]> {
    if pyramids.len() != 4 {
        return None;
    }
    const T: usize = 12;
    let mut rows: Vec<(Vec<Q>, Q)> = Vec::new();
    for (i, (pyramid, frame)) in pyramids.iter().zip(frames).enumerate() {
        for n in &pyramid.facet_normals {
            // t - c . z_i <= 0, with n . f_i = c . z_i.
            let c = unit_max(frame.basis.each_ref().map(|b| n.dot(b)));
            let mut coeffs = vec![Q::zero(); 13];
            for k in 0..3 {
                coeffs[3 * i + k] = -c[k].clone();
            }
            coeffs[T] = Q::one();
            rows.push((coeffs, Q::zero()));
        }
        let mut coeffs = vec![Q::zero(); 13];
        coeffs[3 * i] = Q::one();
        rows.push((coeffs, Q::one()));
    }
    let reference = &frames[0];
    for (b, b2) in reference.basis.iter().zip(&reference.norms2) {
        let r = b2.recip()?;
        let sum: Vec<Q> = (0..13)
            .map(|j| match j {
                T => Q::zero(),
                _ => frames[j / 3].basis[j % 3].dot(b) * &r,
            })
            .collect();
        rows.push((sum.clone(), Q::zero()));
        rows.push((sum.iter().map(|x| -x).collect(), Q::zero()));
    }
    let mut objective = vec![Q::zero(); 13];
    objective[T] = Q::one();
    let LpOutcome::Optimal(optimum) = maximize_inequalities(&objective, &rows) else {
        return None;
    };
    if !optimum.value.is_positive() {
        return None;
    }
    let x = &optimum.x;
    Some(std::array::from_fn(|i| {
        frames[i].world(&[x[3 * i].clone(), x[3 * i + 1].clone(), x[3 * i + 2].clone()])
    }))
}

/// Directions strictly inside the pyramids, summing to 0, that positively span R^3: the
/// given ones, or, while they span less, moved by `+-eps nu` with `nu` orthogonal to their
/// span and signs summing to zero (`+ + - -`, `+ - + -`, `+ - - +`), `eps` halved until
/// every direction stays strictly inside its pyramid (`nu` scaled to largest coordinate 1
/// in `frame`, so the steps move with the object). `None` if that fails.
fn spanning(mut d: [Vec3; 4], pyramids: &[Pyramid], frame: &Frame) -> Option<[Vec3; 4]> {
    let inside = |d: &[Vec3; 4]| {
        d.iter()
            .zip(pyramids)
            .all(|(v, p)| p.facet_normals.iter().all(|n| n.dot(v).is_positive()))
    };
    for _ in 0..2 {
        if positively_span([&d[0], &d[1], &d[2], &d[3]]).is_ok() {
            return Some(d);
        }
        let nu = frame.unit_max(&orthogonal_to_span(&d, frame)?);
        let patterns = [[1, 1, -1, -1], [1, -1, 1, -1], [1, -1, -1, 1]];
        let mut moved = None;
        'search: for pattern in patterns {
            let mut eps = Q::one();
            for _ in 0..64 {
                let candidate: [Vec3; 4] =
                    std::array::from_fn(|i| d[i].add(&nu.scale(&(&eps * Q::from_int(pattern[i])))));
                if inside(&candidate) && rank(&candidate) > rank(&d) {
                    moved = Some(candidate);
                    break 'search;
                }
                eps = &eps / &Q::from_int(2);
            }
        }
        d = moved?;
    }
    positively_span([&d[0], &d[1], &d[2], &d[3]])
        .is_ok()
        .then_some(d)
}

/// The rank of four vectors (0 to 3).
fn rank(d: &[Vec3; 4]) -> usize {
    let nonzero: Vec<&Vec3> = d.iter().filter(|v| !v.is_zero()).collect();
    if nonzero.is_empty() {
        return 0;
    }
    let crosses: Vec<Vec3> = nonzero
        .iter()
        .flat_map(|a| nonzero.iter().map(move |b| a.cross(b)))
        .filter(|c| !c.is_zero())
        .collect();
    if crosses.is_empty() {
        return 1;
    }
    if crosses
        .iter()
        .any(|c| nonzero.iter().any(|v| !c.dot(v).is_zero()))
    {
        3
    } else {
        2
    }
}

/// A non-zero vector orthogonal to the span of four vectors of rank 1 or 2: the first
/// non-zero cross product of two of them, or for rank 1 of the line with a vector of
/// `frame` (so it moves with the object).
fn orthogonal_to_span(d: &[Vec3; 4], frame: &Frame) -> Option<Vec3> {
    let nonzero: Vec<&Vec3> = d.iter().filter(|v| !v.is_zero()).collect();
    for a in &nonzero {
        for b in &nonzero {
            let c = a.cross(b);
            if !c.is_zero() {
                return Some(c);
            }
        }
    }
    let a = nonzero.first()?;
    frame
        .basis
        .iter()
        .map(|e| a.cross(e))
        .find(|c| !c.is_zero())
}

/// A square pyramid circumscribed about the Coulomb cone of `mu` at `face`: edges
/// `N' +- X u +- Y v` with `X |u|, Y |v| >= mu |N'|` (`N'` the frame normal), so its cross
/// section contains the cone's disc. It is a superset of the cone, used only to prove that
/// no pyramid inside the cone can work.
pub fn circumscribed_pyramid(face: &Face, mu: &Q) -> Result<Pyramid, FrictionError> {
    let axis = face.frame_normal();
    let a2 = axis.norm_squared();
    if a2.is_zero() || face.u.is_zero() || face.v.is_zero() {
        return Err(FrictionError::DegenerateFrame);
    }
    let above = |x: &Q| {
        // sqrt_below is within 1/1000 below: 1001/1000 of it is above.
        crate::num::sqrt_below(x, 1000) * Q::from_int(1001) / Q::from_int(1000)
    };
    let mu2 = mu * mu;
    let x = above(&(&mu2 * &a2 / face.u.norm_squared()));
    let y = above(&(&mu2 * &a2 / face.v.norm_squared()));
    let corner = |sx: i64, sy: i64| {
        axis.add(&face.u.scale(&(&x * Q::from_int(sx))))
            .add(&face.v.scale(&(&y * Q::from_int(sy))))
    };
    let edges = vec![corner(1, 1), corner(-1, 1), corner(-1, -1), corner(1, -1)];
    super::friction::pyramid_from_edges(&face.normal, edges)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::faces::object_from_polygons;
    use crate::grasp::Object;

    /// The box [0, a] x [0, b] x [0, c] with outward quads.
    fn cuboid(a: i64, b: i64, c: i64) -> Object {
        moved_cuboid(a, b, c, |p| p)
    }

    /// The box [0, a] x [0, b] x [0, c], its vertices moved by `motion`.
    fn moved_cuboid(a: i64, b: i64, c: i64, motion: impl Fn(Vec3) -> Vec3) -> Object {
        let mut v = Vec::new();
        for x in [0, a] {
            for y in [0, b] {
                for z in [0, c] {
                    v.push(motion(Vec3::from_ints(x, y, z)));
                }
            }
        }
        // index = 4x + 2y + z (x, y, z in {0, 1}).
        let quads = vec![
            vec![0, 1, 3, 2],
            vec![4, 6, 7, 5],
            vec![0, 4, 5, 1],
            vec![2, 3, 7, 6],
            vec![0, 2, 6, 4],
            vec![1, 5, 7, 3],
        ];
        object_from_polygons(v, quads).unwrap()
    }

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    #[test]
    fn four_side_faces_of_a_cube_get_tilted_pyramids_that_satisfy_p3() {
        let cube = cuboid(1, 1, 1);
        // Faces x = 0, x = 1, y = 0, y = 1: coplanar normals, centred P3 fails.
        let faces = [0, 1, 2, 3].map(|i| &cube.faces[i]);
        match tilt(faces, &q(1, 2), 4).unwrap() {
            Tilt::Found {
                axes,
                scale,
                pyramids,
            } => {
                // By hand: with the pairs tilted by +-tau along z and offsets h = 0.3535 s
                // (the inscribed square's half-width), P3 needs tau > h and the cone
                // h^2 + (h + tau)^2 < 1/4; the best tau gives s = 0.586. The half-way move
                // (tau = 0.265) allows s = 0.552: at least 1/2 must be found.
                assert!(scale >= q(1, 2) && scale <= Q::one(), "scale {scale}");
                assert!(positively_span([&axes[0], &axes[1], &axes[2], &axes[3]]).is_ok());
                let edges: [&[Vec3]; 4] = std::array::from_fn(|i| pyramids[i].edges.as_slice());
                assert!(p3_sign(edges).is_some());
                for (p, f) in pyramids.iter().zip(faces) {
                    for e in &p.edges {
                        assert!(super::super::friction::strictly_inside_cone(
                            e,
                            &f.normal,
                            &q(1, 2)
                        ));
                    }
                }
            }
            other => panic!("expected tilted pyramids, got {other:?}"),
        }
    }

    #[test]
    fn faces_on_one_side_of_an_octahedron_cannot_balance() {
        // The octahedron's four faces on the side x > 0 have inward normals (-1, +-1, +-1),
        // 54.7 degrees from -x. With mu = 1/4 every force in their cones (even in the
        // circumscribed square pyramids, tangential part at most 1/4 * sqrt 2 * 1.001 of the
        // normal one: 19.5 degrees) has a negative x component, so no four sum to 0.
        let path =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/objects/octahedron.off");
        let octahedron = crate::grasp::faces::load_object(&path).unwrap();
        let side: Vec<&Face> = octahedron
            .faces
            .iter()
            .filter(|f| f.normal.x().is_negative())
            .collect();
        assert_eq!(side.len(), 4);
        let faces = [side[0], side[1], side[2], side[3]];
        assert_eq!(tilt(faces, &q(1, 4), 4).unwrap(), Tilt::Impossible);
        // Two opposite faces squeezed hard hold any small forces: faces x = 0, x = 1,
        // y = 0, z = 1 of a cube work even at mu = 1/100.
        let cube = cuboid(1, 1, 1);
        let faces = [0, 1, 2, 5].map(|i| &cube.faces[i]);
        assert!(matches!(
            tilt(faces, &q(1, 100), 4).unwrap(),
            Tilt::Found { .. }
        ));
    }

    #[test]
    fn the_lp_decides_like_brute_force_on_axis_cones() {
        // Four cones about +-x, +-y of half-width w (square pyramids, exactly): directions
        // strictly inside summing to 0 that span R^3 exist for every w > 0 (tilt the x pair
        // up and the y pair down). Four cones all about +x: never (all x components > 0).
        let cube = cuboid(1, 1, 1);
        let side = [0, 1, 2, 3].map(|i| &cube.faces[i]);
        let pyramids: Vec<Pyramid> = side
            .iter()
            .map(|f| inscribed_pyramid(f, &q(1, 10), 4).unwrap())
            .collect();
        let frames = side.map(Frame::of);
        let d = central_directions(&frames, &pyramids).expect("sum-zero directions exist");
        let sum = d.iter().fold(Vec3::zero(), |acc, v| acc.add(v));
        assert!(sum.is_zero());
        let same: Vec<Pyramid> = (0..4).map(|_| pyramids[0].clone()).collect();
        assert_eq!(central_directions(&frames, &same), None);
        // The central solution of the symmetric case is the normals (rank 2); spanning
        // moves it out of the plane, inside the pyramids.
        let spanned = spanning(d, &pyramids, &frames[0]).expect("a spanning perturbation");
        assert!(positively_span([&spanned[0], &spanned[1], &spanned[2], &spanned[3]]).is_ok());
        assert!(spanned.iter().fold(Vec3::zero(), |a, v| a.add(v)).is_zero());
    }

    #[test]
    fn the_tilt_moves_with_the_box() {
        // The 2 x 3 x 5 box rotated by the Cayley transform of (1, 2, 3), R = ((1 - 14) I +
        // 2 k k^T + 2 K) / 15, and translated; then scaled by 3/2. Faces keep their order
        // (they follow the polygons), so faces 0 1 2 3 (x = 0, x = 2, y = 0, y = 3) must get
        // the same scale and the moved axes, up to a positive factor each.
        let k = [1, 2, 3];
        let skew = [[0, -3, 2], [3, 0, -1], [-2, 1, 0]];
        let rotate = |p: &Vec3| {
            let row = |i: usize| {
                Vec3::new(
                    q(
                        (if i == 0 { -13 } else { 0 }) + 2 * k[i] * k[0] + 2 * skew[i][0],
                        15,
                    ),
                    q(
                        (if i == 1 { -13 } else { 0 }) + 2 * k[i] * k[1] + 2 * skew[i][1],
                        15,
                    ),
                    q(
                        (if i == 2 { -13 } else { 0 }) + 2 * k[i] * k[2] + 2 * skew[i][2],
                        15,
                    ),
                )
            };
            Vec3::new(row(0).dot(p), row(1).dot(p), row(2).dot(p))
        };
        let shift = Vec3::new(q(1, 3), q(-2, 1), q(7, 1));
        let plain = cuboid(2, 3, 5);
        let turned = moved_cuboid(2, 3, 5, |p| rotate(&p).add(&shift));
        let scaled = moved_cuboid(2, 3, 5, |p| p.scale(&q(3, 2)).add(&shift));
        let found =
            |object: &Object| match tilt([0, 1, 2, 3].map(|i| &object.faces[i]), &q(1, 2), 4) {
                Ok(Tilt::Found { axes, scale, .. }) => (axes, scale),
                other => panic!("expected tilted pyramids, got {other:?}"),
            };
        let parallel = |a: &Vec3, b: &Vec3| a.cross(b).is_zero() && a.dot(b).is_positive();
        let (axes, scale) = found(&plain);
        for (object, motion) in [
            (&turned, &rotate as &dyn Fn(&Vec3) -> Vec3),
            (&scaled, &|p: &Vec3| p.clone()),
        ] {
            let (moved_axes, moved_scale) = found(object);
            assert_eq!(moved_scale, scale);
            for (a, b) in axes.iter().zip(moved_axes.iter()) {
                assert!(parallel(&motion(a), b), "{a:?} moved to {b:?}");
            }
        }
    }
}
