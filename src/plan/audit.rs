//! The records of a plan directory checked against the object before `merge` or `plan
//! --resume` uses them. A records database is hostile input: whoever can write the file
//! can write any record, and a record is trusted by the ranking (its value), the summary
//! (which quadruples failed P3, which patterns were empty) and `result.json` (the
//! representative grasp's forces). So everything a record says that decides what is
//! reported is decided again here, from the object, and a record that differs is refused
//! (the whole directory with it: a database holding one record this run cannot have
//! written is not trusted for the others; plan again into a new directory):
//!
//! - **P3**: the pyramid choice (`plan::pyramids::choose`) is run for every quadruple,
//!   and its P3 record must be the record's (for a quadruple that fails: the reason, the
//!   largest mu', what the tilt search found; for one that is planned: the pyramids).
//! - **Patterns without a region**: a pattern recorded as an empty P_s must be one (an
//!   exact LP), a lower-dimensional Q_s must be one (the equality set of P_s,
//!   `lifted_facets::projection_is_full_dimensional`), and a full-dimensional Q_s whose
//!   optimal box has `u = 0` is planned again (`pipeline::plan_pattern`) and must give no
//!   region (such patterns are rare: most patterns without a region have an empty P_s).
//! - **Regions**: the box lies in the four faces, and its shortest side `u`, centring
//!   distance `v` and value are those of `regions::reported::measure` of the recorded box,
//!   exactly; the value is at most the recorded LP optimum and at least the reported value
//!   below it (`value_below`), as the planner makes it.
//! - **Forces**: none, or four forces along `s_i (x0 - x_i)` (positive multiples, the
//!   contacts at the box centre), strictly inside the Coulomb cones of mu, with sum 0 and
//!   moments `sum x_i x f_i` 0, exactly.
//!
//! Not decided again: that a region's box lies in Q_s (that needs the projection; the
//! proof writer certifies every box vertex when proofs are written, and a region of an
//! exact run whose box it cannot certify is an error there, `plan::output`), and the
//! counts `facets` and `vertex_rows`, which nothing decides on. The float planner's records
//! (`--float`) carry its own float `u`, `v` and values and its own float decisions that a
//! pattern has no region; those are not recomputed (its P3 records, boxes, empty polytopes
//! and forces are checked).

use super::pipeline::{is_feasible, pattern_polytope, plan_pattern, PlanOptions};
use super::pyramids::{choose, Choice, PyramidMode, PyramidSet};
use super::record::{signs_text, P3Record, PatternOutcome, QuadrupleRecord, RegionRecord, Signs};
use super::store::Manifest;
use crate::grasp::{Face, Object};
use crate::linalg::Vec3;
use crate::num::Q;
use crate::polytope::projection::lifted_facets::projection_is_full_dimensional;
use crate::polytope::projection::Method;
use crate::regions::box_lp::{GraspBox, VertexRows, Weights, GRASP_DIM};
use crate::regions::reported::{measure, value_below};
use crate::regions::solve::Hint;
use rayon::prelude::*;
use std::collections::BTreeMap;

/// The focus-point coordinates of P_s.
const FOCUS: [usize; 3] = [GRASP_DIM, GRASP_DIM + 1, GRASP_DIM + 2];

/// Checks every record against `object` under `manifest` (module docs); the first record
/// that does not match, in quadruple order, as `quadruple N: what differs`.
pub fn audit_records(
    object: &Object,
    manifest: &Manifest,
    records: &BTreeMap<u64, QuadrupleRecord>,
) -> Result<(), String> {
    let list: Vec<&QuadrupleRecord> = records.values().collect();
    let failures: Vec<Option<String>> = list
        .par_iter()
        .map(|record| {
            audit_record(object, manifest, record)
                .err()
                .map(|e| format!("quadruple {}: {e}", record.index))
        })
        .collect();
    match failures.into_iter().flatten().next() {
        Some(first) => Err(first),
        None => Ok(()),
    }
}

