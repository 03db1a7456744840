//! The float planner run over a quadruple (`plan --float`): the exact P3 filter and P_s,
//! then everything else in `f64` ([`super::float_plan`]), with the float box recorded exactly.

use super::plan::{
    float_feasible, float_region_lp, float_tuple_projection, FloatBox, FloatFrame, FloatPolytope,
};
use crate::grasp::{Face, Object};
use crate::num::Q;
use crate::plan::pipeline::{
    pattern_polytope, plan_quadruple_p3, representative_forces, PatternStats, PlanError,
    PlanOptions, QuadrupleOutput,
};
use crate::plan::record::{
    sign_patterns, P3Record, PatternOutcome, PatternRecord, QuadrupleRecord, RegionRecord,
};
use crate::regions::box_lp::GraspBox;
use std::time::Instant;

/// The exact value of a float (non-finite values become zero; they do not occur for
/// an optimum minilp reports).
fn exact(x: f64) -> Q {
    Q::from_f64_exact(x).unwrap_or_else(Q::zero)
}

/// The float region LP under weights `wu`, `wv`; where its optimum has `u` at most
/// `tolerance`, the LP of `u` alone decides, as in the exact pipeline (a centring penalty
/// can put the weighted optimum at `u = 0` although boxes exist), and its box is reported
/// with its value under the requested weights.
fn float_region_lp_widest(
    projected: &FloatPolytope,
    frame: &FloatFrame,
    wu: f64,
    wv: f64,
    tolerance: f64,
) -> Option<FloatBox> {
    let weighted = float_region_lp(projected, frame, wu, wv)?;
    if weighted.u > tolerance || wv <= 0.0 {
        return Some(weighted);
    }
    match float_region_lp(projected, frame, 1.0, 0.0) {
        Some(widest) if widest.u > tolerance => {
            let v = frame.centre_offset(&widest.lower, &widest.upper);
            Some(FloatBox {
                value: wu * widest.u - wv * v,
                v,
                ..widest
            })
        }
        _ => Some(weighted),
    }
}

/// Plans quadruple `index` as the float planner would: the exact P3 filter and the exact
/// P_s rounded to `f64`, then float emptiness, float tuple projection and the float region
/// LP. The float box is recorded exactly (every `f64` is a rational), so the proof writer
/// and the checker can then tell whether the float planner's region is right.
pub fn plan_quadruple_float(
    object: &Object,
    index: u64,
    faces: [usize; 4],
    options: &PlanOptions,
    tolerance: f64,
) -> Result<QuadrupleOutput, PlanError> {
    let (p3_record, sets) = match plan_quadruple_p3(object, index, faces, options)? {
        Ok(planned) => planned,
        Err(output) => return Ok(output),
    };
    // The float planner plans one set: the first (centred where there are two).
    let p3_record = match p3_record {
        P3Record::Both { mu_used, .. } => P3Record::Shrunk { mu_used },
        other => other,
    };
    let Some(first) = sets.first() else {
        return Err(PlanError::NoPyramids { faces });
    };
    let pyramids = &first.pyramids;
    let face_refs: [&Face; 4] = std::array::from_fn(|i| &object.faces[faces[i]]);
    let frame = FloatFrame::new(face_refs, &object.centre_of_mass);
    let wu = options.weights.wu.to_f64();
    let wv = options.weights.wv.to_f64();
    let mut patterns = Vec::new();
    let mut stats = Vec::new();
    for signs in sign_patterns() {
        let polytope = pattern_polytope(object, &faces, &signs, pyramids)?;
        let float = FloatPolytope::from_exact(&polytope);
        let mut pattern_stats = PatternStats {
            signs,
            polytope_rows: float.rows.len(),
            ..PatternStats::default()
        };
        let outcome = if !float_feasible(&float) {
            PatternOutcome::EmptyPolytope
        } else {
            let started = Instant::now();
            let projected = float_tuple_projection(&float, tolerance);
            pattern_stats.projection = started.elapsed();
            pattern_stats.facets = projected.rows.len();
            let started = Instant::now();
            let found = float_region_lp_widest(&projected, &frame, wu, wv, tolerance);
            pattern_stats.region_lp = started.elapsed();
            match found {
                Some(b) if b.u > tolerance => {
                    pattern_stats.vertex_rows = b.vertex_rows;
                    let grasp_box = GraspBox {
                        lower: b.lower.map(exact),
                        upper: b.upper.map(exact),
                    };
                    let centre = grasp_box.centre();
                    let (focus, forces) =
                        representative_forces(object, &faces, &signs, &polytope, &centre);
                    PatternOutcome::Region(Box::new(RegionRecord {
                        facets: projected.rows.len(),
                        vertex_rows: b.vertex_rows,
                        lower: grasp_box.lower.to_vec(),
                        upper: grasp_box.upper.to_vec(),
                        u: exact(b.u),
                        v: exact(b.v),
                        optimum: exact(b.value),
                        lp_optimum: exact(b.value),
                        focus,
                        forces,
                    }))
                }
                Some(b) => PatternOutcome::EmptyBox {
                    facets: projected.rows.len(),
                    vertex_rows: b.vertex_rows,
                },
                None => PatternOutcome::EmptyBox {
                    facets: projected.rows.len(),
                    vertex_rows: 0,
                },
            }
        };
        patterns.push(PatternRecord {
            signs,
            tilted: false,
            outcome,
        });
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
