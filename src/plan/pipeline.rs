//! Planning one face quadruple, exactly: P3 filter (optionally shrinking the cone), the 16
//! sign patterns, P_s, exact emptiness, projection to 8-D, the region LP, and the
//! representative grasp's focus point and forces.

use super::pyramids::{choose, Choice, PyramidMode, PyramidSet};
use super::record::{
    sign_patterns, P3Record, PatternOutcome, PatternRecord, Point, QuadrupleRecord, RegionRecord,
    Signs,
};
use crate::grasp::concurrent::{concurrent_grasp_polytope, ConcurrentError};
use crate::grasp::friction::{inscribed_pyramid, FrictionError, Pyramid};
use crate::grasp::p3::{p3_holds_with_normals, P3Result};
use crate::grasp::Object;
use crate::linalg::Vec3;
use crate::lp::{maximize_inequalities, LpOutcome};
use crate::num::{Sign, Q};
use crate::polytope::projection::contour::ContourError;
use crate::polytope::projection::lifted_facets::projection_is_full_dimensional;
use crate::polytope::projection::{project, Method, ProjectionError};
use crate::polytope::{HPolytope, Inequality};
use crate::regions::box_lp::{
    build_region_lp, GraspBox, RegionLpError, VertexRows, Weights, GRASP_DIM,
};
use crate::regions::focus_bound::bound_focus_point;
use crate::regions::reported::{reported_box, value_below, ReportedBox};
use crate::regions::solve::{solve_region_lp, Hint, RegionSolveError};
use rayon::prelude::*;
use std::fmt;
use std::time::{Duration, Instant};

/// What a plan computes for every quadruple.
#[derive(Clone, Debug)]
pub struct PlanOptions {
    pub mu: Q,
    /// Edges per pyramid.
    pub cone: usize,
    pub weights: Weights,
    pub method: Method,
    /// Which friction pyramids a quadruple may be planned with (`plan::pyramids`).
    pub pyramids: PyramidMode,
    pub rows: VertexRows,
    /// Let the float LP propose the region LP's starting basis.
    pub hint: Hint,
}

/// Why a quadruple could not be planned (an internal failure, not an empty answer).
#[derive(Debug)]
pub enum PlanError {
    P3 {
        faces: [usize; 4],
        error: crate::grasp::p3::P3Error,
    },
    Friction {
        face: usize,
        error: FrictionError,
    },
    Concurrent {
        faces: [usize; 4],
        error: ConcurrentError,
    },
    /// Choosing the quadruple's pyramids failed (`plan::pyramids`).
    Tilt {
        faces: [usize; 4],
        error: FrictionError,
    },
    /// The pyramid choice gave no set to plan with (an internal error).
    NoPyramids {
        faces: [usize; 4],
    },
    Projection {
        faces: [usize; 4],
        signs: Signs,
        error: ProjectionError,
    },
    RegionLp {
        faces: [usize; 4],
        signs: Signs,
        error: RegionLpError,
    },
    Solve {
        faces: [usize; 4],
        signs: Signs,
        error: RegionSolveError,
    },
}

impl fmt::Display for PlanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let at = |faces: &[usize; 4], signs: &Signs| {
            format!(
                "faces {} {} {} {}, signs {}",
                faces[0],
                faces[1],
                faces[2],
                faces[3],
                super::record::signs_text(signs)
            )
        };
        match self {
            PlanError::P3 { faces, error } => write!(
                f,
                "faces {} {} {} {}: P3: {error}",
                faces[0], faces[1], faces[2], faces[3]
            ),
            PlanError::Friction { face, error } => write!(f, "face {face}: {error}"),
            PlanError::Concurrent { faces, error } => write!(
                f,
                "faces {} {} {} {}: {error}",
                faces[0], faces[1], faces[2], faces[3]
            ),
            PlanError::Tilt { faces, error } => write!(
                f,
                "faces {} {} {} {}: friction pyramids: {error}",
                faces[0], faces[1], faces[2], faces[3]
            ),
            PlanError::NoPyramids { faces } => write!(
                f,
                "faces {} {} {} {}: no pyramid set to plan with",
                faces[0], faces[1], faces[2], faces[3]
            ),
            PlanError::Projection {
                faces,
                signs,
                error,
            } => write!(f, "{}: projection: {error}", at(faces, signs)),
            PlanError::RegionLp {
                faces,
                signs,
                error,
            } => write!(f, "{}: region LP: {error}", at(faces, signs)),
            PlanError::Solve {
                faces,
                signs,
                error,
            } => write!(f, "{}: region LP: {error}", at(faces, signs)),
        }
    }
}

