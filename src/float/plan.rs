//! The float planner: what a planner written in `f64` with tolerances computes, kept to
//! be compared against the exact pipeline (never used for a result or a proof).
//!
//! Projection is the paper's (k+1)-tuple elimination in `f64` (cofactor null vectors,
//! multipliers accepted when of one sign within a tolerance), followed by LP redundancy
//! removal with the minilp solver that rejects rows at distance `<= tolerance`; the region
//! LP is the same 18-variable LP as the exact one, solved by minilp.

use crate::float::lp::FLOAT_TIME_LIMIT_SECONDS;
use crate::grasp::Face;
use crate::linalg::Vec3;
use crate::polytope::HPolytope;
use crate::regions::box_lp::{lower_var, upper_var, GRASP_DIM, NUM_VARS, U, V};
use good_lp::{
    variable, Expression, ProblemVariables, ResolutionError, Solution, SolverModel, WithTimeLimit,
};

/// The default tolerance of the float planner.
pub const DEFAULT_TOLERANCE: f64 = 1e-9;

/// `coeffs . x <= rhs` in `f64`.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatRow {
    pub coeffs: Vec<f64>,
    pub rhs: f64,
}

/// An H-polytope in `f64`.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatPolytope {
    pub dim: usize,
    pub rows: Vec<FloatRow>,
}

impl FloatPolytope {
    /// The nearest-`f64` rounding of an exact polytope (equalities as two rows).
    pub fn from_exact(polytope: &HPolytope) -> FloatPolytope {
        let mut rows = Vec::new();
        for row in &polytope.inequalities {
            rows.push(FloatRow {
                coeffs: row.coeffs.iter().map(|c| c.to_f64()).collect(),
                rhs: row.rhs.to_f64(),
            });
        }
        for row in &polytope.equalities {
            let coeffs: Vec<f64> = row.coeffs.iter().map(|c| c.to_f64()).collect();
            rows.push(FloatRow {
                coeffs: coeffs.iter().map(|c| -c).collect(),
                rhs: -row.rhs.to_f64(),
            });
            rows.push(FloatRow {
                coeffs,
                rhs: row.rhs.to_f64(),
            });
        }
        FloatPolytope {
            dim: polytope.dim,
            rows,
        }
    }
}

/// The answer of a float LP.
#[derive(Clone, Debug, PartialEq)]
pub enum FloatLp {
    Optimal {
        x: Vec<f64>,
        value: f64,
    },
    Infeasible,
    Unbounded,
    /// The solver failed for another reason.
    Failed(String),
}

/// Maximises `objective . x` subject to `rows` with minilp; `lower[j]` bounds `x_j` below.
pub fn float_maximise(objective: &[f64], rows: &[FloatRow], lower: &[Option<f64>]) -> FloatLp {
    let mut vars = ProblemVariables::new();
    let x: Vec<_> = (0..objective.len())
        .map(|j| match lower.get(j).copied().flatten() {
            Some(l) => vars.add(variable().min(l)),
            None => vars.add(variable()),
        })
        .collect();
    let mut goal = Expression::with_capacity(objective.len());
    for (j, &c) in objective.iter().enumerate() {
        if c != 0.0 {
            goal.add_mul(c, x[j]);
        }
    }
    let mut model = vars
        .maximise(goal)
        .using(good_lp::solvers::microlp::microlp)
        .with_time_limit(FLOAT_TIME_LIMIT_SECONDS);
    for row in rows {
        let mut lhs = Expression::with_capacity(row.coeffs.len());
        for (j, &c) in row.coeffs.iter().enumerate() {
            if c != 0.0 {
                lhs.add_mul(c, x[j]);
            }
        }
        model.add_constraint(lhs.leq(row.rhs));
    }
    let Some(solved) = guarded_solve(|| model.solve()) else {
        return FloatLp::Failed("the float solver panicked".to_string());
    };
    match solved {
        Ok(solution) => {
            let point: Vec<f64> = x.iter().map(|&var| solution.value(var)).collect();
            let value = objective.iter().zip(&point).map(|(c, p)| c * p).sum();
            FloatLp::Optimal { x: point, value }
        }
        Err(ResolutionError::Infeasible) => FloatLp::Infeasible,
        Err(ResolutionError::Unbounded) => FloatLp::Unbounded,
        Err(other) => FloatLp::Failed(other.to_string()),
    }
}

