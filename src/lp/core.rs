//! The exact core: maximise `c . x` over `{ x : a_k . x <= b_k for all k }` with integer
//! data and free `x` in Q^n, by a primal simplex that walks from vertex to vertex.
//!
//! A basis is a set of `n` linearly independent rows, tight at the current point. Besides
//! the `m` real rows it may hold *virtual* rows `x_j = 0` (index `m + j`), which stand for
//! free directions not yet fixed by a real row: the walk starts from the origin with all
//! virtual rows, and a virtual row may leave in either direction but never comes back. So
//! no separate "crash" or lineality handling is needed: a virtual row left in the basis at
//! the end has a zero dual (or its free direction is an unbounded ray).
//!
//! The state is fraction-free: `cols` (the columns of `R` with `A_B R = det I`, `det > 0`),
//! so the point is `x = R b_B / det`, the duals of the basis rows are `c^T R / det`, and the
//! slack of row `k` is `slack[k] / det` with `slack[k]` an integer. A pivot replaces one
//! basis row and updates `R`, `det` and all slacks by Bareiss-style exact divisions
//! (`O(n^2 + m n)` integer operations, the `m n` being the ratio test).
//!
//! Pricing is Dantzig's (largest dual violation) until `BLAND_AFTER` degenerate pivots in a
//! row, then Bland's smallest-index rule until the next non-degenerate pivot; ratio-test
//! ties always go to the smallest row index. This terminates: a non-degenerate pivot strictly
//! increases the objective, so no basis repeats across one; virtual rows leave at most `n`
//! times in all; and a run of Bland pivots among real rows cannot cycle (Bland's argument
//! holds with free variables that stay basic).
//!
//! Phase 1 adds one variable `t >= 0` to the rows violated at the starting point and
//! minimises it from the vertex made of the starting basis plus the most violated row; at
//! `t = 0` the basis without the row `-t <= 0` is a feasible basis of the original system.

use crate::linalg::integer::{
    adjugate, independent_rows, int_dot, to_small, to_wide, wide_bits, wide_dot,
};
use crate::num::Q;
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

/// Consecutive degenerate pivots after which pricing switches to Bland's rule.
const BLAND_AFTER: usize = 8;

/// `a_k . x <= b_k` for every row `k`, with integer coefficients, in `n` variables.
#[derive(Clone, Debug)]
pub(crate) struct System {
    pub n: usize,
    pub rows: Vec<Vec<BigInt>>,
    pub rhs: Vec<BigInt>,
    /// The rows as machine integers when every coefficient is below `2^31` (fast path).
    small: Option<Vec<Vec<i64>>>,
}

impl System {
    pub(crate) fn new(n: usize, rows: Vec<Vec<BigInt>>, rhs: Vec<BigInt>) -> System {
        let small = rows.iter().map(|r| to_small(r, 31)).collect();
        System {
            n,
            rows,
            rhs,
            small,
        }
    }

    /// `a_k . v` for every real row not in `skip`, by the machine-integer path when the
    /// numbers allow (`None` entries are skipped rows).
    fn dots(&self, v: &[BigInt], skip: &[bool]) -> Vec<Option<BigInt>> {
        let fast = self.small.as_ref().zip(to_wide(v, wide_bits(self.n)));
        (0..self.m())
            .map(|k| {
                if skip.get(k).copied().unwrap_or(false) {
                    return None;
                }
                Some(match &fast {
                    Some((rows, vs)) => BigInt::from(wide_dot(&rows[k], vs)),
                    None => int_dot(&self.rows[k], v),
                })
            })
            .collect()
    }

    fn m(&self) -> usize {
        self.rows.len()
    }

    /// The right-hand side of a real row; virtual rows are `x_j = 0`.
    fn row_rhs(&self, k: usize) -> BigInt {
        self.rhs.get(k).cloned().unwrap_or_default()
    }

    /// The coefficient vector of a real or virtual row.
    fn row_vec(&self, k: usize) -> Vec<BigInt> {
        match self.rows.get(k) {
            Some(a) => a.clone(),
            None => {
                let mut e = vec![BigInt::zero(); self.n];
                e[k - self.m()] = BigInt::one();
                e
            }
        }
    }
}

/// A basic point of the system with its fraction-free basis data.
#[derive(Clone, Debug)]
struct Vertex {
    /// Basis position -> row index (`>= m` for virtual rows).
    basis: Vec<usize>,
    /// `cols[p]` is column `p` of `R` with `A_B R = det I`.
    cols: Vec<Vec<BigInt>>,
    det: BigInt,
    /// `slack[k] / det = b_k - a_k . x` for the real rows.
    slack: Vec<BigInt>,
}