impl std::error::Error for PlanError {}

/// Sizes and times of one sign pattern (the paper's Table 3), kept out of the records so
/// that records are byte-identical across runs.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PatternStats {
    pub signs: Signs,
    pub polytope_rows: usize,
    pub facets: usize,
    pub vertex_rows: usize,
    pub projection: Duration,
    pub region_lp: Duration,
}

/// The record of one quadruple and the statistics of its patterns.
#[derive(Clone, Debug)]
pub struct QuadrupleOutput {
    pub record: QuadrupleRecord,
    pub stats: Vec<PatternStats>,
}

/// The four centred pyramids of a quadruple at `mu`.
pub fn pyramids(
    object: &Object,
    faces: &[usize; 4],
    mu: &Q,
    m: usize,
) -> Result<Vec<Pyramid>, PlanError> {
    faces
        .iter()
        .map(|&face| {
            inscribed_pyramid(&object.faces[face], mu, m)
                .map_err(|error| PlanError::Friction { face, error })
        })
        .collect()
}

/// P3 for the quadruple's centred pyramids at `mu`.
pub fn p3_at(
    object: &Object,
    faces: &[usize; 4],
    mu: &Q,
    m: usize,
) -> Result<(P3Result, Vec<Pyramid>), PlanError> {
    let pyramids = pyramids(object, faces, mu, m)?;
    let normals: [&Vec3; 4] = std::array::from_fn(|i| &object.faces[faces[i]].normal);
    let edges: [&[Vec3]; 4] = std::array::from_fn(|i| pyramids[i].edges.as_slice());
    Ok((p3_holds_with_normals(normals, edges), pyramids))
}

/// The P3 stage of a quadruple (`plan::pyramids::choose` under the options' mode):
/// `Ok((record, sets))` to plan with, or `Err(output)`, the finished output of a quadruple
/// that no pyramids of the mode let pass P3.
#[allow(clippy::type_complexity)]
pub fn plan_quadruple_p3(
    object: &Object,
    index: u64,
    faces: [usize; 4],
    options: &PlanOptions,
) -> Result<Result<(P3Record, Vec<PyramidSet>), QuadrupleOutput>, PlanError> {
    Ok(
        match choose(object, &faces, options.pyramids, &options.mu, options.cone)? {
            Choice::Plan { record, sets } => Ok((record, sets)),
            Choice::Fails(record) => Err(QuadrupleOutput {
                record: QuadrupleRecord {
                    index,
                    faces,
                    p3: record,
                    patterns: Vec::new(),
                },
                stats: Vec::new(),
            }),
        },
    )
}

/// Plans quadruple `index` (faces `faces`, increasing) exactly.
pub fn plan_quadruple(
    object: &Object,
    index: u64,
    faces: [usize; 4],
    options: &PlanOptions,
) -> Result<QuadrupleOutput, PlanError> {
    let (p3_record, sets) = match plan_quadruple_p3(object, index, faces, options)? {
        Ok(planned) => planned,
        Err(output) => return Ok(output),
    };
    let mut best: Option<QuadrupleOutput> = None;
    for set in &sets {
        let output = plan_with_pyramids(
            object,
            index,
            faces,
            p3_record.clone(),
            &set.pyramids,
            options,
        )?;
        best = Some(match best {
            None => mark_tilted(output, set.tilted && sets.len() > 1),
            Some(previous) => better_patterns(previous, mark_tilted(output, set.tilted)),
        });
    }
    best.ok_or(PlanError::NoPyramids { faces })
}