thread_local! {
    /// Set while this thread runs a float solve, so that a panic hook can stay silent about
    /// a solver panic that [`float_maximise`] catches.
    static FLOAT_SOLVE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs a float solve, `None` when it panics. microlp asserts on some badly scaled problems
/// (`dual_edge_sq_norms[r].is_finite()`): a float solve that panics is a failed solve, never
/// a crash of the planner (nor of an exact computation it only proposes hints to).
pub(crate) fn guarded_solve<T>(solve: impl FnOnce() -> T) -> Option<T> {
    let solved = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        FLOAT_SOLVE.with(|flag| flag.set(true));
        solve()
    }));
    FLOAT_SOLVE.with(|flag| flag.set(false));
    solved.ok()
}

/// Whether this thread is inside a float solve (for a panic hook: such panics are caught
/// and reported as failed solves).
pub fn in_float_solve() -> bool {
    FLOAT_SOLVE.with(|flag| flag.get())
}

/// Whether the float polytope has a point, by a float LP.
pub fn float_feasible(polytope: &FloatPolytope) -> bool {
    let objective = vec![0.0; polytope.dim];
    let lower = vec![None; polytope.dim];
    matches!(
        float_maximise(&objective, &polytope.rows, &lower),
        FloatLp::Optimal { .. } | FloatLp::Unbounded
    )
}

/// Projects out the last `k` coordinates by (k+1)-tuple elimination in `f64` for k = 3,
/// then removes redundant rows by float LP.
pub fn float_tuple_projection(polytope: &FloatPolytope, tolerance: f64) -> FloatPolytope {
    let keep = polytope.dim.saturating_sub(3);
    let mut vertical = Vec::new();
    let mut slanted = Vec::new();
    for row in &polytope.rows {
        if row.coeffs[keep..].iter().all(|c| c.abs() <= tolerance) {
            vertical.push(normalised(&row.coeffs[..keep], row.rhs));
        } else {
            slanted.push(row);
        }
    }
    let mut candidates = Vec::new();
    let n = slanted.len();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                for l in k + 1..n {
                    let tuple = [slanted[i], slanted[j], slanted[k], slanted[l]];
                    if let Some(row) = eliminate_tuple(&tuple, keep, tolerance) {
                        candidates.push(row);
                    }
                }
            }
        }
    }
    let mut rows = vertical;
    rows.extend(candidates);
    let rows = deduplicated(rows, tolerance);
    FloatPolytope {
        dim: keep,
        rows: remove_redundant(rows, tolerance),
    }
}

/// The combination of four rows with non-negative multipliers that cancels the last three
/// coordinates, if the cofactor null vector has one sign (within `tolerance`).
fn eliminate_tuple(tuple: &[&FloatRow; 4], keep: usize, tolerance: f64) -> Option<FloatRow> {
    let column = |r: usize| -> [f64; 3] {
        let c = &tuple[r].coeffs;
        [c[keep], c[keep + 1], c[keep + 2]]
    };
    let mut lambda = [0.0f64; 4];
    for (omit, value) in lambda.iter_mut().enumerate() {
        let others: Vec<[f64; 3]> = (0..4).filter(|&r| r != omit).map(column).collect();
        let det = det3(&others[0], &others[1], &others[2]);
        *value = if omit % 2 == 0 { det } else { -det };
    }
    let scale = lambda.iter().fold(0.0f64, |m, l| m.max(l.abs()));
    if scale <= tolerance {
        return None;
    }
    let sign = if lambda.iter().sum::<f64>() >= 0.0 {
        1.0
    } else {
        -1.0
    };
    let lambda: Vec<f64> = lambda.iter().map(|l| sign * l / scale).collect();
    if lambda.iter().any(|&l| l < -tolerance) {
        return None;
    }
    let mut coeffs = vec![0.0; keep];
    let mut rhs = 0.0;
    for (row, &l) in tuple.iter().zip(&lambda) {
        let l = l.max(0.0);
        for (c, a) in coeffs.iter_mut().zip(&row.coeffs[..keep]) {
            *c += l * a;
        }
        rhs += l * row.rhs;
    }
    if coeffs.iter().all(|c| c.abs() <= tolerance) {
        return None;
    }
    Some(normalised(&coeffs, rhs))
}

fn det3(a: &[f64; 3], b: &[f64; 3], c: &[f64; 3]) -> f64 {
    a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
}

/// The row scaled so that its largest coefficient has absolute value 1.
fn normalised(coeffs: &[f64], rhs: f64) -> FloatRow {
    let scale = coeffs.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    if scale == 0.0 {
        return FloatRow {
            coeffs: coeffs.to_vec(),
            rhs,
        };
    }
    FloatRow {
        coeffs: coeffs.iter().map(|c| c / scale).collect(),
        rhs: rhs / scale,
    }
}