/// Checks one record (shape already checked by `store::check_record`).
pub fn audit_record(
    object: &Object,
    manifest: &Manifest,
    record: &QuadrupleRecord,
) -> Result<(), String> {
    if record.faces.iter().any(|&f| f >= object.faces.len()) {
        return Err(format!(
            "faces {:?} are not faces of the object ({} faces)",
            record.faces,
            object.faces.len()
        ));
    }
    let mode = PyramidMode::parse(&manifest.pyramids)
        .ok_or_else(|| format!("unknown pyramid mode '{}'", manifest.pyramids))?;
    let choice = choose(object, &record.faces, mode, &manifest.mu, manifest.cone)
        .map_err(|e| format!("the pyramid choice failed: {e}"))?;
    let (expected, sets) = match choice {
        Choice::Plan { record, sets } => (record, sets),
        Choice::Fails(record) => (record, Vec::new()),
    };
    // The float planner plans the centred set only, and records a `both` choice so.
    let expected = match expected {
        P3Record::Both { mu_used, .. } if manifest.float => P3Record::Shrunk { mu_used },
        other => other,
    };
    if expected != record.p3 {
        return Err(format!(
            "the record says {}, but the pyramid choice of this run (--pyramids {} at mu = \
             {}) gives {}",
            describe_p3(&record.p3),
            manifest.pyramids,
            manifest.mu,
            describe_p3(&expected)
        ));
    }
    if sets.is_empty() {
        return Ok(());
    }
    let faces: [&Face; 4] = std::array::from_fn(|i| &object.faces[record.faces[i]]);
    let weights = Weights {
        wu: manifest.wu.clone(),
        wv: manifest.wv.clone(),
    };
    for pattern in &record.patterns {
        let at = |e: String| format!("signs {}: {e}", signs_text(&pattern.signs));
        let set = pyramid_set(&sets, pattern.tilted, manifest.float).map_err(at)?;
        match &pattern.outcome {
            PatternOutcome::Region(region) => {
                audit_region(object, faces, &pattern.signs, region, manifest, &weights)
                    .map_err(at)?;
            }
            PatternOutcome::EmptyPolytope => {
                let polytope =
                    pattern_polytope(object, &record.faces, &pattern.signs, &set.pyramids)
                        .map_err(|e| at(e.to_string()))?;
                if is_feasible(&polytope) {
                    return Err(at(
                        "the record says P_s is empty, but it has a point (exact LP)".into(),
                    ));
                }
            }
            PatternOutcome::EmptyBox {
                facets: 0,
                vertex_rows: 0,
            } if !manifest.float => {
                let polytope =
                    pattern_polytope(object, &record.faces, &pattern.signs, &set.pyramids)
                        .map_err(|e| at(e.to_string()))?;
                let full = projection_is_full_dimensional(&polytope, &FOCUS)
                    .map_err(|e| at(e.to_string()))?;
                if full != Some(false) {
                    return Err(at(format!(
                        "the record says Q_s is lower-dimensional, but {}",
                        match full {
                            None => "P_s is empty",
                            _ => "it is full-dimensional",
                        }
                    )));
                }
            }
            PatternOutcome::EmptyBox { .. } if !manifest.float => {
                let method = Method::ALL
                    .iter()
                    .copied()
                    .find(|m| m.name() == manifest.method)
                    .ok_or_else(|| at(format!("unknown method '{}'", manifest.method)))?;
                let options = PlanOptions {
                    mu: manifest.mu.clone(),
                    cone: manifest.cone,
                    weights: weights.clone(),
                    method,
                    pyramids: mode,
                    rows: VertexRows::All,
                    hint: Hint::Float,
                };
                let (planned, _) = plan_pattern(
                    object,
                    &record.faces,
                    pattern.signs,
                    &set.pyramids,
                    &options,
                )
                .map_err(|e| at(e.to_string()))?;
                if let PatternOutcome::Region(region) = planned.outcome {
                    return Err(at(format!(
                        "the record says the pattern holds no box with positive sides, but \
                         planned again it has a region of value {} (about {})",
                        region.optimum,
                        region.optimum.to_decimal(6)
                    )));
                }
            }
            PatternOutcome::EmptyBox { .. } => {}
        }
    }
    Ok(())
}

/// The pyramids a pattern used: under a `both` choice the set its `tilted` flag names, else
/// the one set (the float planner plans the first set only).
fn pyramid_set(sets: &[PyramidSet], tilted: bool, float: bool) -> Result<&PyramidSet, String> {
    let set = if float || sets.len() == 1 {
        sets.first()
    } else {
        sets.iter().find(|s| s.tilted == tilted)
    };
    set.ok_or_else(|| "the pattern names pyramids the quadruple was not planned with".into())
}

/// A P3 record in words, for messages.
fn describe_p3(p3: &P3Record) -> String {
    match p3 {
        P3Record::Holds => "P3 holds at mu".to_string(),
        P3Record::Shrunk { mu_used } => {
            format!("P3 holds with the centred pyramids of mu' = {mu_used}")
        }
        P3Record::Tilted(t) => format!("P3 holds with tilted sub-pyramids of scale {}", t.scale),
        P3Record::Both { mu_used, tilt } => format!(
            "P3 holds with the centred pyramids of mu' = {mu_used} and with tilted ones of \
             scale {}",
            tilt.scale
        ),
        P3Record::Fails {
            largest_mu,
            reason,
            tilt,
        } => format!(
            "P3 fails ({}; largest mu' {}{})",
            crate::io::printable(reason),
            largest_mu
                .as_ref()
                .map_or("none".to_string(), ToString::to_string),
            tilt.map_or(String::new(), |t| format!("; tilt {t:?}"))
        ),
    }
}

