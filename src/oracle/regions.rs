//! Claims about regions: a box (or a rectangle per contact) claimed to be a region of
//! force-closure grasps or of concurrent equilibrium grasps, decided exactly at its 256
//! vertices (`regions::claim`); VERIFIED, REFUTED with a counterexample vertex, or
//! UNDECIDED, and the region proof of every box that is a concurrent-grasp region.

use crate::formats::region_claims::{NamedClaim, OffPlane, RegionClaimKind, RegionClaimsFile};
use crate::formats::FormatError;
use crate::grasp::coulomb::{cone_verdict, ConeContact, ConeVerdict};
use crate::grasp::friction::Pyramid;
use crate::grasp::verdict::{self, Verdict};
use crate::num::Q;
use crate::proof::types::CLAIM_FORCE_CLOSURE;
use crate::proof::writer::{region_proof, RegionInput};
use crate::proof::RegionsProof;
use crate::regions::claim::{
    box_vertex, claim_pyramids, decide_box, vertex_grasp, BoxClaim, BoxDecision, Concurrency,
    VERTICES,
};
use serde_json::{json, Value};

/// The conclusion for one claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    Verified,
    Refuted,
    Undecided,
}

impl Status {
    /// The word the report prints: `VERIFIED`, `REFUTED`, `UNDECIDED`.
    pub fn name(self) -> &'static str {
        match self {
            Status::Verified => "VERIFIED",
            Status::Refuted => "REFUTED",
            Status::Undecided => "UNDECIDED",
        }
    }
}

/// A counterexample: a box vertex and why it contradicts the claim.
pub struct Counterexample {
    pub vertex: usize,
    pub reason: String,
}

/// What the exact certificate at a counterexample vertex shows for the true Coulomb cones of
/// mu (the verdicts are for the inscribed pyramids, which lie strictly inside them).
fn cone_conclusion(
    file: &RegionClaimsFile,
    claim: &BoxClaim,
    vertex: usize,
) -> Option<ConeVerdict> {
    let pyramids = claim_pyramids(&file.object, claim, &file.mu, file.m).ok()?;
    let v = box_vertex(&file.object, claim, vertex);
    let certificate = verdict::decide_grasp(&vertex_grasp(&v, &pyramids)).ok()?;
    let cones: Vec<ConeContact> = (0..4)
        .map(|i| ConeContact {
            point: v.points[i].clone(),
            normal: file.object.faces[claim.faces[i]].normal.clone(),
            mu: file.mu.clone(),
        })
        .collect();
    Some(cone_verdict(&certificate, &cones))
}

/// A decided claim with everything the report says.
pub struct Judged {
    pub label: String,
    pub kind: RegionClaimKind,
    pub claim: BoxClaim,
    /// The contacts whose rectangles are off their face's plane (the claim is then refuted,
    /// whatever the decision of the corners' projections says).
    pub off_plane: Vec<OffPlane>,
    pub decision: BoxDecision,
    pub status: Status,
    pub counterexample: Option<Counterexample>,
    /// Why an undecided claim is undecided.
    pub undecided: Option<String>,
    /// Whether a region proof with the force-closure claim passes the checker.
    pub whole_box_force_closure: Result<(), String>,
    /// The region proof the checker accepts, when the box is a concurrent-grasp region.
    pub proof: Option<RegionsProof>,
    /// For a counterexample vertex whose contacts are in their faces: the conclusion for
    /// the true Coulomb cones.
    pub cones: Option<ConeVerdict>,
}

pub fn signs_text(signs: &[i8; 4]) -> String {
    signs
        .iter()
        .map(|&s| if s < 0 { '-' } else { '+' })
        .collect()
}

/// The counterexample to the force-closure claim, if any.
fn force_closure_counterexample(d: &BoxDecision, faces: &[usize; 4]) -> Option<Counterexample> {
    if let Some(o) = &d.outside {
        return Some(outside_counterexample(o.vertex, o.contact, o.edge, faces));
    }
    d.first_not_force_closure().map(|vertex| Counterexample {
        vertex,
        reason: format!(
            "not force closure (exact verdict: {})",
            d.verdicts.get(vertex).copied().unwrap_or(Verdict::None)
        ),
    })
}

fn outside_counterexample(
    vertex: usize,
    contact: usize,
    edge: usize,
    faces: &[usize; 4],
) -> Counterexample {
    Counterexample {
        vertex,
        reason: format!(
            "contact {contact} lies outside face {} (edge constraint {edge})",
            faces[contact]
        ),
    }
}

