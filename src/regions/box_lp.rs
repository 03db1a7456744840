//! The region LP of the paper's section 3.3: inscribe an axis-aligned 8-D box in the
//! projected polytope Q_s, with the shortest side `u` as long as possible and the mean of
//! the four rectangle centres as close as possible (L-infinity) to the centre of mass.
//! Both are measured in object lengths (SPEC 5): a side `[a-, a+]` of a face with axis `u_i`
//! is `L (a+ - a-)` long, `L` the rational approximation of `|u_i|` of
//! [`Face::axis_lengths`], so `u` and `v` share one unit whatever the frames' scales.
//!
//! Variables (18): for each contact i = 0..4, `a_i-, a_i+, b_i-, b_i+` at `4i .. 4i+3`,
//! then `u` (index 16) and `v` (index 17). Q_s lives in R^8 with the grasp coordinates
//! `(a1, b1, ..., a4, b4)`.

use crate::grasp::Face;
use crate::linalg::Vec3;
use crate::lp::{Constraint, LinearProgram, Relation, Sense};
use crate::num::Q;
use crate::polytope::{HPolytope, Inequality};
use std::collections::BTreeSet;
use std::fmt;

/// Number of variables of the region LP.
pub const NUM_VARS: usize = 18;
/// Index of `u`, the shortest side of the box.
pub const U: usize = 16;
/// Index of `v`, the L-infinity distance of the contact centroid from the centre of mass.
pub const V: usize = 17;
/// Dimension of the grasp configuration space.
pub const GRASP_DIM: usize = 8;

/// The LP index of the lower end of grasp coordinate `k` (k = 2i for a_i, 2i + 1 for b_i).
pub fn lower_var(k: usize) -> usize {
    2 * k
}

/// The LP index of the upper end of grasp coordinate `k`.
pub fn upper_var(k: usize) -> usize {
    2 * k + 1
}

/// The weights of the objective `w_u u - w_v v`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Weights {
    pub wu: Q,
    pub wv: Q,
}

impl Default for Weights {
    /// The paper's `w_u = w_v = 1/2`.
    fn default() -> Weights {
        let half = Q::one() / Q::from_int(2);
        Weights {
            wu: half.clone(),
            wv: half,
        }
    }
}

/// Which box-vertex rows the LP carries for each facet of Q_s.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum VertexRows {
    /// The paper's construction: the facet written at every one of the 256 box vertices,
    /// deduplicated (a facet with k non-zero coefficients gives 2^k distinct rows).
    #[default]
    All,
    /// Only the worst vertex of each facet (upper end where the coefficient is positive,
    /// lower end where it is negative). Equivalent to `All` because `u >= 0` and
    /// `u <= upper - lower` force every lower end below its upper end.
    Worst,
}

/// Why the region LP cannot be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RegionLpError {
    /// Q_s is not in R^8.
    WrongDimension { found: usize },
    /// Facet `row` of Q_s has the wrong number of coefficients.
    RowLength { row: usize, found: usize },
}

impl fmt::Display for RegionLpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RegionLpError::WrongDimension { found } => {
                write!(f, "projected polytope has dimension {found}, not 8")
            }
            RegionLpError::RowLength { row, found } => write!(
                f,
                "projected polytope row {row} has {found} coefficients, not 8"
            ),
        }
    }
}

impl std::error::Error for RegionLpError {}

/// The region LP in inequality form (`maximise objective . x` subject to `row . x <= rhs`
/// for every row, `x` free; `u >= 0` is the row `-u <= 0`), with the counts of the
/// paper's Table 3.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegionLp {
    pub objective: Vec<Q>,
    /// Box-vertex rows first, then the 8 side rows, `-u <= 0`, and two centring rows per
    /// centring direction.
    pub rows: Vec<Inequality>,
    /// Indices of the rows of an equivalent smaller LP: each facet's worst-vertex row and
    /// all non-vertex rows. Every other vertex row is implied by these (the side rows
    /// force `lower <= upper`), which the solver re-checks exactly.
    pub core: Vec<usize>,
    /// Facets of Q_s (inequalities and both halves of each equality).
    pub facets: usize,
    /// Distinct box-vertex rows (the "final convex size" of Table 3).
    pub vertex_rows: usize,
}

