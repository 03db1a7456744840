//! From quadruple records to the answer: regions ranked by their exact optimum, the
//! representative grasp (box centre) of each, and a summary that says why when there are
//! no regions.

use super::box_lp::{axis_lengths, GraspBox, GRASP_DIM};
use crate::grasp::{Face, Object};
use crate::linalg::Vec3;
use crate::num::Q;
use crate::plan::pyramids::{PyramidMode, PyramidsUsed};
use crate::plan::record::{
    q_list, q_option, q_text, sign_patterns, P3Record, PatternOutcome, Point, QuadrupleRecord,
    RegionRecord, Signs, TiltFailure, TiltRecord,
};
use crate::plan::store::Manifest;
use crate::proof::types::QualityBoundRecord;
use crate::quality::Metric;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One ranked region with its representative grasp.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RankedRegion {
    /// 1 for the best.
    pub rank: usize,
    pub quadruple: u64,
    pub faces: [usize; 4],
    pub signs: Signs,
    /// Which pyramids the region used: `full` (centred, of mu), `shrunk` (centred, of
    /// `mu_used < mu`) or `tilted` (`tilt`, inside the cones of mu); see `plan::pyramids`.
    #[serde(default)]
    pub pyramids: String,
    /// The friction coefficient the pyramids were built for (below the requested one when
    /// the cone was shrunk; mu itself for tilted sub-pyramids).
    #[serde(with = "q_text")]
    pub mu_used: Q,
    /// The tilted sub-pyramids the region was planned with (their axes, one per face, and
    /// common scale), when the centred pyramids fail P3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tilt: Option<TiltRecord>,
    #[serde(flatten)]
    pub region: RegionRecord,
    /// The box centre `(a1, b1, ..., a4, b4)`: the representative grasp.
    #[serde(with = "q_list")]
    pub grasp: Vec<Q>,
    /// The four contact points of the representative grasp, exact.
    pub contacts: Vec<Point>,
    /// The eight box sides in object units, `a1 b1 a2 b2 a3 b3 a4 b4` (each contact's
    /// rectangle is `a_i` by `b_i`), in decimal with [`SIDE_DIGITS`] significant digits:
    /// the sides of the certified box, within one part in 10^9 below the true lengths.
    #[serde(default)]
    pub sides: Vec<String>,
    /// The four contact rectangles in object coordinates, exact: for each contact its
    /// corners at `(a-, b-)`, `(a+, b-)`, `(a+, b+)`, `(a-, b+)`.
    #[serde(default)]
    pub rectangles: Vec<Vec<Point>>,
    /// The Ferrari-Canny quality of the region (`plan --quality`): epsilon at the
    /// representative grasp and a proved lower bound over the whole region.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quality: Option<RegionQualityRecord>,
    /// The quality bound as the region's proof records it (not in the result: the proof
    /// holds it).
    #[serde(skip)]
    pub quality_proof: Option<QualityBoundRecord>,
    /// The proof file of this region, relative to the plan directory (when written).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub proof: Option<String>,
    /// The claim of the written proof (`equilibrium` or `force-closure`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub claim: Option<String>,
    /// Why no proof could be built (float regions whose box leaves the exact region).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub proof_error: Option<String>,
}

/// A region's quality as a result records it (`quality::region`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RegionQualityRecord {
    pub metric: Metric,
    /// epsilon^2 at the representative grasp, exact.
    #[serde(with = "q_text")]
    pub representative_epsilon_squared: Q,
    /// Its root in decimal, for people.
    pub representative_epsilon: String,
    /// A proved lower bound on epsilon over every grasp of the region (0: none proved).
    #[serde(with = "q_text")]
    pub lower_bound: Q,
    /// How far a hull point can move over the region (`D / rho`), the bound's margin.
    #[serde(with = "q_text")]
    pub reach: Q,
    /// Why the quality could not be computed (then the bound is 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// The quality record of a ranked region, and the bound as its proof records it (when