/// The status of the equilibrium claim, its counterexample, or why it is undecided.
fn equilibrium_status(
    d: &BoxDecision,
    faces: &[usize; 4],
) -> (Status, Option<Counterexample>, Option<String>) {
    if let Some(o) = &d.outside {
        let c = outside_counterexample(o.vertex, o.contact, o.edge, faces);
        return (Status::Refuted, Some(c), None);
    }
    if let Some(vertex) = d.first_without_equilibrium() {
        let reason = "no equilibrium (exact verdict: none)".to_string();
        return (
            Status::Refuted,
            Some(Counterexample { vertex, reason }),
            None,
        );
    }
    match &d.concurrency {
        Concurrency::Certified { .. } => (Status::Verified, None, None),
        Concurrency::NoFocusPoint { signs, vertex } => {
            let reason = format!("no focus point for signs {}", signs_text(signs));
            let c = Counterexample {
                vertex: *vertex,
                reason,
            };
            (Status::Refuted, Some(c), None)
        }
        Concurrency::NoCommonPattern { vertex } => {
            let reason =
                "no focus point for any sign pattern that has one at every lower-numbered \
                          vertex (no pattern fits the whole box)"
                    .to_string();
            let c = Counterexample {
                vertex: *vertex,
                reason,
            };
            (Status::Refuted, Some(c), None)
        }
        Concurrency::P3Fails(failure) => (
            Status::Undecided,
            None,
            Some(format!(
                "P3 fails for the four pyramids ({failure}), so focus points would not give \
                 equilibrium; every vertex is in equilibrium, but only the vertices were checked"
            )),
        ),
        Concurrency::OutsideFace => (Status::Refuted, None, None),
    }
}

/// Builds the region proof of a concurrent box (the builder runs the checker on it and keeps
/// the strongest claim accepted).
fn concurrent_region_proof(
    file: &RegionClaimsFile,
    number: usize,
    claim: &BoxClaim,
    decision: &BoxDecision,
    pyramids: &[Pyramid],
) -> Result<RegionsProof, String> {
    let Concurrency::Certified { signs } = decision.concurrency else {
        return Err("the box is not certified as a concurrent-grasp region".to_string());
    };
    let bounds = claim.bounds().ok_or_else(|| {
        "the rectangles are not boxes in the faces' (a, b) coordinates, and a region proof \
         holds boxes only"
            .to_string()
    })?;
    let object_format = crate::proof::writer::object_format(&file.object_file)
        .map_err(|e| format!("no region proof: {e}"))?;
    let input = RegionInput {
        object: &file.object,
        object_path: &file.object_path,
        object_format,
        object_bytes: &file.object_bytes,
        mu: &file.mu,
        number,
        faces: claim.faces,
        signs,
        pyramids: [&pyramids[0], &pyramids[1], &pyramids[2], &pyramids[3]],
        bounds,
        quality: None,
    };
    region_proof(&input).map_err(|e| format!("no region proof: {e}"))
}

/// `Ok` when the proof's claim is force closure over the whole box.
fn whole_box_force_closure(proof: &Result<RegionsProof, String>) -> Result<(), String> {
    let proof = proof.as_ref().map_err(Clone::clone)?;
    match proof.regions.first() {
        Some(r) if r.claim == CLAIM_FORCE_CLOSURE => Ok(()),
        _ => Err(
            "the checker accepts only non-marginal equilibrium: no certificate that the \
             contacts are never collinear (docs/PROOF_FORMAT.md, item 6)"
                .to_string(),
        ),
    }
}

/// Decides one claim exactly (a claim that cannot be decided at all, such as a face index
/// beyond the object's, is an error placed at `regions[i]`).
pub fn judge(
    file: &RegionClaimsFile,
    index: usize,
    named: &NamedClaim,
) -> Result<Judged, FormatError> {
    let in_region = |e: String| FormatError::at(format!("regions[{index}]"), e);
    let claim = &named.claim;
    let decision =
        decide_box(&file.object, claim, &file.mu, file.m).map_err(|e| in_region(e.to_string()))?;
    let pyramids = claim_pyramids(&file.object, claim, &file.mu, file.m)
        .map_err(|e| in_region(e.to_string()))?;
    let (status, counterexample, undecided) = match named.kind {
        // A rectangle not on its face's plane holds no contact of the object: a wrong claim,
        // refuted with the distance (`OffPlane::reason`), before any vertex is decided.
        _ if !named.off_plane.is_empty() => (Status::Refuted, None, None),
        RegionClaimKind::ForceClosure => {
            match force_closure_counterexample(&decision, &claim.faces) {
                Some(c) => (Status::Refuted, Some(c), None),
                None => (Status::Verified, None, None),
            }
        }
        RegionClaimKind::Equilibrium => equilibrium_status(&decision, &claim.faces),
    };
    let cones = match (&counterexample, &decision.outside) {
        (Some(c), None) => cone_conclusion(file, claim, c.vertex),
        _ => None,
    };
    let proof = if named.off_plane.is_empty() {
        concurrent_region_proof(file, index + 1, claim, &decision, &pyramids)
    } else {
        Err("no region proof: a rectangle is not on its face's plane".to_string())
    };
    let whole = whole_box_force_closure(&proof);
    Ok(Judged {
        label: named.label.clone(),
        kind: named.kind,
        claim: claim.clone(),
        off_plane: named.off_plane.clone(),
        decision,
        status,
        counterexample,
        undecided,
        whole_box_force_closure: whole,
        proof: proof.ok(),
        cones,
    })
}

