//! Solving the region LP exactly (every pivot over Q), optionally from a starting basis
//! proposed by the float LP. A wrong proposal costs pivots, never correctness.

use super::box_lp::{GraspBox, RegionLp, U, V};
use crate::float::plan::{float_maximise, FloatLp, FloatRow};
use crate::linalg::integer::CommonDenominator;
use crate::lp::{maximize_inequalities_from, verify_inequalities, LpOutcome, OptimalSolution};
use crate::num::Q;
use crate::polytope::Inequality;
use std::fmt;

/// Where the exact simplex starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Hint {
    /// From the solver's own initial basis.
    None,
    /// From the rows the float (minilp) optimum makes tight.
    #[default]
    Float,
}

/// The exact optimum of a region LP.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegionSolution {
    pub grasp_box: GraspBox,
    pub u: Q,
    pub v: Q,
    pub optimum: Q,
}

/// Why the region LP has no optimum (impossible for a non-empty Q_s: the LP is feasible
/// with `u = 0` and bounded since the faces are).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RegionSolveError {
    Infeasible,
    Unbounded,
    /// The solver's certificate did not verify.
    BadCertificate(String),
}

impl fmt::Display for RegionSolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RegionSolveError::Infeasible => write!(f, "the region LP is infeasible"),
            RegionSolveError::Unbounded => write!(f, "the region LP is unbounded"),
            RegionSolveError::BadCertificate(e) => {
                write!(f, "the region LP's optimality certificate is wrong: {e}")
            }
        }
    }
}

impl std::error::Error for RegionSolveError {}

/// Solves the region LP exactly and verifies the optimality certificate against all rows.
///
/// The simplex runs on the LP's core rows (an equivalent smaller LP); its optimum is checked
/// exactly against every row, violated rows are added and the LP solved again (never needed
/// when the core implies the rest, but checked, not assumed). The core's dual multipliers,
/// padded with zeros, certify optimality for the whole LP; that certificate is verified.
pub fn solve_region_lp(lp: &RegionLp, hint: Hint) -> Result<RegionSolution, RegionSolveError> {
    let mut active: Vec<usize> = if lp.core.is_empty() {
        (0..lp.rows.len()).collect()
    } else {
        lp.core.clone()
    };
    loop {
        let rows: Vec<Inequality> = active.iter().map(|&k| lp.rows[k].clone()).collect();
        let sub = RegionLp {
            objective: lp.objective.clone(),
            rows,
            core: Vec::new(),
            facets: lp.facets,
            vertex_rows: lp.vertex_rows,
        };
        let basis = match hint {
            Hint::None => Vec::new(),
            Hint::Float => float_basis(&sub).unwrap_or_default(),
        };
        let outcome = maximize_inequalities_from(&sub.objective, &sub.rows, &basis);
        let solution = match outcome {
            LpOutcome::Optimal(solution) => solution,
            LpOutcome::Infeasible(_) => return Err(RegionSolveError::Infeasible),
            LpOutcome::Unbounded(_) => return Err(RegionSolveError::Unbounded),
        };
        let point = CommonDenominator::of(&solution.x);
        let violated: Vec<usize> = (0..lp.rows.len())
            .filter(|k| {
                let row = &lp.rows[*k];
                point.compare(&row.coeffs, &row.rhs).is_gt()
            })
            .collect();
        if !violated.is_empty() {
            active.extend(violated);
            active.sort_unstable();
            active.dedup();
            continue;
        }
        let mut duals = vec![Q::zero(); lp.rows.len()];
        for (position, &k) in active.iter().enumerate() {
            if let Some(y) = solution.duals.get(position) {
                duals[k] = y.clone();
            }
        }
        let full = LpOutcome::Optimal(OptimalSolution {
            x: solution.x.clone(),
            value: solution.value.clone(),
            duals,
        });
        verify_inequalities(&lp.objective, &lp.rows, &full)
            .map_err(|e| RegionSolveError::BadCertificate(e.to_string()))?;
        let grasp_box = GraspBox::from_lp_point(&solution.x).ok_or_else(|| {
            RegionSolveError::BadCertificate("solution of the wrong length".to_string())
        })?;
        return Ok(RegionSolution {
            grasp_box,
            u: solution.x[U].clone(),
            v: solution.x[V].clone(),
            optimum: solution.value,
        });
    }
}

/// The LP's objective and rows rounded to `f64`, for the float solver (a hint only).
/// Each row is first divided, exactly, by its largest absolute coefficient: the same LP,
/// with coefficients in [-1, 1] (rows of facet normals near 1e15 made microlp fail).
pub fn float_rows(lp: &RegionLp) -> (Vec<f64>, Vec<FloatRow>) {
    let rows = lp
        .rows
        .iter()
        .map(|r| {
            let largest = r.coeffs.iter().map(Q::abs).max().unwrap_or_else(Q::zero);
            let scale = largest.recip().unwrap_or_else(Q::one);
            FloatRow {
                coeffs: r.coeffs.iter().map(|c| (c * &scale).to_f64()).collect(),
                rhs: (&r.rhs * &scale).to_f64(),
            }
        })
        .collect();
    (lp.objective.iter().map(Q::to_f64).collect(), rows)
}