/// there is one to record).
fn region_quality_record(
    object: &Object,
    region: &RankedRegion,
    mu: &Q,
    m: usize,
    metric: Metric,
) -> (RegionQualityRecord, Option<QualityBoundRecord>) {
    let point = |p: &Point| -> Option<Vec3> {
        let [x, y, z] = <[Q; 3]>::try_from(p.0.clone()).ok()?;
        Some(Vec3::new(x, y, z))
    };
    let contacts: Option<Vec<Vec3>> = region.contacts.iter().map(point).collect();
    let rectangles: Option<Vec<Vec<Vec3>>> = region
        .rectangles
        .iter()
        .map(|r| r.iter().map(point).collect())
        .collect();
    let computed = match (contacts, rectangles) {
        (Some(c), Some(r)) if c.len() == 4 && r.len() == 4 => {
            crate::quality::region::region_quality(object, &region.faces, &c, &r, mu, m, metric)
                .map_err(|e| e.to_string())
        }
        _ => Err("the region has no representative grasp".to_string()),
    };
    match computed {
        Ok(q) => {
            let proof = q.proof_record();
            let record = RegionQualityRecord {
                metric,
                representative_epsilon: crate::num::sqrt_below(
                    &q.representative.epsilon_squared,
                    1_000_000_000_000,
                )
                .to_decimal(9),
                representative_epsilon_squared: q.representative.epsilon_squared,
                lower_bound: q.lower_bound,
                reach: q.reach,
                error: None,
            };
            (record, proof)
        }
        Err(e) => (
            RegionQualityRecord {
                metric,
                representative_epsilon_squared: Q::zero(),
                representative_epsilon: "0".into(),
                lower_bound: Q::zero(),
                reach: Q::zero(),
                error: Some(e),
            },
            None,
        ),
    }
}

/// The counts that explain a plan's answer.
#[derive(Clone, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Summary {
    pub quadruples: u64,
    pub p3_holds: u64,
    /// Quadruples planned with a smaller mu' because P3 failed at mu (`--shrink-cone`).
    pub p3_shrunk: u64,
    /// Quadruples planned with tilted sub-pyramids because the centred ones fail P3.
    #[serde(default)]
    pub p3_tilted: u64,
    /// Quadruples planned both with shrunk centred pyramids and with tilted sub-pyramids
    /// (each sign pattern keeps the better region).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub p3_both: u64,
    /// Quadruples not planned because P3 fails.
    pub p3_fails: u64,
    /// Among them, those for which no pyramids inside the cones, tilted or not, can satisfy
    /// P3 (an LP proves that no directions in the cones sum to zero).
    #[serde(default)]
    pub tilt_impossible: u64,
    /// Among them, those for which tilted sub-pyramids exist in principle but none were found.
    #[serde(default)]
    pub tilt_not_found: u64,
    /// Among the quadruples that fail P3, the largest mu' at which one of them passes.
    #[serde(with = "q_option")]
    pub p3_best_mu: Option<Q>,
    /// The quadruple that passes at `p3_best_mu`.
    pub p3_best_faces: Option<[usize; 4]>,
    pub patterns: u64,
    pub empty_polytopes: u64,
    pub empty_boxes: u64,
    pub regions: u64,
    /// Quadruples that fail P3, rejected by the exact candidate filter without a record
    /// (`plan::candidates`; large objects only).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub p3_filtered: u64,
    /// When no quadruple could be planned: of (up to 64) failing quadruples, the one whose
    /// friction forces balance at the smallest mu (`nearest_mu`, about; none below 16).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nearest_faces: Option<[usize; 4]>,
    #[serde(default, with = "q_option", skip_serializing_if = "Option::is_none")]
    pub nearest_mu: Option<Q>,
}

fn is_zero(n: &u64) -> bool {
    *n == 0
}

/// Significant digits of the sides written in results.
pub const SIDE_DIGITS: usize = 9;