/// Decides every claim of a file.
pub fn judge_all(file: &RegionClaimsFile) -> Result<Vec<Judged>, FormatError> {
    file.regions
        .iter()
        .enumerate()
        .map(|(i, named)| judge(file, i, named))
        .collect()
}

/// How many claims have `status`.
pub fn count(judged: &[Judged], status: Status) -> usize {
    judged.iter().filter(|j| j.status == status).count()
}

/// The report as `certify-grasp oracle --regions --json` prints it.
pub fn report_json(file: &RegionClaimsFile, judged: &[Judged]) -> Value {
    let list: Vec<Value> = judged.iter().map(|j| judged_json(file, j)).collect();
    json!({ "regions": list })
}

/// What was checked at the vertices, as one line.
pub fn vertices_checked(d: &BoxDecision) -> String {
    match &d.outside {
        Some(o) => format!(
            "the contacts of every vertex against their faces; vertex {} has a contact \
             outside its face, so no verdicts were computed",
            o.vertex
        ),
        None => format!(
            "every vertex ({VERTICES} of {VERTICES}), exact verdict for the inscribed pyramids: \
             force-closure at {}, marginal at {}, none at {}",
            d.count(Verdict::ForceClosure),
            d.count(Verdict::Marginal),
            d.count(Verdict::None)
        ),
    }
}

/// What the concurrent-grasp test showed, as one line.
pub fn equilibrium_line(d: &BoxDecision) -> String {
    match &d.concurrency {
        Concurrency::Certified { signs } => format!(
            "the whole box is in non-marginal equilibrium (signs {}: a focus point at every \
             vertex, P3 holds, and P_s is convex)",
            signs_text(signs)
        ),
        Concurrency::NoFocusPoint { signs, vertex } => format!(
            "not a concurrent-grasp region: vertex {vertex} has no focus point for signs {}",
            signs_text(signs)
        ),
        Concurrency::NoCommonPattern { vertex } => format!(
            "not a concurrent-grasp region: no sign pattern has a focus point at every vertex \
             (the last candidates fail at vertex {vertex})"
        ),
        Concurrency::P3Fails(f) => format!("not certified: P3 fails ({f})"),
        Concurrency::OutsideFace => "not a region of grasps of the object".to_string(),
    }
}

pub fn force_closure_line(j: &Judged) -> String {
    match &j.whole_box_force_closure {
        Ok(()) => "the whole box (Proposition 1: the region proof with the force-closure claim \
                   passes the checker: non-marginal equilibrium, and the contacts are never \
                   collinear)"
            .to_string(),
        Err(why) => format!("only the vertices were checked inside the box ({why})"),
    }
}

fn judged_json(file: &RegionClaimsFile, j: &Judged) -> Value {
    let counterexample = j.counterexample.as_ref().map(|c| {
        let v = box_vertex(&file.object, &j.claim, c.vertex);
        let contacts: Vec<Value> = (0..4)
            .map(|i| {
                json!({
                    "face": j.claim.faces[i],
                    "a": v.ab[i].0.to_string(),
                    "b": v.ab[i].1.to_string(),
                    "point": v.points[i].0.iter().map(Q::to_string).collect::<Vec<_>>(),
                })
            })
            .collect();
        json!({
            "vertex": c.vertex,
            "reason": c.reason,
            "contacts": contacts,
            "cones": j.cones.map(ConeVerdict::name),
        })
    });
    let d = &j.decision;
    let certified_signs = match &d.concurrency {
        Concurrency::Certified { signs } => Some(signs.to_vec()),
        _ => None,
    };
    json!({
        "name": j.label,
        "off_plane": j.off_plane.iter().map(|o| json!({
            "contact": o.contact,
            "corner": o.corner,
            "face": o.face,
            "point": o.point.0.iter().map(Q::to_string).collect::<Vec<_>>(),
            "distance_squared": o.distance_squared.to_string(),
            "distance": o.distance_text(),
            "reason": o.reason(),
        })).collect::<Vec<_>>(),
        "claim": j.kind.name(),
        "status": j.status.name(),
        "counterexample": counterexample,
        "undecided": j.undecided,
        "contacts_outside_faces": d.outside.is_some(),
        "verdicts": {
            "force-closure": d.count(Verdict::ForceClosure),
            "marginal": d.count(Verdict::Marginal),
            "none": d.count(Verdict::None),
        },
        "equilibrium_whole_box": certified_signs.is_some(),
        "equilibrium_signs": certified_signs,
        "equilibrium": equilibrium_line(d),
        "force_closure_whole_box": j.whole_box_force_closure.is_ok(),
        "proof_claim": j.proof.as_ref().and_then(|p| p.regions.first()).map(|r| r.claim.clone()),
        "force_closure": force_closure_line(j),
    })
}