/// A region's box, values and forces (module docs).
fn audit_region(
    object: &Object,
    faces: [&Face; 4],
    signs: &Signs,
    region: &RegionRecord,
    manifest: &Manifest,
    weights: &Weights,
) -> Result<(), String> {
    let grasp_box = region
        .grasp_box()
        .ok_or_else(|| "a box without 8 ends on each side".to_string())?;
    in_faces(faces, &grasp_box)?;
    if !manifest.float {
        let measured = measure(grasp_box.clone(), faces, &object.centre_of_mass, weights);
        let differs = |what: &str, recorded: &Q, measured: &Q| {
            format!(
                "the record says {what} {recorded}, but its box gives {measured} (about {})",
                measured.to_decimal(6)
            )
        };
        if measured.u != region.u {
            return Err(differs("the shortest side u =", &region.u, &measured.u));
        }
        if measured.v != region.v {
            return Err(differs("the centring distance v =", &region.v, &measured.v));
        }
        if measured.value != region.optimum {
            return Err(differs("the optimum", &region.optimum, &measured.value));
        }
        if region.optimum > region.lp_optimum || region.optimum < value_below(&region.lp_optimum) {
            return Err(format!(
                "the recorded LP optimum {} is not the LP optimum of a box of value {} (which \
                 is at most the LP optimum and at least the 20-bit value below it)",
                region.lp_optimum, region.optimum
            ));
        }
    }
    audit_forces(faces, signs, region, &grasp_box, &manifest.mu)
}

/// Every corner of every rectangle in its face.
fn in_faces(faces: [&Face; 4], grasp_box: &GraspBox) -> Result<(), String> {
    for (i, face) in faces.iter().enumerate() {
        let (a, b) = (2 * i, 2 * i + 1);
        for (x, y) in [
            (&grasp_box.lower[a], &grasp_box.lower[b]),
            (&grasp_box.upper[a], &grasp_box.lower[b]),
            (&grasp_box.lower[a], &grasp_box.upper[b]),
            (&grasp_box.upper[a], &grasp_box.upper[b]),
        ] {
            if let Some(edge) = face.violated_edge(x, y) {
                return Err(format!(
                    "contact {i}: the box corner (a, b) = ({x}, {y}) is outside its face (edge \
                     constraint {edge})"
                ));
            }
        }
    }
    Ok(())
}

fn point(p: &super::record::Point) -> Result<Vec3, String> {
    match p.0.as_slice() {
        [x, y, z] => Ok(Vec3::new(x.clone(), y.clone(), z.clone())),
        _ => Err("a point without three coordinates".into()),
    }
}

/// The representative grasp's forces (module docs).
fn audit_forces(
    faces: [&Face; 4],
    signs: &Signs,
    region: &RegionRecord,
    grasp_box: &GraspBox,
    mu: &Q,
) -> Result<(), String> {
    if region.forces.is_empty() {
        return Ok(());
    }
    if region.forces.len() != 4 {
        return Err(format!("{} forces, not 4 (or none)", region.forces.len()));
    }
    let centre = grasp_box.centre();
    let focus = point(&region.focus)?;
    let mut sum = Vec3::zero();
    let mut moment = Vec3::zero();
    for (i, face) in faces.iter().enumerate() {
        let force = point(&region.forces[i])?;
        let x = face.point(&centre[2 * i], &centre[2 * i + 1]);
        let w = focus.sub(&x);
        let w = if signs[i] > 0 { w } else { w.neg() };
        if !force.cross(&w).is_zero() || !force.dot(&w).is_positive() {
            return Err(format!(
                "force {i} {force} is not a positive multiple of s_{i} (x0 - x_{i}) = {w} (focus \
                 point {focus}, contact {x} at the box centre)"
            ));
        }
        // Strictly inside the Coulomb cone of mu: f.N > 0 and |f|^2 |N|^2 - (f.N)^2 <
        // mu^2 (f.N)^2 (squared norms, exact).
        let n = &face.normal;
        let along = force.dot(n);
        let tangential = &(&force.norm_squared() * &n.norm_squared()) - &(&along * &along);
        if !along.is_positive() || tangential >= &(mu * mu) * &(&along * &along) {
            return Err(format!(
                "force {i} {force} is not strictly inside the Coulomb cone of mu = {mu} at face \
                 normal {n}"
            ));
        }
        sum = sum.add(&force);
        moment = moment.add(&x.cross(&force));
    }
    if !sum.is_zero() {
        return Err(format!("the forces sum to {sum}, not 0"));
    }
    if !moment.is_zero() {
        return Err(format!(
            "the moments of the forces (contacts at the box centre) sum to {moment}, not 0"
        ));
    }
    Ok(())
}