/// Which ranked regions a result keeps.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Selection {
    /// Keep only the best `top`.
    pub top: Option<usize>,
    /// Drop the regions whose shortest side, in object units, is below this (a finger's
    /// placement tolerance) before taking the best `top`.
    pub min_side: Option<Q>,
    /// Compute each kept region's quality under this metric (`plan --quality`).
    pub quality: Option<Metric>,
    /// Rank by the quality's lower bound (larger first; ties by the default order) before
    /// taking the best `top` (`plan --rank quality`; needs `quality`).
    pub by_quality: bool,
}

/// The result of a plan: what was planned, the summary, the ranked regions.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PlanResult {
    pub manifest: Manifest,
    /// Whether every quadruple of the run has a record.
    pub complete: bool,
    /// The signal (`SIGINT`, `SIGTERM`) that stopped the run before its shard was done;
    /// absent otherwise. `plan --resume` goes on where it stopped.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interrupted: Option<String>,
    pub summary: Summary,
    /// The `--min-side` of the selection, in object units.
    #[serde(default, with = "q_option")]
    pub min_side: Option<Q>,
    /// Regions dropped because their shortest side is below `min_side`.
    #[serde(default)]
    pub dropped_below_min_side: u64,
    /// What the best-first `--top` search searched and skipped (when it ran).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub best_first: Option<crate::plan::best_first::BestFirstSummary>,
    pub regions: Vec<RankedRegion>,
}

/// Counts the records' outcomes.
pub fn summarise<'a>(records: impl IntoIterator<Item = &'a QuadrupleRecord>) -> Summary {
    let mut summary = Summary::default();
    for record in records {
        summary.quadruples += 1;
        match &record.p3 {
            P3Record::Holds => summary.p3_holds += 1,
            P3Record::Shrunk { .. } => summary.p3_shrunk += 1,
            P3Record::Tilted(_) => summary.p3_tilted += 1,
            P3Record::Both { .. } => summary.p3_both += 1,
            P3Record::Fails {
                largest_mu, tilt, ..
            } => {
                summary.p3_fails += 1;
                match tilt {
                    Some(TiltFailure::Impossible) => summary.tilt_impossible += 1,
                    Some(TiltFailure::NotInInscribed | TiltFailure::NotFound) => {
                        summary.tilt_not_found += 1
                    }
                    None => {}
                }
                if let Some(mu) = largest_mu {
                    if summary.p3_best_mu.as_ref().is_none_or(|best| mu > best) {
                        summary.p3_best_mu = Some(mu.clone());
                        summary.p3_best_faces = Some(record.faces);
                    }
                }
            }
        }
        for pattern in &record.patterns {
            summary.patterns += 1;
            match &pattern.outcome {
                PatternOutcome::EmptyPolytope => summary.empty_polytopes += 1,
                PatternOutcome::EmptyBox { .. } => summary.empty_boxes += 1,
                PatternOutcome::Region(_) => summary.regions += 1,
            }
        }
    }
    summary
}

/// The position of a sign pattern in [`sign_patterns`] order (16 if not a pattern).
fn pattern_position(signs: &Signs) -> usize {
    sign_patterns()
        .iter()
        .position(|p| p == signs)
        .unwrap_or(16)
}

