//! Contour-tracking projection (paper sections 3.2.2 and 4.1.2), exact, with no
//! general-position assumption.
//!
//! Eliminating the variables `E` (k of them) from a bounded polytope `P = { x : A x <= b }` in
//! `Q^d`, the projection `Q` onto the kept coordinates `F` is computed by walking the vertices of
//! `P` on its apparent contour:
//!
//! 1. **Start.** An exact LP maximises a kept coordinate over `P`; the optimal point is moved
//!    inside the optimal face to a vertex (purification: step along the null space of the tight
//!    rows until a new row becomes tight). That vertex lies on a face of `P` projecting into a
//!    facet of `Q`, i.e. on the contour. (When `d - k = 1` both ends are seeded.)
//! 2. **Support planes at a vertex `v`.** With `T` the rows tight at `v` (a bit word), the
//!    vertical normals at `v` form the cone `V = { sum_{i in T} l_i a_i : l >= 0, sum l_i a_iE = 0 }`,
//!    which is the normal cone of `Q` at the projection of `v`. Its extreme rays are images of
//!    *positive circuits*: row sets `S` of `T` of size at most `k + 1` whose `E`-parts have a
//!    one-dimensional null space spanned by a vector with every entry of the same non-zero
//!    sign (for `|S| = k + 1` this is the paper's Gaussian elimination of a (k+1)-tuple with
//!    positive multipliers; smaller circuits, which general position would exclude, cover
//!    parallel or coplanar `E`-parts; a vertical row is a circuit of size one). Each circuit
//!    gives a valid vertical inequality `c . x_F <= beta`, tight at `v`; circuits are memoised
//!    by their bit word, so each subset is eliminated once ("combinations checked").
//! 3. **Edges at `v`.** Degenerate vertices (many more than `d` tight rows, as in the grasp
//!    polytopes) are handled by exact incidence reasoning, not perturbation: the edges of `P` at
//!    `v` are the extreme rays of the tangent cone `{ y : a_i . y <= 0, i in T }`, computed
//!    exactly by double description on the tight rows only (fraction-free integer arithmetic,
//!    combinatorial adjacency test). A ray is a contour edge iff the support of some circuit at
//!    `v` lies in the ray's zero set (then `c . y = 0` for that support plane); the other end is
//!    found by an exact ratio test, its tight rows come out of the same test, and vertices are
//!    keyed by their tight-row bit word.
//! 4. **Rejection of redundant vertical planes** (paper 4.1.2, made exact and complete): each
//!    support plane collects the projections of the visited vertices on it; it is a facet of
//!    `Q` iff they span `d - k - 1` affine dimensions. This is sound (the plane is valid and the
//!    points are in `Q`) and complete: every vertex of every face `P n pi^{-1}(G)`, `G` a facet,
//!    is visited (that face's graph is connected, adjacent facets share vertices) and `G`'s
//!    normal is an extreme ray of `V` at each of them, hence found from a circuit. No LP is
//!    needed for redundancy.
//!
//! Unbounded inputs are reported (`ContourError::Unbounded`) when the LP or a contour edge is
//! unbounded (a bounded optimum with an unbounded `P` always shows an unbounded edge on the
//! contour); a projection of dimension below `d - k` is reported as
//! `ContourError::LowerDimensional` (detected exactly: the visited projected vertices span
//! every vertex of `Q`). All arithmetic is exact (primitive integer rows, Bareiss elimination).

mod bits;
mod cone;
mod int;
mod start;

use super::{empty_polytope, Projection, ProjectionError, ProjectionStats};
use crate::num::Q;
use crate::polytope::canonical::canonical_form;
use crate::polytope::{HPolytope, Inequality};
use bits::Bits;
use int::{
    dot, integer_row, make_primitive, null_vector_of_corank_one, small_null_vector_of_corank_one,
    Span,
};
use num_bigint::BigInt;
use num_traits::{Signed, Zero};
use std::collections::{BTreeMap, HashMap, HashSet};
use std::fmt;
use std::time::Instant;

