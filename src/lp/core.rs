//! The exact core: maximise `c . x` over `{ x : a_k . x <= b_k for all k }` with integer
//! data and free `x` in Q^n, by a primal simplex that walks from vertex to vertex.
//!
//! A basis is a set of `n` linearly independent rows, tight at the current vertex. The state
//! is kept fraction-free: `cols` (the columns of `R`, `A_B R = det I`, `det > 0`), so the
//! vertex is `x = R b_B / det`, the duals of the basis rows are `c^T R / det`, and the slack
//! of row `k` is `slack[k] / det` with `slack[k]` an integer. A pivot replaces one basis row
//! and updates `R`, `det` and all slacks by Bareiss-style exact divisions (O(n^2 + m n)).
//!
//! Pricing is Dantzig's (most negative dual) until `BLAND_AFTER` degenerate pivots in a row,
//! then Bland's smallest-index rule until the next non-degenerate pivot; ratio-test ties
//! always go to the smallest row index. This terminates: a non-degenerate pivot strictly
//! increases the objective, so no basis repeats across one, and within a degenerate run the
//! Bland pivots cannot cycle (the free variables stay basic and never enter Bland's argument).
//!
//! Phase 1 adds one variable `t >= 0` to the rows violated at the starting basic point and
//! minimises it from the vertex made of the starting basis plus the most violated row.

use crate::linalg::integer::{adjugate, independent_rows, int_dot};
use crate::num::Q;
use num_bigint::BigInt;
use num_traits::{Signed, Zero};

/// Consecutive degenerate pivots after which pricing switches to Bland's rule.
const BLAND_AFTER: usize = 8;

/// `a_k . x <= b_k` for every row `k`, with integer coefficients, in `n` variables.
#[derive(Clone, Debug)]
pub(crate) struct System {
    pub n: usize,
    pub rows: Vec<Vec<BigInt>>,
    pub rhs: Vec<BigInt>,
}

/// A vertex of the system with its fraction-free basis data.
#[derive(Clone, Debug)]
pub(crate) struct Vertex {
    /// Basis position -> row index.
    pub basis: Vec<usize>,
    /// `cols[p]` is column `p` of `R` with `A_B R = det I`.
    cols: Vec<Vec<BigInt>>,
    det: BigInt,
    /// `slack[k] / det = b_k - a_k . x`, non-negative for every row.
    slack: Vec<BigInt>,
}

/// How the core's answer came out, in the system's own (integer) scaling.
#[derive(Clone, Debug)]
pub(crate) enum CoreOutcome {
    /// An optimal vertex; `duals` are the multipliers of the basis rows (all others zero).
    Optimal { x: Vec<Q>, duals: Vec<(usize, Q)> },
    /// Non-negative multipliers `y` (listed rows, others zero) with `y^T A = 0`, `y^T b < 0`.
    Infeasible { multipliers: Vec<(usize, Q)> },
    /// A feasible point and a direction `r` with `A r <= 0` and `c . r > 0`.
    Unbounded { x: Vec<Q>, ray: Vec<BigInt> },
}

enum Walk {
    Optimal(Vertex),
    Unbounded(Vertex, Vec<BigInt>),
    Stopped(Vertex),
}

impl Vertex {
    /// The basic point of `basis` (which must be `n` independent rows), feasible or not.
    fn new(sys: &System, basis: Vec<usize>) -> Option<Vertex> {
        let rows: Vec<&[BigInt]> = basis.iter().map(|&k| sys.rows[k].as_slice()).collect();
        let (r, det) = adjugate(&rows)?;
        let n = sys.n;
        let cols: Vec<Vec<BigInt>> = (0..n)
            .map(|p| r.iter().map(|row| row[p].clone()).collect())
            .collect();
        let mut v = Vertex {
            basis,
            cols,
            det,
            slack: Vec::new(),
        };
        let x_num = v.x_numerators(sys);
        v.slack = sys
            .rows
            .iter()
            .zip(&sys.rhs)
            .map(|(a, b)| b * &v.det - int_dot(a, &x_num))
            .collect();
        Some(v)
    }

    /// `det * x`.
    fn x_numerators(&self, sys: &System) -> Vec<BigInt> {
        let mut x = vec![BigInt::zero(); sys.n];
        for (p, col) in self.cols.iter().enumerate() {
            let b = &sys.rhs[self.basis[p]];
            if b.is_zero() {
                continue;
            }
            for (xi, ci) in x.iter_mut().zip(col) {
                *xi += b * ci;
            }
        }
        x
    }

