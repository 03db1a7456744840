//! Projection of an H-polytope onto a coordinate subspace (elimination of chosen variables),
//! exactly, by Fourier-Motzkin, by the paper's (k+1)-tuple elimination, or by the paper's
//! contour tracking (bounded polytopes with full-dimensional projections; see [`contour`]).
//!
//! Both methods return the same thing: the minimal description of the projection in the
//! remaining variables (their order kept), in [`canonical_form`].
//!
//! Degenerate inputs are handled as follows, without any general-position assumption:
//! - *Equalities* (cdd linearity rows, and the implicit equalities that redundancy removal
//!   finds) that involve an eliminated variable are used first to substitute that variable
//!   out of every other row (Gaussian elimination is exact for equalities); equalities that
//!   involve no eliminated variable pass through to the projection.
//! - *Lower-dimensional projections*: the final redundancy removal runs in the projected
//!   space and reports the implicit equalities of the projection, which become its
//!   equalities (cdd linearity rows); canonical form makes the description unique.
//! - *Empty input*: the projection is empty and is returned as the single row `0 <= -1`.
//! - *Unbounded input*: nothing assumes boundedness (the projection cone theorem behind
//!   both methods holds for every polyhedron), so the projection is still exact.

pub mod contour;
pub mod fourier_motzkin;
pub mod lifted_facets;
pub mod tuple_elimination;

use super::canonical::canonical_form;
use super::hrep::{HPolytope, Inequality};
use super::redundancy::{remove_redundancy_hinted, RedundancyError, RedundancyOutcome};
use crate::lp::{maximize_inequalities, LpOutcome};
use crate::num::Q;
use std::fmt;

/// How to project.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Method {
    /// One variable at a time (smallest `#pos x #neg` first), exact redundancy removal
    /// after each step.
    FourierMotzkin,
    /// The paper's section 3.2.1: all variables at once from `(k+1)`-tuples of rows with a
    /// positive dependency of their eliminated coefficients, then redundancy removal.
    Tuple,
    /// The paper's section 3.2.2: walk the vertices of the apparent contour, collecting
    /// support planes (bounded polytopes only; see [`contour`]).
    Contour,
}

impl Method {
    /// Every method, in the order the CLI lists them.
    pub const ALL: &'static [Method] = &[Method::FourierMotzkin, Method::Tuple, Method::Contour];

    /// The short name the CLI uses (`fm`, `tuple`, `contour`).
    pub fn name(self) -> &'static str {
        match self {
            Method::FourierMotzkin => "fm",
            Method::Tuple => "tuple",
            Method::Contour => "contour",
        }
    }
}

/// Counters of one projection (what the paper's Tables 1 and 2 report).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ProjectionStats {
    /// Inequality rows of the input.
    pub rows_in: usize,
    /// Tuples of `k + 1` rows examined (tuple method) or row pairs combined (FM).
    pub tuples_checked: usize,
    /// Smaller tuples examined for degenerate dependencies (tuple method).
    pub small_tuples_checked: usize,
    /// Distinct candidate rows handed to the final redundancy removal.
    pub candidates: usize,
    /// Inequalities of the result.
    pub final_facets: usize,
    /// Equalities of the result.
    pub final_equalities: usize,
    /// Wall-clock time, for reporting only.
    pub seconds: f64,
    /// Contour tracking: vertices visited.
    pub vertices_found: usize,
    /// Contour tracking: edges followed.
    pub edges_found: usize,
}

/// The projection and how it was obtained.
#[derive(Clone, Debug, PartialEq)]
pub struct Projection {
    /// In the remaining variables, order kept; minimal; canonical.
    pub polytope: HPolytope,
    pub stats: ProjectionStats,
}

/// Why a projection could not be computed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ProjectionError {
    /// An index to eliminate is not a variable (0-based).
    NoSuchVariable {
        index: usize,
        dim: usize,
    },
    /// An index to eliminate is listed twice (0-based).
    DuplicateVariable {
        index: usize,
    },
    /// A row's length differs from the dimension.
    RowLength {
        row: usize,
        expected: usize,
        found: usize,
    },
    Redundancy(RedundancyError),
    /// Contour tracking cannot project this input (unbounded, or a lower-dimensional
    /// projection).
    Contour(contour::ContourError),
    /// The tuple method would examine more tuples than [`tuple_elimination::TUPLE_LIMIT`]:
    /// `tuples` subsets of 2 to `k + 1` of the `rows` rows that involve the `k` eliminated
    /// variables.
    TooManyTuples {
        k: usize,
        rows: usize,
        tuples: u128,
    },
    /// A Fourier-Motzkin step (1-based `step`) eliminating variable `variable` (0-based)
    /// would give more than [`fourier_motzkin::CANDIDATE_LIMIT`] candidate rows.
    TooManyCandidates {
        variable: usize,
        step: usize,
        candidates: usize,
    },
}