/// Counters of one contour-tracking run (the columns of the paper's Table 2).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ContourStats {
    /// Rows of the input (equalities count twice).
    pub rows_in: usize,
    /// Distinct row subsets eliminated while looking for support planes.
    pub combinations_checked: usize,
    /// Vertices of P visited on the contour.
    pub vertices_found: usize,
    /// Edges of P on the contour that were followed.
    pub edges_found: usize,
    /// Distinct support planes found, before rejection of the redundant ones.
    pub output_size: usize,
    /// Facets of the projection.
    pub final_size: usize,
    /// Wall-clock time of the projection.
    pub seconds: f64,
}

/// The projection and its counters.
#[derive(Clone, Debug)]
pub struct ContourProjection {
    /// The projection, over the kept coordinates in increasing order.
    pub polytope: HPolytope,
    pub stats: ContourStats,
}

/// Why contour tracking gave no projection.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ContourError {
    /// An index to eliminate is not a coordinate, or is repeated.
    BadEliminate { index: usize, dim: usize },
    /// Row `row` (inequalities first, then equalities) has the wrong length.
    RowLength { row: usize, len: usize, dim: usize },
    /// The polytope is empty, so is its projection.
    Empty,
    /// The polytope is unbounded (or has a line); contour tracking needs vertices.
    Unbounded,
    /// The projection has dimension `dim`, below the number of kept coordinates.
    LowerDimensional { dim: usize, kept: usize },
    /// The exact LP solver failed.
    Lp(String),
    /// An internal invariant failed (a bug): never a silently wrong answer.
    Internal(&'static str),
}

impl fmt::Display for ContourError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ContourError::BadEliminate { index, dim } => write!(
                f,
                "cannot eliminate variable {index}: not a coordinate of dimension {dim}, or repeated"
            ),
            ContourError::RowLength { row, len, dim } => {
                write!(f, "row {row} has {len} coefficients, expected {dim}")
            }
            ContourError::Empty => write!(f, "the polytope is empty"),
            ContourError::Unbounded => write!(
                f,
                "the polytope is unbounded; contour tracking needs a bounded polytope"
            ),
            ContourError::LowerDimensional { dim, kept } => write!(
                f,
                "the projection has dimension {dim}, below the {kept} kept coordinates"
            ),
            ContourError::Lp(message) => write!(f, "exact LP failed: {message}"),
            ContourError::Internal(what) => write!(f, "internal error in contour tracking: {what}"),
        }
    }
}

impl std::error::Error for ContourError {}

/// The input as primitive integer rows `a . x <= b`.
struct System {
    d: usize,
    rows: Vec<Vec<BigInt>>,
    rhs: Vec<BigInt>,
    eliminate: Vec<usize>,
    keep: Vec<usize>,
    /// Rows whose eliminated coefficients are all zero.
    vertical: Bits,
    /// The eliminated coefficients of every row as machine integers, when they all fit.
    small_eliminated: Option<Vec<Vec<i128>>>,
}

impl System {
    fn new(p: &HPolytope, eliminate: &[usize]) -> Result<System, ContourError> {
        let d = p.dim;
        let mut elim = Vec::with_capacity(eliminate.len());
        for &index in eliminate {
            if index >= d || elim.contains(&index) {
                return Err(ContourError::BadEliminate { index, dim: d });
            }
            elim.push(index);
        }
        elim.sort_unstable();
        let keep: Vec<usize> = (0..d).filter(|i| !elim.contains(i)).collect();
        let mut rows = Vec::new();
        let mut rhs = Vec::new();
        let equalities = p.equalities.iter().flat_map(|e| {
            let negated = Inequality {
                coeffs: e.coeffs.iter().map(|q| -q.clone()).collect(),
                rhs: -e.rhs.clone(),
            };
            [e.clone(), negated]
        });
        let all: Vec<Inequality> = p.inequalities.iter().cloned().chain(equalities).collect();
        for (row, inequality) in all.iter().enumerate() {
            let len = inequality.coeffs.len();
            if len != d {
                let row = if row < p.inequalities.len() {
                    row
                } else {
                    p.inequalities.len() + (row - p.inequalities.len()) / 2
                };
                return Err(ContourError::RowLength { row, len, dim: d });
            }
            let (a, b) = integer_row(&inequality.coeffs, &inequality.rhs);
            if a.iter().all(Zero::is_zero) {
                if b.is_negative() {
                    return Err(ContourError::Empty);
                }
                continue;
            }
            rows.push(a);
            rhs.push(b);
        }
        let n = rows.len();
        let mut vertical = Bits::empty(n);
        for (i, a) in rows.iter().enumerate() {
            if elim.iter().all(|&e| a[e].is_zero()) {
                vertical.insert(i);
            }
        }
        let small_eliminated = rows
            .iter()
            .map(|a| {
                elim.iter()
                    .map(|&e| i128::try_from(&a[e]).ok())
                    .collect::<Option<Vec<i128>>>()
            })
            .collect::<Option<Vec<Vec<i128>>>>();
        Ok(System {
            d,
            rows,
            rhs,
            eliminate: elim,
            keep,
            vertical,
            small_eliminated,
        })
    }