impl RegionLp {
    /// The LP that maximises `u` over the boxes whose value `w_u u - w_v v` (under
    /// `weights`) is at least `target`: the same rows and one more.
    pub fn widest_at_least(&self, weights: &Weights, target: &Q) -> RegionLp {
        let mut objective = vec![Q::zero(); NUM_VARS];
        objective[U] = Q::one();
        let mut coeffs = vec![Q::zero(); NUM_VARS];
        coeffs[U] = -weights.wu.clone();
        coeffs[V] = weights.wv.clone();
        let mut rows = self.rows.clone();
        rows.push(Inequality {
            coeffs,
            rhs: -target.clone(),
        });
        let mut core = self.core.clone();
        if !core.is_empty() {
            core.push(rows.len() - 1);
        }
        RegionLp {
            objective,
            rows,
            core,
            facets: self.facets,
            vertex_rows: self.vertex_rows,
        }
    }

    /// The same LP as a general [`LinearProgram`] (for export to other solvers).
    pub fn to_linear_program(&self) -> LinearProgram {
        let mut program = LinearProgram::new(NUM_VARS);
        program.sense = Sense::Maximize;
        program.objective = self.objective.clone();
        program.constraints = self
            .rows
            .iter()
            .map(|row| Constraint {
                coeffs: row.coeffs.clone(),
                relation: Relation::LessEq,
                rhs: row.rhs.clone(),
            })
            .collect();
        program
    }
}

/// Builds the region LP for the facets of Q_s over the four faces (in quadruple order).
pub fn build_region_lp(
    projection: &HPolytope,
    faces: [&Face; 4],
    centre_of_mass: &Vec3,
    weights: &Weights,
    rows: VertexRows,
) -> Result<RegionLp, RegionLpError> {
    let facets = facet_rows(projection)?;
    let mut vertex_rows = BTreeSet::new();
    for facet in &facets {
        match rows {
            VertexRows::All => vertex_rows.extend(all_vertex_rows(facet)),
            VertexRows::Worst => {
                vertex_rows.insert(worst_vertex_row(facet));
            }
        }
    }
    let mut objective = vec![Q::zero(); NUM_VARS];
    objective[U] = weights.wu.clone();
    objective[V] = -weights.wv.clone();
    let vertex_count = vertex_rows.len();
    let mut all: Vec<Inequality> = vertex_rows.into_iter().collect();
    let mut core: Vec<usize> = facets
        .iter()
        .filter_map(|facet| all.binary_search(&worst_vertex_row(facet)).ok())
        .collect();
    core.sort_unstable();
    core.dedup();
    all.extend(side_rows(&axis_lengths(faces)));
    let mut non_negative = vec![Q::zero(); NUM_VARS];
    non_negative[U] = -Q::one();
    all.push(Inequality {
        coeffs: non_negative,
        rhs: Q::zero(),
    });
    all.extend(centring_rows(faces, centre_of_mass));
    core.extend(vertex_count..all.len());
    Ok(RegionLp {
        objective,
        rows: all,
        core,
        facets: facets.len(),
        vertex_rows: vertex_count,
    })
}

/// The inequalities of Q_s, with each equality split into two inequalities, checked to be 8-D.
fn facet_rows(projection: &HPolytope) -> Result<Vec<Inequality>, RegionLpError> {
    if projection.dim != GRASP_DIM {
        return Err(RegionLpError::WrongDimension {
            found: projection.dim,
        });
    }
    let mut rows = Vec::new();
    for inequality in &projection.inequalities {
        rows.push(inequality.clone());
    }
    for equality in &projection.equalities {
        rows.push(equality.clone());
        rows.push(Inequality {
            coeffs: equality.coeffs.iter().map(|c| -c.clone()).collect(),
            rhs: -equality.rhs.clone(),
        });
    }
    for (index, row) in rows.iter().enumerate() {
        if row.coeffs.len() != GRASP_DIM {
            return Err(RegionLpError::RowLength {
                row: index,
                found: row.coeffs.len(),
            });
        }
    }
    Ok(rows)
}