/// Plans quadruple `index` with the given pyramids (which satisfy P3), recorded as `p3_record`.
pub fn plan_with_pyramids(
    object: &Object,
    index: u64,
    faces: [usize; 4],
    p3_record: P3Record,
    pyramids: &[Pyramid],
    options: &PlanOptions,
) -> Result<QuadrupleOutput, PlanError> {
    // The 16 patterns are independent: plan them in parallel, keep their order.
    let planned: Vec<Result<(PatternRecord, PatternStats), PlanError>> = sign_patterns()
        .into_par_iter()
        .map(|signs| plan_pattern(object, &faces, signs, pyramids, options))
        .collect();
    let mut patterns = Vec::new();
    let mut stats = Vec::new();
    for result in planned {
        let (pattern, pattern_stats) = result?;
        patterns.push(pattern);
        stats.push(pattern_stats);
    }
    Ok(QuadrupleOutput {
        record: QuadrupleRecord {
            index,
            faces,
            p3: p3_record,
            patterns,
        },
        stats,
    })
}

/// `output` with every pattern marked as planned with tilted sub-pyramids (if `tilted`).
fn mark_tilted(mut output: QuadrupleOutput, tilted: bool) -> QuadrupleOutput {
    for pattern in &mut output.record.patterns {
        pattern.tilted = tilted;
    }
    output
}

/// Per sign pattern, the better outcome of two plans of one quadruple with different
/// pyramids: a region of larger value (the first on ties), a region over none.
fn better_patterns(first: QuadrupleOutput, second: QuadrupleOutput) -> QuadrupleOutput {
    let value = |p: &PatternRecord| match &p.outcome {
        PatternOutcome::Region(r) => Some(r.optimum.clone()),
        _ => None,
    };
    let mut out = first;
    for ((pattern, stats), (other, other_stats)) in out
        .record
        .patterns
        .iter_mut()
        .zip(out.stats.iter_mut())
        .zip(second.record.patterns.into_iter().zip(second.stats))
    {
        let better = match (value(pattern), value(&other)) {
            (None, Some(_)) => true,
            (Some(a), Some(b)) => b > a,
            _ => false,
        };
        if better {
            *pattern = other;
            *stats = other_stats;
        }
    }
    out
}

/// The exact signs of a pattern.
pub fn exact_signs(signs: &Signs) -> [Sign; 4] {
    std::array::from_fn(|i| {
        if signs[i] > 0 {
            Sign::Positive
        } else {
            Sign::Negative
        }
    })
}

/// The focus-point coordinates of P_s, eliminated by the projection.
const FOCUS: [usize; 3] = [8, 9, 10];

/// Q_s, the projection of P_s onto the grasp space, for a Q_s known to be full-dimensional
/// (the planner decides that first, in `plan_pattern`; contour tracking finding it
/// lower-dimensional anyway is an error, not an empty answer). Contour tracking needs a
/// bounded polytope: when the focus point is unbounded it runs on P_s with the focus box of
/// [`bound_focus_point`], which has the same projection.
pub fn project_pattern(polytope: &HPolytope, method: Method) -> Result<HPolytope, ProjectionError> {
    let outcome = match project(polytope, &FOCUS, method) {
        Err(ProjectionError::Contour(ContourError::Unbounded)) => {
            match bound_focus_point(polytope, GRASP_DIM) {
                Some(bounded) => project(&bounded, &FOCUS, method),
                None => return Err(ProjectionError::Contour(ContourError::Unbounded)),
            }
        }
        other => other,
    };
    outcome.map(|projection| projection.polytope)
}

/// P_s of a pattern.
pub fn pattern_polytope(
    object: &Object,
    faces: &[usize; 4],
    signs: &Signs,
    pyramids: &[Pyramid],
) -> Result<HPolytope, PlanError> {
    concurrent_grasp_polytope(object, faces, &exact_signs(signs), pyramids).map_err(|error| {
        PlanError::Concurrent {
            faces: *faces,
            error,
        }
    })
}