/// Rows equal within `tolerance` (after normalisation) kept once.
fn deduplicated(rows: Vec<FloatRow>, tolerance: f64) -> Vec<FloatRow> {
    let mut kept: Vec<FloatRow> = Vec::new();
    for row in rows {
        let duplicate = kept.iter().any(|k| {
            (k.rhs - row.rhs).abs() <= tolerance
                && k.coeffs
                    .iter()
                    .zip(&row.coeffs)
                    .all(|(a, b)| (a - b).abs() <= tolerance)
        });
        if !duplicate {
            kept.push(row);
        }
    }
    kept
}

/// Drops, one at a time, each row whose maximum over the remaining rows is within
/// `tolerance` of its right-hand side or below it (the paper's "distance negative or zero").
pub fn remove_redundant(rows: Vec<FloatRow>, tolerance: f64) -> Vec<FloatRow> {
    let mut kept = rows;
    let mut index = 0;
    while index < kept.len() {
        let candidate = kept[index].clone();
        let others: Vec<FloatRow> = kept
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != index)
            .map(|(_, r)| r.clone())
            .collect();
        let lower = vec![None; candidate.coeffs.len()];
        let redundant = match float_maximise(&candidate.coeffs, &others, &lower) {
            FloatLp::Optimal { value, .. } => value <= candidate.rhs + tolerance,
            _ => false,
        };
        if redundant {
            kept.remove(index);
        } else {
            index += 1;
        }
    }
    kept
}

/// The float version of the four faces' parametrisations and the centre of mass.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatFrame {
    pub origins: [[f64; 3]; 4],
    pub us: [[f64; 3]; 4],
    pub vs: [[f64; 3]; 4],
    /// `|u_1|, |v_1|, ..., |u_4|, |v_4|`: the axis lengths that make box sides object lengths.
    pub lengths: [f64; GRASP_DIM],
    pub centre_of_mass: [f64; 3],
}

impl FloatFrame {
    /// Rounds the exact faces and centre of mass to `f64`.
    pub fn new(faces: [&Face; 4], centre_of_mass: &Vec3) -> FloatFrame {
        let f = |v: &Vec3| [v.0[0].to_f64(), v.0[1].to_f64(), v.0[2].to_f64()];
        let length = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let us: [[f64; 3]; 4] = std::array::from_fn(|i| f(&faces[i].u));
        let vs: [[f64; 3]; 4] = std::array::from_fn(|i| f(&faces[i].v));
        FloatFrame {
            origins: std::array::from_fn(|i| f(&faces[i].origin)),
            us,
            vs,
            lengths: std::array::from_fn(|k| {
                length(if k % 2 == 0 { us[k / 2] } else { vs[k / 2] })
            }),
            centre_of_mass: f(centre_of_mass),
        }
    }

    /// The L-infinity distance of the mean of the four rectangle centres of a box from the
    /// centre of mass (`v` of the region LP at that box).
    pub fn centre_offset(&self, lower: &[f64; GRASP_DIM], upper: &[f64; GRASP_DIM]) -> f64 {
        (0..3)
            .map(|axis| {
                let mean: f64 = (0..4)
                    .map(|i| {
                        let a = (lower[2 * i] + upper[2 * i]) / 2.0;
                        let b = (lower[2 * i + 1] + upper[2 * i + 1]) / 2.0;
                        self.origins[i][axis] + a * self.us[i][axis] + b * self.vs[i][axis]
                    })
                    .sum::<f64>()
                    / 4.0;
                (mean - self.centre_of_mass[axis]).abs()
            })
            .fold(0.0, f64::max)
    }
}

/// A box found by the float region LP.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatBox {
    pub lower: [f64; GRASP_DIM],
    pub upper: [f64; GRASP_DIM],
    pub u: f64,
    pub v: f64,
    pub value: f64,
    /// Distinct box-vertex rows of the LP.
    pub vertex_rows: usize,
}

/// The 18-variable region LP over the float facets, solved by minilp; `None` when the
/// solver finds no optimum.
pub fn float_region_lp(
    projection: &FloatPolytope,
    frame: &FloatFrame,
    wu: f64,
    wv: f64,
) -> Option<FloatBox> {
    let rows = float_region_rows(projection, frame);
    let vertex_rows = rows.len() - 8 - 6;
    let mut objective = vec![0.0; NUM_VARS];
    objective[U] = wu;
    objective[V] = -wv;
    let mut lower = vec![None; NUM_VARS];
    lower[U] = Some(0.0);
    match float_maximise(&objective, &rows, &lower) {
        FloatLp::Optimal { x, value } => Some(FloatBox {
            lower: std::array::from_fn(|k| x[lower_var(k)]),
            upper: std::array::from_fn(|k| x[upper_var(k)]),
            u: x[U],
            v: x[V],
            value,
            vertex_rows,
        }),
        _ => None,
    }
}

