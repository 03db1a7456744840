//! The usual floating-point force-closure test, as float grasp tools do it: f64 wrenches,
//! an LP solved by good_lp + minilp, and a tolerance.
//!
//! This is the implementation the exact oracle is compared against. It is kept apart: no
//! exact code calls it. Its decision is
//! - maximise t subject to sum_k lambda_k w_k = 0, sum_k lambda_k = 1, lambda_k >= t >= ...;
//! - infeasible: `none`; otherwise force closure iff t > tolerance and the numerical rank
//!   (Gaussian elimination with partial pivoting, pivots below tolerance times the largest
//!   entry count as zero) is 6; else `marginal`.

use crate::float::lp::FLOAT_TIME_LIMIT_SECONDS;
use crate::grasp::verdict::Verdict;
use good_lp::{
    constraint, microlp, variable, Expression, ProblemVariables, Solution, SolverModel,
    WithTimeLimit,
};
use std::fmt;

/// The default tolerance of the float test.
pub const DEFAULT_TOLERANCE: f64 = 1e-9;

/// A hard-finger contact in floating point.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatContact {
    pub point: [f64; 3],
    pub edges: Vec<[f64; 3]>,
}

/// What the float test concluded, with the numbers a float tool would report.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatReport {
    pub verdict: Verdict,
    /// The LP optimum t (the smallest multiplier of the best equilibrium with unit sum), a
    /// common quality measure; 0 when the LP is infeasible.
    pub margin: f64,
    /// The numerical rank of the wrench matrix.
    pub rank: usize,
}

/// The float LP failed for a reason other than infeasibility.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FloatError(pub String);

impl fmt::Display for FloatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "float LP failed: {}", self.0)
    }
}

impl std::error::Error for FloatError {}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalise(a: [f64; 3]) -> [f64; 3] {
    let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    if n == 0.0 {
        a
    } else {
        [a[0] / n, a[1] / n, a[2] / n]
    }
}

/// The primitive wrenches (e, x cross e), contact by contact, edge by edge.
pub fn float_wrenches(contacts: &[FloatContact]) -> Vec<[f64; 6]> {
    contacts
        .iter()
        .flat_map(|c| {
            c.edges.iter().map(move |e| {
                let m = cross(&c.point, e);
                [e[0], e[1], e[2], m[0], m[1], m[2]]
            })
        })
        .collect()
}

/// The float tools' pyramid: unit normal plus mu times m unit tangents at angles 2 pi j / m,
/// i.e. edges exactly on the Coulomb cone (up to rounding). The first tangent is the unit
/// normal crossed with the coordinate axis least aligned with it.
pub fn float_pyramid(normal: [f64; 3], mu: f64, m: usize) -> Vec<[f64; 3]> {
    let n = normalise(normal);
    let axis = (0..3)
        .min_by(|&i, &j| n[i].abs().total_cmp(&n[j].abs()))
        .unwrap_or(0);
    let mut e = [0.0; 3];
    e[axis] = 1.0;
    let t1 = normalise(cross(&n, &e));
    let t2 = cross(&n, &t1);
    (0..m)
        .map(|j| {
            let angle = 2.0 * std::f64::consts::PI * j as f64 / m as f64;
            let (s, c) = angle.sin_cos();
            [
                n[0] + mu * (c * t1[0] + s * t2[0]),
                n[1] + mu * (c * t1[1] + s * t2[1]),
                n[2] + mu * (c * t1[2] + s * t2[2]),
            ]
        })
        .collect()
}

/// The numerical rank of the 6 x n matrix with columns `wrenches`.
pub fn float_rank(wrenches: &[[f64; 6]], tolerance: f64) -> usize {
    let mut rows: Vec<Vec<f64>> = (0..6)
        .map(|i| wrenches.iter().map(|w| w[i]).collect())
        .collect();
    let scale = wrenches
        .iter()
        .flat_map(|w| w.iter())
        .fold(0.0f64, |a, x| a.max(x.abs()));
    let threshold = tolerance * scale.max(1.0);
    let mut rank = 0;
    for col in 0..wrenches.len() {
        if rank == 6 {
            break;
        }
        let (best, value) = (rank..6)
            .map(|r| (r, rows[r][col].abs()))
            .fold((rank, -1.0), |acc, x| if x.1 > acc.1 { x } else { acc });
        if value <= threshold {
            continue;
        }
        rows.swap(rank, best);
        let pivot_row = rows[rank].clone();
        for row in rows.iter_mut().skip(rank + 1) {
            let factor = row[col] / pivot_row[col];
            for (x, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                *x -= factor * p;
            }
        }
        rank += 1;
    }
    rank
}