/// How the core's answer came out, in the system's own (integer) scaling.
#[derive(Clone, Debug)]
pub(crate) enum CoreOutcome {
    /// An optimum; `duals` are the multipliers of the real basis rows (all others zero).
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
    /// The basic point of `basis` (`n` independent rows), feasible or not.
    fn new(sys: &System, basis: Vec<usize>) -> Option<Vertex> {
        let rows: Vec<Vec<BigInt>> = basis.iter().map(|&k| sys.row_vec(k)).collect();
        let refs: Vec<&[BigInt]> = rows.iter().map(Vec::as_slice).collect();
        let (r, det) = adjugate(&refs)?;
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
            .dots(&x_num, &[])
            .into_iter()
            .zip(&sys.rhs)
            .map(|(ax, b)| b * &v.det - ax.unwrap_or_default())
            .collect();
        Some(v)
    }

    /// `det * x`.
    fn x_numerators(&self, sys: &System) -> Vec<BigInt> {
        let mut x = vec![BigInt::zero(); sys.n];
        for (p, col) in self.cols.iter().enumerate() {
            let b = sys.row_rhs(self.basis[p]);
            if b.is_zero() {
                continue;
            }
            for (xi, ci) in x.iter_mut().zip(col) {
                *xi += &b * ci;
            }
        }
        x
    }

    /// The point.
    fn x(&self, sys: &System) -> Vec<Q> {
        let det = Q::from_bigint(self.det.clone());
        self.x_numerators(sys)
            .into_iter()
            .map(|v| Q::from_bigint(v) / &det)
            .collect()
    }

    /// The multipliers of the real basis rows that combine to `c` (virtual rows, whose
    /// duals are zero at an optimum, are left out).
    fn duals(&self, sys: &System, c: &[BigInt]) -> Vec<(usize, Q)> {
        let det = Q::from_bigint(self.det.clone());
        self.cols
            .iter()
            .zip(&self.basis)
            .filter(|(_, &k)| k < sys.m())
            .map(|(col, &k)| (k, Q::from_bigint(int_dot(c, col)) / &det))
            .collect()
    }

    fn is_feasible(&self) -> bool {
        !self.slack.iter().any(Signed::is_negative)
    }
}

/// The basis position that leaves, by the pricing rule, or `None` at an optimum.
fn price(sys: &System, v: &Vertex, z: &[BigInt], bland: bool) -> Option<usize> {
    let m = sys.m();
    let mut best: Option<usize> = None;
    for p in 0..z.len() {
        let is_virtual = v.basis[p] >= m;
        let eligible = z[p].is_negative() || (is_virtual && z[p].is_positive());
        if !eligible {
            continue;
        }
        best = Some(match best {
            None => p,
            Some(q) => {
                // Virtual rows first: they leave once and for all.
                let (pv, qv) = (is_virtual, v.basis[q] >= m);
                let better = if pv != qv {
                    pv
                } else if bland {
                    v.basis[p] < v.basis[q]
                } else {
                    let (ap, aq) = (z[p].abs(), z[q].abs());
                    ap > aq || (ap == aq && v.basis[p] < v.basis[q])
                };
                if better {
                    p
                } else {
                    q
                }
            }
        });
    }
    best
}

/// Walks from the feasible basic point `v` to an optimum or an unbounded edge; stops early
/// when the slack of `stop_row` reaches zero.
fn walk(sys: &System, c: &[BigInt], mut v: Vertex, stop_row: Option<usize>) -> Walk {
    let m = sys.m();
    let mut in_basis = vec![false; m];
    for &k in &v.basis {
        if k < m {
            in_basis[k] = true;
        }
    }
    let mut g = vec![BigInt::zero(); m];
    let mut degenerate_run = 0usize;
    loop {
        if stop_row.is_some_and(|s| v.slack[s].is_zero()) {
            return Walk::Stopped(v);
        }
        let z: Vec<BigInt> = v.cols.iter().map(|col| int_dot(c, col)).collect();
        let Some(p) = price(sys, &v, &z, degenerate_run >= BLAND_AFTER) else {
            return Walk::Optimal(v);
        };
        if z[p].is_positive() {
            // A virtual row leaving upwards: the same as the row -x_j <= 0 leaving.
            for x in v.cols[p].iter_mut() {
                *x = -&*x;
            }
        }
        // Direction d = -cols[p]: row basis[p] loosens, the other basis rows stay tight.
        let mut enter: Option<usize> = None;
        for (k, dot) in sys.dots(&v.cols[p], &in_basis).into_iter().enumerate() {
            let Some(dot) = dot else {
                continue;
            };
            let gk = -dot;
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
        let leaving = v.basis[p];
        let step_is_zero = v.slack[r].is_zero();
        pivot(sys, &mut v, &mut g, &in_basis, p, r);
        if leaving < m {
            in_basis[leaving] = false;
        }
        in_basis[r] = true;
        degenerate_run = if step_is_zero { degenerate_run + 1 } else { 0 };
        v.basis[p] = r;
    }
}

/// Replaces basis position `p` by row `r`, given `g[k] = -a_k . cols[p]` for non-basic `k`.
fn pivot(sys: &System, v: &mut Vertex, g: &mut [BigInt], in_basis: &[bool], p: usize, r: usize) {
    let leaving = v.basis[p];
    if leaving < sys.m() {
        g[leaving] = -v.det.clone();
    }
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
        v.slack[k] = if v.det.is_one() { s } else { s / &v.det };
    }
    v.slack[r] = BigInt::zero();
    let w: Vec<BigInt> = v
        .cols
        .iter()
        .map(|col| int_dot(&sys.rows[r], col))
        .collect();
    let col_p = std::mem::take(&mut v.cols[p]);
    for (j, col) in v.cols.iter_mut().enumerate() {
        if j == p {
            continue;
        }
        for (x, y) in col.iter_mut().zip(&col_p) {
            let mut s = &gr * &*x;
            if !w[j].is_zero() && !y.is_zero() {
                s += &w[j] * y;
            }
            *x = if v.det.is_one() { s } else { s / &v.det };
        }
    }
    v.cols[p] = col_p.into_iter().map(|x| -x).collect();
    v.det = gr;
}