impl fmt::Display for ProjectionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProjectionError::NoSuchVariable { index, dim } => write!(
                f,
                "variable {} does not exist (the polytope has {dim} variables)",
                index + 1
            ),
            ProjectionError::DuplicateVariable { index } => {
                write!(f, "variable {} is listed twice", index + 1)
            }
            ProjectionError::RowLength {
                row,
                expected,
                found,
            } => write!(f, "row {row} has {found} coefficients, expected {expected}"),
            ProjectionError::Redundancy(e) => write!(f, "redundancy removal: {e}"),
            ProjectionError::Contour(e) => write!(f, "contour tracking: {e}"),
            ProjectionError::TooManyTuples { k, rows, tuples } => write!(
                f,
                "the tuple method would examine {tuples} tuples of 2 to {} of the {rows} rows \
                 that involve the {k} eliminated variables (at most {} are examined: the \
                 count grows as rows^(k + 1)); --method fm eliminates one variable at a time",
                k + 1,
                tuple_elimination::TUPLE_LIMIT
            ),
            ProjectionError::TooManyCandidates {
                variable,
                step,
                candidates,
            } => write!(
                f,
                "Fourier-Motzkin step {step} (eliminating variable {}) would give \
                 {candidates} candidate rows (at most {} are taken: each costs exact LPs, \
                 and the count multiplies at every step); --method tuple, the default, \
                 projects it",
                variable + 1,
                fourier_motzkin::CANDIDATE_LIMIT
            ),
        }
    }
}

impl std::error::Error for ProjectionError {}

impl From<RedundancyError> for ProjectionError {
    fn from(e: RedundancyError) -> ProjectionError {
        ProjectionError::Redundancy(e)
    }
}

/// Projects `p` by eliminating the variables `eliminate` (0-based), exactly.
pub fn project(
    p: &HPolytope,
    eliminate: &[usize],
    method: Method,
) -> Result<Projection, ProjectionError> {
    validate(p, eliminate)?;
    let start = std::time::Instant::now();
    let mut projection = if eliminate.len() == p.dim {
        onto_no_variables(p)?
    } else {
        by_method(p, eliminate, method)?
    };
    projection.stats.rows_in = p.inequalities.len();
    projection.stats.final_facets = projection.polytope.inequalities.len();
    projection.stats.final_equalities = projection.polytope.equalities.len();
    projection.stats.seconds = start.elapsed().as_secs_f64();
    Ok(projection)
}

/// The projection of `p` onto no variables: the point R^0 if `p` has a point, else empty
/// (`0 <= -1`), decided by redundancy removal's exact emptiness test, whatever the method.
fn onto_no_variables(p: &HPolytope) -> Result<Projection, ProjectionError> {
    let polytope = match super::redundancy::remove_redundancy(p)? {
        RedundancyOutcome::Empty { .. } => empty_polytope(0),
        RedundancyOutcome::NonEmpty(_) => HPolytope::new(0),
    };
    Ok(Projection {
        polytope,
        stats: ProjectionStats::default(),
    })
}

fn by_method(
    p: &HPolytope,
    eliminate: &[usize],
    method: Method,
) -> Result<Projection, ProjectionError> {
    Ok(match method {
        Method::FourierMotzkin => fourier_motzkin::project(p, eliminate)?,
        Method::Tuple => tuple_elimination::project(p, eliminate)?,
        Method::Contour => contour::project_contour(p, eliminate)?,
    })
}

fn validate(p: &HPolytope, eliminate: &[usize]) -> Result<(), ProjectionError> {
    for (k, &index) in eliminate.iter().enumerate() {
        if index >= p.dim {
            return Err(ProjectionError::NoSuchVariable { index, dim: p.dim });
        }
        if eliminate[..k].contains(&index) {
            return Err(ProjectionError::DuplicateVariable { index });
        }
    }
    for (row, r) in p.equalities.iter().chain(&p.inequalities).enumerate() {
        if r.dim() != p.dim {
            return Err(ProjectionError::RowLength {
                row,
                expected: p.dim,
                found: r.dim(),
            });
        }
    }
    Ok(())
}

/// The empty polytope in `dim` variables, as the single row `0 <= -1`.
pub fn empty_polytope(dim: usize) -> HPolytope {
    HPolytope::from_inequalities(dim, vec![Inequality::new(vec![Q::zero(); dim], -Q::one())])
}