/// One sign pattern: P_s, emptiness, projection, region LP, representative grasp (also
/// run by `plan::audit` to decide again a pattern recorded without a region).
pub fn plan_pattern(
    object: &Object,
    faces: &[usize; 4],
    signs: Signs,
    pyramids: &[Pyramid],
    options: &PlanOptions,
) -> Result<(PatternRecord, PatternStats), PlanError> {
    let polytope = pattern_polytope(object, faces, &signs, pyramids)?;
    let mut stats = PatternStats {
        signs,
        polytope_rows: polytope.inequalities.len() + polytope.equalities.len(),
        ..PatternStats::default()
    };
    // One LP on the equality set of P_s tells an empty P_s and a lower-dimensional Q_s (which
    // holds no box with positive sides) from the rest, so that no method has to project a
    // polytope with equalities.
    let projection_error = |error: ProjectionError| PlanError::Projection {
        faces: *faces,
        signs,
        error,
    };
    let full = projection_is_full_dimensional(&polytope, &FOCUS)
        .map_err(|e| projection_error(e.into()))?;
    let flat_outcome = match full {
        None => Some(PatternOutcome::EmptyPolytope),
        Some(false) => Some(PatternOutcome::EmptyBox {
            facets: 0,
            vertex_rows: 0,
        }),
        Some(true) => None,
    };
    if let Some(outcome) = flat_outcome {
        return Ok((
            PatternRecord {
                signs,
                tilted: false,
                outcome,
            },
            stats,
        ));
    }
    let started = Instant::now();
    let projected = project_pattern(&polytope, options.method).map_err(projection_error)?;
    stats.projection = started.elapsed();
    let face_refs: [&crate::grasp::Face; 4] = std::array::from_fn(|i| &object.faces[faces[i]]);
    let region_lp = |weights: &Weights| {
        build_region_lp(
            &projected,
            face_refs,
            &object.centre_of_mass,
            weights,
            options.rows,
        )
        .map_err(|error| PlanError::RegionLp {
            faces: *faces,
            signs,
            error,
        })
    };
    let lp = region_lp(&options.weights)?;
    stats.facets = lp.facets;
    stats.vertex_rows = lp.vertex_rows;
    let started = Instant::now();
    let solve = |lp: &_| {
        solve_region_lp(lp, options.hint).map_err(|error| PlanError::Solve {
            faces: *faces,
            signs,
            error,
        })
    };
    let solution = solve(&lp)?;
    // The reported value (regions::reported): strictly below the LP optimum, so that the
    // optimal box, or the widest box of at least that value, reaches it with u > 0.
    let target = value_below(&solution.optimum);
    let start = if solution.u.is_positive() {
        Some(solution.grasp_box.clone())
    } else if options.weights.wv.is_positive() {
        let widest = solve(&lp.widest_at_least(&options.weights, &target))?;
        widest.u.is_positive().then_some(widest.grasp_box)
    } else {
        None
    };
    stats.region_lp = started.elapsed();
    let Some(start) = start else {
        let record = PatternRecord {
            signs,
            tilted: false,
            outcome: PatternOutcome::EmptyBox {
                facets: lp.facets,
                vertex_rows: lp.vertex_rows,
            },
        };
        return Ok((record, stats));
    };
    let ReportedBox {
        grasp_box,
        u,
        v,
        value: optimum,
    } = reported_box(
        &start,
        &target,
        face_refs,
        &object.centre_of_mass,
        &options.weights,
        &box_rounding(),
    );
    let centre = grasp_box.centre();
    let (focus, forces) = representative_forces(object, faces, &signs, &polytope, &centre);
    let region = RegionRecord {
        facets: lp.facets,
        vertex_rows: lp.vertex_rows,
        lower: grasp_box.lower.to_vec(),
        upper: grasp_box.upper.to_vec(),
        u,
        v,
        optimum,
        lp_optimum: solution.optimum,
        focus,
        forces,
    };
    let record = PatternRecord {
        signs,
        tilted: false,
        outcome: PatternOutcome::Region(Box::new(region)),
    };
    Ok((record, stats))
}

/// How far the reported box's centre may move from the LP optimal box's centre, as a
/// fraction of each side (`GraspBox::simplified`): `1/4096`.
pub fn box_rounding() -> Q {
    Q::one() / Q::from_int(4096)
}