/// The facet at every box vertex: one row per choice of end for each non-zero coefficient.
fn all_vertex_rows(facet: &Inequality) -> Vec<Inequality> {
    let support: Vec<usize> = (0..GRASP_DIM)
        .filter(|&k| !facet.coeffs[k].is_zero())
        .collect();
    let mut rows = Vec::with_capacity(1 << support.len());
    for choice in 0u32..(1u32 << support.len()) {
        let mut coeffs = vec![Q::zero(); NUM_VARS];
        for (bit, &k) in support.iter().enumerate() {
            let var = if choice & (1 << bit) == 0 {
                lower_var(k)
            } else {
                upper_var(k)
            };
            coeffs[var] = facet.coeffs[k].clone();
        }
        rows.push(Inequality {
            coeffs,
            rhs: facet.rhs.clone(),
        });
    }
    rows
}

/// The facet at its worst box vertex.
fn worst_vertex_row(facet: &Inequality) -> Inequality {
    let mut coeffs = vec![Q::zero(); NUM_VARS];
    for (k, c) in facet.coeffs.iter().enumerate() {
        if c.is_positive() {
            coeffs[upper_var(k)] = c.clone();
        } else if c.is_negative() {
            coeffs[lower_var(k)] = c.clone();
        }
    }
    Inequality {
        coeffs,
        rhs: facet.rhs.clone(),
    }
}

/// The lengths in object units of the eight grasp coordinates' axes: `|u_1|, |v_1|, ...,
/// |u_4|, |v_4|` (rational, within [`crate::grasp::object::LENGTH_PRECISION`] below).
pub fn axis_lengths(faces: [&Face; 4]) -> [Q; GRASP_DIM] {
    let per_face = faces.map(Face::axis_lengths);
    std::array::from_fn(|k| per_face[k / 2][k % 2].clone())
}

/// `u <= L_k (upper_k - lower_k)` for the eight grasp coordinates.
fn side_rows(lengths: &[Q; GRASP_DIM]) -> Vec<Inequality> {
    (0..GRASP_DIM)
        .map(|k| {
            let mut coeffs = vec![Q::zero(); NUM_VARS];
            coeffs[U] = Q::one();
            coeffs[upper_var(k)] = -lengths[k].clone();
            coeffs[lower_var(k)] = lengths[k].clone();
            Inequality {
                coeffs,
                rhs: Q::zero(),
            }
        })
        .collect()
}

/// The directions the centring distance `v` is measured along: each face's inward normal
/// `u x v` and its axes `u`, `v`, divided by their lengths rounded below (so each has
/// length at least 1, within the lengths' 1e-9), one of each pair equal up to sign. They
/// are the quadruple's own directions, so `v` does not change when the object is rotated,
/// translated or renumbered (the world axes would: SPEC 5). Each face's three are
/// orthogonal, so for any offset `w`, `max_d |w . d| >= |w| / sqrt(3)`.
pub fn centring_directions(faces: [&Face; 4]) -> Vec<Vec3> {
    let mut out: Vec<Vec3> = Vec::with_capacity(12);
    for face in faces {
        let [lu, lv] = face.axis_lengths();
        let (Some(iu), Some(iv)) = (lu.recip(), lv.recip()) else {
            continue;
        };
        for d in [
            face.frame_normal().scale(&(&iu * &iv)),
            face.u.scale(&iu),
            face.v.scale(&iv),
        ] {
            if !d.is_zero() && !out.iter().any(|e| *e == d || *e == d.neg()) {
                out.push(d);
            }
        }
    }
    out
}

/// The centring distance of a point `p` (the mean of the four contacts) from the centre of
/// mass `g`: `max_d |(p - g) . d|` over [`centring_directions`].
pub fn centring_distance(directions: &[Vec3], p: &Vec3, g: &Vec3) -> Q {
    let w = p.sub(g);
    directions
        .iter()
        .map(|d| w.dot(d).abs())
        .max()
        .unwrap_or_else(Q::zero)
}