    /// The vertex.
    pub fn x(&self, sys: &System) -> Vec<Q> {
        let det = Q::from_bigint(self.det.clone());
        self.x_numerators(sys)
            .into_iter()
            .map(|v| Q::from_bigint(v) / &det)
            .collect()
    }

    /// The multipliers of the basis rows that combine to `c`.
    fn duals(&self, c: &[BigInt]) -> Vec<(usize, Q)> {
        let det = Q::from_bigint(self.det.clone());
        self.cols
            .iter()
            .zip(&self.basis)
            .map(|(col, &k)| (k, Q::from_bigint(int_dot(c, col)) / &det))
            .collect()
    }

    fn is_feasible(&self) -> bool {
        !self.slack.iter().any(Signed::is_negative)
    }
}

/// Walks from the feasible vertex `v` to an optimum or an unbounded edge; stops early when
/// the slack of `stop_row` reaches zero.
fn walk(sys: &System, c: &[BigInt], mut v: Vertex, stop_row: Option<usize>) -> Walk {
    let m = sys.rows.len();
    let mut in_basis = vec![false; m];
    for &k in &v.basis {
        in_basis[k] = true;
    }
    let mut g = vec![BigInt::zero(); m];
    let mut degenerate_run = 0usize;
    loop {
        if stop_row.is_some_and(|s| v.slack[s].is_zero()) {
            return Walk::Stopped(v);
        }
        // Pricing: the basis row whose dual is negative leaves.
        let z: Vec<BigInt> = v.cols.iter().map(|col| int_dot(c, col)).collect();
        let bland = degenerate_run >= BLAND_AFTER;
        let mut leave: Option<usize> = None;
        for p in 0..z.len() {
            if !z[p].is_negative() {
                continue;
            }
            leave = Some(match leave {
                None => p,
                Some(q) => {
                    let better = if bland {
                        v.basis[p] < v.basis[q]
                    } else {
                        z[p] < z[q] || (z[p] == z[q] && v.basis[p] < v.basis[q])
                    };
                    if better {
                        p
                    } else {
                        q
                    }
                }
            });
        }
        let Some(p) = leave else {
            return Walk::Optimal(v);
        };
        // Direction d = -cols[p]: row basis[p] loosens, the other basis rows stay tight.
        let mut enter: Option<usize> = None;
        for k in 0..m {
            if in_basis[k] {
                continue;
            }
            let gk = -int_dot(&sys.rows[k], &v.cols[p]);
            let positive = gk.is_positive();
            g[k] = gk;
            if !positive {
                continue;
            }
            enter = Some(match enter {
                None => k,
                Some(r) => {
                    if &v.slack[k] * &g[r] < &v.slack[r] * &g[k] {
                        k
                    } else {
                        r
                    }
                }
            });
        }
        let Some(r) = enter else {
            let ray = v.cols[p].iter().map(|x| -x).collect();
            return Walk::Unbounded(v, ray);
        };
        pivot(sys, &mut v, &mut g, &in_basis, p, r);
        let leaving = v.basis[p];
        in_basis[leaving] = false;
        in_basis[r] = true;
        degenerate_run = if v.slack[leaving].is_zero() {
            degenerate_run + 1
        } else {
            0
        };
        v.basis[p] = r;
    }
}

/// Replaces basis position `p` by row `r`, given `g[k] = -a_k . cols[p]` for non-basic `k`.
fn pivot(sys: &System, v: &mut Vertex, g: &mut [BigInt], in_basis: &[bool], p: usize, r: usize) {
    let leaving = v.basis[p];
    g[leaving] = -v.det.clone();
    let gr = g[r].clone();
    let sr = v.slack[r].clone();
    for k in 0..v.slack.len() {
        if k == r || (in_basis[k] && k != leaving) {
            continue;
        }
        let mut s = &v.slack[k] * &gr;
        if !sr.is_zero() && !g[k].is_zero() {
            s -= &sr * &g[k];
        }
        v.slack[k] = s / &v.det;
    }
    v.slack[r] = BigInt::zero();
    let w: Vec<BigInt> = v
        .cols
        .iter()
        .map(|col| int_dot(&sys.rows[r], col))
        .collect();
    let col_p = v.cols[p].clone();
    for (j, col) in v.cols.iter_mut().enumerate() {
        if j == p {
            continue;
        }
        for (x, y) in col.iter_mut().zip(&col_p) {
            let mut s = &gr * &*x;
            if !w[j].is_zero() && !y.is_zero() {
                s += &w[j] * y;
            }
            *x = s / &v.det;
        }
    }
    for x in v.cols[p].iter_mut() {
        *x = -&*x;
    }
    v.det = gr;
}