/// Substitutes out, one at a time, every eliminated variable that some equality involves.
/// Returns the system (same dimension; substituted variables now have zero coefficients
/// everywhere and their equalities are dropped).
pub fn substitute_equalities(p: &HPolytope, eliminate: &[usize]) -> HPolytope {
    let mut q = p.clone();
    for &v in eliminate {
        let Some(pos) = q.equalities.iter().position(|e| e.involves(v)) else {
            continue;
        };
        let eq = q.equalities.remove(pos);
        let Some(inv) = eq.coeffs[v].recip() else {
            continue;
        };
        let substitute = |row: &mut Inequality| {
            if !row.involves(v) {
                return;
            }
            let factor = &row.coeffs[v] * &inv;
            for (c, e) in row.coeffs.iter_mut().zip(&eq.coeffs) {
                *c -= &factor * e;
            }
            row.rhs -= &factor * &eq.rhs;
            row.coeffs[v] = Q::zero();
        };
        q.inequalities.iter_mut().for_each(substitute);
        q.equalities.iter_mut().for_each(substitute);
    }
    q
}

/// Maximisers over the lifted polytope, as hints for redundancy removal in a projection
/// of it: a row of the projection, padded with zeros at the eliminated columns, is
/// maximised over `lifted` by the exact LP (few rows, so cheap) and the optimum, with the
/// eliminated coordinates dropped, is a maximiser over the projection.
pub struct LiftedHint {
    /// The inequalities of the lifted polytope, then each equality as two rows.
    rows: Vec<Inequality>,
    dim: usize,
    eliminated: Vec<usize>,
}

impl LiftedHint {
    /// Hints for rows in the variables of `lifted` except `eliminated` (which may be empty:
    /// then rows are in all the variables, with zeros at eliminated ones).
    pub fn new(lifted: &HPolytope, eliminated: &[usize]) -> LiftedHint {
        let mut rows = lifted.inequalities.clone();
        for e in &lifted.equalities {
            rows.push(e.clone());
            rows.push(e.scaled(&-Q::one()));
        }
        LiftedHint {
            rows,
            dim: lifted.dim,
            eliminated: eliminated.to_vec(),
        }
    }

    /// A maximiser of `row`'s left-hand side over the projection, if the LP has one.
    pub fn maximizer(&self, row: &Inequality) -> Option<Vec<Q>> {
        let mut c = vec![Q::zero(); self.dim];
        let mut rest = row.coeffs.iter();
        for (v, slot) in c.iter_mut().enumerate() {
            if row.coeffs.len() == self.dim || !self.eliminated.contains(&v) {
                *slot = rest.next()?.clone();
            }
        }
        match maximize_inequalities(&c, &self.rows) {
            LpOutcome::Optimal(s) => Some(if row.coeffs.len() == self.dim {
                s.x
            } else {
                s.x.into_iter()
                    .enumerate()
                    .filter(|(v, _)| !self.eliminated.contains(v))
                    .map(|(_, value)| value)
                    .collect()
            }),
            _ => None,
        }
    }
}

/// The final step shared by the methods: drop the eliminated columns (which must be zero
/// in every row), remove redundancy exactly (with maximisers over `lifted` as hints), and
/// put the result in canonical form.
pub fn finish(
    lifted: &HPolytope,
    inequalities: Vec<Inequality>,
    equalities: Vec<Inequality>,
    eliminate: &[usize],
) -> Result<HPolytope, ProjectionError> {
    let dim = lifted.dim;
    let reduced = HPolytope {
        dim: dim - eliminate.len(),
        inequalities: inequalities
            .iter()
            .map(|r| r.without_columns(eliminate))
            .collect(),
        equalities: equalities
            .iter()
            .map(|r| r.without_columns(eliminate))
            .collect(),
    };
    let hint = LiftedHint::new(lifted, eliminate);
    minimal_canonical(&reduced, Some(&hint))
}

/// Exact redundancy removal (optionally hinted) followed by canonical form (empty: `0 <= -1`).
pub fn minimal_canonical(
    p: &HPolytope,
    hint: Option<&LiftedHint>,
) -> Result<HPolytope, ProjectionError> {
    let outcome = match hint {
        Some(h) => remove_redundancy_hinted(p, &|row: &Inequality| h.maximizer(row))?,
        None => remove_redundancy_hinted(p, &|_: &Inequality| None)?,
    };
    match outcome {
        RedundancyOutcome::Empty { .. } => Ok(empty_polytope(p.dim)),
        RedundancyOutcome::NonEmpty(r) => Ok(canonical_form(&r.minimal)),
    }
}