/// All regions, best first: by exact optimum (larger first), then quadruple index, then
/// sign-pattern order; those below `selection.min_side` dropped, then the best
/// `selection.top` kept.
pub fn rank(
    manifest: &Manifest,
    records: &BTreeMap<u64, QuadrupleRecord>,
    object: &Object,
    selection: &Selection,
) -> PlanResult {
    let mut found = Vec::new();
    for record in records.values() {
        for pattern in &record.patterns {
            let Some(used) = PyramidsUsed::of(&record.p3, pattern.tilted, &manifest.mu) else {
                continue;
            };
            if let PatternOutcome::Region(region) = &pattern.outcome {
                found.push((record, pattern.signs, used, region));
            }
        }
    }
    found.sort_by(|a, b| {
        b.3.optimum
            .cmp(&a.3.optimum)
            .then(a.0.index.cmp(&b.0.index))
            .then(pattern_position(&a.1).cmp(&pattern_position(&b.1)))
    });
    let before = found.len();
    if let Some(min_side) = &selection.min_side {
        found.retain(|(_, _, _, region)| &region.u >= min_side);
    }
    let dropped_below_min_side = (before - found.len()) as u64;
    let limit = selection.top.unwrap_or(found.len());
    let take = if selection.by_quality {
        found.len()
    } else {
        limit
    };
    let mut regions: Vec<RankedRegion> = found
        .into_iter()
        .take(take)
        .enumerate()
        .map(|(position, (record, signs, used, region))| {
            let grasp_box = region.grasp_box();
            let grasp = grasp_box
                .as_ref()
                .map(|b| b.centre().to_vec())
                .unwrap_or_default();
            let (sides, rectangles) = match &grasp_box {
                Some(b) => (
                    box_sides(object, &record.faces, b),
                    rectangles(object, &record.faces, b),
                ),
                None => (Vec::new(), Vec::new()),
            };
            RankedRegion {
                rank: position + 1,
                quadruple: record.index,
                faces: record.faces,
                signs,
                pyramids: used.kind(&manifest.mu).to_string(),
                mu_used: used.mu,
                tilt: used.tilt,
                region: region.as_ref().clone(),
                contacts: contact_points(object, &record.faces, &grasp),
                sides,
                rectangles,
                grasp,
                quality: None,
                quality_proof: None,
                proof: None,
                claim: None,
                proof_error: None,
            }
        })
        .collect();
    if let Some(metric) = selection.quality {
        for region in regions.iter_mut() {
            let (record, proof) =
                region_quality_record(object, region, &manifest.mu, manifest.cone, metric);
            region.quality = Some(record);
            region.quality_proof = proof;
        }
    }
    if selection.by_quality {
        let bound = |r: &RankedRegion| r.quality.as_ref().map(|q| q.lower_bound.clone());
        regions.sort_by(|a, b| bound(b).cmp(&bound(a)).then(a.rank.cmp(&b.rank)));
        regions.truncate(limit);
        for (position, region) in regions.iter_mut().enumerate() {
            region.rank = position + 1;
        }
    }
    PlanResult {
        manifest: manifest.clone(),
        complete: records.len() as u64 == manifest.quadruples,
        interrupted: None,
        summary: summarise(records.values()),
        min_side: selection.min_side.clone(),
        dropped_below_min_side,
        best_first: None,
        regions,
    }
}

/// The four faces of a quadruple, if they exist.
fn quadruple_faces<'a>(object: &'a Object, faces: &[usize; 4]) -> Option<[&'a Face; 4]> {
    let found: Vec<&Face> = faces.iter().filter_map(|&f| object.faces.get(f)).collect();
    found.try_into().ok()
}

/// The eight sides of a box in object units, as decimals (empty if a face is missing).
fn box_sides(object: &Object, faces: &[usize; 4], grasp_box: &GraspBox) -> Vec<String> {
    let Some(faces) = quadruple_faces(object, faces) else {
        return Vec::new();
    };
    grasp_box
        .sides(&axis_lengths(faces))
        .iter()
        .map(|side| side.to_decimal(SIDE_DIGITS))
        .collect()
}

/// The four rectangles of a box in object coordinates (empty if a face is missing).
pub fn rectangles(object: &Object, faces: &[usize; 4], grasp_box: &GraspBox) -> Vec<Vec<Point>> {
    let Some(faces) = quadruple_faces(object, faces) else {
        return Vec::new();
    };
    (0..4)
        .map(|i| {
            let (a, b) = (2 * i, 2 * i + 1);
            let (a0, a1) = (&grasp_box.lower[a], &grasp_box.upper[a]);
            let (b0, b1) = (&grasp_box.lower[b], &grasp_box.upper[b]);
            [(a0, b0), (a1, b0), (a1, b1), (a0, b1)]
                .iter()
                .map(|(a, b)| Point::of(&faces[i].point(a, b)))
                .collect()
        })
        .collect()
}