/// A starting basis: the independent rows of `preferred` first, completed by virtual rows.
fn initial_basis(sys: &System, preferred: &[usize]) -> Vec<usize> {
    let m = sys.m();
    let mut candidates: Vec<usize> = preferred.iter().copied().filter(|&k| k < m).collect();
    candidates.extend(m..m + sys.n);
    let rows: Vec<Vec<BigInt>> = candidates.iter().map(|&k| sys.row_vec(k)).collect();
    let refs: Vec<&[BigInt]> = rows.iter().map(Vec::as_slice).collect();
    let order: Vec<usize> = (0..candidates.len()).collect();
    let (chosen, _) = independent_rows(&refs, &order, sys.n);
    chosen.into_iter().map(|i| candidates[i]).collect()
}

/// Phase 1: a feasible basic point, or Farkas multipliers proving there is none.
fn find_feasible(sys: &System, start: Vertex) -> Result<Vertex, Vec<(usize, Q)>> {
    if start.is_feasible() {
        return Ok(start);
    }
    let (n, m) = (sys.n, sys.m());
    let violated: Vec<bool> = start.slack.iter().map(Signed::is_negative).collect();
    let mut most = 0;
    for k in 0..m {
        if start.slack[k] < start.slack[most] {
            most = k;
        }
    }
    // Row 0: -t <= 0; row k + 1: a_k . x - [k violated] t <= b_k; virtual rows m + 1 + j.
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
    let aux = System::new(n + 1, rows, rhs);
    let mut objective = vec![BigInt::zero(); n + 1];
    objective[n] = BigInt::from(-1);
    let mut basis: Vec<usize> = start.basis.iter().map(|k| k + 1).collect();
    basis.push(most + 1);
    let v1 = Vertex::new(&aux, basis).ok_or_else(Vec::new)?;
    let end = match walk(&aux, &objective, v1, Some(0)) {
        Walk::Stopped(v) | Walk::Optimal(v) => v,
        // The objective -t is bounded by the row -t <= 0.
        Walk::Unbounded(..) => return Err(Vec::new()),
    };
    if !end.slack[0].is_zero() {
        let multipliers = end
            .duals(&aux, &objective)
            .into_iter()
            .filter(|(k, _)| *k > 0)
            .map(|(k, y)| (k - 1, y))
            .collect();
        return Err(multipliers);
    }
    // Aux row k + 1 is row k, aux virtual m + 1 + j is virtual m + j (j < n).
    let rest: Vec<usize> = end
        .basis
        .iter()
        .filter(|&&k| k > 0)
        .map(|k| k - 1)
        .collect();
    let chosen = if rest.len() == n {
        rest
    } else {
        let rows: Vec<Vec<BigInt>> = rest.iter().map(|&k| sys.row_vec(k)).collect();
        let refs: Vec<&[BigInt]> = rows.iter().map(Vec::as_slice).collect();
        let (picked, _) = independent_rows(&refs, &[], n);
        picked.into_iter().map(|i| rest[i]).collect()
    };
    let vertex = Vertex::new(sys, chosen).ok_or_else(Vec::new)?;
    if vertex.is_feasible() {
        Ok(vertex)
    } else {
        Err(Vec::new())
    }
}

/// Maximises `c . x` over the system, starting from the rows of `preferred` where they
/// form (part of) a basis.
pub(crate) fn maximize(sys: &System, c: &[BigInt], preferred: &[usize]) -> CoreOutcome {
    let basis = initial_basis(sys, preferred);
    let Some(start) = Vertex::new(sys, basis) else {
        return CoreOutcome::Infeasible {
            multipliers: Vec::new(),
        };
    };
    let vertex = match find_feasible(sys, start) {
        Ok(v) => v,
        Err(multipliers) => return CoreOutcome::Infeasible { multipliers },
    };
    match walk(sys, c, vertex, None) {
        Walk::Optimal(v) | Walk::Stopped(v) => CoreOutcome::Optimal {
            x: v.x(sys),
            duals: v.duals(sys, c),
        },
        Walk::Unbounded(v, ray) => CoreOutcome::Unbounded { x: v.x(sys), ray },
    }
}