/// `v >= (x_c - g_p) . d` and `v >= -(x_c - g_p) . d` for each centring direction `d`,
/// written as `<=` rows.
fn centring_rows(faces: [&Face; 4], centre_of_mass: &Vec3) -> Vec<Inequality> {
    let directions = centring_directions(faces);
    let axes: Vec<(Vec<Q>, Q)> = (0..3)
        .map(|axis| centroid_coordinate(faces, axis))
        .collect();
    let mut rows = Vec::with_capacity(2 * directions.len());
    for d in &directions {
        // (x_c - g) . d = linear . x + constant.
        let mut linear = vec![Q::zero(); NUM_VARS];
        let mut constant = -centre_of_mass.dot(d);
        for (axis, (coeffs, c)) in axes.iter().enumerate() {
            let k = &d.0[axis];
            if k.is_zero() {
                continue;
            }
            for (l, x) in linear.iter_mut().zip(coeffs) {
                *l += x * k;
            }
            constant += c * k;
        }
        for sign in [Q::one(), -Q::one()] {
            // sign * (linear . x + constant) - v <= 0
            let mut coeffs: Vec<Q> = linear.iter().map(|c| c * &sign).collect();
            coeffs[V] = -Q::one();
            rows.push(Inequality {
                coeffs,
                rhs: -(&sign * &constant),
            });
        }
    }
    rows
}

/// Coordinate `axis` of the mean of the four rectangle centres, as `linear . x + constant`
/// over the LP variables.
pub fn centroid_coordinate(faces: [&Face; 4], axis: usize) -> (Vec<Q>, Q) {
    let eighth = Q::one() / Q::from_int(8);
    let quarter = Q::one() / Q::from_int(4);
    let mut linear = vec![Q::zero(); NUM_VARS];
    let mut constant = Q::zero();
    for (i, face) in faces.iter().enumerate() {
        constant += &face.origin.0[axis] * &quarter;
        let ua = &face.u.0[axis] * &eighth;
        let vb = &face.v.0[axis] * &eighth;
        let (ka, kb) = (2 * i, 2 * i + 1);
        linear[lower_var(ka)] += &ua;
        linear[upper_var(ka)] += &ua;
        linear[lower_var(kb)] += &vb;
        linear[upper_var(kb)] += &vb;
    }
    (linear, constant)
}

/// An axis-aligned box `prod [lower_k, upper_k]` in the grasp configuration space.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct GraspBox {
    pub lower: [Q; GRASP_DIM],
    pub upper: [Q; GRASP_DIM],
}

impl GraspBox {
    /// The box read off a region-LP point.
    pub fn from_lp_point(x: &[Q]) -> Option<GraspBox> {
        if x.len() != NUM_VARS {
            return None;
        }
        Some(GraspBox {
            lower: std::array::from_fn(|k| x[lower_var(k)].clone()),
            upper: std::array::from_fn(|k| x[upper_var(k)].clone()),
        })
    }

    /// The centre, the representative grasp `(a1, b1, ..., a4, b4)`.
    pub fn centre(&self) -> [Q; GRASP_DIM] {
        let half = Q::one() / Q::from_int(2);
        std::array::from_fn(|k| (&self.lower[k] + &self.upper[k]) * &half)
    }

    /// The sides in object units, `L_k (upper_k - lower_k)`, for axis lengths `lengths`
    /// (see [`axis_lengths`]).
    pub fn sides(&self, lengths: &[Q; GRASP_DIM]) -> [Q; GRASP_DIM] {
        std::array::from_fn(|k| &lengths[k] * &(&self.upper[k] - &self.lower[k]))
    }

    /// The shortest side in object units.
    pub fn shortest_side(&self, lengths: &[Q; GRASP_DIM]) -> Q {
        self.sides(lengths)
            .into_iter()
            .min()
            .unwrap_or_else(Q::zero)
    }