/// A starting basis: the independent rows of `preferred` first, completed greedily.
/// `None` when the rows do not have rank `n`.
fn initial_basis(sys: &System, preferred: &[usize]) -> Option<Vec<usize>> {
    let rows: Vec<&[BigInt]> = sys.rows.iter().map(Vec::as_slice).collect();
    let (chosen, _) = independent_rows(&rows, preferred, sys.n);
    (chosen.len() == sys.n).then_some(chosen)
}

/// Phase 1: a feasible vertex, or Farkas multipliers proving there is none.
fn find_vertex(sys: &System, start: Vertex) -> Result<Vertex, Vec<(usize, Q)>> {
    if start.is_feasible() {
        return Ok(start);
    }
    let n = sys.n;
    let violated: Vec<bool> = start.slack.iter().map(Signed::is_negative).collect();
    let mut most = 0;
    for k in 0..violated.len() {
        if start.slack[k] < start.slack[most] {
            most = k;
        }
    }
    // Row 0: -t <= 0; row k + 1: a_k . x - [k violated] t <= b_k.
    let mut t_row = vec![BigInt::zero(); n + 1];
    t_row[n] = BigInt::from(-1);
    let mut rows = vec![t_row];
    let mut rhs = vec![BigInt::zero()];
    for (k, a) in sys.rows.iter().enumerate() {
        let mut row = a.clone();
        row.push(if violated[k] {
            BigInt::from(-1)
        } else {
            BigInt::zero()
        });
        rows.push(row);
        rhs.push(sys.rhs[k].clone());
    }
    let aux = System {
        n: n + 1,
        rows,
        rhs,
    };
    let mut objective = vec![BigInt::zero(); n + 1];
    objective[n] = BigInt::from(-1);
    let mut basis: Vec<usize> = start.basis.iter().map(|k| k + 1).collect();
    basis.push(most + 1);
    let Some(v1) = Vertex::new(&aux, basis) else {
        return Err(Vec::new());
    };
    debug_assert!(v1.is_feasible());
    let end = match walk(&aux, &objective, v1, Some(0)) {
        Walk::Stopped(v) | Walk::Optimal(v) => v,
        // The objective -t is bounded by the row -t <= 0.
        Walk::Unbounded(..) => return Err(Vec::new()),
    };
    if !end.slack[0].is_zero() {
        let multipliers = end
            .duals(&objective)
            .into_iter()
            .filter(|(k, _)| *k > 0)
            .map(|(k, y)| (k - 1, y))
            .collect();
        return Err(multipliers);
    }
    let tight: Vec<usize> = end
        .basis
        .iter()
        .filter(|&&k| k > 0)
        .map(|k| k - 1)
        .collect();
    let chosen = if tight.len() == n {
        tight
    } else {
        let rows: Vec<&[BigInt]> = tight.iter().map(|&k| sys.rows[k].as_slice()).collect();
        let (picked, _) = independent_rows(&rows, &[], n);
        picked.into_iter().map(|i| tight[i]).collect()
    };
    let vertex = Vertex::new(sys, chosen).ok_or_else(Vec::new)?;
    debug_assert!(vertex.is_feasible());
    Ok(vertex)
}

/// Maximises `c . x` over the system, whose rows must have rank `n`, starting from the rows
/// of `preferred` where they form (part of) a basis.
pub(crate) fn maximize(sys: &System, c: &[BigInt], preferred: &[usize]) -> CoreOutcome {
    let Some(basis) = initial_basis(sys, preferred) else {
        return CoreOutcome::Infeasible {
            multipliers: Vec::new(),
        };
    };
    let Some(start) = Vertex::new(sys, basis) else {
        return CoreOutcome::Infeasible {
            multipliers: Vec::new(),
        };
    };
    let vertex = match find_vertex(sys, start) {
        Ok(v) => v,
        Err(multipliers) => return CoreOutcome::Infeasible { multipliers },
    };
    match walk(sys, c, vertex, None) {
        Walk::Optimal(v) | Walk::Stopped(v) => CoreOutcome::Optimal {
            x: v.x(sys),
            duals: v.duals(c),
        },
        Walk::Unbounded(v, ray) => CoreOutcome::Unbounded { x: v.x(sys), ray },
    }
}