/// The rows of an H-polytope as `<=` rows (each equality as two).
pub fn as_rows(polytope: &HPolytope) -> Vec<Inequality> {
    let mut rows = polytope.inequalities.clone();
    for e in &polytope.equalities {
        rows.push(e.clone());
        rows.push(Inequality {
            coeffs: e.coeffs.iter().map(|c| -c.clone()).collect(),
            rhs: -e.rhs.clone(),
        });
    }
    rows
}

/// Whether the polytope has a point, by exact LP.
pub fn is_feasible(polytope: &HPolytope) -> bool {
    let objective = vec![Q::zero(); polytope.dim];
    !matches!(
        maximize_inequalities(&objective, &as_rows(polytope)),
        LpOutcome::Infeasible(_)
    )
}

/// P_s with the grasp coordinates fixed at `grasp`: the focus points that work, in R^3
/// (rows of another dimension are dropped; equalities become two rows).
pub fn fix_grasp(polytope: &HPolytope, grasp: &[Q; GRASP_DIM]) -> HPolytope {
    let mut fixed = HPolytope::new(3);
    for row in as_rows(polytope) {
        if row.coeffs.len() != GRASP_DIM + 3 {
            continue;
        }
        let rhs = &row.rhs - &crate::linalg::dot(&row.coeffs[..GRASP_DIM], grasp);
        fixed.inequalities.push(Inequality {
            coeffs: row.coeffs[GRASP_DIM..].to_vec(),
            rhs,
        });
    }
    fixed
}

/// A focus point of the grasp `grasp` as deep inside the signed pyramids as one exact LP
/// finds (maximise `t` with every pyramid row at slack `t`, `t <= 1`), and forces
/// `f_i = lambda_i s_i (x0 - x_i)` in equilibrium (cofactors `lambda`, all positive).
/// Empty forces if the grasp has no strictly interior focus point.
pub fn representative_forces(
    object: &Object,
    faces: &[usize; 4],
    signs: &Signs,
    polytope: &HPolytope,
    grasp: &[Q; GRASP_DIM],
) -> (Point, Vec<Point>) {
    let fixed = fix_grasp(polytope, grasp);
    let mut rows: Vec<(Vec<Q>, Q)> = Vec::new();
    for row in &fixed.inequalities {
        if row.coeffs.iter().all(Q::is_zero) {
            continue;
        }
        let mut coeffs = row.coeffs.clone();
        coeffs.push(Q::one());
        rows.push((coeffs, row.rhs.clone()));
    }
    rows.push((vec![Q::zero(), Q::zero(), Q::zero(), Q::one()], Q::one()));
    let objective = vec![Q::zero(), Q::zero(), Q::zero(), Q::one()];
    let LpOutcome::Optimal(solution) = maximize_inequalities(&objective, &rows) else {
        return (Point(vec![Q::zero(); 3]), Vec::new());
    };
    let focus = Vec3::new(
        solution.x[0].clone(),
        solution.x[1].clone(),
        solution.x[2].clone(),
    );
    if !solution.value.is_positive() {
        return (Point::of(&focus), Vec::new());
    }
    let directions: Vec<Vec3> = (0..4)
        .map(|i| {
            let face = &object.faces[faces[i]];
            let x = face.point(&grasp[2 * i], &grasp[2 * i + 1]);
            let w = focus.sub(&x);
            if signs[i] > 0 {
                w
            } else {
                w.neg()
            }
        })
        .collect();
    let lambda = crate::grasp::p3::cofactors([
        &directions[0],
        &directions[1],
        &directions[2],
        &directions[3],
    ]);
    let sign = lambda[0].sign();
    if sign == Sign::Zero || lambda.iter().any(|l| l.sign() != sign) {
        return (Point::of(&focus), Vec::new());
    }
    let forces = directions
        .iter()
        .zip(&lambda)
        .map(|(w, l)| Point::of(&w.scale(&l.abs())))
        .collect();
    (Point::of(&focus), forces)
}

/// The box of an exact region LP solution.
pub fn box_of(record: &RegionRecord) -> Option<GraspBox> {
    record.grasp_box()
}