    /// A sub-box with simple ends: per side, its centre moves to the simplest rational
    /// within `fraction` of the side's length, and its half-length shrinks to the simplest
    /// rational that keeps the side inside the original one, so each side loses at most
    /// `4 * fraction` of its length. Every sub-box of a certified box is certified (its
    /// vertices lie in the box, and the projected polytope is convex); simple ends keep the
    /// proofs small and quick to check, and a simple centre (such as a face's centroid) is
    /// kept exactly.
    pub fn simplified(&self, fraction: &Q) -> GraspBox {
        let half = Q::one() / Q::from_int(2);
        let sides: [(Q, Q); GRASP_DIM] = std::array::from_fn(|k| {
            let (lo, hi) = (&self.lower[k], &self.upper[k]);
            let centre = (lo + hi) * &half;
            let half_length = (hi - lo) * &half;
            let slack = (hi - lo) * fraction;
            let new_centre = Q::simplest_between(&(&centre - &slack), &(&centre + &slack))
                .unwrap_or_else(|| centre.clone());
            let room = &half_length - (&new_centre - &centre).abs();
            let new_half = Q::simplest_between(&(&half_length - &slack * Q::from_int(2)), &room)
                .unwrap_or(room);
            (&new_centre - &new_half, &new_centre + &new_half)
        });
        GraspBox {
            lower: std::array::from_fn(|k| sides[k].0.clone()),
            upper: std::array::from_fn(|k| sides[k].1.clone()),
        }
    }

    /// Vertex `index` (0..256): bit k chooses the upper end of coordinate k.
    pub fn vertex(&self, index: usize) -> [Q; GRASP_DIM] {
        std::array::from_fn(|k| {
            if index & (1 << k) == 0 {
                self.lower[k].clone()
            } else {
                self.upper[k].clone()
            }
        })
    }

    /// Whether every vertex satisfies every row of `polytope` (an 8-D H-polytope), exactly.
    pub fn inside(&self, polytope: &HPolytope) -> bool {
        (0..1usize << GRASP_DIM).all(|index| {
            let point = self.vertex(index);
            polytope
                .inequalities
                .iter()
                .all(|row| crate::linalg::dot(&row.coeffs, &point) <= row.rhs)
                && polytope
                    .equalities
                    .iter()
                    .all(|row| crate::linalg::dot(&row.coeffs, &point) == row.rhs)
        })
    }
}