    fn n(&self) -> usize {
        self.rows.len()
    }

    /// `b_i * den - a_i . x` for every row: the slacks of the vertex `x / den`, scaled by `den`.
    fn slacks(&self, v: &Vertex) -> Vec<BigInt> {
        self.rows
            .iter()
            .zip(&self.rhs)
            .map(|(a, b)| b * &v.den - dot(a, &v.x))
            .collect()
    }
}

/// A vertex `x / den` of P (`den > 0`, the whole vector primitive) with its tight rows and,
/// when it was reached along a ray of a simplicial cone, that cone pivoted (a starting cone
/// for the tangent cone here, saving an inversion).
#[derive(Clone, Debug)]
struct Vertex {
    x: Vec<BigInt>,
    den: BigInt,
    tight: Bits,
    seed: Option<cone::Seed>,
}

/// A vertical half-space `coeffs . x_F <= rhs` (primitive) and the visited vertices on it.
struct Plane {
    coeffs: Vec<BigInt>,
    rhs: BigInt,
    vertices: Vec<u32>,
}

/// The memo key of a row subset: up to eight row indices packed in 16 bits each, or the list.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
enum SubsetKey {
    Packed(u128),
    Wide(Vec<usize>),
}

impl SubsetKey {
    fn of(rows: &[usize]) -> SubsetKey {
        if rows.len() <= 8 && rows.iter().all(|&i| i < 0xffff) {
            SubsetKey::Packed(
                rows.iter()
                    .fold(0u128, |key, &i| (key << 16) | (i as u128 + 1)),
            )
        } else {
            SubsetKey::Wide(rows.to_vec())
        }
    }
}

/// The state of one traversal.
struct Tracker<'a> {
    sys: &'a System,
    /// Row subset -> the support plane it gives (None: not a positive circuit).
    circuits: HashMap<SubsetKey, Option<usize>>,
    planes: Vec<Plane>,
    plane_index: HashMap<Vec<BigInt>, usize>,
    seen: HashSet<Bits>,
    stack: Vec<Vertex>,
    /// The homogenised projection `(x_F, den)` of every visited vertex.
    projected: Vec<Vec<BigInt>>,
    directed_edges: usize,
    vertices: usize,
}