/// All rows of the float region LP: box-vertex rows (deduplicated, zero coefficients
/// within nothing: exactly zero), then the 8 side rows and the 6 centring rows.
pub fn float_region_rows(projection: &FloatPolytope, frame: &FloatFrame) -> Vec<FloatRow> {
    let mut rows = Vec::new();
    for facet in &projection.rows {
        let support: Vec<usize> = (0..GRASP_DIM).filter(|&k| facet.coeffs[k] != 0.0).collect();
        for choice in 0u32..(1u32 << support.len()) {
            let mut coeffs = vec![0.0; NUM_VARS];
            for (bit, &k) in support.iter().enumerate() {
                let var = if choice & (1 << bit) == 0 {
                    lower_var(k)
                } else {
                    upper_var(k)
                };
                coeffs[var] = facet.coeffs[k];
            }
            rows.push(FloatRow {
                coeffs,
                rhs: facet.rhs,
            });
        }
    }
    for k in 0..GRASP_DIM {
        let mut coeffs = vec![0.0; NUM_VARS];
        coeffs[U] = 1.0;
        coeffs[upper_var(k)] = -frame.lengths[k];
        coeffs[lower_var(k)] = frame.lengths[k];
        rows.push(FloatRow { coeffs, rhs: 0.0 });
    }
    for axis in 0..3 {
        let mut linear = [0.0; NUM_VARS];
        let mut constant = 0.0;
        for i in 0..4 {
            constant += frame.origins[i][axis] / 4.0;
            let (ka, kb) = (2 * i, 2 * i + 1);
            linear[lower_var(ka)] += frame.us[i][axis] / 8.0;
            linear[upper_var(ka)] += frame.us[i][axis] / 8.0;
            linear[lower_var(kb)] += frame.vs[i][axis] / 8.0;
            linear[upper_var(kb)] += frame.vs[i][axis] / 8.0;
        }
        let g = frame.centre_of_mass[axis];
        for sign in [1.0, -1.0] {
            let mut coeffs: Vec<f64> = linear.iter().map(|c| c * sign).collect();
            coeffs[V] = -1.0;
            rows.push(FloatRow {
                coeffs,
                rhs: sign * (g - constant),
            });
        }
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(coeffs: &[f64], rhs: f64) -> FloatRow {
        FloatRow {
            coeffs: coeffs.to_vec(),
            rhs,
        }
    }

    #[test]
    fn float_lp_maximises_over_a_square() {
        let rows = [
            row(&[1.0, 0.0], 1.0),
            row(&[0.0, 1.0], 2.0),
            row(&[-1.0, 0.0], 0.0),
            row(&[0.0, -1.0], 0.0),
        ];
        match float_maximise(&[1.0, 1.0], &rows, &[None, None]) {
            FloatLp::Optimal { value, .. } => assert!((value - 3.0).abs() < 1e-9),
            other => panic!("unexpected {other:?}"),
        }
        assert_eq!(
            float_maximise(&[-1.0, -1.0], &rows[..2], &[None, None]),
            FloatLp::Unbounded
        );
    }

    #[test]
    fn redundant_rows_are_removed() {
        // The unit square plus x + y <= 5 (never tight) and x + y <= 2 (touches at a corner).
        let rows = vec![
            row(&[1.0, 0.0], 1.0),
            row(&[0.0, 1.0], 1.0),
            row(&[-1.0, 0.0], 0.0),
            row(&[0.0, -1.0], 0.0),
            row(&[1.0, 1.0], 5.0),
            row(&[1.0, 1.0], 2.0),
        ];
        assert_eq!(remove_redundant(rows, 1e-9).len(), 4);
    }

    #[test]
    fn tuple_projection_of_a_cube_in_four_d_is_a_segment() {
        // x in [0,1], y, z, w in [-1, 1], x + y + z + w <= 2: project out y, z, w.
        // Hand result: 0 <= x <= 1 (the sum row reaches x <= 5, redundant).
        let mut rows = vec![
            row(&[1.0, 0.0, 0.0, 0.0], 1.0),
            row(&[-1.0, 0.0, 0.0, 0.0], 0.0),
        ];
        for k in 1..4 {
            let mut plus = vec![0.0; 4];
            plus[k] = 1.0;
            rows.push(row(&plus, 1.0));
            let minus: Vec<f64> = plus.iter().map(|c| -c).collect();
            rows.push(row(&minus, 1.0));
        }
        rows.push(row(&[1.0, 1.0, 1.0, 1.0], 2.0));
        let projected = float_tuple_projection(&FloatPolytope { dim: 4, rows }, 1e-9);
        assert_eq!(projected.dim, 1);
        assert_eq!(projected.rows.len(), 2);
    }
}
