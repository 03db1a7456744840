//! Float planner against exact planner: for each quadruple and sign pattern, whether the
//! float planner's region is right (every box vertex has an exact focus point, hence an
//! exact equilibrium), wrong, missing, or extra.

use crate::grasp::friction::Pyramid;
use crate::grasp::Object;
use crate::num::Q;
use crate::plan::pipeline::{fix_grasp, is_feasible, pattern_polytope, PlanError};
use crate::plan::pyramids::{rebuild, PyramidsUsed};
use crate::plan::record::{PatternOutcome, QuadrupleRecord, RegionRecord, Signs};
use std::fmt;

/// How the float planner's answer for one pattern relates to the exact one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Difference {
    /// Both found a region and every float box vertex is in exact equilibrium; the optimum
    /// differs by `optimum_gap = exact - float` (the exact region LP's optimum, before its
    /// box is shrunk to simple ends, minus the float optimum read exactly).
    Agree { optimum_gap: Q },
    /// The float box has `bad` of 256 vertices with no exact focus point (the first is
    /// `first`): the float planner's claim is wrong there.
    Wrong {
        bad: usize,
        first: usize,
        exact_has_region: bool,
    },
    /// The exact planner found a region, the float planner none.
    Missing { float_outcome: &'static str },
    /// The float planner found a region the exact planner did not, and it is right
    /// (possible only through the exact LP's `u = 0` optimum being matched by a float `u`
    /// just above the tolerance).
    Extra,
    /// Neither found a region.
    BothEmpty,
}

/// One compared pattern.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Comparison {
    pub quadruple: u64,
    pub faces: [usize; 4],
    pub signs: Signs,
    pub difference: Difference,
}

impl fmt::Display for Comparison {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c, d] = self.faces;
        let signs = crate::plan::record::signs_text(&self.signs);
        write!(f, "faces {a} {b} {c} {d} {signs}: ")?;
        match &self.difference {
            Difference::Agree { optimum_gap } => write!(
                f,
                "agree (exact - float optimum = {:.3e})",
                optimum_gap.to_f64()
            ),
            Difference::Wrong {
                bad,
                first,
                exact_has_region,
            } => write!(
                f,
                "float region WRONG: {bad} of 256 box vertices have no equilibrium (first: \
                 vertex {first}){}",
                if *exact_has_region {
                    ""
                } else {
                    "; the exact planner has no region here"
                }
            ),
            Difference::Missing { float_outcome } => {
                write!(f, "float planner MISSES the exact region ({float_outcome})")
            }
            Difference::Extra => write!(f, "float-only region, right"),
            Difference::BothEmpty => write!(f, "both empty"),
        }
    }
}

fn outcome_name(outcome: &PatternOutcome) -> &'static str {
    match outcome {
        PatternOutcome::EmptyPolytope => "empty polytope",
        PatternOutcome::EmptyBox { .. } => "empty box",
        PatternOutcome::Region(_) => "region",
    }
}

/// The box vertices (0..256) of `region` that have no focus point in the exact P_s.
pub fn vertices_without_focus(
    object: &Object,
    faces: &[usize; 4],
    signs: &Signs,
    pyramids: &[Pyramid],
    region: &RegionRecord,
) -> Result<Vec<usize>, PlanError> {
    let polytope = pattern_polytope(object, faces, signs, pyramids)?;
    let Some(grasp_box) = region.grasp_box() else {
        return Ok((0..256).collect());
    };
    Ok((0..256)
        .filter(|&k| !is_feasible(&fix_grasp(&polytope, &grasp_box.vertex(k))))
        .collect())
}

/// Compares the float and exact records of one quadruple, pattern by pattern.
pub fn compare_records(
    object: &Object,
    exact: &QuadrupleRecord,
    float: &QuadrupleRecord,
    mu: &Q,
    cone: usize,
) -> Result<Vec<Comparison>, PlanError> {
    let mut comparisons = Vec::new();
    for (e, f) in exact.patterns.iter().zip(&float.patterns) {
        // The float planner plans the first (centred) set; compare with what it used.
        let Some(used) = PyramidsUsed::of(&float.p3, f.tilted, mu) else {
            continue;
        };
        let Some(pyramids) = rebuild(object, &exact.faces, &used, mu, cone)? else {
            continue;
        };
        let exact_region = match &e.outcome {
            PatternOutcome::Region(er) => Some(er),
            _ => None,
        };
        let difference = match (&f.outcome, exact_region) {
            (PatternOutcome::Region(fr), _) => {
                let bad = vertices_without_focus(object, &exact.faces, &f.signs, &pyramids, fr)?;
                match (bad.first(), exact_region) {
                    (Some(&first), _) => Difference::Wrong {
                        bad: bad.len(),
                        first,
                        exact_has_region: exact_region.is_some(),
                    },
                    (None, Some(er)) => Difference::Agree {
                        optimum_gap: &er.lp_optimum - &fr.optimum,
                    },
                    (None, None) => Difference::Extra,
                }
            }
            (other, Some(_)) => Difference::Missing {
                float_outcome: outcome_name(other),
            },
            (_, None) => Difference::BothEmpty,
        };
        comparisons.push(Comparison {
            quadruple: exact.index,
            faces: exact.faces,
            signs: e.signs,
            difference,
        });
    }
    Ok(comparisons)
}