/// The rows the float optimum of the same LP makes tight (relative slack below 1e-9),
/// tightest first, at most one per variable.
pub fn float_basis(lp: &RegionLp) -> Option<Vec<usize>> {
    let (objective, rows) = float_rows(lp);
    let lower = vec![None; objective.len()];
    let FloatLp::Optimal { x, .. } = float_maximise(&objective, &rows, &lower) else {
        return None;
    };
    let mut tight: Vec<(f64, usize)> = rows
        .iter()
        .enumerate()
        .filter_map(|(k, r)| {
            let lhs: f64 = r.coeffs.iter().zip(&x).map(|(a, b)| a * b).sum();
            let scale = 1.0 + r.rhs.abs() + lhs.abs();
            let slack = (r.rhs - lhs) / scale;
            (slack.abs() <= 1e-9).then_some((slack.abs(), k))
        })
        .collect();
    tight.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    Some(
        tight
            .into_iter()
            .take(objective.len())
            .map(|(_, k)| k)
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::Vec3;
    use crate::polytope::HPolytope;
    use crate::regions::box_lp::tests::faces4;
    use crate::regions::box_lp::{build_region_lp, contact_centroid, VertexRows, Weights};

    fn unit_cube_8d() -> HPolytope {
        let mut p = HPolytope::new(8);
        for k in 0..8 {
            let mut up = vec![Q::zero(); 8];
            up[k] = Q::one();
            p.inequalities.push(Inequality {
                coeffs: up.clone(),
                rhs: Q::one(),
            });
            p.inequalities.push(Inequality {
                coeffs: up.iter().map(|c| -c.clone()).collect(),
                rhs: Q::zero(),
            });
        }
        // A facet on all eight coordinates: sum <= 8 (never tight inside the cube, 256 rows).
        p.inequalities.push(Inequality {
            coeffs: vec![Q::one(); 8],
            rhs: Q::from_int(8),
        });
        p
    }

    #[test]
    fn unit_cube_with_centred_mass_gives_the_whole_cube() {
        let f = faces4();
        let faces = [&f[0], &f[1], &f[2], &f[3]];
        let half = Q::new(1, 2).unwrap();
        // Hand reasoning: u <= 1 (the cube's side), v >= 0; with g the centroid of the
        // rectangle centres of the whole cube both bounds are met: optimum 1/2 - 0.
        let g = contact_centroid(faces, &std::array::from_fn(|_| half.clone()));
        for rows in [VertexRows::All, VertexRows::Worst] {
            let lp =
                build_region_lp(&unit_cube_8d(), faces, &g, &Weights::default(), rows).unwrap();
            for hint in [Hint::None, Hint::Float] {
                let s = solve_region_lp(&lp, hint).unwrap();
                assert_eq!(s.optimum, half, "{rows:?} {hint:?}");
                assert_eq!(s.u, Q::one());
                assert_eq!(s.v, Q::zero());
                // Faces 0-2 have unit axes: their sides need the whole [0, 1]. Face 3's
                // axes are 2 long: half of [0, 1] is enough, centred to keep v = 0.
                let b = &s.grasp_box;
                for k in 0..6 {
                    assert_eq!((&b.lower[k], &b.upper[k]), (&Q::zero(), &Q::one()));
                }
                for k in 6..8 {
                    assert_eq!(&b.lower[k] + &b.upper[k], Q::one());
                    assert!(&b.upper[k] - &b.lower[k] >= half);
                }
            }
        }
        // Only the shortest side counts: optimum 1 whatever the centre of mass.
        let weights = Weights {
            wu: Q::one(),
            wv: Q::zero(),
        };
        let far = Vec3::from_ints(100, -50, 7);
        let lp = build_region_lp(&unit_cube_8d(), faces, &far, &weights, VertexRows::All).unwrap();
        assert_eq!(lp.vertex_rows, 16 * 2 + 256);
        assert_eq!(solve_region_lp(&lp, Hint::Float).unwrap().optimum, Q::one());
    }

    #[test]
    fn the_shortest_side_is_measured_in_object_lengths() {
        // Face 0 has axes of lengths 3 (u) and 1/7 (v); Q_s is the unit cube cut by
        // a1 + b1 <= 1. A box [0, da] x [0, db] on face 0 needs da + db <= 1; its sides are
        // 3 da and db / 7 long. Maximising the shorter: 3 da = db / 7, so db = 21 da,
        // da = 1/22 and u = 3/22 (the other faces' unit sides allow that). In raw
        // parameters the optimum would be da = db = 1/2: a rectangle 3/2 by 1/14.
        let mut f = faces4();
        f[0].u = Vec3::from_ints(3, 0, 0);
        f[0].v = Vec3::new(Q::zero(), Q::new(1, 7).unwrap(), Q::zero());
        let faces = [&f[0], &f[1], &f[2], &f[3]];
        let mut q_s = unit_cube_8d();
        let mut cut = vec![Q::zero(); 8];
        cut[0] = Q::one();
        cut[1] = Q::one();
        q_s.inequalities.push(Inequality {
            coeffs: cut,
            rhs: Q::one(),
        });
        let weights = Weights {
            wu: Q::one(),
            wv: Q::zero(),
        };
        let lp = build_region_lp(&q_s, faces, &Vec3::zero(), &weights, VertexRows::All).unwrap();
        let s = solve_region_lp(&lp, Hint::None).unwrap();
        assert_eq!(s.optimum, Q::new(3, 22).unwrap());
        let b = &s.grasp_box;
        assert_eq!(&b.upper[0] - &b.lower[0], Q::new(1, 22).unwrap());
        assert_eq!(&b.upper[1] - &b.lower[1], Q::new(21, 22).unwrap());
    }
}