/// The contact points `x_i(a_i, b_i)` of a grasp on the given faces (empty if a face index
/// or the grasp is out of range).
pub fn contact_points(object: &Object, faces: &[usize; 4], grasp: &[Q]) -> Vec<Point> {
    if grasp.len() != GRASP_DIM {
        return Vec::new();
    }
    let mut points = Vec::new();
    for (i, &f) in faces.iter().enumerate() {
        let Some(face) = object.faces.get(f) else {
            return Vec::new();
        };
        points.push(Point(
            face.point(&grasp[2 * i], &grasp[2 * i + 1]).0.to_vec(),
        ));
    }
    points
}

/// The box of a ranked region.
pub fn region_box(region: &RankedRegion) -> Option<GraspBox> {
    region.region.grasp_box()
}

/// The sentences that explain an empty answer in the user's terms: which condition failed,
/// the quadruple that came nearest, and what would change the answer (or `None` when
/// there are regions). `mode` is the run's `--pyramids`.
pub fn why_empty(summary: &Summary, mu: &Q, mode: PyramidMode) -> Option<String> {
    if summary.regions > 0 {
        return None;
    }
    let faces_text = |f: &[usize; 4]| format!("{} {} {} {}", f[0], f[1], f[2], f[3]);
    let mut parts = Vec::new();
    let total = summary.quadruples + summary.p3_filtered;
    if total == 0 {
        return Some("no region: the object has fewer than four faces.".to_string());
    }
    let planned = summary.quadruples - summary.p3_fails;
    let failing = summary.p3_fails + summary.p3_filtered;
    if failing > 0 {
        let what = match mode {
            PyramidMode::Full => format!(
                "the centred friction pyramids of mu = {mu} fail P3 for {failing} of {total} \
                 quadruples (some choice of force directions, one per face, lies in a \
                 half-space, so the four forces cannot balance every way)"
            ),
            PyramidMode::Tilted => format!(
                "no tilted sub-pyramids satisfying P3 were found for {failing} of {total} \
                 quadruples"
            ),
            PyramidMode::Best | PyramidMode::Shrunk => format!(
                "for {failing} of {total} quadruples no friction pyramids inside the cones of \
                 mu = {mu} satisfy P3: their four face normals do not positively span R^3 \
                 (four faces on one side of the object), so centred pyramids fail at every mu'"
            ),
        };
        parts.push(what);
        if summary.p3_filtered > 0 {
            parts.push(format!(
                "{} of them were rejected by the exact candidate filter without a record",
                summary.p3_filtered
            ));
        }
        if summary.tilt_impossible > 0 {
            parts.push(format!(
                "for {} of them no forces inside the friction cones can balance at all (an LP \
                 proves no directions in the cones sum to zero)",
                summary.tilt_impossible
            ));
        }
        if summary.tilt_not_found > 0 {
            parts.push(format!(
                "for {} of them tilted sub-pyramids may exist but none were found",
                summary.tilt_not_found
            ));
        }
    }
    if planned > 0 {
        parts.push(format!(
            "{planned} quadruples have pyramids that pass P3, but for every sign pattern the \
             concurrent-grasp polytope is empty ({} patterns) or holds no box with positive \
             sides ({} patterns): no four independent contact regions exist there",
            summary.empty_polytopes, summary.empty_boxes
        ));
    }
    let mut advice = Vec::new();
    match (&summary.p3_best_mu, &summary.p3_best_faces, mode) {
        (Some(best), Some(faces), PyramidMode::Full) => advice.push(format!(
            "faces {} would pass with the centred pyramids of mu' = {} (about {}): \
             --pyramids best (the default) plans it so",
            faces_text(faces),
            best,
            best.to_decimal(4)
        )),
        (_, _, PyramidMode::Full | PyramidMode::Shrunk)
            if failing > 0 && summary.nearest_faces.is_none() =>
        {
            advice.push("--pyramids best also tries tilted sub-pyramids".to_string())
        }
        _ => {}
    }
    match (&summary.nearest_faces, &summary.nearest_mu) {
        (Some(faces), Some(need)) if need <= mu => advice.push(format!(
            "forces inside the cones of faces {} can already balance at mu = {mu}: {}",
            faces_text(faces),
            match mode {
                PyramidMode::Best => {
                    "--pyramids tilted tries tilted sub-pyramids for every quadruple (the \
                     default tilts only those whose forces balance within mu/8)"
                }
                PyramidMode::Tilted => "a pyramid with more sides (--cone 8) may find them",
                _ => "tilted sub-pyramids (--pyramids best, the default) may give regions",
            }
        )),
        (Some(faces), Some(need)) => advice.push(format!(
            "the nearest quadruple, faces {}, has forces inside its cones that balance from \
             mu = {} on: a higher friction coefficient (rubber fingertips have 0.5 to 1) \
             would give it pyramids",
            faces_text(faces),
            need.to_decimal(4)
        )),
        (Some(faces), None) => advice.push(format!(
            "even the nearest quadruple, faces {}, has no balancing forces below mu = 16: \
             this object has no four faces a four-finger grasp with friction can use",
            faces_text(faces)
        )),
        _ => {}
    }
    let mut text = format!("no region: {}.", parts.join("; "));
    if !advice.is_empty() {
        text.push_str(&format!(" What would change it: {}.", advice.join("; ")));
    }
    Some(text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::record::PatternRecord;

    fn region(optimum: i64) -> PatternOutcome {
        PatternOutcome::Region(Box::new(RegionRecord {
            facets: 1,
            vertex_rows: 2,
            lower: vec![Q::zero(); 8],
            upper: vec![Q::one(); 8],
            u: Q::one(),
            v: Q::zero(),
            optimum: Q::from_int(optimum),
            lp_optimum: Q::from_int(optimum),
            focus: Point(vec![Q::zero(); 3]),
            forces: Vec::new(),
        }))
    }

    fn record(index: u64, p3: P3Record, outcomes: Vec<(Signs, PatternOutcome)>) -> QuadrupleRecord {
        QuadrupleRecord {
            index,
            faces: [0, 1, 2, index as usize + 3],
            p3,
            patterns: outcomes
                .into_iter()
                .map(|(signs, outcome)| PatternRecord {
                    signs,
                    tilted: false,
                    outcome,
                })
                .collect(),
        }
    }

    #[test]
    fn summary_counts_and_best_mu() {
        let records = [
            record(
                0,
                P3Record::Fails {
                    largest_mu: Some(Q::new(1, 3).unwrap()),
                    reason: String::new(),
                    tilt: None,
                },
                vec![],
            ),
            record(
                1,
                P3Record::Fails {
                    largest_mu: Some(Q::new(2, 5).unwrap()),
                    reason: String::new(),
                    tilt: None,
                },
                vec![],
            ),
            record(
                2,
                P3Record::Fails {
                    largest_mu: None,
                    reason: String::new(),
                    tilt: None,
                },
                vec![],
            ),
            record(
                3,
                P3Record::Holds,
                vec![
                    ([1, 1, 1, 1], PatternOutcome::EmptyPolytope),
                    (
                        [1, 1, 1, -1],
                        PatternOutcome::EmptyBox {
                            facets: 3,
                            vertex_rows: 4,
                        },
                    ),
                ],
            ),
        ];
        let summary = summarise(records.iter());
        assert_eq!(summary.quadruples, 4);
        assert_eq!(summary.p3_fails, 3);
        assert_eq!(summary.p3_best_mu, Some(Q::new(2, 5).unwrap()));
        assert_eq!(summary.p3_best_faces, Some([0, 1, 2, 4]));
        assert_eq!(summary.empty_polytopes, 1);
        assert_eq!(summary.empty_boxes, 1);
        let text = why_empty(&summary, &Q::new(1, 2).unwrap(), PyramidMode::Full).unwrap();
        assert!(text.contains("fail P3 for 3 of 4 quadruples"), "{text}");
        assert!(text.contains("mu' = 2/5"), "{text}");
        assert!(text.contains("--pyramids best"), "{text}");
        assert!(
            text.contains("holds no box with positive sides (1 patterns)"),
            "{text}"
        );
        let tilted = Summary {
            tilt_not_found: 1,
            nearest_faces: Some([0, 1, 2, 4]),
            nearest_mu: Some(Q::new(5, 8).unwrap()),
            ..summary
        };
        let text = why_empty(&tilted, &Q::new(1, 2).unwrap(), PyramidMode::Best).unwrap();
        assert!(text.contains("tilted sub-pyramids may exist"), "{text}");
        assert!(text.contains("faces 0 1 2 4, has forces"), "{text}");
        assert!(text.contains("mu = 0.625 on"), "{text}");
        assert!(!text.contains("--pyramids best"), "{text}");
    }

    #[test]
    fn filtered_quadruples_are_counted_as_failing_p3() {
        // A large run whose quadruples the candidate filter all rejected: no records, but
        // the object has four faces and the answer must say that P3 fails, not that.
        let summary = Summary {
            p3_filtered: 1_578_481,
            ..Summary::default()
        };
        let text = why_empty(&summary, &Q::new(1, 4).unwrap(), PyramidMode::Best).unwrap();
        assert!(!text.contains("fewer than four faces"), "{text}");
        assert!(
            text.contains("for 1578481 of 1578481 quadruples no friction pyramids"),
            "{text}"
        );
        assert!(
            text.contains("rejected by the exact candidate filter"),
            "{text}"
        );
    }

    #[test]
    fn ranking_is_by_optimum_then_index_then_pattern() {
        let records: BTreeMap<u64, QuadrupleRecord> = [
            record(
                0,
                P3Record::Holds,
                vec![([1, -1, 1, 1], region(2)), ([1, 1, 1, 1], region(2))],
            ),
            record(1, P3Record::Holds, vec![([1, 1, 1, 1], region(5))]),
            record(2, P3Record::Holds, vec![([-1, 1, 1, 1], region(2))]),
        ]
        .into_iter()
        .map(|r| (r.index, r))
        .collect();
        let manifest = crate::plan::store::tests_support::manifest();
        let object = Object {
            vertices: Vec::new(),
            faces: Vec::new(),
            centre_of_mass: crate::linalg::Vec3::zero(),
            is_convex: true,
        };
        let result = rank(&manifest, &records, &object, &Selection::default());
        let order: Vec<(u64, Signs)> = result
            .regions
            .iter()
            .map(|r| (r.quadruple, r.signs))
            .collect();
        assert_eq!(
            order,
            vec![
                (1, [1, 1, 1, 1]),
                (0, [1, 1, 1, 1]),
                (0, [1, -1, 1, 1]),
                (2, [-1, 1, 1, 1])
            ]
        );
        assert_eq!(result.regions[0].rank, 1);
        assert_eq!(result.regions[0].grasp, vec![Q::new(1, 2).unwrap(); 8]);
        assert!(!result.complete);
        let top2 = Selection {
            top: Some(2),
            ..Selection::default()
        };
        assert_eq!(rank(&manifest, &records, &object, &top2).regions.len(), 2);
        assert_eq!(
            why_empty(&result.summary, &manifest.mu, PyramidMode::Best),
            None
        );
    }
}