/// The float force-closure test on explicit wrenches.
pub fn float_verdict(wrenches: &[[f64; 6]], tolerance: f64) -> Result<FloatReport, FloatError> {
    let rank = float_rank(wrenches, tolerance);
    if wrenches.is_empty() {
        return Ok(FloatReport {
            verdict: Verdict::None,
            margin: 0.0,
            rank,
        });
    }
    let mut vars = ProblemVariables::new();
    let lambda: Vec<_> = wrenches
        .iter()
        .map(|_| vars.add(variable().min(0.0)))
        .collect();
    let t = vars.add(variable().min(-1.0).max(1.0));
    let mut model = vars
        .maximise(t)
        .using(microlp)
        .with_time_limit(FLOAT_TIME_LIMIT_SECONDS);
    for i in 0..6 {
        let row: Expression = lambda.iter().zip(wrenches).map(|(&l, w)| w[i] * l).sum();
        model = model.with(constraint::eq(row, 0.0));
    }
    let total: Expression = lambda.iter().map(|&l| Expression::from(l)).sum();
    model = model.with(constraint::eq(total, 1.0));
    for &l in &lambda {
        model = model.with(constraint::geq(l, t));
    }
    match model.solve() {
        Ok(solution) => {
            let margin = solution.value(t);
            let verdict = if margin > tolerance && rank == 6 {
                Verdict::ForceClosure
            } else {
                Verdict::Marginal
            };
            Ok(FloatReport {
                verdict,
                margin,
                rank,
            })
        }
        Err(good_lp::ResolutionError::Infeasible) => Ok(FloatReport {
            verdict: Verdict::None,
            margin: 0.0,
            rank,
        }),
        Err(other) => Err(FloatError(other.to_string())),
    }
}

/// The float force-closure test on contacts.
pub fn float_grasp_verdict(
    contacts: &[FloatContact],
    tolerance: f64,
) -> Result<FloatReport, FloatError> {
    float_verdict(&float_wrenches(contacts), tolerance)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Contacts at the face centres of the regular tetrahedron with vertices
    /// (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1): the face opposite v has centre -v/3 and
    /// inward normal v.
    fn tetrahedron(mu: f64) -> Vec<FloatContact> {
        let vs = [
            [1.0, 1.0, 1.0],
            [1.0, -1.0, -1.0],
            [-1.0, 1.0, -1.0],
            [-1.0, -1.0, 1.0],
        ];
        vs.iter()
            .map(|v| FloatContact {
                point: [-v[0] / 3.0, -v[1] / 3.0, -v[2] / 3.0],
                edges: float_pyramid(*v, mu, 4),
            })
            .collect()
    }

    #[test]
    fn pyramid_edges_lie_on_the_cone() {
        for e in float_pyramid([0.0, 0.0, 2.0], 0.5, 6) {
            // Unit normal component 1, tangential component 0.5.
            assert!((e[2] - 1.0).abs() < 1e-12);
            assert!(((e[0] * e[0] + e[1] * e[1]).sqrt() - 0.5).abs() < 1e-12);
        }
    }

    #[test]
    fn tetrahedron_face_centres_are_force_closure() {
        let r = float_grasp_verdict(&tetrahedron(0.5), DEFAULT_TOLERANCE).unwrap();
        assert_eq!(r.verdict, Verdict::ForceClosure);
        assert_eq!(r.rank, 6);
        assert!(r.margin > 0.0);
    }

    #[test]
    fn three_contacts_on_one_face_are_none() {
        // All forces have z >= 1 (normal (0,0,1), mu 1/2): no equilibrium.
        let contacts: Vec<FloatContact> = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
            .iter()
            .map(|p| FloatContact {
                point: *p,
                edges: float_pyramid([0.0, 0.0, 1.0], 0.5, 4),
            })
            .collect();
        let r = float_grasp_verdict(&contacts, DEFAULT_TOLERANCE).unwrap();
        assert_eq!(r.verdict, Verdict::None);
    }

    #[test]
    fn antipodal_pair_has_rank_five_and_is_marginal() {
        // No force at either contact has a moment about the x axis through both points.
        let contacts = vec![
            FloatContact {
                point: [0.0, 0.5, 0.5],
                edges: float_pyramid([1.0, 0.0, 0.0], 0.5, 4),
            },
            FloatContact {
                point: [1.0, 0.5, 0.5],
                edges: float_pyramid([-1.0, 0.0, 0.0], 0.5, 4),
            },
        ];
        let r = float_grasp_verdict(&contacts, DEFAULT_TOLERANCE).unwrap();
        assert_eq!(r.rank, 5);
        assert_eq!(r.verdict, Verdict::Marginal);
    }
}