/// The mean of the four contact points of grasp `grasp` (a1, b1, ..., a4, b4).
pub fn contact_centroid(faces: [&Face; 4], grasp: &[Q; GRASP_DIM]) -> Vec3 {
    let quarter = Q::one() / Q::from_int(4);
    let mut sum = Vec3::zero();
    for (i, face) in faces.iter().enumerate() {
        sum = sum.add(&face.point(&grasp[2 * i], &grasp[2 * i + 1]));
    }
    sum.scale(&quarter)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::grasp::EdgeConstraint;

    fn q(n: i64) -> Q {
        Q::from_int(n)
    }

    fn face(origin: Vec3, u: Vec3, v: Vec3) -> Face {
        Face {
            corners: Vec::new(),
            normal: u.cross(&v),
            origin,
            u,
            v,
            edges: vec![EdgeConstraint {
                ca: q(1),
                cb: q(0),
                rhs: q(1),
            }],
            source_polygons: Vec::new(),
        }
    }

    /// Four faces at different origins with unit axes and one edge row `a <= 1` each (the
    /// region LP tests here and in `solve`).
    pub(crate) fn faces4() -> Vec<Face> {
        vec![
            face(
                Vec3::from_ints(0, 0, 0),
                Vec3::from_ints(1, 0, 0),
                Vec3::from_ints(0, 1, 0),
            ),
            face(
                Vec3::from_ints(4, 0, 0),
                Vec3::from_ints(0, 1, 0),
                Vec3::from_ints(0, 0, 1),
            ),
            face(
                Vec3::from_ints(0, 8, 0),
                Vec3::from_ints(0, 0, 1),
                Vec3::from_ints(1, 0, 0),
            ),
            face(
                Vec3::from_ints(0, 0, 12),
                Vec3::from_ints(2, 0, 0),
                Vec3::from_ints(0, 0, 2),
            ),
        ]
    }

    fn row(coeffs: [i64; 8], rhs: i64) -> Inequality {
        Inequality {
            coeffs: coeffs.iter().map(|&c| q(c)).collect(),
            rhs: q(rhs),
        }
    }

    #[test]
    fn vertex_rows_count_two_to_the_support() {
        let mut polytope = HPolytope::new(8);
        polytope.inequalities.push(row([1, 0, 0, 0, 0, 0, 0, 0], 1));
        polytope
            .inequalities
            .push(row([1, -1, 0, 0, 0, 0, 0, 0], 1));
        polytope.inequalities.push(row([1, 0, 2, 0, 0, 0, 3, 0], 5));
        polytope.inequalities.push(row([1, 1, 1, 1, 1, 1, 1, 1], 5));
        let f = faces4();
        let lp = build_region_lp(
            &polytope,
            [&f[0], &f[1], &f[2], &f[3]],
            &Vec3::zero(),
            &Weights::default(),
            VertexRows::All,
        )
        .unwrap();
        // 2 + 4 + 8 + 256 distinct rows, then 8 side rows and 6 centring rows.
        assert_eq!(lp.vertex_rows, 2 + 4 + 8 + 256);
        assert_eq!(lp.facets, 4);
        assert_eq!(lp.rows.len(), 270 + 8 + 1 + 6);
        assert_eq!(lp.to_linear_program().constraints.len(), 285);
        let worst = build_region_lp(
            &polytope,
            [&f[0], &f[1], &f[2], &f[3]],
            &Vec3::zero(),
            &Weights::default(),
            VertexRows::Worst,
        )
        .unwrap();
        assert_eq!(worst.vertex_rows, 4);
        assert_eq!(worst.core.len(), worst.rows.len());
        // The full LP's core: one worst row per facet plus the 15 other rows.
        assert_eq!(lp.core.len(), 4 + 15);
        for (k, &index) in lp.core.iter().take(4).enumerate() {
            assert_eq!(lp.rows[index], worst.rows[k]);
        }
    }

    #[test]
    fn worst_row_picks_upper_for_positive_and_lower_for_negative() {
        let r = worst_vertex_row(&row([3, -2, 0, 0, 0, 0, 0, 1], 7));
        let mut expected = vec![q(0); NUM_VARS];
        expected[1] = q(3); // a1+
        expected[2] = q(-2); // b1-
        expected[15] = q(1); // b4+
        assert_eq!(r.coeffs, expected);
        assert_eq!(r.rhs, q(7));
    }

    #[test]
    fn duplicate_facets_give_no_duplicate_rows() {
        let mut polytope = HPolytope::new(8);
        polytope.inequalities.push(row([1, 0, 0, 0, 0, 0, 0, 0], 1));
        polytope.inequalities.push(row([1, 0, 0, 0, 0, 0, 0, 0], 1));
        polytope.equalities.push(row([0, 1, 0, 0, 0, 0, 0, 0], 0));
        let f = faces4();
        let lp = build_region_lp(
            &polytope,
            [&f[0], &f[1], &f[2], &f[3]],
            &Vec3::zero(),
            &Weights::default(),
            VertexRows::All,
        )
        .unwrap();
        // a1 <= 1 twice: 2 rows; b1 == 0 gives b1 <= 0 and -b1 <= 0: 2 rows each.
        assert_eq!(lp.vertex_rows, 6);
        assert_eq!(lp.facets, 4);
    }

    #[test]
    fn centroid_is_the_mean_of_rectangle_centres() {
        // Hand computation: rectangle centres at (a, b) = (1, 3), (5, 7), (2, 2), (1, 1)
        // give points (1,3,0), (4,5,7), (2,8,2), (2,0,14): mean (9/4, 4, 23/4).
        let f = faces4();
        let faces = [&f[0], &f[1], &f[2], &f[3]];
        let mut x = vec![q(0); NUM_VARS];
        let ends = [
            (0, 2),
            (2, 4),
            (4, 6),
            (6, 8),
            (1, 3),
            (1, 3),
            (0, 2),
            (0, 2),
        ];
        for (k, &(lo, hi)) in ends.iter().enumerate() {
            x[lower_var(k)] = q(lo);
            x[upper_var(k)] = q(hi);
        }
        let expected = [Q::new(9, 4).unwrap(), q(4), Q::new(23, 4).unwrap()];
        for (axis, want) in expected.iter().enumerate() {
            let (linear, constant) = centroid_coordinate(faces, axis);
            let value = crate::linalg::dot(&linear, &x) + constant;
            assert_eq!(&value, want, "axis {axis}");
        }
        let grasp = GraspBox::from_lp_point(&x).unwrap().centre();
        assert_eq!(contact_centroid(faces, &grasp).0, expected);
    }

    #[test]
    fn wrong_dimension_is_an_error() {
        let f = faces4();
        let result = build_region_lp(
            &HPolytope::new(7),
            [&f[0], &f[1], &f[2], &f[3]],
            &Vec3::zero(),
            &Weights::default(),
            VertexRows::All,
        );
        assert_eq!(result, Err(RegionLpError::WrongDimension { found: 7 }));
    }

    #[test]
    fn box_vertices_and_inside() {
        let b = GraspBox {
            lower: std::array::from_fn(|_| q(0)),
            upper: std::array::from_fn(|k| q(k as i64 + 1)),
        };
        let unit: [Q; 8] = std::array::from_fn(|_| q(1));
        assert_eq!(b.shortest_side(&unit), q(1));
        // With axis lengths 8, 7, ..., 1 the sides are 8, 14, 18, 20, 20, 18, 14, 8.
        let lengths: [Q; 8] = std::array::from_fn(|k| q(8 - k as i64));
        assert_eq!(b.shortest_side(&lengths), q(8));
        assert_eq!(b.sides(&lengths)[3], q(20));
        assert_eq!(b.vertex(0b1000_0001)[0], q(1));
        assert_eq!(b.vertex(0b1000_0001)[7], q(8));
        assert_eq!(b.vertex(0b1000_0001)[3], q(0));
        let mut polytope = HPolytope::new(8);
        polytope.inequalities.push(row([1, 1, 0, 0, 0, 0, 0, 0], 3));
        assert!(b.inside(&polytope));
        polytope.inequalities.push(row([1, 0, 0, 0, 0, 0, 0, 1], 8));
        assert!(!b.inside(&polytope));
    }

    #[test]
    fn simplified_box_lies_inside_loses_little_and_keeps_a_simple_centre() {
        let q = |n: i64, d: i64| Q::new(n, d).unwrap();
        // Ugly ends around the simple centre 1/3 (coordinate 0) and around an ugly centre.
        let ugly = GraspBox {
            lower: std::array::from_fn(|k| q(1, 3) - q(1_000_003 + k as i64, 30_000_017)),
            upper: std::array::from_fn(|k| {
                q(1, 3) + q(1_000_003 + k as i64, 30_000_017) + q(k as i64 * 7, 1_000_003)
            }),
        };
        let fraction = q(1, 4096);
        let simple = ugly.simplified(&fraction);
        for k in 0..GRASP_DIM {
            assert!(ugly.lower[k] <= simple.lower[k] && simple.upper[k] <= ugly.upper[k]);
            let side = &ugly.upper[k] - &ugly.lower[k];
            let lost = &side - (&simple.upper[k] - &simple.lower[k]);
            assert!(
                lost <= &side * &fraction * Q::from_int(4),
                "side {k} lost {lost}"
            );
            assert!(simple.lower[k].denom() < ugly.lower[k].denom());
        }
        assert_eq!(
            (&simple.lower[0] + &simple.upper[0]) / Q::from_int(2),
            q(1, 3),
            "a simple centre is kept"
        );
    }
}