impl<'a> Tracker<'a> {
    fn new(sys: &'a System) -> Tracker<'a> {
        Tracker {
            sys,
            circuits: HashMap::new(),
            planes: Vec::new(),
            plane_index: HashMap::new(),
            seen: HashSet::new(),
            stack: Vec::new(),
            projected: Vec::new(),
            directed_edges: 0,
            vertices: 0,
        }
    }

    fn push(&mut self, v: Vertex) {
        if self.seen.insert(v.tight.clone()) {
            self.stack.push(v);
        }
    }

    fn run(&mut self) -> Result<(), ContourError> {
        while let Some(v) = self.stack.pop() {
            self.visit(v)?;
        }
        Ok(())
    }

    /// The homogenised projection `(x_F, den)` of a vertex.
    fn projection(&self, v: &Vertex) -> Vec<BigInt> {
        let mut p: Vec<BigInt> = self.sys.keep.iter().map(|&i| v.x[i].clone()).collect();
        p.push(v.den.clone());
        p
    }

    fn visit(&mut self, mut v: Vertex) -> Result<(), ContourError> {
        self.vertices += 1;
        let id = u32::try_from(self.projected.len())
            .map_err(|_| ContourError::Internal("too many vertices"))?;
        self.projected.push(self.projection(&v));
        let supports = self.support_planes(&v.tight);
        let mut plane_ids: Vec<usize> = supports.iter().map(|(_, id)| *id).collect();
        plane_ids.sort_unstable();
        plane_ids.dedup();
        for plane in plane_ids {
            self.planes[plane].vertices.push(id);
        }
        if supports.is_empty() {
            return Ok(());
        }
        let (seed, rays) =
            cone::tangent_rays(&self.sys.rows, &v.tight, self.sys.n(), v.seed.take())
                .ok_or(ContourError::Internal("a visited point is not a vertex"))?;
        let slacks = self.sys.slacks(&v);
        for ray in rays {
            if supports.iter().any(|(s, _)| s.is_subset(&ray.zero)) {
                self.directed_edges += 1;
                let (tight, entering, alpha) = self.shoot(&v, &slacks, &ray)?;
                // Most edges lead to a vertex already visited: its coordinates (and their
                // gcd) are only computed for a new one.
                if self.seen.contains(&tight) {
                    continue;
                }
                let mut w = edge_end(&v, &slacks[entering], &alpha, &ray, tight)?;
                if let Some(leaving) = ray.origin {
                    w.seed = Some(cone::pivot(
                        &self.sys.rows,
                        &seed,
                        leaving,
                        entering,
                        &alpha,
                    ));
                }
                self.push(w);
            }
        }
        Ok(())
    }

    /// The positive circuits among the tight rows, with their support planes.
    fn support_planes(&mut self, tight: &Bits) -> Vec<(Bits, usize)> {
        let n = self.sys.n();
        let mut found = Vec::new();
        let mut non_vertical = Vec::new();
        for i in tight.iter() {
            if self.sys.vertical.contains(i) {
                if let Some(id) = self.circuit(&[i]) {
                    found.push((Bits::from_indices(n, &[i]), id));
                }
            } else {
                non_vertical.push(i);
            }
        }
        let k = self.sys.eliminate.len();
        let max = (k + 1).min(non_vertical.len());
        let mut chosen = Vec::with_capacity(max);
        for size in 2..=max {
            self.subsets(&non_vertical, size, 0, &mut chosen, &mut found);
        }
        found
    }

    fn subsets(
        &mut self,
        from: &[usize],
        size: usize,
        start: usize,
        chosen: &mut Vec<usize>,
        found: &mut Vec<(Bits, usize)>,
    ) {
        if chosen.len() == size {
            if let Some(id) = self.circuit(chosen) {
                found.push((Bits::from_indices(self.sys.n(), chosen), id));
            }
            return;
        }
        let needed = size - chosen.len();
        for j in start..=from.len().saturating_sub(needed) {
            chosen.push(from[j]);
            self.subsets(from, size, j + 1, chosen, found);
            chosen.pop();
        }
    }

    /// The support plane of the row set, when it is a positive circuit (memoised).
    fn circuit(&mut self, rows: &[usize]) -> Option<usize> {
        let key = SubsetKey::of(rows);
        if let Some(&known) = self.circuits.get(&key) {
            return known;
        }
        let result = positive_circuit_plane(self.sys, rows).map(|(coeffs, rhs)| {
            let mut key = coeffs.clone();
            key.push(rhs.clone());
            let next = self.planes.len();
            let id = *self.plane_index.entry(key).or_insert(next);
            if id == next {
                self.planes.push(Plane {
                    coeffs,
                    rhs,
                    vertices: Vec::new(),
                });
            }
            id
        });
        self.circuits.insert(key, result);
        result
    }

    /// Follows the edge from `v` along `ray`: the rows tight at its other end, the first
    /// blocking row and its rate `a . ray`.
    fn shoot(
        &self,
        v: &Vertex,
        slacks: &[BigInt],
        ray: &cone::Ray,
    ) -> Result<(Bits, usize, BigInt), ContourError> {
        let sys = self.sys;
        let mut best: Option<(usize, BigInt)> = None;
        let mut rates: Vec<(usize, BigInt)> = Vec::new();
        for i in 0..sys.n() {
            if v.tight.contains(i) {
                continue;
            }
            let rate = dot(&sys.rows[i], &ray.direction);
            if !rate.is_positive() {
                continue;
            }
            // Ratio slack_i / rate_i; keep the smallest.
            let better = match &best {
                None => true,
                Some((j, rate_j)) => &slacks[i] * rate_j < &slacks[*j] * &rate,
            };
            if better {
                best = Some((i, rate.clone()));
            }
            rates.push((i, rate));
        }
        let (j, rate_j) = best.ok_or(ContourError::Unbounded)?;
        let slack_j = &slacks[j];
        let mut tight = ray.zero.clone();
        for (i, rate) in &rates {
            if &slacks[*i] * &rate_j == slack_j * rate {
                tight.insert(*i);
            }
        }
        Ok((tight, j, rate_j))
    }
}

/// The vertex `v + (slack / rate) ray` at the other end of an edge, with its tight rows.
fn edge_end(
    v: &Vertex,
    slack: &BigInt,
    rate: &BigInt,
    ray: &cone::Ray,
    tight: Bits,
) -> Result<Vertex, ContourError> {
    let mut x: Vec<BigInt> =
        v.x.iter()
            .zip(&ray.direction)
            .map(|(xi, ri)| xi * rate + slack * ri)
            .collect();
    x.push(&v.den * rate);
    make_primitive(&mut x);
    let den = x.pop().ok_or(ContourError::Internal("empty vertex"))?;
    Ok(Vertex {
        x,
        den,
        tight,
        seed: None,
    })
}

/// The primitive null vector of the eliminated parts of `rows` when their null space is a
/// line; machine integers first, `BigInt` when they might overflow.
fn circuit_multipliers(sys: &System, rows: &[usize]) -> Option<Vec<BigInt>> {
    let k = sys.eliminate.len();
    if let Some(small) = &sys.small_eliminated {
        let matrix: Vec<Vec<i128>> = (0..k)
            .map(|e| rows.iter().map(|&i| small[i][e]).collect())
            .collect();
        if let Some(answer) = small_null_vector_of_corank_one(matrix, rows.len()) {
            return answer.map(|v| v.into_iter().map(BigInt::from).collect());
        }
    }
    let matrix: Vec<Vec<BigInt>> = sys
        .eliminate
        .iter()
        .map(|&e| rows.iter().map(|&i| sys.rows[i][e].clone()).collect())
        .collect();
    null_vector_of_corank_one(matrix, rows.len())
}

/// The rank of the homogenised points `ids`, computed up to `cap`.
fn rank_of(projected: &[Vec<BigInt>], ids: &[u32], cap: usize) -> usize {
    let mut span = Span::new();
    for &id in ids {
        if span.rank() >= cap {
            break;
        }
        span.add(projected[id as usize].clone());
    }
    span.rank()
}

/// When the rows form a positive circuit on the eliminated coordinates, the vertical
/// inequality `(coeffs over the kept coordinates, rhs)` (primitive) of their positive
/// combination; `None` otherwise, and for the trivial inequality `0 <= rhs`.
fn positive_circuit_plane(sys: &System, rows: &[usize]) -> Option<(Vec<BigInt>, BigInt)> {
    let lambda: Vec<BigInt> = if rows.len() == 1 {
        vec![BigInt::from(1)]
    } else {
        let mut lambda = circuit_multipliers(sys, rows)?;
        if lambda.iter().any(Zero::is_zero) {
            return None;
        }
        let positive = lambda[0].is_positive();
        if lambda.iter().any(|l| l.is_positive() != positive) {
            return None;
        }
        if !positive {
            for l in lambda.iter_mut() {
                *l = -l.clone();
            }
        }
        lambda
    };
    let mut combined = vec![BigInt::zero(); sys.d];
    let mut rhs = BigInt::zero();
    for (l, &i) in lambda.iter().zip(rows) {
        for (c, a) in combined.iter_mut().zip(&sys.rows[i]) {
            *c += l * a;
        }
        rhs += l * &sys.rhs[i];
    }
    if sys.eliminate.iter().any(|&e| !combined[e].is_zero()) {
        return None;
    }
    let mut plane: Vec<BigInt> = sys.keep.iter().map(|&i| combined[i].clone()).collect();
    if plane.iter().all(Zero::is_zero) {
        return None;
    }
    plane.push(rhs);
    make_primitive(&mut plane);
    let rhs = plane.pop()?;
    Some((plane, rhs))
}

/// Projects `p` onto the coordinates not in `eliminate` by contour tracking.
///
/// The result lives in the kept coordinates, in increasing order, and has exactly one
/// inequality per facet (primitive integer coefficients, sorted). `p` must be bounded and its
/// projection full-dimensional; otherwise a typed error says which.
pub fn contour_project(
    p: &HPolytope,
    eliminate: &[usize],
) -> Result<ContourProjection, ContourError> {
    let clock = Instant::now();
    let sys = System::new(p, eliminate)?;
    let kept = sys.keep.len();
    let mut stats = ContourStats {
        rows_in: p.inequalities.len() + 2 * p.equalities.len(),
        ..ContourStats::default()
    };
    let mut polytope = HPolytope::new(kept);
    if kept == 0 {
        start::feasible(&sys)?;
        stats.seconds = clock.elapsed().as_secs_f64();
        return Ok(ContourProjection { polytope, stats });
    }
    let mut tracker = Tracker::new(&sys);
    let mut objective = vec![BigInt::zero(); sys.d];
    objective[sys.keep[0]] = BigInt::from(1);
    tracker.push(start::vertex(&sys, &objective)?);
    if kept == 1 {
        objective[sys.keep[0]] = BigInt::from(-1);
        tracker.push(start::vertex(&sys, &objective)?);
    }
    tracker.run()?;
    let every: Vec<u32> = (0..tracker.projected.len() as u32).collect();
    let rank = rank_of(&tracker.projected, &every, kept + 1);
    if rank <= kept {
        return Err(ContourError::LowerDimensional {
            dim: rank.saturating_sub(1),
            kept,
        });
    }
    // A plane is a facet iff its vertices span kept - 1 affine dimensions; planes with the
    // same vertex set share the answer.
    let mut ranks: HashMap<&[u32], usize> = HashMap::new();
    let mut facets: BTreeMap<(Vec<BigInt>, BigInt), ()> = BTreeMap::new();
    for plane in &tracker.planes {
        let rank = *ranks
            .entry(&plane.vertices)
            .or_insert_with(|| rank_of(&tracker.projected, &plane.vertices, kept));
        if rank == kept {
            facets.insert((plane.coeffs.clone(), plane.rhs.clone()), ());
        }
    }
    for (coeffs, rhs) in facets.into_keys() {
        polytope.inequalities.push(Inequality {
            coeffs: coeffs.into_iter().map(Q::from_bigint).collect(),
            rhs: Q::from_bigint(rhs),
        });
    }
    stats.combinations_checked = tracker.circuits.len();
    stats.vertices_found = tracker.vertices;
    stats.edges_found = tracker.directed_edges / 2;
    stats.output_size = tracker.planes.len();
    stats.final_size = polytope.inequalities.len();
    stats.seconds = clock.elapsed().as_secs_f64();
    Ok(ContourProjection { polytope, stats })
}

/// [`contour_project`] behind the common projection API: the result in canonical form, an
/// empty input as the empty polytope `0 <= -1`, the counters as [`ProjectionStats`]
/// (`tuples_checked` = row subsets eliminated, `candidates` = distinct support planes).
/// Unbounded inputs and lower-dimensional projections are [`ProjectionError::Contour`].
pub fn project_contour(p: &HPolytope, eliminate: &[usize]) -> Result<Projection, ProjectionError> {
    let kept = p.dim.saturating_sub(eliminate.len());
    match contour_project(p, eliminate) {
        Ok(ContourProjection { polytope, stats }) => Ok(Projection {
            polytope: canonical_form(&polytope),
            stats: ProjectionStats {
                rows_in: p.inequalities.len(),
                tuples_checked: stats.combinations_checked,
                candidates: stats.output_size,
                final_facets: stats.final_size,
                seconds: stats.seconds,
                vertices_found: stats.vertices_found,
                edges_found: stats.edges_found,
                ..ProjectionStats::default()
            },
        }),
        Err(ContourError::Empty) => Ok(Projection {
            polytope: empty_polytope(kept),
            stats: ProjectionStats {
                rows_in: p.inequalities.len(),
                ..ProjectionStats::default()
            },
        }),
        Err(e) => Err(ProjectionError::Contour(e)),
    }
}
