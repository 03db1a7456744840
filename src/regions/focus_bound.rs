//! A box on the focus point that makes a concurrent-grasp polytope bounded without changing
//! its projection onto the grasp space, so that contour tracking (which needs vertices) can
//! project every sign pattern.
//!
//! Why the projection is unchanged: for a grasp g the fibre `{x0 : (g, x0) in P_s}` is cut out
//! by the cone rows `c . x0 <= rhs - c_g . g`, whose normals (the pyramid facet normals) span
//! R^3, so a non-empty fibre is pointed and has a vertex. That vertex solves three of these rows
//! with independent normals, so by Cramer's rule each coordinate is at most
//! `sum_k |(C^-1)_jk| (|rhs_k| + sum_l |c_g,kl| G_l)`, with `G_l` a bound on `|g_l|` over P_s
//! (exact LPs). The largest such value over all triples bounds a point of every non-empty
//! fibre, so adding `|x0_j| <= M` keeps every grasp of the projection.

use crate::linalg::Vec3;
use crate::lp::{maximize_inequalities, LpOutcome};
use crate::num::Q;
use crate::polytope::{HPolytope, Inequality};

/// P_s with the rows `-M <= x0_j <= M` added for the focus coordinates `grasp_dim..grasp_dim+3`,
/// or `None` when a grasp coordinate is unbounded over P_s (then no such box exists).
pub fn bound_focus_point(polytope: &HPolytope, grasp_dim: usize) -> Option<HPolytope> {
    let grasp_bounds = grasp_coordinate_bounds(polytope, grasp_dim)?;
    let limit = focus_limit(polytope, grasp_dim, &grasp_bounds) + Q::one();
    let mut bounded = polytope.clone();
    for j in 0..3 {
        for sign in [Q::one(), -Q::one()] {
            let mut coeffs = vec![Q::zero(); polytope.dim];
            coeffs[grasp_dim + j] = sign;
            bounded.inequalities.push(Inequality {
                coeffs,
                rhs: limit.clone(),
            });
        }
    }
    Some(bounded)
}

/// `max |g_l|` over P_s for each grasp coordinate, by two exact LPs each.
fn grasp_coordinate_bounds(polytope: &HPolytope, grasp_dim: usize) -> Option<Vec<Q>> {
    let mut rows = polytope.inequalities.clone();
    for equality in &polytope.equalities {
        rows.push(equality.clone());
        rows.push(Inequality {
            coeffs: equality.coeffs.iter().map(|c| -c).collect(),
            rhs: -&equality.rhs,
        });
    }
    let mut bounds = Vec::with_capacity(grasp_dim);
    for l in 0..grasp_dim {
        let mut largest = Q::zero();
        for sign in [Q::one(), -Q::one()] {
            let mut objective = vec![Q::zero(); polytope.dim];
            objective[l] = sign;
            match maximize_inequalities(&objective, &rows) {
                LpOutcome::Optimal(solution) => largest = largest.max(solution.value.abs()),
                _ => return None,
            }
        }
        bounds.push(largest);
    }
    Some(bounds)
}

/// The Cramer bound on a vertex coordinate of any non-empty fibre (see the module doc).
fn focus_limit(polytope: &HPolytope, grasp_dim: usize, grasp_bounds: &[Q]) -> Q {
    let focus_rows: Vec<(Vec3, Q)> = polytope
        .inequalities
        .iter()
        .filter_map(|row| {
            let normal = Vec3([
                row.coeffs[grasp_dim].clone(),
                row.coeffs[grasp_dim + 1].clone(),
                row.coeffs[grasp_dim + 2].clone(),
            ]);
            if normal.is_zero() {
                return None;
            }
            let slack_bound = row.rhs.abs()
                + row.coeffs[..grasp_dim]
                    .iter()
                    .zip(grasp_bounds)
                    .map(|(c, g)| c.abs() * g)
                    .sum::<Q>();
            Some((normal, slack_bound))
        })
        .collect();
    let mut limit = Q::zero();
    for i in 0..focus_rows.len() {
        for j in i + 1..focus_rows.len() {
            for k in j + 1..focus_rows.len() {
                let (c1, r1) = &focus_rows[i];
                let (c2, r2) = &focus_rows[j];
                let (c3, r3) = &focus_rows[k];
                let det = Vec3::triple(c1, c2, c3);
                if det.is_zero() {
                    continue;
                }
                let columns = [c2.cross(c3), c3.cross(c1), c1.cross(c2)];
                for axis in 0..3 {
                    let numerator = columns[0].0[axis].abs() * r1
                        + columns[1].0[axis].abs() * r2
                        + columns[2].0[axis].abs() * r3;
                    limit = limit.max(numerator / det.abs());
                }
            }
        }
    }
    limit
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64) -> Q {
        Q::from_int(n)
    }

    fn row(coeffs: &[i64], rhs: i64) -> Inequality {
        Inequality {
            coeffs: coeffs.iter().map(|&c| q(c)).collect(),
            rhs: q(rhs),
        }
    }

    #[test]
    fn an_unbounded_fibre_gets_a_box_that_keeps_its_vertex() {
        // One grasp coordinate g in [0, 2]; the fibre is the octant x, y, z >= g, whose
        // vertex (g, g, g) has coordinates at most 2: the box must keep it.
        let polytope = HPolytope {
            dim: 4,
            inequalities: vec![
                row(&[-1, 0, 0, 0], 0),
                row(&[1, 0, 0, 0], 2),
                row(&[1, -1, 0, 0], 0),
                row(&[1, 0, -1, 0], 0),
                row(&[1, 0, 0, -1], 0),
            ],
            equalities: Vec::new(),
        };
        let bounded = bound_focus_point(&polytope, 1).expect("g is bounded");
        assert_eq!(bounded.inequalities.len(), 11);
        let limit = &bounded.inequalities[5].rhs;
        assert!(*limit >= q(2), "the vertex (2, 2, 2) must stay inside");
    }

    #[test]
    fn an_unbounded_grasp_coordinate_has_no_box() {
        let polytope = HPolytope {
            dim: 4,
            inequalities: vec![row(&[-1, 0, 0, 0], 0), row(&[1, -1, 0, 0], 0)],
            equalities: Vec::new(),
        };
        assert!(bound_focus_point(&polytope, 1).is_none());
    }
}
